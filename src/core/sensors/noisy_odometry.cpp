#include "quadrotor_sim/core/sensors/noisy_odometry.hpp"

#include <cmath>

namespace quadrotor_sim {

NoisyOdometryModel::NoisyOdometryModel(const NoisyOdometryConfig& c, NoiseStream stream) : stream_(stream) {
  if (c.noise) sigmas_ = {c.position_sigma, c.orientation_sigma, c.velocity_sigma, c.angular_velocity_sigma};
}

OdometryReading NoisyOdometryModel::measure(const OdometryReading& x) {
  if (sigmas_.isZero(0.0)) return x;
  OdometryReading r = x;
  r.position += sigmas_(0) * stream_.normal3();
  // The orientation error is a small rotation in the sensor frame:
  // q = q_true exp(delta), delta ~ N(0, sigma^2 I).
  const Eigen::Vector3d delta = sigmas_(1) * stream_.normal3();
  const double angle = delta.norm();
  if (angle > 0.0) r.orientation = (x.orientation * Eigen::AngleAxisd(angle, delta / angle)).normalized();
  r.velocity += sigmas_(2) * stream_.normal3();
  r.angular_velocity += sigmas_(3) * stream_.normal3();
  return r;
}

}  // namespace quadrotor_sim
