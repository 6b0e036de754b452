// The IMU: Kalibr's discrete-time model of a gyroscope and an
// accelerometer triad (white noise from a noise density, a bias random walk
// or RotorS's Gauss-Markov bias, a turn-on bias, a fixed bias, saturation),
// measuring at its mounting in the body; its keys under sensors.imu and its
// row. No ROS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor.hpp"

namespace quadrotor_sim {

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

/// One triad sampled every dt s.
class ImuTriad {
 public:
  ImuTriad() = default;
  /// `noise` false: exact. Draws the turn-on bias from `stream`.
  ImuTriad(const ImuAxisConfig& config, double dt, bool noise, NoiseStream& stream);
  /// truth + bias + white noise, saturated at +-range; advances the bias.
  Eigen::Vector3d measure(const Eigen::Vector3d& truth, NoiseStream& stream);
  /// The white noise's standard deviation per sample, sigma_d.
  double sigma_d() const { return sigma_d_; }
  /// The whole bias now (fixed + turn-on + drifting).
  Eigen::Vector3d bias() const { return fixed_ + turn_on_ + drift_; }

 private:
  double sigma_d_ = 0.0;
  double range_ = 0.0;
  bool noise_ = false;
  Eigen::Vector3d fixed_ = Eigen::Vector3d::Zero(), turn_on_ = Eigen::Vector3d::Zero();
  double phi_ = 1.0, sigma_bd_ = 0.0;  ///< the drifting bias's step
  Eigen::Vector3d drift_ = Eigen::Vector3d::Zero();
};

struct ImuReading {
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();  ///< specific force, sensor frame, m/s^2
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();     ///< sensor frame, rad/s
};

/// What a sensor at its mounting sees of the body's motion.
struct ImuTruth {
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();        ///< f, body, at the centre of mass, m/s^2
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();            ///< omega, body, rad/s
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< alpha, body, rad/s^2
};

class ImuModel {
 public:
  ImuModel() = default;
  /// Sampled at config.rate.
  ImuModel(const ImuConfig& config, NoiseStream stream);

  /// One sample: the truth at the mounting, in the sensor frame, + bias + noise.
  ImuReading measure(const ImuTruth& truth);

  const ImuTriad& gyroscope() const { return gyro_; }
  const ImuTriad& accelerometer() const { return accel_; }

 private:
  NoiseStream stream_{0, 0};
  Eigen::Vector3d r_ = Eigen::Vector3d::Zero();       ///< mounting position, body
  Eigen::Matrix3d R_sb_ = Eigen::Matrix3d::Identity();  ///< body -> sensor
  ImuTriad gyro_, accel_;
};

/// The IMU in the sensor list (sensor_list.hpp).
struct ImuSensor {
  using Config = ImuConfig;
  using Model = ImuModel;
  using Reading = ImuReading;
  /// Its row: world.sensor("imu") in Python, PREFIX.imu.csv of the offline
  /// runner (which calls the rates wx, wy, wz): t, then write()'s numbers,
  /// specific force and rate in the sensor frame.
  static constexpr const char* kRow = "imu";
  static constexpr std::array kColumns{"t", "ax", "ay", "az", "gx", "gy", "gz"};
  static constexpr std::array kCsvColumns{"t", "ax", "ay", "az", "wx", "wy", "wz"};

  static void read(const SensorYaml& s, Config& c);
  static void check(const SensorCheck& s, const Config& c);
  static double delay(const Config&) { return 0.0; }
  static Model make(const Config& c, const SensorWorld&, NoiseStream stream) { return Model(c, stream); }
  static Reading sample(Model& m, const Config& c, const BodyTruth& b);
  static void write(const Reading& r, double* row);
};

}  // namespace quadrotor_sim
