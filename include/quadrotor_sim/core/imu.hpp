// An IMU: the true specific force and body rates, plus optional constant
// bias and white noise drawn from a seeded generator (no ROS).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace quadrotor_sim {

struct ImuNoise {
  double accel_noise = 0.0;  ///< white noise standard deviation per sample, m/s^2
  double gyro_noise = 0.0;   ///< white noise standard deviation per sample, rad/s
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  ///< m/s^2
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();   ///< rad/s
  std::uint32_t seed = 0;  ///< the same seed gives the same noise sequence
};

struct ImuReading {
  Eigen::Vector3d linear_acceleration;  ///< specific force, body frame, m/s^2
  Eigen::Vector3d angular_velocity;     ///< body frame, rad/s
};

class ImuModel {
 public:
  explicit ImuModel(const ImuNoise& noise = {});

  /// One sample: truth + bias + noise.
  ImuReading measure(const Eigen::Vector3d& specific_force, const Eigen::Vector3d& body_rates);

  const ImuNoise& noise() const { return noise_; }

 private:
  Eigen::Vector3d white(double sigma);

  ImuNoise noise_;
  std::mt19937 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace quadrotor_sim
