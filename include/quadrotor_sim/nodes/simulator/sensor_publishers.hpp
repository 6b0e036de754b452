// A vehicle's sensor readings on ROS: a publisher for each sensor of the
// core's list (sensor_list.hpp), its topics and the conversion of its
// reading (sensor_msgs semantics: SI units, covariances from the model), the
// static transforms body -> sensor frame, and the simulator node's
// deprecated ~imu/* parameters. The core samples; this only converts.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>

#include <memory>
#include <string>
#include <vector>

#include "quadrotor_sim/core/runtime/vehicle.hpp"
#include "quadrotor_sim/nodes/common/listened_publisher.hpp"

namespace quadrotor_sim {

class ParamReader;

/// The name of a sensor's frame beside the body frame: "uav1/base_link" ->
/// "uav1/imu_link" ("base_link" -> "imu_link"; another body name B -> B_imu_link).
std::string sensor_frame(const std::string& body_frame, Sensor s);

/// The deprecated ~imu/* parameters into the sensor overrides, each with a
/// warning naming the airframe key that replaces it (~sensors, ~sensors_noise
/// and ~sensors_seed are rows of vehicle_option_table).
void read_deprecated_imu(ParamReader& params, SensorOverrides& overrides);

class SensorPublishers {
 public:
  /// Advertises, relative to `nh`, the topics of the vehicle's enabled sensors.
  SensorPublishers(ros::NodeHandle nh, const Vehicle& vehicle, std::string world_frame, std::string body_frame);
  ~SensorPublishers();

  /// Publishes every reading the last step made fresh, stamped
  /// origin + step dt (the step it was measured at).
  void publish(const ros::Time& origin, double dt);
  /// body -> sensor frame of each enabled sensor.
  std::vector<geometry_msgs::TransformStamped> static_transforms() const;

 private:
  struct Topics;  ///< each sensor's publisher (sensor_publishers.cpp)
  const SensorSuite& suite() const { return vehicle_.sensors(); }

  const Vehicle& vehicle_;
  std::string world_frame_, body_frame_;
  std::vector<std::string> frames_;  ///< by sensor
  std::unique_ptr<Topics> topics_;
};

}  // namespace quadrotor_sim
