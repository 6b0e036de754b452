#include "quadrotor_sim/core/sensors/sensor_suite.hpp"

#include <cmath>

#include "quadrotor_sim/core/config/config_error.hpp"

namespace quadrotor_sim {

const char* sensor_key(Sensor s) {
  static const char* const keys[kSensorCount] = {"imu",       "gps",         "magnetometer",
                                                 "barometer", "rangefinder", "noisy_odometry"};
  return keys[static_cast<int>(s)];
}

SensorsConfig apply_overrides(SensorsConfig c, const SensorOverrides& o, double imu_rate) {
  if (o.seed) c.seed = *o.seed;
  c.seed += o.seed_offset;
  if (o.noise) {
    c.imu.noise = c.gps.noise = c.magnetometer.noise = c.barometer.noise = c.rangefinder.noise =
        c.noisy_odometry.noise = *o.noise;
  }
  if (o.enabled && !*o.enabled) {
    c.imu.enabled = c.gps.enabled = c.magnetometer.enabled = c.barometer.enabled = c.rangefinder.enabled =
        c.noisy_odometry.enabled = false;
  }
  if (imu_rate == 0.0) c.imu.enabled = false;
  if (imu_rate > 0.0) c.imu.rate = imu_rate;
  // Kalibr: sigma_d = sigma / sqrt(dt), so a per-sample sigma at `rate` Hz
  // is the density sigma / sqrt(rate).
  if (o.gyro_noise) c.imu.gyroscope.noise_density = *o.gyro_noise / std::sqrt(c.imu.rate);
  if (o.accel_noise) c.imu.accelerometer.noise_density = *o.accel_noise / std::sqrt(c.imu.rate);
  if (o.gyro_bias) c.imu.gyroscope.bias = *o.gyro_bias;
  if (o.accel_bias) c.imu.accelerometer.bias = *o.accel_bias;
  return c;
}

namespace {

const SensorCommon& common(const SensorsConfig& c, Sensor s) {
  switch (s) {
    case Sensor::kImu:
      return c.imu;
    case Sensor::kGps:
      return c.gps;
    case Sensor::kMagnetometer:
      return c.magnetometer;
    case Sensor::kBarometer:
      return c.barometer;
    case Sensor::kRangefinder:
      return c.rangefinder;
    case Sensor::kNoisyOdometry:
      break;
  }
  return c.noisy_odometry;
}

}  // namespace

SensorSchedule schedule_sensors(const SensorsConfig& c, double dt, const std::string& source) {
  SensorSchedule s;
  const std::string where = source.empty() ? "" : source + ": ";
  for (int i = 0; i < kSensorCount; ++i) {
    const Sensor sensor = static_cast<Sensor>(i);
    const SensorCommon& sc = common(c, sensor);
    if (!sc.enabled) continue;
    s.cadence[i] = Cadence(sc.rate, dt, std::string("sensors.") + sensor_key(sensor) + ".rate", where);
  }
  s.delay[static_cast<int>(Sensor::kGps)] = delay_in_steps(c.gps.delay, dt, where + "sensors.gps.delay");
  s.delay[static_cast<int>(Sensor::kNoisyOdometry)] =
      delay_in_steps(c.noisy_odometry.delay, dt, where + "sensors.noisy_odometry.delay");
  return s;
}

SensorSuite::SensorSuite(const SensorsConfig& c, const SensorSchedule& schedule, double ground_height, bool ground)
    : config_(c),
      schedule_(schedule),
      // One stream per sensor, from the one seed.
      imu_model_(c.imu, NoiseStream(c.seed, 1)),
      gps_model_(c.gps, NoiseStream(c.seed, 2)),
      magnetometer_model_(c.magnetometer, NoiseStream(c.seed, 3)),
      barometer_model_(c.barometer, c.gps.altitude_m, NoiseStream(c.seed, 4)),
      rangefinder_model_(c.rangefinder, ground_height, ground, NoiseStream(c.seed, 5)),
      odometry_model_(c.noisy_odometry, NoiseStream(c.seed, 6)) {
  for (int s = 0; s < kSensorCount; ++s) any_on_ = any_on_ || schedule_.on(static_cast<Sensor>(s));
}

void SensorSuite::sample(long k, const SensorTruth& truth) {
  fresh_.fill(false);
  if (!any_on_) return;  // every sensor off: nothing due, nothing delayed
  const State& x = *truth.state;
  bool any_due = false;
  for (int s = 0; s < kSensorCount; ++s) any_due = any_due || due(static_cast<Sensor>(s), k);
  // Body -> world, when a sensor samples at all.
  const Eigen::Matrix3d R =
      any_due ? x.attitude.normalized().toRotationMatrix() : Eigen::Matrix3d::Identity().eval();
  // A sensor's position in the world: p + R r.
  const auto at = [&](const Mounting& m) -> Eigen::Vector3d { return x.position + R * m.position; };
  if (due(Sensor::kImu, k)) {
    imu_ = {k, imu_model_.measure({truth.specific_force, x.body_rates, truth.angular_acceleration})};
    fresh_[static_cast<int>(Sensor::kImu)] = true;
  }
  if (due(Sensor::kGps, k)) {
    // The antenna's velocity: v + R (omega x r).
    const Eigen::Vector3d r = config_.gps.mounting.position;
    gps_.push(k, gps_model_.measure(at(config_.gps.mounting), R * (x.velocity + x.body_rates.cross(r))));
  }
  fresh_[static_cast<int>(Sensor::kGps)] = gps_.release(k, delay(Sensor::kGps));
  if (due(Sensor::kMagnetometer, k)) {
    magnetic_field_ = {k, magnetometer_model_.measure(x.attitude.normalized())};
    fresh_[static_cast<int>(Sensor::kMagnetometer)] = true;
  }
  if (due(Sensor::kBarometer, k)) {
    barometer_ = {k, barometer_model_.measure(at(config_.barometer.mounting).z())};
    fresh_[static_cast<int>(Sensor::kBarometer)] = true;
  }
  if (due(Sensor::kRangefinder, k)) {
    const Mounting& m = config_.rangefinder.mounting;
    // The beam: the sensor frame's +x (sensor_msgs/Range).
    range_ = {k, rangefinder_model_.measure(at(m), R * m.rotation().col(0))};
    fresh_[static_cast<int>(Sensor::kRangefinder)] = true;
  }
  if (due(Sensor::kNoisyOdometry, k)) {
    const Mounting& m = config_.noisy_odometry.mounting;
    const Eigen::Matrix3d R_sb = m.rotation().transpose();
    OdometryReading exact;
    exact.position = at(m);
    exact.orientation = Eigen::Quaterniond(R * m.rotation()).normalized();
    exact.velocity = R_sb * (x.velocity + x.body_rates.cross(m.position));
    exact.angular_velocity = R_sb * x.body_rates;
    odometry_.push(k, odometry_model_.measure(exact));
  }
  fresh_[static_cast<int>(Sensor::kNoisyOdometry)] = odometry_.release(k, delay(Sensor::kNoisyOdometry));
}

}  // namespace quadrotor_sim
