// A trajectory as points in time (no ROS): what a planner samples or a
// trajectory_msgs/MultiDOFJointTrajectory carries. Sampled by linear
// interpolation of position, velocity, acceleration and (the short way
// round) yaw between neighbouring points; dense points give a smooth path.
// A sample's jerk and yaw rate are the slopes of that interpolation (the
// acceleration's and the yaw's change between the two points over their
// time apart): the feed-forward of the body rates (stages.hpp).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace quadrotor_sim {

struct TrajectoryPoint {
  double t = 0.0;                                          ///< s (absolute)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< world, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< world, m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< world, m/s^2
  double yaw = 0.0;                                        ///< rad
  /// Set by TimedTrajectory::sample(), ignored in the points given.
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();          ///< world, m/s^3
  double yaw_rate = 0.0;                                   ///< rad/s
};

class TimedTrajectory {
 public:
  TimedTrajectory() = default;
  /// Throws std::invalid_argument (naming the point) when empty, not
  /// finite, or the times do not increase.
  explicit TimedTrajectory(std::vector<TrajectoryPoint> points);

  /// The point at time t: the first before the start; the last, at rest,
  /// after the end.
  TrajectoryPoint sample(double t) const;
  double start_time() const { return points_.front().t; }
  double end_time() const { return points_.back().t; }
  bool empty() const { return points_.empty(); }
  const std::vector<TrajectoryPoint>& points() const { return points_; }

 private:
  std::vector<TrajectoryPoint> points_;
};

}  // namespace quadrotor_sim
