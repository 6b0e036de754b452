// A vehicle's sensors on the World's step clock: which fall due on which
// step (each rate's Cadence on the step grid), their delays, the truth each
// measures at its mounting, and the latest readings for a front end to
// publish. The World samples them after every step, so every front end gets
// the same samples. No ROS.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "quadrotor_sim/core/runtime/cadence.hpp"
#include "quadrotor_sim/core/sensors/gps.hpp"
#include "quadrotor_sim/core/sensors/imu.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"
#include "quadrotor_sim/core/sensors/barometer.hpp"
#include "quadrotor_sim/core/sensors/magnetometer.hpp"
#include "quadrotor_sim/core/sensors/noisy_odometry.hpp"
#include "quadrotor_sim/core/sensors/rangefinder.hpp"

namespace quadrotor_sim {

enum class Sensor { kImu, kGps, kMagnetometer, kBarometer, kRangefinder, kNoisyOdometry };
constexpr int kSensorCount = 6;
/// The sensor's key under `sensors:` ("imu", "gps", ...).
const char* sensor_key(Sensor s);

/// What a front end may change of an airframe's sensors.
struct SensorOverrides {
  std::optional<std::uint32_t> seed;  ///< instead of sensors.seed
  std::uint32_t seed_offset = 0;      ///< added to the seed (vehicle i of a list: i)
  std::optional<bool> noise;          ///< instead of every sensor's `noise`
  std::optional<bool> enabled;        ///< false: every sensor off (large swarms, benchmarks)
  /// Deprecated (the simulator node's ~imu/*): white noise as a standard
  /// deviation per sample, and a fixed bias.
  std::optional<double> gyro_noise, accel_noise;
  std::optional<Eigen::Vector3d> gyro_bias, accel_bias;
};

/// The airframe's sensors with the overrides: `imu_rate` >= 0 replaces
/// sensors.imu.rate (0: no IMU); a per-sample sigma becomes the noise
/// density sigma / sqrt(rate) (Kalibr: sigma_d = sigma / sqrt(dt)).
SensorsConfig apply_overrides(SensorsConfig config, const SensorOverrides& overrides, double imu_rate);

/// On which steps each sensor samples (a default Cadence: off), and its
/// delay in whole steps.
struct SensorSchedule {
  std::array<Cadence, kSensorCount> cadence{};
  std::array<long, kSensorCount> delay{};
  bool on(Sensor s) const { return cadence[static_cast<int>(s)].on(); }
};

/// Throws ConfigError naming `source` and sensors.<name>.rate when a rate
/// is above the physics rate 1/dt. A rate that does not divide it samples on
/// the step grid (Cadence); a delay is rounded up to whole steps.
SensorSchedule schedule_sensors(const SensorsConfig& config, double dt, const std::string& source);

/// A reading and the step it was measured at (its time: step dt).
template <typename Reading>
struct Sample {
  long step = 0;
  Reading reading;
};

/// Readings held back by a delay of whole steps.
template <typename Reading>
class DelayLine {
 public:
  void push(long step, const Reading& r) { pending_.push_back({step, r}); }
  /// Releases what was measured `delay` or more steps before k; true if any.
  bool release(long k, long delay) {
    bool released = false;
    while (!pending_.empty() && pending_.front().step + delay <= k) {
      last_ = pending_.front();
      pending_.pop_front();
      released = true;
    }
    return released;
  }
  const Sample<Reading>& last() const { return last_; }

 private:
  std::deque<Sample<Reading>> pending_;
  Sample<Reading> last_;
};

/// What the sensors see of a vehicle after a step.
struct SensorTruth {
  const State* state = nullptr;
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();        ///< body, at the centre of mass
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< body
};

class SensorSuite {
 public:
  SensorSuite() = default;  ///< no sensors
  /// `ground_height`, `ground`: the airframe's ground plane (rangefinder).
  SensorSuite(const SensorsConfig& config, const SensorSchedule& schedule, double ground_height, bool ground);

  bool due(Sensor s, long k) const { return schedule_.cadence[static_cast<int>(s)].due(k); }
  /// Whether the sensor's mounting has a lever arm (the IMU then needs the
  /// angular acceleration).
  bool imu_lever_arm() const { return !config_.imu.mounting.position.isZero(0.0); }
  /// Samples what falls due at the end of step k - 1 (t = k dt) and
  /// releases what its delay held back.
  void sample(long k, const SensorTruth& truth);

  /// Some sensor has a rate. When none has, sample() never gives a reading
  /// and need not be called.
  bool any_on() const { return any_on_; }
  /// Whether the last sample() gave a new reading of `s`.
  bool fresh(Sensor s) const { return fresh_[static_cast<int>(s)]; }
  /// Whether it gave a new reading of any sensor.
  bool any_fresh() const {
    for (const bool f : fresh_) {
      if (f) return true;
    }
    return false;
  }
  const Sample<ImuReading>& imu() const { return imu_; }
  const Sample<GpsReading>& gps() const { return gps_.last(); }
  const Sample<Eigen::Vector3d>& magnetic_field() const { return magnetic_field_; }
  const Sample<BarometerReading>& barometer() const { return barometer_; }
  const Sample<RangeReading>& range() const { return range_; }
  const Sample<OdometryReading>& odometry() const { return odometry_.last(); }

  const SensorsConfig& config() const { return config_; }
  const SensorSchedule& schedule() const { return schedule_; }
  const ImuModel& imu_model() const { return imu_model_; }
  const GpsModel& gps_model() const { return gps_model_; }
  const MagnetometerModel& magnetometer_model() const { return magnetometer_model_; }
  const NoisyOdometryModel& odometry_model() const { return odometry_model_; }

 private:
  long delay(Sensor s) const { return schedule_.delay[static_cast<int>(s)]; }

  SensorsConfig config_;
  SensorSchedule schedule_;
  bool any_on_ = false;  ///< some sensor has a rate (fixed by the schedule)
  std::array<bool, kSensorCount> fresh_{};
  ImuModel imu_model_;
  GpsModel gps_model_;
  MagnetometerModel magnetometer_model_;
  BarometerModel barometer_model_;
  RangefinderModel rangefinder_model_;
  NoisyOdometryModel odometry_model_;
  Sample<ImuReading> imu_;
  Sample<Eigen::Vector3d> magnetic_field_;
  Sample<BarometerReading> barometer_;
  Sample<RangeReading> range_;
  DelayLine<GpsReading> gps_;
  DelayLine<OdometryReading> odometry_;
};

}  // namespace quadrotor_sim
