// The noisy odometry: the exact pose and twist at the mounting, plus seeded
// white noise; its keys under sensors.noisy_odometry and its row. No ROS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor.hpp"

namespace quadrotor_sim {

struct NoisyOdometryConfig : SensorCommon {
  double position_sigma = 0.0;          ///< m
  double orientation_sigma = 0.0;       ///< rad (a rotation vector's, per axis)
  double velocity_sigma = 0.0;          ///< m/s, body
  double angular_velocity_sigma = 0.0;  ///< rad/s, body
  double delay = 0.0;                   ///< s (rounded up to whole physics steps)
  NoisyOdometryConfig();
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

/// The noisy odometry in the sensor list (sensor_list.hpp).
struct NoisyOdometrySensor {
  using Config = NoisyOdometryConfig;
  using Model = NoisyOdometryModel;
  using Reading = OdometryReading;
  /// Its row (world.sensor("odometry"), PREFIX.noisy_odometry.csv): t, the
  /// world pose and the sensor-frame twist.
  static constexpr const char* kRow = "odometry";
  static constexpr std::array kColumns{"t", "x", "y", "z", "qw", "qx", "qy", "qz", "u", "v", "w", "p", "q", "r"};
  static constexpr std::array kCsvColumns = kColumns;

  static void read(const SensorYaml& s, Config& c);
  static void check(const SensorCheck& s, const Config& c);
  static double delay(const Config& c) { return c.delay; }
  static Model make(const Config& c, const SensorWorld&, NoiseStream stream) { return Model(c, stream); }
  static Reading sample(Model& m, const Config& c, const BodyTruth& b);
  static void write(const Reading& r, double* row) {
    write_pose_twist(r.position, r.orientation, r.velocity, r.angular_velocity, row);
  }
};

}  // namespace quadrotor_sim
