// quadrotor_sim_world_bench: the depth camera in a world of obstacles,
// through the World as the simulator steps it (the airframe's
// sensors.depth_camera section, sampled on the step grid). Prints one
// figure per line, `name value`. A benchmark, not a test.
//
//   quadrotor_sim_world_bench depth WORLD.yaml AIRFRAME.yaml [frames]
//     one vehicle inside the world's obstacles, a 640 x 480 depth camera
//     (horizontal_fov 1.5 rad, 0.1 to 10 m, noise on) sampled every step,
//     one thread: depth_frames_per_second and depth_frames_per_cpu_second,
//     the best of three runs of `frames` frames (default 60).
//   quadrotor_sim_world_bench drones WORLD.yaml AIRFRAME.yaml N [sim_seconds [threads]]
//     N vehicles hovering 1.5 m up, spread over the obstacles' extent, each
//     with a 64 x 48 depth camera at 30 Hz, 1 kHz physics, on `threads`
//     threads (default: every core): drones_with_depth_rtf, sim seconds per
//     wall second over `sim_seconds` (default 5) after one of warm-up, and
//     drones_with_depth_cpu_seconds_per_sim_second, the process's CPU time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <sys/resource.h>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "quadrotor_sim/core/config/config_error.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"
#include "quadrotor_sim/core/sensors/sensor_list.hpp"

namespace qs = quadrotor_sim;

namespace {

using Clock = std::chrono::steady_clock;

/// CPU seconds every thread of this process has run, user and system.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// The airframe with its depth camera as given and every other sensor off.
qs::Airframe with_depth_camera(qs::Airframe airframe, int width, int height, double rate) {
  qs::for_each_sensor([&](auto tag) {
    using S = typename decltype(tag)::Traits;
    qs::config_of<S>(airframe.sensors).enabled = false;
  });
  qs::DepthCameraConfig& c = airframe.sensors.depth_camera;
  c.enabled = true;
  c.noise = true;
  c.rate = rate;
  c.width = width;
  c.height = height;
  c.horizontal_fov = 1.5;  // rad: a RealSense D435's 87 deg
  c.min_range = 0.1;
  c.max_range = 10.0;
  return airframe;
}

/// The point nearest `wanted` on a 0.25 m grid around it whose 0.5 m sphere
/// touches none of the scene's shapes (`wanted` itself with no scene).
Eigen::Vector3d free_point(const qs::Scene* scene, const Eigen::Vector3d& wanted) {
  if (scene == nullptr) return wanted;
  for (int ring = 0; ring < 40; ++ring) {
    for (int i = -ring; i <= ring; ++i) {
      for (int j = -ring; j <= ring; ++j) {
        if (std::max(std::abs(i), std::abs(j)) != ring) continue;
        const Eigen::Vector3d p = wanted + 0.25 * Eigen::Vector3d(i, j, 0.0);
        if (scene->deepest_contact(p, 0.5).shape < 0) return p;
      }
    }
  }
  return wanted;
}

qs::WorldOptions world_options(const std::string& world_file, int threads) {
  qs::WorldOptions options;
  options.dt = 0.001;
  options.odom_rate = options.imu_rate = options.status_rate = 0.0;  // the sensors' own work alone
  options.threads = threads;
  options.world = world_file;
  return options;
}

qs::VehicleOptions hovering_at(const Eigen::Vector3d& p) {
  qs::VehicleOptions v;
  v.initial_position = p;
  v.start_at_hover = true;
  v.command_timeout = 1e300;  // the hover command holds for the whole run
  v.restart_on_failure = false;
  return v;
}

bool failed(qs::World& world) {
  for (int i = 0; i < world.size(); ++i) {
    if (world.vehicle(i).last_step().failed) {
      std::fprintf(stderr, "quadrotor_sim_world_bench: vehicle %d: %s\n", i, world.vehicle(i).last_step().error.c_str());
      return true;
    }
  }
  return false;
}

int depth(const std::string& world_file, const qs::Airframe& base, long frames) {
  // Sampled on every step: a frame a step, the step's own cost (about a
  // microsecond) negligible beside a frame's.
  const qs::Airframe airframe = with_depth_camera(base, 640, 480, 1000.0);
  double best = 0.0, best_cpu = 0.0, seen = 0.0;
  for (int run = 0; run < 3; ++run) {
    qs::World world(world_options(world_file, 1));
    Eigen::Vector2d lo, hi;
    qs::bench::extent(world.geometry(), lo, hi);
    // In the middle of the obstacles, 1.5 m up, looking along +x.
    const Eigen::Vector3d p = free_point(world.scene(), Eigen::Vector3d(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 1.5));
    qs::Vehicle& v = world.add_vehicle(airframe, hovering_at(p));
    const auto start = Clock::now();
    const double cpu_start = qs::bench::thread_cpu_seconds();
    long count = 0;
    for (long k = 0; k < frames; ++k) {
      world.step();
      count += v.sensors().fresh(qs::Sensor::kDepthCamera) ? 1 : 0;
    }
    const double cpu = qs::bench::thread_cpu_seconds() - cpu_start;
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    if (failed(world)) return 1;
    best = std::max(best, count / wall);
    best_cpu = std::max(best_cpu, count / cpu);
    const std::vector<float>& d = v.sensors().depth_camera().reading.depth;
    seen = static_cast<double>(std::count_if(d.begin(), d.end(), [](float z) { return std::isfinite(z); })) / d.size();
    if (run == 0) std::fprintf(stderr, "# camera at (%.2f, %.2f, %.2f)\n", p.x(), p.y(), p.z());
  }
  std::fprintf(stderr, "# %.3f of the last frame's pixels within 0.1 to 10 m\n", seen);
  std::printf("depth_frames_per_second %.1f\n", best);
  std::printf("depth_frames_per_cpu_second %.1f\n", best_cpu);
  return 0;
}

int drones(const std::string& world_file, const qs::Airframe& base, int n, double sim_seconds, int threads) {
  const qs::Airframe airframe = with_depth_camera(base, 64, 48, 30.0);
  qs::World world(world_options(world_file, threads));
  Eigen::Vector2d lo, hi;
  qs::bench::extent(world.geometry(), lo, hi);
  // A square grid of n cells over the extent, a drone near each centre.
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d cell((i % side + 0.5) / side, (i / side + 0.5) / side);
    const Eigen::Vector2d xy = lo + cell.cwiseProduct(hi - lo);
    world.add_vehicle(airframe, hovering_at(free_point(world.scene(), Eigen::Vector3d(xy.x(), xy.y(), 1.5))));
  }
  const long warm_up = std::lround(1.0 / world.dt()), steps = std::lround(sim_seconds / world.dt());
  for (long k = 0; k < warm_up; ++k) world.step();
  const auto start = Clock::now();
  const double cpu_start = process_cpu_seconds();
  for (long k = 0; k < steps; ++k) world.step();
  const double cpu = process_cpu_seconds() - cpu_start;
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (failed(world)) return 1;
  const double sim = steps * world.dt();
  std::fprintf(stderr, "# %d drones with depth on %d threads: %.1f sim s in %.2f wall s, %.2f CPU s\n", n,
               world.threads(), sim, wall, cpu);
  std::printf("drones_with_depth_rtf %.3f\n", sim / wall);
  // What the load of other processes does not change (but it counts the
  // threads' spinning while they wait for each other's vehicles).
  std::printf("drones_with_depth_cpu_seconds_per_sim_second %.3f\n", cpu / sim);
  return 0;
}

