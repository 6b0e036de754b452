// The rangefinder: the beam along the sensor's +x against the ground plane,
// plus seeded noise (REP 117 for out of range). No ROS.
#pragma once

#include <Eigen/Core>

#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor_config.hpp"

namespace quadrotor_sim {

struct RangeReading {
  double range = 0.0;  ///< m; +Inf: nothing within max_range, -Inf: closer than min_range (REP 117)
};

class RangefinderModel {
 public:
  RangefinderModel() = default;
  RangefinderModel(const RangefinderConfig& config, double ground_height, bool ground, NoiseStream stream);
  /// The beam (sensor +x) from the sensor at p (world) along the unit d
  /// (world) against the ground plane.
  RangeReading measure(const Eigen::Vector3d& p, const Eigen::Vector3d& d);

 private:
  NoiseStream stream_{0, 0};
  double min_ = 0.0, max_ = 0.0, sigma_ = 0.0, ground_height_ = 0.0;
  bool ground_ = true;
};

}  // namespace quadrotor_sim
