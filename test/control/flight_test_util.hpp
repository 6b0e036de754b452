// The flight manager's tests' fixture: one vehicle on the ground flown by a
// manager at 100 Hz on the vehicle runtime, without ROS.
#pragma once

#include <string>
#include <vector>

#include "quadrotor_sim/control/closed_loop.hpp"
#include "quadrotor_sim/control/flight_manager.hpp"
#include "quadrotor_sim/core/runtime/vehicle_list.hpp"
#include "test_util.hpp"

namespace quadrotor_sim::test {

inline std::string config_file() { return std::string(QS_CONFIG_DIR) + "/controller.yaml"; }

/// One vehicle on the ground flown by a manager at 100 Hz.
struct Flight {
  explicit Flight(quadrotor_sim::FlightParams params = quadrotor_sim::load_flight_params(config_file()),
                  const quadrotor_sim::Airframe& plant = shipped("hummingbird_x"))
      : world(options()),
        vehicle(world.add_vehicle(plant, {})),
        manager(shipped("hummingbird_x"), quadrotor_sim::load_controller_params(config_file()), params,
                [this](quadrotor_sim::FlightManager::Severity s, const std::string& what) {
                  log.push_back((s == quadrotor_sim::FlightManager::Severity::kWarn ? "warn: " : "info: ") + what);
                }) {}

  static quadrotor_sim::WorldOptions options() {
    quadrotor_sim::WorldOptions o;
    o.imu_rate = 0.0;
    o.status_rate = 0.0;
    return o;
  }

  /// Flies until `until` (sim time) or `stop` holds; returns the time it stopped.
  template <typename Stop>
  double fly_until(double until, Stop&& stop) {
    while (world.time() < until - 1e-9) {
      quadrotor_sim::step_closed_loop(world, {&manager});
      if (world.odometry_due() && stop()) break;
    }
    return world.time();
  }
  double fly(double seconds) {
    return fly_until(world.time() + seconds, [] { return false; });
  }
  bool logged(const std::string& part) const {
    for (const std::string& l : log) {
      if (l.find(part) != std::string::npos) return true;
    }
    return false;
  }

  quadrotor_sim::World world;
  quadrotor_sim::Vehicle& vehicle;
  std::vector<std::string> log;
  quadrotor_sim::FlightManager manager;
};


}  // namespace quadrotor_sim::test
