// The rangefinder: the beam along the sensor's +x against the world's
// shapes and the ground plane (the nearer), plus seeded noise (REP 117 for out of range); its keys under
// sensors.rangefinder and its row. No ROS.
#pragma once

#include <Eigen/Core>
#include <array>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/rays/ray_cast.hpp"
#include "quadrotor_sim/core/sensors/sensor.hpp"

namespace quadrotor_sim {

struct RangefinderConfig : SensorCommon {
  double min_range = 0.0, max_range = 0.0;  ///< m
  double field_of_view = 0.0;               ///< rad
  double sigma = 0.0;                       ///< m, white
  RangefinderConfig();
};

struct RangeReading {
  double range = 0.0;  ///< m; +Inf: nothing within max_range, -Inf: closer than min_range (REP 117)
};

class RangefinderModel {
 public:
  RangefinderModel() = default;
  RangefinderModel(const RangefinderConfig& config, const SensorWorld& world, NoiseStream stream);
  /// The beam (sensor +x) from the sensor at p (world) along the unit d
  /// (world) against the world's shapes and the ground plane.
  RangeReading measure(const Eigen::Vector3d& p, const Eigen::Vector3d& d);

 private:
  NoiseStream stream_{0, 0};
  double min_ = 0.0, max_ = 0.0, sigma_ = 0.0;
  SensorWorld world_;
  RayBatch rays_;
};

/// The rangefinder in the sensor list (sensor_list.hpp).
struct RangefinderSensor {
  using Config = RangefinderConfig;
  using Model = RangefinderModel;
  using Reading = RangeReading;
  /// Its row (world.sensor("rangefinder"), PREFIX.rangefinder.csv): t, the
  /// range, m, +-inf out of range.
  static constexpr const char* kRow = "rangefinder";
  static constexpr std::array kColumns{"t", "range"};
  static constexpr std::array kCsvColumns = kColumns;

  static void read(const SensorYaml& s, Config& c);
  static void check(const SensorCheck& s, const Config& c);
  static double delay(const Config&) { return 0.0; }
  static Model make(const Config& c, const SensorWorld& w, NoiseStream stream) {
    return Model(c, w, stream);
  }
  static Reading sample(Model& m, const Config& c, const BodyTruth& b);
  static void write(const Reading& r, double* row) { row[0] = r.range; }
};

}  // namespace quadrotor_sim
