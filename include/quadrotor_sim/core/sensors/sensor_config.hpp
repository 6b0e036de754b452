// The `sensors:` section of an airframe file: the seed and one entry per
// sensor of the list (sensor_list.hpp), every key optional, the defaults
// those of a Pixhawk-class flight controller's sensors (each sensor's file;
// docs/airframe_keys.md states each with its source). No ROS.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "quadrotor_sim/core/sensors/sensor_list.hpp"

namespace quadrotor_sim {

struct SensorsConfig {
  std::uint32_t seed = 0;  ///< every sensor's noise stream derives from it
#define QS_SENSOR_MEMBER(Type, key) Type##Sensor::Config key;
  QS_SENSORS(QS_SENSOR_MEMBER)
#undef QS_SENSOR_MEMBER
};

/// The configuration of the sensor whose traits are S (config_of<GpsSensor>(c) is c.gps).
template <typename S>
typename S::Config& config_of(SensorsConfig& c);
template <typename S>
const typename S::Config& config_of(const SensorsConfig& c);
#define QS_SENSOR_CONFIG_OF(Type, key)                                                 \
  template <>                                                                          \
  inline Type##Sensor::Config& config_of<Type##Sensor>(SensorsConfig& c) {             \
    return c.key;                                                                      \
  }                                                                                    \
  template <>                                                                          \
  inline const Type##Sensor::Config& config_of<Type##Sensor>(const SensorsConfig& c) { \
    return c.key;                                                                      \
  }
QS_SENSORS(QS_SENSOR_CONFIG_OF)
#undef QS_SENSOR_CONFIG_OF

/// What sensor `s` has of every sensor (enabled, rate, noise, mounting).
const SensorCommon& sensor_common(const SensorsConfig& c, Sensor s);
SensorCommon& sensor_common(SensorsConfig& c, Sensor s);

/// Reads the `sensors:` mapping (strict: an unknown key names the nearest
/// known one) and validates it; throws AirframeError naming `source` and
/// the dotted key.
SensorsConfig parse_sensors(const YAML::Node& node, const std::string& source);

/// Checks every value parse_sensors checks (for configurations built in code).
void validate_sensors(const SensorsConfig& config, const std::string& source);

}  // namespace quadrotor_sim
