// quadrotor_sim_bench: how fast the vehicle runtime steps an airframe and
// optionally a second one (the one with every aerodynamic term on), in the
// same run, their runs alternating; with --raycast, how fast a world's
// scene casts rays. Prints one figure per line, `name value`. A benchmark,
// not a test.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "quadrotor_sim/core/config/config_error.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/geometry/scene.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"

namespace qs = quadrotor_sim;

namespace {

using Clock = std::chrono::steady_clock;

/// The flight each airframe is timed on: slightly unequal rotors around hover from
/// rest at 1 m, a climbing, turning flight (no ground contact after lift-off).
qs::RotorVector bench_command(const qs::Airframe& airframe) {
  qs::RotorVector u = qs::Allocation(airframe).hover_speeds(airframe) * 1.02;
  u(0) *= 1.001;
  return u;
}

/// Steps per second of wall time over `steps` steps of one vehicle, or a
/// negative value if a step failed.
double core_steps_per_second(const qs::Airframe& airframe, long steps, double dt) {
  qs::WorldOptions options;
  options.dt = dt;
  options.odom_rate = options.imu_rate = options.status_rate = 0.0;  // stepping alone
  qs::VehicleOptions vehicle_options;
  vehicle_options.initial_position = Eigen::Vector3d(0, 0, 1);
  vehicle_options.command_timeout = 1e300;  // the command holds for the whole run
  vehicle_options.restart_on_failure = false;
  vehicle_options.sensors.enabled = false;  // no GPS, magnetometer, barometer either

  qs::World world(options);
  qs::Vehicle& vehicle = world.add_vehicle(airframe, vehicle_options);
  vehicle.command(bench_command(airframe));
  const auto start = Clock::now();
  for (long k = 0; k < steps; ++k) {
    world.step();
    if (vehicle.last_step().failed) {
      std::fprintf(stderr, "quadrotor_sim_bench: %s\n", vehicle.last_step().error.c_str());
      return -1.0;
    }
  }
  return steps / std::chrono::duration<double>(Clock::now() - start).count();
}

/// Rays one thread casts per second of wall time and of its CPU time:
/// `rays` rays from points inside the horizontal extent of the world's
/// shapes' centres, 0.5 to 5 m over the ground (z = 0, in the scene as a
/// sensor sees it) and 0.3 m or more from every shape (or where the 1,000th
/// try falls), in uniformly random directions, 30 m of range, cast in batches
/// of 1,024; the best of five passes over them. The same rays go through a
/// second scene whose Embree kernels are the CPU's widest (SceneOptions::
/// max_isa ""), the two scenes' passes alternating: the `_widest_isa`
/// figures, against which the default (AVX2 at most) is chosen.
int raycast(const std::string& world_file, long rays) {
  qs::WorldGeometry world;
  try {
    world = qs::load_world_geometry(world_file);
  } catch (const qs::ConfigError& e) {
    std::fprintf(stderr, "quadrotor_sim_bench: %s\n", e.what());
    return 2;
  }
  qs::SceneOptions options;
  options.ground_height = 0.0;
  const qs::Scene scene(world, options);
  options.max_isa = "";
  const qs::Scene widest(world, options);
  Eigen::Vector2d lo, hi;
  qs::bench::extent(world, lo, hi);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g;
  qs::Rows3 origins(rays, 3), directions(rays, 3);
  for (long i = 0; i < rays; ++i) {
    Eigen::Vector3d o;
    int tries = 0;
    do {
      o = Eigen::Vector3d(lo.x() + (hi.x() - lo.x()) * u(rng), lo.y() + (hi.y() - lo.y()) * u(rng), 0.5 + 4.5 * u(rng));
    } while (scene.deepest_contact(o, 0.3).shape >= 0 && ++tries < 1000);
    origins.row(i) = o;
    directions.row(i) = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  }
  constexpr long kBatch = 1024;
  qs::RayHits hits;
  struct Figures {
    double best = 0.0, best_cpu = 0.0;
    long hit_count = 0;
  };
  const auto pass = [&](const qs::Scene& s, Figures& f) {
    f.hit_count = 0;
    const auto start = Clock::now();
    const double cpu_start = qs::bench::thread_cpu_seconds();
    for (long first = 0; first < rays; first += kBatch) {
      const long n = std::min(kBatch, rays - first);
      s.cast_rays(origins.middleRows(first, n), directions.middleRows(first, n), 30.0, hits);
      f.hit_count += (hits.shape.array() >= 0).count();
    }
    f.best_cpu = std::max(f.best_cpu, rays / (qs::bench::thread_cpu_seconds() - cpu_start));
    f.best = std::max(f.best, rays / std::chrono::duration<double>(Clock::now() - start).count());
  };
  Figures chosen, wide;
  for (int k = 0; k < 5; ++k) {
    pass(scene, chosen);
    pass(widest, wide);
  }
  if (chosen.hit_count != wide.hit_count) {
    std::fprintf(stderr, "quadrotor_sim_bench: the two scenes' rays hit %ld and %ld shapes\n", chosen.hit_count,
                 wide.hit_count);
    return 1;
  }
  std::fprintf(stderr, "# %d shapes, %.3f of the rays hit one within 30 m\n", scene.shape_count(),
               static_cast<double>(chosen.hit_count) / rays);
  std::printf("raycast_rays_per_second %.0f\n", chosen.best);
  std::printf("raycast_rays_per_cpu_second %.0f\n", chosen.best_cpu);
  std::printf("raycast_rays_per_second_widest_isa %.0f\n", wide.best);
  std::printf("raycast_rays_per_cpu_second_widest_isa %.0f\n", wide.best_cpu);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && argc <= 4 && std::string(argv[1]) == "--raycast") {
    return raycast(argv[2], argc > 3 ? std::stol(argv[3]) : 1000000);
  }
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr,
                 "usage: quadrotor_sim_bench AIRFRAME.yaml [steps [AERO_AIRFRAME.yaml]]\n"
                 "       quadrotor_sim_bench --raycast WORLD.yaml [rays]\n");
    return 2;
  }
  std::vector<qs::Airframe> airframes;
  for (int k = 1; k < argc; k += 2) {
    try {
      airframes.push_back(qs::load_airframe(argv[k]));
    } catch (const qs::AirframeError& e) {
      std::fprintf(stderr, "quadrotor_sim_bench: %s\n", e.what());
      return 2;
    }
  }
  const long steps = argc > 2 ? std::stol(argv[2]) : 5000000;
  const double dt = 0.001;
  // The runs, in the order they alternate: the core on each airframe.
  std::vector<std::function<double()>> runs;
  for (const qs::Airframe& a : airframes) runs.push_back([&a, steps, dt] { return core_steps_per_second(a, steps, dt); });
  // The runs alternate, so that all see the same drift of a shared machine.
  // Rates: best of the repeats. Ratios: the median over the repeats of the
  // ratio within one repeat (runs next to each other in time).
  constexpr int kRepeats = 5;
  std::vector<std::vector<double>> rates(runs.size());
  for (int repeat = 0; repeat < kRepeats; ++repeat) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const double rate = runs[i]();
      if (rate < 0.0) return 1;
      rates[i].push_back(rate);
    }
  }
  const auto best = [&](std::size_t i) { return *std::max_element(rates[i].begin(), rates[i].end()); };
  const auto median_ratio = [&](std::size_t a, std::size_t b) {
    std::vector<double> r;
    for (int k = 0; k < kRepeats; ++k) r.push_back(rates[a][k] / rates[b][k]);
    std::nth_element(r.begin(), r.begin() + kRepeats / 2, r.end());
    return r[kRepeats / 2];
  };
  std::printf("rk4_steps_per_second %.0f\n", best(0));
  std::printf("simulated_seconds_per_wall_second %.0f\n", best(0) * dt);
  if (airframes.size() > 1) {
    std::printf("aero_rk4_steps_per_second %.0f\n", best(1));
    std::printf("aero_speed_ratio %.3f\n", median_ratio(1, 0));
  }
  return 0;
}
