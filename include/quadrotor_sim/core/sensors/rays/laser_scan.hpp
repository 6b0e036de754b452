// The 2D laser scanner: `samples` beams in the sensor frame's x-y plane
// from angle_min to angle_max (about +z, 0 along +x) against the world's
// shapes and the ground plane, each range plus seeded white noise (REP
// 117: +inf past max_range or nothing, -inf nearer than min_range). Its
// keys under sensors.laser_scan; no row (as many ranges as beams). No ROS.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/rays/ray_cast.hpp"
#include "quadrotor_sim/core/sensors/sensor.hpp"

namespace quadrotor_sim {

struct LaserScanConfig : SensorCommon {
  int samples = 0;
  double angle_min = 0.0, angle_max = 0.0;  ///< rad about the sensor's +z, 0 along +x
  double min_range = 0.0, max_range = 0.0;  ///< m
  double sigma = 0.0;                       ///< m, white
  LaserScanConfig();
  /// The angle between beams: (angle_max - angle_min) / (samples - 1) (0 for one beam).
  double angle_increment() const;
};

struct LaserScanReading {
  std::vector<float> ranges;  ///< m, beam i at angle_min + i angle_increment
};

class LaserScanModel {
 public:
  LaserScanModel() = default;
  LaserScanModel(const LaserScanConfig& c, const SensorWorld& world, NoiseStream stream);
  LaserScanReading measure(const Eigen::Vector3d& p, const Eigen::Matrix3d& R_ws);

 private:
  NoiseStream stream_{0, 0};
  double min_ = 0.0, max_ = 0.0, sigma_ = 0.0;
  SensorWorld world_;
  Rows3 directions_, world_directions_;  ///< sensor frame, world
  Eigen::VectorXd unbounded_, distance_;
  RayBatch rays_;
};

/// The laser scanner in the sensor list (sensor_list.hpp).
struct LaserScanSensor : RaySensorTraits<LaserScanConfig, LaserScanModel, LaserScanReading> {
  static constexpr const char* kRow = "laser_scan";
  static void read(const SensorYaml& s, Config& c);
  static void check(const SensorCheck& s, const Config& c);
};

}  // namespace quadrotor_sim
