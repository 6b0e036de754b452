// quadrotor_sim_bench: how fast the vehicle runtime steps the default airframe,
// and optionally a second airframe (the one with every aerodynamic term on)
// in the same run, their runs alternating. Prints one figure per line,
// `name value`. A benchmark, not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "quadrotor_sim/core/airframe.hpp"
#include "quadrotor_sim/core/world.hpp"

namespace qs = quadrotor_sim;

namespace {

/// Steps per second of wall time over `steps` steps of one vehicle, or a
/// negative value if a step failed.
double steps_per_second(const qs::Airframe& airframe, long steps, double dt) {
  qs::WorldOptions options;
  options.dt = dt;
  options.odom_rate = options.imu_rate = options.status_rate = 0.0;  // stepping alone
  qs::VehicleOptions vehicle_options;
  vehicle_options.initial_position = Eigen::Vector3d(0, 0, 1);
  vehicle_options.command_timeout = 1e300;  // the command holds for the whole run
  vehicle_options.restart_on_failure = false;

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
      return -1.0;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return steps / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: quadrotor_sim_bench AIRFRAME.yaml [steps [AERO_AIRFRAME.yaml]]\n");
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

  // Best of 3 each; with two airframes their runs alternate, so that both
  // see the same drift of a shared machine.
  std::vector<double> best(airframes.size(), 0.0);
  for (int repeat = 0; repeat < 3; ++repeat) {
    for (std::size_t i = 0; i < airframes.size(); ++i) {
      const double rate = steps_per_second(airframes[i], steps, dt);
      if (rate < 0.0) return 1;
      best[i] = std::max(best[i], rate);
    }
  }
  std::printf("rk4_steps_per_second %.0f\n", best[0]);
  std::printf("simulated_seconds_per_wall_second %.0f\n", best[0] * dt);
  if (airframes.size() > 1) {
    std::printf("aero_rk4_steps_per_second %.0f\n", best[1]);
    std::printf("aero_speed_ratio %.3f\n", best[1] / best[0]);
  }
  return 0;
}
