// The `sensors:` section of an airframe file: every key read, defaults
// when absent, and each bad input an error naming the key at load time.
#include <gtest/gtest.h>

#include <string>

#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"

namespace qs = quadrotor_sim;

namespace {

std::string hummingbird() {
  return qs::read_text_file<qs::AirframeError>(std::string(QS_AIRFRAME_DIR) + "/hummingbird_x.yaml", "airframe file");
}

qs::Airframe with_sensors(const std::string& section) {
  return qs::parse_airframe(hummingbird() + "sensors:\n" + section, "test.yaml");
}

std::string error_of(const std::string& section) {
  try {
    with_sensors(section);
  } catch (const qs::AirframeError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SensorConfig, AbsentSectionGivesTheDefaults) {
  const qs::Airframe a = qs::parse_airframe(hummingbird(), "test.yaml");
  EXPECT_TRUE(a.sensors.imu.enabled);
  EXPECT_DOUBLE_EQ(a.sensors.imu.rate, 200.0);
  EXPECT_NEAR(a.sensors.imu.gyroscope.noise_density, 8.7266e-5, 1e-9);
  EXPECT_FALSE(a.sensors.rangefinder.enabled);
  EXPECT_DOUBLE_EQ(a.sensors.gps.latitude_deg, 47.397742);
}

TEST(SensorConfig, ReadsEveryKey) {
  const qs::Airframe a = with_sensors(R"(
  seed: 12
  imu:
    enabled: true
    rate: 250
    noise: false
    mounting: {position: [0.01, 0.0, -0.02], rpy: [0.0, 0.0, 3.14159]}
    gyroscope: {noise_density: 1e-4, random_walk: 2e-5, turn_on_bias_sigma: 0.01, range: 30, bias: [0.001, 0, 0], bias_correlation_time: 500}
    accelerometer: {noise_density: 2e-3, random_walk: 3e-3, turn_on_bias_sigma: 0.1, range: 150, bias: [0, 0, 0.02], bias_correlation_time: 300}
  gps:
    reference: [-33.5, 151.25, 12.5]
    horizontal: {sigma: 2.0, time_constant: 30}
    vertical: {sigma: 4.0, time_constant: 40}
    velocity_sigma: 0.1
    delay: 0.1
  magnetometer: {declination_deg: 12.5, inclination_deg: -64, strength: 5.7e-5, sigma: 1e-7, bias: [1e-6, 0, 0]}
  barometer: {sigma: 2.0, bias_random_walk: 0.05, rate: 25}
  rangefinder: {enabled: true, min_range: 0.1, max_range: 40, field_of_view: 0.05, sigma: 0.01}
  noisy_odometry: {enabled: true, position_sigma: 0.01, orientation_sigma: 0.02, velocity_sigma: 0.03, angular_velocity_sigma: 0.04, delay: 0.05}
)");
  const qs::SensorsConfig& s = a.sensors;
  EXPECT_EQ(s.seed, 12u);
  EXPECT_DOUBLE_EQ(s.imu.rate, 250.0);
  EXPECT_FALSE(s.imu.noise);
  EXPECT_DOUBLE_EQ(s.imu.mounting.position.z(), -0.02);
  EXPECT_DOUBLE_EQ(s.imu.mounting.rpy.z(), 3.14159);
  EXPECT_DOUBLE_EQ(s.imu.gyroscope.bias_correlation_time, 500.0);
  EXPECT_DOUBLE_EQ(s.imu.accelerometer.bias.z(), 0.02);
  EXPECT_DOUBLE_EQ(s.imu.accelerometer.range, 150.0);
  EXPECT_DOUBLE_EQ(s.gps.latitude_deg, -33.5);
  EXPECT_DOUBLE_EQ(s.gps.altitude_m, 12.5);
  EXPECT_DOUBLE_EQ(s.gps.vertical.time_constant, 40.0);
  EXPECT_DOUBLE_EQ(s.gps.delay, 0.1);
  EXPECT_DOUBLE_EQ(s.magnetometer.inclination_deg, -64.0);
  EXPECT_DOUBLE_EQ(s.barometer.rate, 25.0);
  EXPECT_DOUBLE_EQ(s.rangefinder.max_range, 40.0);
  EXPECT_TRUE(s.noisy_odometry.enabled);
  EXPECT_DOUBLE_EQ(s.noisy_odometry.angular_velocity_sigma, 0.04);
}

TEST(SensorConfig, BadInputNamesTheKey) {
  const std::string typo = error_of("  imu:\n    gyroscope: {noise_densty: 1e-4}\n");
  EXPECT_NE(typo.find("test.yaml: key 'sensors.imu.gyroscope.noise_densty': unknown key; did you mean "
                      "'noise_density'?"),
            std::string::npos)
      << typo;
  const std::string sensor = error_of("  barometr: {sigma: 1}\n");
  EXPECT_NE(sensor.find("'sensors.barometr': unknown key; did you mean 'barometer'?"), std::string::npos) << sensor;
  const std::string negative = error_of("  imu:\n    accelerometer: {noise_density: -1e-3}\n");
  EXPECT_NE(negative.find("key 'sensors.imu.accelerometer.noise_density': must be >= 0, got -0.001"),
            std::string::npos)
      << negative;
  const std::string latitude = error_of("  gps: {reference: [91.0, 8.0, 400]}\n");
  EXPECT_NE(latitude.find("key 'sensors.gps.reference[0]': the latitude must be in [-90, 90] deg, got 91"),
            std::string::npos)
      << latitude;
  EXPECT_NE(error_of("  magnetometer: {sigma: -1e-7}\n").find("sensors.magnetometer.sigma"), std::string::npos);
  EXPECT_NE(error_of("  gps: {horizontal: {sigma: 1, time_constant: 0}}\n").find("sensors.gps.horizontal.time_constant"),
            std::string::npos);
  EXPECT_NE(error_of("  rangefinder: {min_range: 5, max_range: 4}\n").find("sensors.rangefinder.max_range"),
            std::string::npos);
  EXPECT_NE(error_of("  imu: {rate: 0}\n").find("sensors.imu.rate': must be > 0"), std::string::npos);
  EXPECT_NE(error_of("  imu: {noise: maybe}\n").find("sensors.imu.noise': expected true or false"), std::string::npos);
  EXPECT_NE(error_of("  seed: -3\n").find("sensors.seed"), std::string::npos);
  EXPECT_NE(error_of("  gps: {mounting: {positon: [0, 0, 0]}}\n").find("did you mean 'position'"), std::string::npos);
}
