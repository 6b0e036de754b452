// A minimum-snap trajectory through waypoints (no ROS).
//
// Formulation: Mellinger and Kumar, "Minimum snap trajectory generation and
// control for quadrotors", ICRA 2011 (position as piecewise polynomials that
// minimise the integral of the squared snap, yaw minimising its squared
// acceleration), solved as the unconstrained quadratic program of Richter,
// Bry and Roy, "Polynomial trajectory planning for aggressive quadrotor
// flight in dense indoor environments", ISRR 2013: the cost written in the
// polynomials' end-point derivatives, the fixed ones (waypoints, rest at the
// ends) given and the free ones (velocity, acceleration, jerk at interior
// knots) optimised in closed form.
//
// Each axis is a degree-7 polynomial per segment. Velocity, acceleration and
// jerk are shared by the segments meeting at a knot; the optimum then also
// makes snap (and its next two derivatives) continuous there, so the
// trajectory is C^4 (in fact C^6) at every interior knot, passes every
// waypoint exactly and starts and ends at rest (velocity, acceleration and
// jerk zero).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "quadrotor_sim/control/cascade.hpp"

namespace quadrotor_sim {

/// A point to pass through, with an optional heading there.
struct Waypoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world, m
  std::optional<double> yaw;                           ///< psi, rad (any value; wrapped)
};

/// The limits from which the planner chooses the segment times.
struct KinematicLimits {
  double max_speed = 0.0;         ///< m/s, norm of the velocity
  double max_acceleration = 0.0;  ///< m/s^2, norm of the acceleration
};

/// What to plan. Give either the segment durations or the limits.
struct MinSnapProblem {
  std::vector<Waypoint> waypoints;         ///< at least 2
  std::vector<double> segment_durations;   ///< s, one per segment (waypoints - 1), or empty
  std::optional<KinematicLimits> limits;   ///< used when segment_durations is empty
};

/// The trajectory at one time.
struct TrajectorySample {
  double t = 0.0;                                          ///< s, from the start
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s^2
  Eigen::Vector3d jerk = Eigen::Vector3d::Zero();          ///< m/s^3
  Eigen::Vector3d snap = Eigen::Vector3d::Zero();          ///< m/s^4
  double yaw = 0.0;                                        ///< rad, in [-pi, pi]
  double yaw_rate = 0.0;                                   ///< rad/s
};

/// A scalar piecewise polynomial of degree n <= 7 in Bernstein form: on segment i
/// (t_i <= t <= t_i + T_i, s = (t - t_i) / T_i)
///   x(t) = sum_k b_{i,k} C(n, k) s^k (1 - s)^(n - k),   k = 0..n.
/// The control points b_{i,0..q} give the derivatives up to q at the start
/// and b_{i,n-q..n} those at the end, so the values at the knots come out
/// exactly (b_{i,0}, b_{i,n}) and derivatives there to the rounding of their
/// own size, whatever the other end does; evaluation (de Casteljau) is a
/// chain of convex combinations. Scaling every T_i by one factor leaves the
/// control points unchanged.
struct PiecewisePolynomial {
  std::vector<double> durations;                ///< T_i > 0, one per segment
  std::vector<double> knots;                    ///< t_0, t_{i+1} = t_i + T_i
  std::vector<Eigen::VectorXd> control_points;  ///< b_i (n + 1 each), one per segment

  /// Sets the durations and the knots from them, starting at t0.
  void set_durations(const std::vector<double>& T, double t0 = 0.0);

  /// The segment holding t (the later one at a knot), t clamped to the knots.
  int segment_at(double t) const;
  /// d^q x / dt^q on segment i at local time tau (0 <= tau <= T_i).
  double derivative(int segment, double tau, int q) const;
  /// d^q x / dt^q at t (outside the knots: the end values, derivatives zero).
  double derivative(double t, int q) const;
};

/// A minimum-snap trajectory, from t = 0 to duration(), made by
/// plan_min_snap (a default-constructed one is empty: no segments, and
/// sampling it throws std::logic_error).
class Trajectory {
 public:
  double duration() const { return axes_[0].knots.empty() ? 0.0 : axes_[0].knots.back(); }
  int segment_count() const { return static_cast<int>(durations_.size()); }
  /// T_i, s: the ones given, or the ones chosen from the limits.
  const std::vector<double>& segment_durations() const { return durations_; }
  /// t_0 = 0, t_1, ..., t_M = duration(): when each waypoint is reached.
  const std::vector<double>& knot_times() const { return axes_[0].knots; }

  /// The trajectory at t; before 0 and after duration() it rests at its
  /// ends. Throws std::invalid_argument when t is not finite.
  TrajectorySample sample(double t) const;
  /// Segment i at local time tau in [0, T_i]: at a knot, the left
  /// (i, T_i) and right (i + 1, 0) limits are separate.
  /// Throws std::invalid_argument when i or tau is out of range.
  TrajectorySample sample_segment(int i, double tau) const;

  /// One axis of the position (0 x, 1 y, 2 z), degree 7.
  const PiecewisePolynomial& axis(int k) const { return axes_[k]; }

 private:
  friend Trajectory plan_min_snap(const MinSnapProblem& problem);
  TrajectorySample make_sample(int segment, double tau, double t) const;

  std::vector<double> durations_;
  PiecewisePolynomial axes_[3];
  /// Unwrapped yaw between the first and last waypoints that give one
  /// (held before and after); no segments: yaw constant at yaw_hold_.
  PiecewisePolynomial yaw_;
  double yaw_hold_ = 0.0;
};

/// Plans the trajectory. With segment durations they are used as given;
/// with limits, each segment first gets the time of a rest-to-rest
/// trapezoidal speed profile over its length, then all times are scaled by
/// one factor so that the peak speed or the peak acceleration (whichever
/// binds) equals its limit and neither exceeds it.
/// Yaw: through every waypoint that gives one, on the shortest turn from
/// the previous, as a minimum-acceleration (cubic) spline at rest at the
/// first and last given yaw; before the first and after the last the yaw
/// holds; when no waypoint gives one it is 0.
/// Throws std::invalid_argument naming what is wrong: fewer than 2
/// waypoints, a non-finite position or yaw, a wrong count of durations, a
/// non-positive or non-finite duration or limit, both or neither of
/// durations and limits, or (with limits) two consecutive waypoints at the
/// same place.
Trajectory plan_min_snap(const MinSnapProblem& problem);

/// A position reference (velocity and acceleration as feed-forward, yaw) for
/// the cascade from a sample.
Reference to_reference(const TrajectorySample& s);

}  // namespace quadrotor_sim
