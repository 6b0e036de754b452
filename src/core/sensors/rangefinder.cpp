#include "quadrotor_sim/core/sensors/rangefinder.hpp"

#include <cmath>
#include <limits>

#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/dynamics/attitude.hpp"

namespace quadrotor_sim {

// A Benewake TFmini-class lidar (datasheet SJ-PM-TFmini-01, 2017): 0.3 m to
// 12 m, 2.3 deg beam, 1 % noise taken as 0.02 m; off by default.
RangefinderConfig::RangefinderConfig() {
  enabled = false;
  rate = 100.0;
  min_range = 0.3;
  max_range = 12.0;
  field_of_view = 2.3 * kRadPerDeg;
  sigma = 0.02;
  mounting.rpy = Eigen::Vector3d(0.0, M_PI / 2.0, 0.0);  // the beam (sensor +x) along body -z
}

void RangefinderSensor::read(const SensorYaml& s, RangefinderConfig& r) {
  s.read_sensor(r, {{"min_range", &r.min_range},
                    {"max_range", &r.max_range},
                    {"field_of_view", &r.field_of_view},
                    {"sigma", &r.sigma}});
}

void RangefinderSensor::check(const SensorCheck& s, const RangefinderConfig& r) {
  s.range_limits(r.min_range, r.max_range);
  s.non_negative(r.field_of_view, "field_of_view");
  s.non_negative(r.sigma, "sigma");
}

RangeReading RangefinderSensor::sample(RangefinderModel& m, const RangefinderConfig& c, const BodyTruth& b) {
  // The beam: the sensor frame's +x (sensor_msgs/Range).
  return m.measure(b.at(c.mounting), b.R * c.mounting.rotation().col(0));
}

RangefinderModel::RangefinderModel(const RangefinderConfig& c, const SensorWorld& world, NoiseStream stream)
    : stream_(stream), min_(c.min_range), max_(c.max_range), sigma_(c.noise ? c.sigma : 0.0), world_(world) {}

RangeReading RangefinderModel::measure(const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  RangeReading r;
  double s = ground_distance(world_, p, d);
  if (world_.scene != nullptr) {
    // The world's shapes at any distance: the noise may bring a hit past
    // max_range back within it, as it does the ground's.
    Eigen::VectorXd distance;
    rays_.cast(world_, p, Rows3(d.transpose()), Eigen::VectorXd::Constant(1, kInf), distance);
    s = distance(0);
  }
  if (s == kInf) {
    r.range = kInf;  // nothing along the beam
    return r;
  }
  if (sigma_ > 0.0) s += sigma_ * stream_.normal();
  // REP 117: +Inf beyond the maximum, -Inf below the minimum.
  r.range = s > max_ ? kInf : s < min_ ? -kInf : s;
  return r;
}

}  // namespace quadrotor_sim
