// A vehicle's sensors on the World's step clock: which fall due on which
// step (each rate's Cadence on the step grid), their delays, the truth each
// measures at its mounting, and the latest readings for a front end to
// publish, each also as a row of numbers (Python's world.sensor(), the
// offline runner's CSVs). The World samples them after every step, so every
// front end gets the same samples. Each sensor of the list (sensor_list.hpp)
// has its storage and accessors here. No ROS.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "quadrotor_sim/core/dynamics/model.hpp"
#include "quadrotor_sim/core/runtime/cadence.hpp"
#include "quadrotor_sim/core/sensors/sensor_config.hpp"

namespace quadrotor_sim {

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

/// What the sensors see of a vehicle after a step.
struct SensorTruth {
  const State* state = nullptr;
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();        ///< body, at the centre of mass
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< body
};

/// A reading and the step it was measured at (its time: step dt).
template <typename Reading>
struct Sample {
  long step = 0;
  Reading reading;
};

/// One sensor of a suite, S its traits: its model and its latest reading,
/// held back by its delay of whole steps.
template <typename S>
class SensorSlot {
 public:
  using Reading = typename S::Reading;
  SensorSlot() = default;
  SensorSlot(const typename S::Config& c, const SensorWorld& world, NoiseStream stream)
      : model_(S::make(c, world, stream)) {}

  /// At step k: samples the truth `b` if `due`, and releases what was
  /// measured `delay` or more steps before; true if a reading came out.
  bool sample(long k, bool due, long delay, const typename S::Config& c, const BodyTruth& b) {
    if (due) {
      if (delay == 0) {
        last_ = {k, S::sample(model_, c, b)};
        return true;
      }
      pending_.push_back({k, S::sample(model_, c, b)});
    }
    return delay > 0 && release(k, delay);
  }
  const Sample<Reading>& last() const { return last_; }
  const typename S::Model& model() const { return model_; }

 private:
  bool release(long k, long delay) {
    bool released = false;
    while (!pending_.empty() && pending_.front().step + delay <= k) {
      last_ = pending_.front();
      pending_.pop_front();
      released = true;
    }
    return released;
  }

  typename S::Model model_;
  std::deque<Sample<Reading>> pending_;
  Sample<Reading> last_;
};

class SensorSuite {
 public:
  SensorSuite() = default;  ///< no sensors
  /// `ground_height`, `ground`: the airframe's ground plane; `scene`: the
  /// world's shapes, nullptr for none (the ray sensors see both).
  SensorSuite(const SensorsConfig& config, const SensorSchedule& schedule, double ground_height, bool ground,
              const Scene* scene = nullptr);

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
  /// The sensor whose traits are S: its model and its latest reading.
  template <typename S>
  const SensorSlot<S>& slot() const;
  // Each sensor's latest reading and its model by its key: imu(),
  // imu_model(), gps(), gps_model(), ...
#define QS_SENSOR_ACCESSORS(Type, key)                                       \
  const Sample<Type##Sensor::Reading>& key() const { return key##_.last(); } \
  const Type##Sensor::Model& key##_model() const { return key##_.model(); }
  QS_SENSORS(QS_SENSOR_ACCESSORS)
#undef QS_SENSOR_ACCESSORS

  const SensorsConfig& config() const { return config_; }
  const SensorSchedule& schedule() const { return schedule_; }

 private:
  template <typename S>
  SensorSlot<S>& mutable_slot();
  long delay(Sensor s) const { return schedule_.delay[static_cast<int>(s)]; }

  SensorsConfig config_;
  SensorSchedule schedule_;
  bool any_on_ = false;  ///< some sensor has a rate (fixed by the schedule)
  std::array<bool, kSensorCount> fresh_{};
#define QS_SENSOR_SLOT(Type, key) SensorSlot<Type##Sensor> key##_;
  QS_SENSORS(QS_SENSOR_SLOT)
#undef QS_SENSOR_SLOT
};

#define QS_SENSOR_SLOT_OF(Type, key)                                               \
  template <>                                                                      \
  inline const SensorSlot<Type##Sensor>& SensorSuite::slot<Type##Sensor>() const { \
    return key##_;                                                                 \
  }                                                                                \
  template <>                                                                      \
  inline SensorSlot<Type##Sensor>& SensorSuite::mutable_slot<Type##Sensor>() {     \
    return key##_;                                                                 \
  }
QS_SENSORS(QS_SENSOR_SLOT_OF)
#undef QS_SENSOR_SLOT_OF

/// A sensor's latest reading as a row of numbers, t first (s, when it was
/// measured), then its traits' write(): quadrotor_sim.core's
/// world.sensor(name) with SENSOR_COLUMNS[name] = columns, and the offline
/// runner's PREFIX.<key>.csv with the header csv_columns.
struct SensorRow {
  const char* name;  ///< world.sensor's (the traits' kRow)
  Sensor sensor;
  std::vector<const char*> columns;
  std::vector<const char*> csv_columns;
  void (*write)(const SensorSuite& suite, double dt, double* row);
};

/// A row for each sensor of the list that has one (not the ray sensors'
/// images, clouds and scans: their readings have no fixed size), in its order.
const std::vector<SensorRow>& sensor_rows();

}  // namespace quadrotor_sim