int usage() {
  std::fprintf(stderr,
               "usage: quadrotor_sim_world_bench depth WORLD.yaml AIRFRAME.yaml [frames]\n"
               "       quadrotor_sim_world_bench drones WORLD.yaml AIRFRAME.yaml N [sim_seconds [threads]]\n"
               "(frames, N and threads >= 1, sim_seconds > 0)\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  const std::string mode = argv[1];
  qs::Airframe airframe;
  try {
    airframe = qs::load_airframe(argv[3]);
    if (mode == "depth" && argc <= 5) {
      const long frames = argc > 4 ? std::stol(argv[4]) : 60;
      if (frames >= 1) return depth(argv[2], airframe, frames);
    }
    if (mode == "drones" && argc >= 5 && argc <= 7) {
      const int n = std::stoi(argv[4]);
      const double sim_seconds = argc > 5 ? std::stod(argv[5]) : 5.0;
      const int threads = argc > 6 ? std::stoi(argv[6]) : qs::WorkerPool::hardware_threads();
      if (n >= 1 && sim_seconds > 0.0 && threads >= 1) return drones(argv[2], airframe, n, sim_seconds, threads);
    }
  } catch (const std::logic_error& e) {  // a count that is not a number
    std::fprintf(stderr, "quadrotor_sim_world_bench: %s: not a number\n", e.what());
  } catch (const qs::ConfigError& e) {
    std::fprintf(stderr, "quadrotor_sim_world_bench: %s\n", e.what());
    return 2;
  } catch (const qs::AirframeError& e) {
    std::fprintf(stderr, "quadrotor_sim_world_bench: %s\n", e.what());
    return 2;
  }
  return usage();
}
