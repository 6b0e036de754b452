// The list of the sensors: the one place that names them all. From it come
// the Sensor enum, kSensorCount and each key under `sensors:`, the members
// of SensorsConfig and their parsing (sensor_config.hpp), the suite's
// storage and sampling, and the rows of Python's world.sensor() and of the
// offline runner's --sensors CSVs (sensor_suite.hpp). Each sensor's own
// header (<key>.hpp, rays/<key>.hpp for those that cast rays, included here) gives its <Type>Sensor: its Config,
// Model and Reading, its keys' reading and checks, its sampling and its row.
// No ROS.
#pragma once

#include "quadrotor_sim/core/sensors/barometer.hpp"
#include "quadrotor_sim/core/sensors/gps.hpp"
#include "quadrotor_sim/core/sensors/imu.hpp"
#include "quadrotor_sim/core/sensors/magnetometer.hpp"
#include "quadrotor_sim/core/sensors/noisy_odometry.hpp"
#include "quadrotor_sim/core/sensors/rangefinder.hpp"
#include "quadrotor_sim/core/sensors/rays/depth_camera.hpp"
#include "quadrotor_sim/core/sensors/rays/laser_scan.hpp"
#include "quadrotor_sim/core/sensors/rays/lidar.hpp"

// X(Type, key) for each sensor: Type##Sensor its traits, Sensor::k##Type
// its enum, `key` its key under `sensors:` and its member of SensorsConfig.
// The order is that of the sensors' noise streams (stream i + 1 for the
// i-th): a new sensor goes last, so that the others' noise stays the same.
#define QS_SENSORS(X)              \
  X(Imu, imu)                      \
  X(Gps, gps)                      \
  X(Magnetometer, magnetometer)    \
  X(Barometer, barometer)          \
  X(Rangefinder, rangefinder)      \
  X(NoisyOdometry, noisy_odometry) \
  X(DepthCamera, depth_camera)     \
  X(Lidar, lidar)                  \
  X(LaserScan, laser_scan)         \
  /* a new sensor: above this line */

namespace quadrotor_sim {

enum class Sensor {
#define QS_SENSOR_ENUM(Type, key) k##Type,
  QS_SENSORS(QS_SENSOR_ENUM)
#undef QS_SENSOR_ENUM
};

#define QS_SENSOR_COUNT(Type, key) +1
constexpr int kSensorCount = 0 QS_SENSORS(QS_SENSOR_COUNT);
#undef QS_SENSOR_COUNT

/// The sensor's key under `sensors:` ("imu", "gps", ...).
const char* sensor_key(Sensor s);

/// The place in the list of the sensor whose traits are S (a sensor not
/// in the list has none: SensorOf<S> is then incomplete).
template <typename S>
struct SensorOf;
#define QS_SENSOR_OF(Type, key)                      \
  template <>                                        \
  struct SensorOf<Type##Sensor> {                    \
    static constexpr Sensor value = Sensor::k##Type; \
  };
QS_SENSORS(QS_SENSOR_OF)
#undef QS_SENSOR_OF

/// A sensor of the list as a value: its traits as a type.
template <typename S>
struct SensorTag {
  using Traits = S;
  static constexpr Sensor kSensor = SensorOf<S>::value;
};

/// Calls f(SensorTag<S>{}) for the traits S of each sensor, in the list's order.
template <typename F>
void for_each_sensor(F&& f) {
#define QS_SENSOR_VISIT(Type, key) f(SensorTag<Type##Sensor>{});
  QS_SENSORS(QS_SENSOR_VISIT)
#undef QS_SENSOR_VISIT
}

}  // namespace quadrotor_sim
