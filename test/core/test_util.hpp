// Helpers shared by the core tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "quadrotor_sim/core/airframe.hpp"
#include "quadrotor_sim/core/model.hpp"

namespace quadrotor_sim::test {

/// A shipped airframe file by name (config/airframes/NAME.yaml).
inline Airframe shipped(const std::string& name) {
  return load_airframe(std::string(QS_AIRFRAME_DIR) + "/" + name + ".yaml");
}

inline const char* const kShippedAirframes[] = {"hummingbird_x", "hummingbird_plus", "seed001", "seed003"};

/// Runs the simulator for `duration` seconds with constant input.
inline void run_for(Simulator& sim, const Input& u, double duration, double h) {
  const long steps = std::lround(duration / h);
  for (long k = 0; k < steps; ++k) ASSERT_EQ(sim.step(u, h), StepStatus::kOk) << sim.last_error();
}

/// Input with every rotor commanded to `Omega`.
inline Input constant_rotors(const Airframe& a, double Omega) {
  Input u;
  u.rotor_speed_commands = RotorVector::Constant(a.rotor_count(), Omega);
  return u;
}

}  // namespace quadrotor_sim::test
