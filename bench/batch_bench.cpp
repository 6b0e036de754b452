// quadrotor_sim_batch_bench: vehicle-steps per second of the World stepping
// M vehicles of one airframe, every vehicle commanded every step (what a
// batch of flights driven from outside does: the Python module's loop is
// the same steps with the commands from numpy). Sensors off, no events.
// Prints `core_batch_vehicle_steps_per_second_m<M> value`, best of the
// repeats (`..._m<M>_threads<T>` when stepped on T threads). `resting`
// instead: the vehicles stand on the ground from a hover start and are never
// commanded, so their rotors run down after the command timeout (0.5 s) and
// every step goes through the ground contact, as the swarm benchmarks'
// drones do (`..._resting`). A benchmark, not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"

namespace qs = quadrotor_sim;

namespace {

/// Vehicle-steps per second of wall time, or a negative value if a step failed.
double vehicle_steps_per_second(const qs::Airframe& airframe, int m, long steps, int threads, bool resting) {
  qs::WorldOptions options;
  options.threads = threads;
  options.odom_rate = options.imu_rate = options.status_rate = 0.0;  // stepping alone
  qs::World world(options);
  qs::VehicleOptions vehicle_options;
  vehicle_options.sensors.enabled = false;
  vehicle_options.restart_on_failure = false;
  vehicle_options.start_at_hover = resting;
  std::vector<qs::RotorVector> commands;
  for (int i = 0; i < m; ++i) {
    vehicle_options.initial_position = Eigen::Vector3d(2.0 * (i % 32), 2.0 * (i / 32), resting ? 0.0 : 1.0);
    qs::Vehicle& v = world.add_vehicle(airframe, vehicle_options);
    if (resting) continue;  // never commanded
    // Slightly unequal rotors around hover, different per vehicle: climbing,
    // turning flights (no ground contact after lift-off).
    qs::RotorVector u = v.model().allocation().hover_speeds(airframe) * 1.02;
    u(0) *= 1.0 + 1e-3 * (1 + i % 7);
    commands.push_back(u);
  }
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    if (!resting) {
      for (int i = 0; i < m; ++i) world.vehicle(i).command(commands[i]);
    }
    world.step();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (int i = 0; i < m; ++i) {
    if (world.vehicle(i).last_step().failed) {
      std::fprintf(stderr, "quadrotor_sim_batch_bench: %s\n", world.vehicle(i).last_step().error.c_str());
      return -1.0;
    }
  }
  return static_cast<double>(m) * static_cast<double>(steps) / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 7) {
    std::fprintf(stderr, "usage: quadrotor_sim_batch_bench AIRFRAME.yaml M [steps [repeats [threads [resting]]]]\n");
    return 2;
  }
  qs::Airframe airframe;
  try {
    airframe = qs::load_airframe(argv[1]);
  } catch (const qs::AirframeError& e) {
    std::fprintf(stderr, "quadrotor_sim_batch_bench: %s\n", e.what());
    return 2;
  }
  const int m = std::stoi(argv[2]);
  const long steps = argc > 3 ? std::stol(argv[3]) : 2000;
  const int repeats = argc > 4 ? std::stoi(argv[4]) : 3;
  const int threads = argc > 5 ? std::stoi(argv[5]) : 1;
  const bool resting = argc > 6 && std::string(argv[6]) == "resting";
  if (argc > 6 && !resting) {
    std::fprintf(stderr, "quadrotor_sim_batch_bench: the sixth argument can only be 'resting', got '%s'\n", argv[6]);
    return 2;
  }
  if (m < 1 || steps < 1 || repeats < 1 || threads < 1) {
    std::fprintf(stderr, "quadrotor_sim_batch_bench: M, steps, repeats and threads must be >= 1\n");
    return 2;
  }
  double best = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const double rate = vehicle_steps_per_second(airframe, m, steps, threads, resting);
    if (rate < 0.0) return 1;
    best = std::max(best, rate);
  }
  std::string name = "core_batch_vehicle_steps_per_second_m" + std::to_string(m);
  if (threads > 1) name += "_threads" + std::to_string(threads);
  if (resting) name += "_resting";
  std::printf("%s %.0f\n", name.c_str(), best);
  return 0;
}
