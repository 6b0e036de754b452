#include "quadrotor_sim/core/sensors/rays/laser_scan.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/dynamics/attitude.hpp"

namespace quadrotor_sim {

// A Hokuyo UTM-30LX (datasheet UTM-30LX, 2012): 1081 beams over 270 deg
// (0.25 deg), 40 Hz, 0.1 m to 30 m, accuracy +-30 mm taken as 3 sigma.
// Off by default.
LaserScanConfig::LaserScanConfig() {
  enabled = false;
  rate = 40.0;
  samples = 1081;
  angle_min = -135.0 * kRadPerDeg;
  angle_max = 135.0 * kRadPerDeg;
  min_range = 0.1;
  max_range = 30.0;
  sigma = 0.01;
}

double LaserScanConfig::angle_increment() const {
  return samples > 1 ? (angle_max - angle_min) / (samples - 1) : 0.0;
}

void LaserScanSensor::read(const SensorYaml& s, LaserScanConfig& c) {
  s.read_sensor(c,
                {{"angle_min", &c.angle_min},
                 {"angle_max", &c.angle_max},
                 {"min_range", &c.min_range},
                 {"max_range", &c.max_range},
                 {"sigma", &c.sigma}},
                {"samples"}, [&](const SensorYaml& m) { m.integer("samples", c.samples); });
}

void LaserScanSensor::check(const SensorCheck& s, const LaserScanConfig& c) {
  if (c.samples < 1) s.fail("samples", "must be >= 1, got " + std::to_string(c.samples));
  s.finite(c.angle_min, "angle_min");
  s.finite(c.angle_max, "angle_max");
  if (!(c.angle_max >= c.angle_min && c.angle_max - c.angle_min <= 2.0 * M_PI)) {
    s.fail("angle_max", "must be in [" + s.key("angle_min") + ", " + s.key("angle_min") + " + 2 pi]");
  }
  s.range_limits(c.min_range, c.max_range);
  s.non_negative(c.sigma, "sigma");
}

LaserScanModel::LaserScanModel(const LaserScanConfig& c, const SensorWorld& world, NoiseStream stream)
    : stream_(stream), min_(c.min_range), max_(c.max_range), sigma_(c.noise ? c.sigma : 0.0), world_(world) {
  directions_.resize(c.samples, 3);
  for (int i = 0; i < c.samples; ++i) {
    // sensor_msgs/LaserScan: beam i at angle_min + i angle_increment, counter-clockwise about +z.
    const double theta = c.angle_min + i * c.angle_increment();
    directions_.row(i) << std::cos(theta), std::sin(theta), 0.0;
  }
  unbounded_ = Eigen::VectorXd::Constant(c.samples, std::numeric_limits<double>::infinity());
}

LaserScanReading LaserScanModel::measure(const Eigen::Vector3d& p, const Eigen::Matrix3d& R_ws) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  world_directions_.noalias() = directions_ * R_ws.transpose();
  rays_.cast(world_, p, world_directions_, unbounded_, distance_);
  LaserScanReading r;
  r.ranges.resize(static_cast<std::size_t>(distance_.size()));
  for (Eigen::Index i = 0; i < distance_.size(); ++i) {
    double s = distance_(i);
    if (s != kInf && sigma_ > 0.0) s += sigma_ * stream_.normal();
    // REP 117: +Inf beyond the maximum or nothing, -Inf below the minimum.
    r.ranges[static_cast<std::size_t>(i)] = static_cast<float>(s > max_ ? kInf : s < min_ ? -kInf : s);
  }
  return r;
}

}  // namespace quadrotor_sim
