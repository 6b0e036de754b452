#include "quadrotor_sim/control/timed_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "quadrotor_sim/core/dynamics/attitude.hpp"

namespace quadrotor_sim {

TimedTrajectory::TimedTrajectory(std::vector<TrajectoryPoint> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("it has no points");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const TrajectoryPoint& p = points_[i];
    if (!std::isfinite(p.t) || !p.position.allFinite() || !p.velocity.allFinite() || !p.acceleration.allFinite() ||
        !std::isfinite(p.yaw)) {
      throw std::invalid_argument("point " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(p.t > points_[i - 1].t)) {
      throw std::invalid_argument("point " + std::to_string(i) + " is not later than the one before it");
    }
  }
}

TrajectoryPoint TimedTrajectory::sample(double t) const {
  if (t <= points_.front().t) {
    TrajectoryPoint first = points_.front();
    first.jerk.setZero();
    first.yaw_rate = 0.0;
    return first;
  }
  if (t >= points_.back().t) {
    TrajectoryPoint rest = points_.back();
    rest.velocity.setZero();
    rest.acceleration.setZero();
    rest.jerk.setZero();
    rest.yaw_rate = 0.0;
    return rest;
  }
  const auto next = std::upper_bound(points_.begin(), points_.end(), t,
                                     [](double x, const TrajectoryPoint& p) { return x < p.t; });
  const TrajectoryPoint& b = *next;
  const TrajectoryPoint& a = *(next - 1);
  // x(t) = x_a + s (x_b - x_a), s = (t - t_a) / (t_b - t_a)
  const double T = b.t - a.t;
  const double s = (t - a.t) / T;
  const double dpsi = wrap_angle(b.yaw - a.yaw);
  TrajectoryPoint p;
  p.t = t;
  p.position = a.position + s * (b.position - a.position);
  p.velocity = a.velocity + s * (b.velocity - a.velocity);
  p.acceleration = a.acceleration + s * (b.acceleration - a.acceleration);
  p.yaw = wrap_angle(a.yaw + s * dpsi);
  // The slopes: j = (a_b - a_a) / (t_b - t_a), psi_dot = (psi_b - psi_a) / (t_b - t_a).
  p.jerk = (b.acceleration - a.acceleration) / T;
  p.yaw_rate = dpsi / T;
  return p;
}

}  // namespace quadrotor_sim
