// quadrotor_sim_bench: how fast the vehicle runtime steps the default airframe.
// Prints one figure per line, `name value`. A benchmark, not a test.
#include <chrono>
#include <cstdio>
#include <string>

#include "quadrotor_sim/core/airframe.hpp"
#include "quadrotor_sim/core/world.hpp"

namespace qs = quadrotor_sim;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: quadrotor_sim_bench AIRFRAME.yaml [steps]\n");
    return 2;
  }
  qs::Airframe airframe;
  try {
    airframe = qs::load_airframe(argv[1]);
  } catch (const qs::AirframeError& e) {
    std::fprintf(stderr, "quadrotor_sim_bench: %s\n", e.what());
    return 2;
  }
  const long steps = argc > 2 ? std::stol(argv[2]) : 5000000;
  const double dt = 0.001;

  qs::WorldOptions options;
  options.dt = dt;
  options.odom_rate = options.imu_rate = options.status_rate = 0.0;  // stepping alone
  qs::VehicleOptions vehicle_options;
  vehicle_options.initial_position = Eigen::Vector3d(0, 0, 1);
  vehicle_options.command_timeout = 1e300;  // the command holds for the whole run
  vehicle_options.restart_on_failure = false;

  double best = 0.0;
  for (int repeat = 0; repeat < 3; ++repeat) {
    qs::World world(options);
    qs::Vehicle& vehicle = world.add_vehicle(airframe, vehicle_options);
    // Slightly unequal rotors around hover: a climbing, turning flight that
    // exercises every term (no ground contact after lift-off).
    qs::RotorVector u = vehicle.model().allocation().hover_speeds(airframe) * 1.02;
    u(0) *= 1.001;
    vehicle.command(u);
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) {
      world.step();
      if (vehicle.last_step().failed) {
        std::fprintf(stderr, "quadrotor_sim_bench: %s\n", vehicle.last_step().error.c_str());
        return 1;
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::max(best, steps / seconds);
  }
  std::printf("rk4_steps_per_second %.0f\n", best);
  std::printf("simulated_seconds_per_wall_second %.0f\n", best * dt);
  return 0;
}
