// The magnetometer: the earth's field (WMM-style declination, inclination,
// strength) in the sensor frame, plus seeded noise; its keys under
// sensors.magnetometer and its row. No ROS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor.hpp"

namespace quadrotor_sim {

struct MagnetometerConfig : SensorCommon {
  double declination_deg = 0.0;  ///< east of true north
  double inclination_deg = 0.0;  ///< below the horizontal
  double strength = 0.0;         ///< T
  double sigma = 0.0;            ///< T, white, per axis
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< T, sensor frame
  MagnetometerConfig();
};

struct MagnetometerReading {
  Eigen::Vector3d magnetic_field = Eigen::Vector3d::Zero();  ///< T, sensor frame
};

/// The earth's field in the world frame (ENU), T, from its declination D
/// (east of north), inclination I (below the horizontal) and strength F.
Eigen::Vector3d magnetic_field_enu(double declination_deg, double inclination_deg, double strength);

class MagnetometerModel {
 public:
  MagnetometerModel() = default;
  MagnetometerModel(const MagnetometerConfig& config, NoiseStream stream);
  /// The field in the sensor frame, T, of a body at attitude q (body -> world).
  Eigen::Vector3d measure(const Eigen::Quaterniond& q);
  double variance() const { return sigma_ * sigma_; }

 private:
  NoiseStream stream_{0, 0};
  Eigen::Vector3d m_world_ = Eigen::Vector3d::Zero(), bias_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_sb_ = Eigen::Matrix3d::Identity();
  double sigma_ = 0.0;
};

/// The magnetometer in the sensor list (sensor_list.hpp).
struct MagnetometerSensor {
  using Config = MagnetometerConfig;
  using Model = MagnetometerModel;
  using Reading = MagnetometerReading;
  /// Its row (world.sensor("magnetometer"), PREFIX.magnetometer.csv): t, the field.
  static constexpr const char* kRow = "magnetometer";
  static constexpr std::array kColumns{"t", "bx", "by", "bz"};
  static constexpr std::array kCsvColumns = kColumns;

  static void read(const SensorYaml& s, Config& c);
  static void check(const SensorCheck& s, const Config& c);
  static double delay(const Config&) { return 0.0; }
  static Model make(const Config& c, const SensorWorld&, NoiseStream stream) { return Model(c, stream); }
  static Reading sample(Model& m, const Config& c, const BodyTruth& b);
  static void write(const Reading& r, double* row) { write_vector3(r.magnetic_field, row); }
};

}  // namespace quadrotor_sim
