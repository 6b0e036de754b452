// The GPS receiver: the antenna's position as WGS84 latitude, longitude and
// ellipsoidal height (the world ENU origin at the configured reference,
// converted with GeographicLib), with horizontal and vertical errors that
// drift as first-order Gauss-Markov processes, and its velocity (ENU) with
// white noise; its keys under sensors.gps and its row. No ROS.
#pragma once

#include <GeographicLib/LocalCartesian.hpp>

#include <Eigen/Core>
#include <array>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor.hpp"

namespace quadrotor_sim {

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

struct GpsReading {
  double latitude = 0.0, longitude = 0.0;  ///< deg, WGS84
  double altitude = 0.0;                   ///< m above the WGS84 ellipsoid
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< world ENU, m/s
  /// Variances of the position error, east, north, up, m^2 (the stationary
  /// Gauss-Markov variances), and of each velocity axis, (m/s)^2.
  Eigen::Vector3d position_variance = Eigen::Vector3d::Zero();
  double velocity_variance = 0.0;
};

class GpsModel {
 public:
  GpsModel() = default;
  /// Sampled at config.rate.
  GpsModel(const GpsConfig& config, NoiseStream stream);

  /// The fix of an antenna at `position` (world ENU, m) moving at `velocity`
  /// (world, m/s); advances the errors.
  GpsReading measure(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity);

  /// Geodetic (deg, deg, m) of a world point, without error.
  Eigen::Vector3d geodetic(const Eigen::Vector3d& position) const;
  /// The position error now (east, north, up), m.
  Eigen::Vector3d error() const;

 private:
  NoiseStream stream_{0, 0};
  GeographicLib::LocalCartesian enu_;
  bool noise_ = false;
  GaussMarkov3 horizontal_, vertical_;  // only x, y of horizontal_ and z of vertical_ are used
  double velocity_sigma_ = 0.0;
  Eigen::Vector3d variance_ = Eigen::Vector3d::Zero();
};

/// The GPS in the sensor list (sensor_list.hpp).
struct GpsSensor {
  using Config = GpsConfig;
  using Model = GpsModel;
  using Reading = GpsReading;
  /// Its row (world.sensor("gps"), PREFIX.gps.csv): t, then WGS84 deg and m,
  /// and the velocity in ENU.
  static constexpr const char* kRow = "gps";
  static constexpr std::array kColumns{"t", "latitude", "longitude", "altitude", "ve", "vn", "vu"};
  static constexpr std::array kCsvColumns = kColumns;

  static void read(const SensorYaml& s, Config& c);
  static void check(const SensorCheck& s, const Config& c);
  static double delay(const Config& c) { return c.delay; }
  static Model make(const Config& c, const SensorWorld&, NoiseStream stream) { return Model(c, stream); }
  static Reading sample(Model& m, const Config& c, const BodyTruth& b);
  static void write(const Reading& r, double* row);
};

}  // namespace quadrotor_sim
