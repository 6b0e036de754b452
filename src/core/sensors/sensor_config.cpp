#include "quadrotor_sim/core/sensors/sensor_config.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"

namespace quadrotor_sim {

const char* sensor_key(Sensor s) {
#define QS_SENSOR_KEY(Type, key) #key,
  static const char* const keys[kSensorCount] = {QS_SENSORS(QS_SENSOR_KEY)};
#undef QS_SENSOR_KEY
  return keys[static_cast<int>(s)];
}

namespace {

// Sensor s's common part of `c`, a SensorsConfig or a const one.
template <typename Common, typename Configs>
Common& common_in(Configs& c, Sensor s) {
  Common* common = nullptr;
  for_each_sensor([&](auto tag) {
    using S = typename decltype(tag)::Traits;
    if (tag.kSensor == s) common = &config_of<S>(c);
  });
  return *common;
}

}  // namespace

SensorCommon& sensor_common(SensorsConfig& c, Sensor s) { return common_in<SensorCommon>(c, s); }

const SensorCommon& sensor_common(const SensorsConfig& c, Sensor s) { return common_in<const SensorCommon>(c, s); }

SensorsConfig parse_sensors(const YAML::Node& node, const std::string& source) {
  const YamlReader<AirframeError> in(source);
  std::vector<std::string> keys = {"seed"};
  for (int i = 0; i < kSensorCount; ++i) keys.push_back(sensor_key(static_cast<Sensor>(i)));
  in.check_keys(node, "sensors", keys);
  SensorsConfig c;
  if (const YAML::Node seed = node["seed"]) {
    const double x = in.number(seed, "sensors.seed");
    if (x < 0.0 || x > 4294967295.0 || x != std::floor(x)) {
      in.fail("sensors.seed", "expected a whole number from 0 to 4294967295, got " + seed.Scalar());
    }
    c.seed = static_cast<std::uint32_t>(x);
  }
  const SensorYaml sensors(node, "sensors", source);
  for_each_sensor([&](auto tag) {
    using S = typename decltype(tag)::Traits;
    S::read(sensors.child(sensor_key(tag.kSensor)), config_of<S>(c));
  });
  validate_sensors(c, source);
  return c;
}

void validate_sensors(const SensorsConfig& c, const std::string& source) {
  for_each_sensor([&](auto tag) {
    using S = typename decltype(tag)::Traits;
    const SensorCheck check(std::string("sensors.") + sensor_key(tag.kSensor), source);
    check.common(config_of<S>(c));
    S::check(check, config_of<S>(c));
  });
}

}  // namespace quadrotor_sim
