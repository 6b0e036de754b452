// A World flown by flight managers without ROS, exactly as controller_node
// flies the simulator node in lockstep (lockstep.hpp): each odometry that
// falls due is measured, answered at once, and the answer acts from the next
// step on. The offline runner and the tests use it.
#pragma once

#include <vector>

#include "quadrotor_sim/control/flight_manager.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"

namespace quadrotor_sim {

/// One step of the world; on an odometry step, manager i answers vehicle i
/// (a null manager leaves its vehicle alone).
inline void step_closed_loop(World& world, const std::vector<FlightManager*>& managers) {
  world.step();
  if (!world.odometry_due()) return;
  const double t = world.time();
  for (int i = 0; i < static_cast<int>(managers.size()) && i < world.size(); ++i) {
    if (!managers[i]) continue;
    Vehicle& v = world.vehicle(i);
    const State& x = v.state();
    managers[i]->measured(t, x.position, x.attitude, x.velocity, x.body_rates);
    if (const auto speeds = managers[i]->update(t)) v.command(*speeds);
  }
}

}  // namespace quadrotor_sim
