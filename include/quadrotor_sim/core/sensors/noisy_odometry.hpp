// The noisy odometry: the exact pose and twist at the mounting, plus seeded
// white noise. No ROS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor_config.hpp"

namespace quadrotor_sim {

struct OdometryReading {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< sensor -> world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< sensor frame, m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< sensor frame, rad/s
};

class NoisyOdometryModel {
 public:
  NoisyOdometryModel() = default;
  NoisyOdometryModel(const NoisyOdometryConfig& config, NoiseStream stream);
  /// The exact reading plus white noise (orientation: a rotation vector's).
  OdometryReading measure(const OdometryReading& truth);
  /// Standard deviations: position, orientation, velocity, angular velocity.
  Eigen::Vector4d sigmas() const { return sigmas_; }

 private:
  NoiseStream stream_{0, 0};
  Eigen::Vector4d sigmas_ = Eigen::Vector4d::Zero();
};

}  // namespace quadrotor_sim
