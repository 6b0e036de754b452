#include "quadrotor_sim/core/sensors/noisy_odometry.hpp"

#include <cmath>

namespace quadrotor_sim {

// A motion-capture-like source: mm and mrad; off by default.
NoisyOdometryConfig::NoisyOdometryConfig() {
  enabled = false;
  rate = 100.0;
  position_sigma = 0.002;
  orientation_sigma = 0.002;
  velocity_sigma = 0.01;
  angular_velocity_sigma = 0.005;
}

void NoisyOdometrySensor::read(const SensorYaml& s, NoisyOdometryConfig& o) {
  s.read_sensor(o, {{"position_sigma", &o.position_sigma},
                    {"orientation_sigma", &o.orientation_sigma},
                    {"velocity_sigma", &o.velocity_sigma},
                    {"angular_velocity_sigma", &o.angular_velocity_sigma},
                    {"delay", &o.delay}});
}

void NoisyOdometrySensor::check(const SensorCheck& s, const NoisyOdometryConfig& o) {
  s.non_negative(o.position_sigma, "position_sigma");
  s.non_negative(o.orientation_sigma, "orientation_sigma");
  s.non_negative(o.velocity_sigma, "velocity_sigma");
  s.non_negative(o.angular_velocity_sigma, "angular_velocity_sigma");
  s.non_negative(o.delay, "delay");
}

OdometryReading NoisyOdometrySensor::sample(NoisyOdometryModel& model, const NoisyOdometryConfig& c,
                                            const BodyTruth& b) {
  const Mounting& m = c.mounting;
  const Eigen::Matrix3d R_sb = m.rotation().transpose();
  OdometryReading exact;
  exact.position = b.at(m);
  exact.orientation = Eigen::Quaterniond(b.R * m.rotation()).normalized();
  exact.velocity = R_sb * (b.v + b.omega.cross(m.position));
  exact.angular_velocity = R_sb * b.omega;
  return model.measure(exact);
}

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
