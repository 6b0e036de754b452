#include "quadrotor_sim/core/sensors/imu.hpp"

#include <cmath>

namespace quadrotor_sim {

// Kalibr's IMU noise model (github.com/ethz-asl/kalibr/wiki/IMU-Noise-Model;
// J. Rehder et al., "Extending kalibr", ICRA 2016; P. Furgale et al., IROS
// 2013), discretised at the sample interval dt:
//   white noise   sigma_d  = sigma / sqrt(dt)        (sigma: noise density)
//   random walk   b_{k+1}  = b_k + sigma_bd w_k,  sigma_bd = sigma_b sqrt(dt)
// With a correlation time tau the bias is RotorS's first-order Gauss-Markov
// process (rotors_gazebo_plugins, gazebo_imu_plugin.cpp, 2015):
//   b_{k+1} = phi b_k + sigma_bd w_k,  phi = exp(-dt/tau),
//   sigma_bd = sqrt(sigma_b^2 tau / 2 (1 - exp(-2 dt / tau))).
ImuTriad::ImuTriad(const ImuAxisConfig& c, double dt, bool noise, NoiseStream& stream)
    : range_(c.range), noise_(noise) {
  if (!noise) return;
  sigma_d_ = c.noise_density / std::sqrt(dt);
  fixed_ = c.bias;
  turn_on_ = c.turn_on_bias_sigma * stream.normal3();
  const double tau = c.bias_correlation_time;
  // A random walk is the Gauss-Markov step with phi = 1.
  phi_ = tau > 0.0 ? std::exp(-dt / tau) : 1.0;
  sigma_bd_ = tau > 0.0 ? std::sqrt(c.random_walk * c.random_walk * tau / 2.0 * (1.0 - phi_ * phi_))
                        : c.random_walk * std::sqrt(dt);
}

Eigen::Vector3d ImuTriad::measure(const Eigen::Vector3d& truth, NoiseStream& stream) {
  Eigen::Vector3d y = truth;
  if (noise_) {
    drift_ = phi_ * drift_ + sigma_bd_ * stream.normal3();
    y += bias() + sigma_d_ * stream.normal3();
  }
  if (range_ > 0.0) y = y.cwiseMax(-range_).cwiseMin(range_);
  return y;
}

ImuModel::ImuModel(const ImuConfig& c, NoiseStream stream)
    : stream_(stream), r_(c.mounting.position), R_sb_(c.mounting.rotation().transpose()) {
  const double dt = 1.0 / c.rate;
  gyro_ = ImuTriad(c.gyroscope, dt, c.noise, stream_);
  accel_ = ImuTriad(c.accelerometer, dt, c.noise, stream_);
}

ImuReading ImuModel::measure(const ImuTruth& x) {
  const Eigen::Vector3d& omega = x.body_rates;
  // The specific force at a point r of a rigid body (body frame):
  //   f_r = f + alpha x r + omega x (omega x r)
  // (Titterton and Weston, "Strapdown Inertial Navigation Technology", 2004,
  // sec. 10.4, lever arm); the rates are the same everywhere on the body.
  const Eigen::Vector3d f_r = x.specific_force + x.angular_acceleration.cross(r_) + omega.cross(omega.cross(r_));
  ImuReading r;
  r.angular_velocity = gyro_.measure(R_sb_ * omega, stream_);
  r.linear_acceleration = accel_.measure(R_sb_ * f_r, stream_);
  return r;
}

}  // namespace quadrotor_sim
