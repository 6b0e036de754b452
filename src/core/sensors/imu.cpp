#include "quadrotor_sim/core/sensors/imu.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "quadrotor_sim/core/dynamics/attitude.hpp"

namespace quadrotor_sim {
namespace {

constexpr double kDeg = kRadPerDeg;

const std::vector<std::string> kAxisKeys = {"noise_density", "random_walk", "turn_on_bias_sigma",
                                            "range",         "bias",        "bias_correlation_time"};

void read_axis(const SensorYaml& imu, const char* name, ImuAxisConfig& a) {
  const std::optional<SensorYaml> s = imu.mapping(name, kAxisKeys);
  if (!s) return;
  s->number("noise_density", a.noise_density);
  s->number("random_walk", a.random_walk);
  s->number("turn_on_bias_sigma", a.turn_on_bias_sigma);
  s->number("range", a.range);
  s->vector3("bias", a.bias);
  s->number("bias_correlation_time", a.bias_correlation_time);
}

void check_axis(const SensorCheck& s, const ImuAxisConfig& a) {
  s.non_negative(a.noise_density, "noise_density");
  s.non_negative(a.random_walk, "random_walk");
  s.non_negative(a.turn_on_bias_sigma, "turn_on_bias_sigma");
  s.non_negative(a.range, "range");
  s.finite(a.bias, "bias");
  s.non_negative(a.bias_correlation_time, "bias_correlation_time");
}

}  // namespace

// Defaults: the InvenSense MPU-6000 of the Pixhawk 1 (datasheet
// PS-MPU-6000A-00 rev 3.4, 2013): gyro rate noise 0.005 deg/s/sqrt(Hz), accel
// noise 400 ug/sqrt(Hz), full scales +-2000 deg/s and +-16 g. The datasheet
// gives no bias instability: the random walks, the turn-on bias sigmas and
// the correlation times are the defaults of RotorS's IMU plugin
// (rotors_gazebo_plugins/gazebo_imu_plugin.h, after an ADIS16448), here with
// Kalibr's pure random walk (no correlation time) by default.
ImuConfig::ImuConfig() {
  rate = 200.0;
  gyroscope.noise_density = 0.005 * kDeg;  // 8.73e-5 rad/s/sqrt(Hz)
  gyroscope.random_walk = 3.8785e-5;
  gyroscope.turn_on_bias_sigma = 0.0087;
  gyroscope.range = 2000.0 * kDeg;
  accelerometer.noise_density = 400e-6 * 9.80665;  // 3.92e-3 m/s^2/sqrt(Hz)
  accelerometer.random_walk = 6.0e-3;
  accelerometer.turn_on_bias_sigma = 0.1960;
  accelerometer.range = 16.0 * 9.80665;
}

void ImuSensor::read(const SensorYaml& s, ImuConfig& c) {
  s.read_sensor(c, {}, {"gyroscope", "accelerometer"}, [&](const SensorYaml& t) {
    read_axis(t, "gyroscope", c.gyroscope);
    read_axis(t, "accelerometer", c.accelerometer);
  });
}

void ImuSensor::check(const SensorCheck& s, const ImuConfig& c) {
  check_axis(s.inner("gyroscope"), c.gyroscope);
  check_axis(s.inner("accelerometer"), c.accelerometer);
}

ImuReading ImuSensor::sample(ImuModel& m, const ImuConfig&, const BodyTruth& b) {
  return m.measure({b.f, b.omega, b.alpha});
}

void ImuSensor::write(const ImuReading& r, double* row) {
  write_vector3(r.linear_acceleration, row);
  write_vector3(r.angular_velocity, row + 3);
}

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
