#include "quadrotor_sim/core/imu.hpp"

#include <cassert>

namespace quadrotor_sim {

ImuModel::ImuModel(const ImuNoise& noise) : noise_(noise), generator_(noise.seed) {
  assert(noise.accel_noise >= 0.0 && noise.gyro_noise >= 0.0);
}

Eigen::Vector3d ImuModel::white(double sigma) {
  if (sigma == 0.0) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d(normal_(generator_), normal_(generator_), normal_(generator_)) * sigma;
}

ImuReading ImuModel::measure(const Eigen::Vector3d& specific_force,
                             const Eigen::Vector3d& body_rates) {
  ImuReading r;
  r.linear_acceleration = specific_force + noise_.accel_bias + white(noise_.accel_noise);
  r.angular_velocity = body_rates + noise_.gyro_bias + white(noise_.gyro_noise);
  return r;
}

}  // namespace quadrotor_sim
