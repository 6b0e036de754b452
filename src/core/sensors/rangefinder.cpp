#include "quadrotor_sim/core/sensors/rangefinder.hpp"

#include <cmath>
#include <limits>

namespace quadrotor_sim {

RangefinderModel::RangefinderModel(const RangefinderConfig& c, double ground_height, bool ground,
                                   NoiseStream stream)
    : stream_(stream),
      min_(c.min_range),
      max_(c.max_range),
      sigma_(c.noise ? c.sigma : 0.0),
      ground_height_(ground_height),
      ground_(ground) {}

RangeReading RangefinderModel::measure(const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  RangeReading r;
  // The ray p + s d meets the plane z = h at s = (p_z - h) / (-d_z): at
  // height h above the ground and tilt phi, s = h / cos(phi).
  if (!ground_ || d.z() >= 0.0) {
    r.range = kInf;  // no ground along the beam
    return r;
  }
  double s = (p.z() - ground_height_) / -d.z();
  if (sigma_ > 0.0) s += sigma_ * stream_.normal();
  // REP 117: +Inf beyond the maximum, -Inf below the minimum.
  r.range = s > max_ ? kInf : s < min_ ? -kInf : s;
  return r;
}

}  // namespace quadrotor_sim
