// The magnetometer: the earth's field (WMM-style declination, inclination,
// strength) in the sensor frame, plus seeded noise. No ROS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor_config.hpp"

namespace quadrotor_sim {

/// The earth's field in the world frame (ENU), T, from its declination D
/// (east of north), inclination I (below the horizontal) and strength F.
Eigen::Vector3d magnetic_field_enu(double declination_deg, double inclination_deg, double strength);

class MagnetometerModel {
 public:
  MagnetometerModel() = default;
  MagnetometerModel(const MagnetometerConfig& config, NoiseStream stream);
  /// The field in the sensor frame, T, of a body at attitude q (body -> world).
  Eigen::Vector3d measure(const Eigen::Quaterniond& q);
  double variance() const { return sigma_ * sigma_; }

 private:
  NoiseStream stream_{0, 0};
  Eigen::Vector3d m_world_ = Eigen::Vector3d::Zero(), bias_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_sb_ = Eigen::Matrix3d::Identity();
  double sigma_ = 0.0;
};

}  // namespace quadrotor_sim
