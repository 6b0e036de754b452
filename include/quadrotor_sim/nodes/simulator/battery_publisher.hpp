// sensor_msgs/BatteryState of every vehicle that flies on a battery (its
// airframe's `battery:` section enabled), on `battery_state` at the
// section's `rate`, from the core Vehicle's battery.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/BatteryState.h>

#include <string>
#include <vector>

#include "quadrotor_sim/core/runtime/vehicle.hpp"
#include "quadrotor_sim/nodes/common/listened_publisher.hpp"

namespace quadrotor_sim {

/// The message of a reading of a pack of `cells` (sensor_msgs semantics:
/// current negative when discharging, NaN for what is not modelled).
sensor_msgs::BatteryState to_battery_msg(const BatteryReading& reading, int cells);

class BatteryPublishers {
 public:
  /// Advertises battery_state in `nh` if the vehicle has a battery. Throws
  /// ConfigError naming the airframe file and battery.rate when the rate
  /// is above the physics rate 1/dt (one that does not divide it falls due
  /// on the step grid).
  void add(ros::NodeHandle nh, const Vehicle& vehicle, double dt, const std::string& frame);
  /// Publishes the states due after `steps` steps of the world, stamped
  /// `stamp`; logs a cut-off once.
  void publish_due(long steps, const ros::Time& stamp);

 private:
  struct Entry {
    const Vehicle* vehicle;
    Cadence cadence;  ///< the steps that carry a message
    std::string frame;
    ListenedPublisher pub;
    bool cut_off_told = false;
  };
  std::vector<Entry> entries_;
};

}  // namespace quadrotor_sim
