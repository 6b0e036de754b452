// quadrotor_sim_bench: how fast the core steps the default airframe.
// Prints one figure per line, `name value`. A benchmark, not a test.
#include <chrono>
#include <cstdio>
#include <string>

#include "quadrotor_sim/core/airframe.hpp"
#include "quadrotor_sim/core/model.hpp"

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

  qs::Simulator sim(airframe);
  qs::Input u;
  // Slightly unequal rotors around hover: a climbing, turning flight that
  // exercises every term (no ground contact after lift-off).
  u.rotor_speed_commands = sim.model().allocation().hover_speeds(airframe) * 1.02;
  u.rotor_speed_commands(0) *= 1.001;

  double best = 0.0;
  for (int repeat = 0; repeat < 3; ++repeat) {
    sim.reset(sim.rest_state(Eigen::Vector3d(0, 0, 1)));
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) {
      if (sim.step(u, dt) != qs::StepStatus::kOk) {
        std::fprintf(stderr, "quadrotor_sim_bench: %s\n", sim.last_error().c_str());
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
