// A vehicle's sensor readings on ROS: one publisher and one conversion per
// sensor (sensor_msgs semantics: SI units, covariances from the model), the
// static transforms body -> sensor frame, and the simulator node's
// deprecated ~imu/* parameters. The core samples; this only converts.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>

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

  /// Publishes every reading the last step made fresh, stamped
  /// origin + step dt (the step it was measured at).
  void publish(const ros::Time& origin, double dt);
  /// body -> sensor frame of each enabled sensor.
  std::vector<geometry_msgs::TransformStamped> static_transforms() const;

 private:
  void publish_imu(const ros::Time& stamp);
  void publish_gps(const ros::Time& stamp);
  void publish_magnetic_field(const ros::Time& stamp);
  void publish_air_pressure(const ros::Time& stamp);
  void publish_range(const ros::Time& stamp);
  void publish_noisy_odometry(const ros::Time& stamp);
  const SensorSuite& suite() const { return vehicle_.sensors(); }
  const std::string& frame(Sensor s) const { return frames_[static_cast<int>(s)]; }

  const Vehicle& vehicle_;
  std::string world_frame_, body_frame_;
  std::vector<std::string> frames_;
  ListenedPublisher imu_pub_, gps_pub_, ground_speed_pub_, mag_pub_, pressure_pub_, temperature_pub_, range_pub_,
      noisy_odom_pub_;
};

}  // namespace quadrotor_sim
