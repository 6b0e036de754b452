// The magnetometer, the barometer (ISA troposphere), the rangefinder and
// the noisy odometry: each the truth at its mounting, in its frame, plus
// seeded noise. No ROS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "quadrotor_sim/core/noise.hpp"
#include "quadrotor_sim/core/sensor_config.hpp"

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

/// The ISA troposphere at geopotential altitude H, m: pressure, Pa, and
/// temperature, K.
double isa_pressure(double H);
double isa_temperature(double H);

struct BarometerReading {
  double pressure = 0.0;     ///< Pa
  double temperature = 0.0;  ///< K (exact: the ISA's)
  double variance = 0.0;     ///< Pa^2 of the white noise
};

class BarometerModel {
 public:
  BarometerModel() = default;
  /// `reference_altitude`: m of the world origin (sensors.gps.reference).
  BarometerModel(const BarometerConfig& config, double reference_altitude, NoiseStream stream);
  /// At world height z, m, of the sensor; advances the bias.
  BarometerReading measure(double z);
  double bias() const { return bias_; }

 private:
  NoiseStream stream_{0, 0};
  double h0_ = 0.0, sigma_ = 0.0, sigma_bd_ = 0.0, bias_ = 0.0;
};

struct RangeReading {
  double range = 0.0;  ///< m; +Inf: nothing within max_range, -Inf: closer than min_range (REP 117)
};

class RangefinderModel {
 public:
  RangefinderModel() = default;
  RangefinderModel(const RangefinderConfig& config, double ground_height, bool ground, NoiseStream stream);
  /// The beam (sensor +x) from the sensor at p (world) along the unit d
  /// (world) against the ground plane.
  RangeReading measure(const Eigen::Vector3d& p, const Eigen::Vector3d& d);

 private:
  NoiseStream stream_{0, 0};
  double min_ = 0.0, max_ = 0.0, sigma_ = 0.0, ground_height_ = 0.0;
  bool ground_ = true;
};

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
