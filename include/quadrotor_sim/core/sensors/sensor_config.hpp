// The `sensors:` section of an airframe file: one entry per sensor, every
// key optional, the defaults those of a Pixhawk-class flight controller's
// sensors (docs/airframe_keys.md states each with its source). No ROS.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace quadrotor_sim {

/// A sensor frame's pose in the body frame (FLU): position, m, and roll,
/// pitch, yaw, rad (R_bs = Rz(yaw) Ry(pitch) Rx(roll), sensor -> body).
struct Mounting {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation() const;  ///< R_bs
};

/// What every sensor has.
struct SensorCommon {
  bool enabled = true;
  double rate = 0.0;   ///< Hz of sim time, at most the physics rate (sampled on the step grid)
  bool noise = true;   ///< false: exact (no noise, no bias)
  Mounting mounting;
};

/// One IMU triad (gyroscope or accelerometer), Kalibr's continuous-time
/// figures. Units for the gyroscope / accelerometer:
struct ImuAxisConfig {
  double noise_density = 0.0;       ///< rad/s/sqrt(Hz) | m/s^2/sqrt(Hz)
  double random_walk = 0.0;         ///< rad/s^2/sqrt(Hz) | m/s^3/sqrt(Hz)
  double turn_on_bias_sigma = 0.0;  ///< rad/s | m/s^2
  double range = 0.0;               ///< saturation, rad/s | m/s^2 (0: none)
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< fixed, rad/s | m/s^2
  /// s; 0: the bias is a random walk (Kalibr), > 0: a first-order
  /// Gauss-Markov process with this time constant (RotorS).
  double bias_correlation_time = 0.0;
};

struct ImuConfig : SensorCommon {
  ImuAxisConfig gyroscope, accelerometer;
  ImuConfig();
};

/// First-order Gauss-Markov error: standard deviation, m, time constant, s.
struct GaussMarkovConfig {
  double sigma = 0.0;
  double time_constant = 1.0;
};

struct GpsConfig : SensorCommon {
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_m = 0.0;  ///< world origin; altitude above WGS84
  GaussMarkovConfig horizontal, vertical;
  double velocity_sigma = 0.0;  ///< m/s, white, per axis
  double delay = 0.0;           ///< s (rounded up to whole physics steps)
  GpsConfig();
};

struct MagnetometerConfig : SensorCommon {
  double declination_deg = 0.0;  ///< east of true north
  double inclination_deg = 0.0;  ///< below the horizontal
  double strength = 0.0;         ///< T
  double sigma = 0.0;            ///< T, white, per axis
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< T, sensor frame
  MagnetometerConfig();
};

struct BarometerConfig : SensorCommon {
  double sigma = 0.0;             ///< Pa, white
  double bias_random_walk = 0.0;  ///< Pa/sqrt(s)
  BarometerConfig();
};

struct RangefinderConfig : SensorCommon {
  double min_range = 0.0, max_range = 0.0;  ///< m
  double field_of_view = 0.0;               ///< rad
  double sigma = 0.0;                       ///< m, white
  RangefinderConfig();
};

struct NoisyOdometryConfig : SensorCommon {
  double position_sigma = 0.0;          ///< m
  double orientation_sigma = 0.0;       ///< rad (a rotation vector's, per axis)
  double velocity_sigma = 0.0;          ///< m/s, body
  double angular_velocity_sigma = 0.0;  ///< rad/s, body
  double delay = 0.0;                   ///< s (rounded up to whole physics steps)
  NoisyOdometryConfig();
};

struct SensorsConfig {
  std::uint32_t seed = 0;  ///< every sensor's noise stream derives from it
  ImuConfig imu;
  GpsConfig gps;
  MagnetometerConfig magnetometer;
  BarometerConfig barometer;
  RangefinderConfig rangefinder;
  NoisyOdometryConfig noisy_odometry;
};

/// Reads the `sensors:` mapping (strict: an unknown key names the nearest
/// known one) and validates it; throws AirframeError naming `source` and
/// the dotted key.
SensorsConfig parse_sensors(const YAML::Node& node, const std::string& source);

/// Checks every value parse_sensors checks (for configurations built in code).
void validate_sensors(const SensorsConfig& config, const std::string& source);

}  // namespace quadrotor_sim
