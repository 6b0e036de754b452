// The minimum-snap planner: waypoints hit, continuity to snap at the knots,
// the closed form of one rest-to-rest segment, the limits kept, the yaw
// through its waypoints, bad input refused by name, and a square's path
// kept on its edges by points along them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "quadrotor_sim/control/min_snap.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

namespace {

qs::Waypoint at(double x, double y, double z) { return {Vector3d(x, y, z), std::nullopt}; }
qs::Waypoint at(double x, double y, double z, double yaw) { return {Vector3d(x, y, z), yaw}; }

/// A zig-zag with uneven durations, some yaw given, some not.
qs::MinSnapProblem zig_zag() {
  qs::MinSnapProblem p;
  p.waypoints = {at(0, 0, 1, 0.0), at(2, 1, 1.5), at(3, -1, 2, 3.0), at(5, 0, 1), at(4, 3, 2.5, -2.5), at(0, 0, 1)};
  p.segment_durations = {1.5, 0.8, 3.0, 2.2, 4.0};
  return p;
}

/// The derivative of order q of a sample (0 position .. 4 snap).
Vector3d derivative(const qs::TrajectorySample& s, int q) {
  switch (q) {
    case 0: return s.position;
    case 1: return s.velocity;
    case 2: return s.acceleration;
    case 3: return s.jerk;
    default: return s.snap;
  }
}

/// The message of the std::invalid_argument that planning throws ("" if none).
std::string refusal(const qs::MinSnapProblem& p) {
  try {
    qs::plan_min_snap(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

double angle_between(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

}  // namespace

TEST(MinSnap, HitsEveryWaypointAtItsKnotTime) {
  const qs::MinSnapProblem p = zig_zag();
  const qs::Trajectory traj = qs::plan_min_snap(p);
  ASSERT_EQ(traj.segment_count(), 5);
  EXPECT_EQ(traj.segment_durations(), p.segment_durations);
  EXPECT_NEAR(traj.duration(), 11.5, 1e-12);
  for (std::size_t j = 0; j < p.waypoints.size(); ++j) {
    const qs::TrajectorySample s = traj.sample(traj.knot_times()[j]);
    EXPECT_NEAR((s.position - p.waypoints[j].position).norm(), 0.0, 1e-9) << "waypoint " << j;
  }
  // Both sides of every interior knot, too.
  for (int i = 0; i + 1 < traj.segment_count(); ++i) {
    const Vector3d& w = p.waypoints[i + 1].position;
    EXPECT_NEAR((traj.sample_segment(i, traj.segment_durations()[i]).position - w).norm(), 0.0, 1e-9);
    EXPECT_NEAR((traj.sample_segment(i + 1, 0.0).position - w).norm(), 0.0, 1e-9);
  }
}

TEST(MinSnap, StartsAndEndsAtRest) {
  const qs::Trajectory traj = qs::plan_min_snap(zig_zag());
  for (const qs::TrajectorySample& s : {traj.sample(0.0), traj.sample(traj.duration())}) {
    for (int q = 1; q <= 3; ++q) EXPECT_NEAR(derivative(s, q).norm(), 0.0, 1e-9) << "t " << s.t << " order " << q;
  }
  // Before and after: the ends, at rest.
  const qs::TrajectorySample after = traj.sample(traj.duration() + 5.0);
  EXPECT_NEAR((after.position - Vector3d(0, 0, 1)).norm(), 0.0, 1e-9);
  EXPECT_EQ(after.velocity, Vector3d::Zero());
  EXPECT_EQ(after.t, traj.duration() + 5.0);
  EXPECT_NEAR((traj.sample(-1.0).position - Vector3d(0, 0, 1)).norm(), 0.0, 1e-9);
}

TEST(MinSnap, IsContinuousThroughSnapAtEveryInteriorKnot) {
  // Uneven, even, and a hundredfold between neighbours.
  for (const std::vector<double>& T : {zig_zag().segment_durations, std::vector<double>(5, 1.0),
                                       std::vector<double>{0.05, 5.0, 0.1, 8.0, 0.2}}) {
    qs::MinSnapProblem p = zig_zag();
    p.segment_durations = T;
    const qs::Trajectory traj = qs::plan_min_snap(p);
    for (int q = 0; q <= 4; ++q) {
      // The scale of that derivative: its largest size on either side of any knot.
      double scale = 1.0;
      for (int i = 0; i < traj.segment_count(); ++i) {
        scale = std::max({scale, derivative(traj.sample_segment(i, 0.0), q).norm(),
                          derivative(traj.sample_segment(i, traj.segment_durations()[i]), q).norm()});
      }
      for (int i = 0; i + 1 < traj.segment_count(); ++i) {
        const Vector3d left = derivative(traj.sample_segment(i, traj.segment_durations()[i]), q);
        const Vector3d right = derivative(traj.sample_segment(i + 1, 0.0), q);
        EXPECT_LE((left - right).norm(), 1e-9 * scale) << "knot " << i + 1 << ", derivative " << q;
      }
    }
    // The knots are not at rest: the free derivatives were optimised, not pinned.
    EXPECT_GT(traj.sample_segment(1, 0.0).velocity.norm(), 0.1);
    for (std::size_t j = 0; j < p.waypoints.size(); ++j) {
      EXPECT_NEAR((traj.sample(traj.knot_times()[j]).position - p.waypoints[j].position).norm(), 0.0, 1e-9);
    }
  }
}

TEST(MinSnap, OneRestToRestSegmentIsTheSeventhDegreeSmoothstep) {
  // Minimum snap on [0, T] with velocity, acceleration and jerk zero at both
  // ends: x(t) = x0 + (x1 - x0) s(tau), tau = t / T,
  // s = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7.
  const Vector3d x0(1.0, -2.0, 0.5), x1(4.0, 3.0, -1.5);
  const double T = 2.5;
  qs::MinSnapProblem p;
  p.waypoints = {{x0, std::nullopt}, {x1, std::nullopt}};
  p.segment_durations = {T};
  const qs::Trajectory traj = qs::plan_min_snap(p);
  for (const double t : {0.0, 0.1, 0.4, 0.9, 1.25, 1.7, 2.2, 2.4, 2.5}) {
    const double tau = t / T;
    const double s = std::pow(tau, 4) * (35.0 - 84.0 * tau + 70.0 * tau * tau - 20.0 * tau * tau * tau);
    const double s_dot = 140.0 * std::pow(tau, 3) * std::pow(1.0 - tau, 3) / T;
    const qs::TrajectorySample sample = traj.sample(t);
    EXPECT_NEAR((sample.position - (x0 + (x1 - x0) * s)).norm(), 0.0, 1e-12) << "t " << t;
    EXPECT_NEAR((sample.velocity - (x1 - x0) * s_dot).norm(), 0.0, 1e-12) << "t " << t;
  }
}

TEST(MinSnap, ChosenTimesKeepTheSampledPeaksWithinTheLimits) {
  for (const qs::KinematicLimits lim : {qs::KinematicLimits{2.0, 3.0}, qs::KinematicLimits{5.0, 1.0}}) {
    qs::MinSnapProblem p = zig_zag();
    p.segment_durations.clear();
    p.limits = lim;
    const qs::Trajectory traj = qs::plan_min_snap(p);
    ASSERT_EQ(traj.segment_count(), 5);
    double v_peak = 0.0, a_peak = 0.0;
    const int n = 20000;
    for (int k = 0; k <= n; ++k) {
      const qs::TrajectorySample s = traj.sample(traj.duration() * k / n);
      v_peak = std::max(v_peak, s.velocity.norm());
      a_peak = std::max(a_peak, s.acceleration.norm());
    }
    EXPECT_LE(v_peak, lim.max_speed * (1.0 + 1e-9));
    EXPECT_LE(a_peak, lim.max_acceleration * (1.0 + 1e-9));
    // The binding limit is reached: no slower than it must be.
    EXPECT_GT(std::max(v_peak / lim.max_speed, a_peak / lim.max_acceleration), 1.0 - 1e-6);
    for (std::size_t j = 0; j < p.waypoints.size(); ++j) {
      EXPECT_NEAR((traj.sample(traj.knot_times()[j]).position - p.waypoints[j].position).norm(), 0.0, 1e-9);
    }
  }
}

TEST(MinSnap, YawPassesThroughTheGivenYawsAndHoldsTheLast) {
  const qs::MinSnapProblem p = zig_zag();  // yaw 0 at 0, 3 at 2, -2.5 at 4, none at 1, 3, 5
  const qs::Trajectory traj = qs::plan_min_snap(p);
  const std::vector<double>& t = traj.knot_times();
  EXPECT_NEAR(angle_between(traj.sample(t[0]).yaw, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(angle_between(traj.sample(t[2]).yaw, 3.0), 0.0, 1e-9);
  EXPECT_NEAR(angle_between(traj.sample(t[4]).yaw, -2.5), 0.0, 1e-9);
  EXPECT_NEAR(traj.sample(t[4]).yaw_rate, 0.0, 1e-9);
  EXPECT_NEAR(angle_between(traj.sample(0.5 * (t[4] + t[5])).yaw, -2.5), 0.0, 1e-9);  // held
  EXPECT_NEAR(angle_between(traj.sample(t[5]).yaw, -2.5), 0.0, 1e-9);
  // From 3 to -2.5 the short way turns up through pi, by 2 pi - 5.5 rad,
  // not down through 0: the yaw rate integrates to that turn.
  const int n = 2000;
  double turn = 0.0;  // Simpson's rule
  for (int k = 0; k <= n; ++k) {
    const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    turn += weight * traj.sample(t[2] + (t[4] - t[2]) * k / n).yaw_rate;
  }
  turn *= (t[4] - t[2]) / n / 3.0;
  EXPECT_NEAR(turn, 2.0 * M_PI - 5.5, 1e-9);
  // The yaw rate is the derivative of the (unwrapped) yaw.
  const double tm = 1.7, h = 1e-5;
  const double numeric = std::remainder(traj.sample(tm + h).yaw - traj.sample(tm - h).yaw, 2.0 * M_PI) / (2 * h);
  EXPECT_NEAR(traj.sample(tm).yaw_rate, numeric, 1e-6);
}

TEST(MinSnap, YawWithoutAnyGivenIsZeroAndOneGivenHolds) {
  qs::MinSnapProblem p;
  p.waypoints = {at(0, 0, 0), at(1, 0, 0), at(1, 1, 0)};
  p.segment_durations = {1.0, 1.0};
  EXPECT_EQ(qs::plan_min_snap(p).sample(0.7).yaw, 0.0);
  p.waypoints[1].yaw = 1.2;
  const qs::Trajectory traj = qs::plan_min_snap(p);
  for (const double t : {0.0, 0.5, 1.5, 2.0}) {
    EXPECT_NEAR(traj.sample(t).yaw, 1.2, 1e-12);
    EXPECT_EQ(traj.sample(t).yaw_rate, 0.0);
  }
}

TEST(MinSnap, GivesAPositionReferenceWithFeedForward) {
  const qs::Trajectory traj = qs::plan_min_snap(zig_zag());
  const qs::TrajectorySample s = traj.sample(2.0);
  const qs::Reference r = qs::to_reference(s);
  EXPECT_EQ(r.level, qs::Level::kPosition);
  EXPECT_EQ(r.position, s.position);
  EXPECT_EQ(r.velocity, s.velocity);
  EXPECT_EQ(r.acceleration, s.acceleration);
  EXPECT_EQ(r.yaw, s.yaw);
}

TEST(MinSnap, RefusesBadInputNamingWhatIsWrong) {
  auto expect_refused = [](const qs::MinSnapProblem& p, const std::string& words) {
    const std::string why = refusal(p);
    EXPECT_NE(why.find(words), std::string::npos) << "message: \"" << why << "\", expected \"" << words << "\"";
  };
  qs::MinSnapProblem p;
  p.waypoints = {at(0, 0, 0)};
  p.segment_durations = {1.0};
  expect_refused(p, "needs at least 2 waypoints, got 1");

  p = zig_zag();
  p.waypoints[2].position.y() = NAN;
  expect_refused(p, "waypoint 2: position is not finite");
  p = zig_zag();
  p.waypoints[3].yaw = INFINITY;
  expect_refused(p, "waypoint 3: yaw is not finite");

  p = zig_zag();
  p.segment_durations.pop_back();
  expect_refused(p, "4 segment durations for 6 waypoints: need 5");
  p = zig_zag();
  p.segment_durations[1] = 0.0;
  expect_refused(p, "segment duration 1 is 0: must be positive and finite");
  p = zig_zag();
  p.segment_durations[4] = -2.0;
  expect_refused(p, "segment duration 4 is -2: must be positive and finite");
  p = zig_zag();
  p.segment_durations[0] = NAN;
  expect_refused(p, "segment duration 0 is nan");

  p = zig_zag();
  p.limits = qs::KinematicLimits{1.0, 1.0};
  expect_refused(p, "not both");
  p.segment_durations.clear();
  p.limits.reset();
  expect_refused(p, "give segment durations or limits");
  p.limits = qs::KinematicLimits{0.0, 1.0};
  expect_refused(p, "max_speed is 0: must be positive and finite");
  p.limits = qs::KinematicLimits{1.0, -3.0};
  expect_refused(p, "max_acceleration is -3: must be positive and finite");
  p.limits = qs::KinematicLimits{1.0, INFINITY};
  expect_refused(p, "max_acceleration is inf");
  p.limits = qs::KinematicLimits{1.0, 1.0};
  p.waypoints[3].position = p.waypoints[2].position;
  expect_refused(p, "waypoints 2 and 3 are at the same place");
  // With durations, a waypoint repeated is fine (a pause there).
  p.limits.reset();
  p.segment_durations = zig_zag().segment_durations;
  EXPECT_EQ(refusal(p), "");

  const qs::Trajectory traj = qs::plan_min_snap(zig_zag());
  EXPECT_THROW(traj.sample(NAN), std::invalid_argument);
  EXPECT_THROW(traj.sample_segment(5, 0.0), std::invalid_argument);
  EXPECT_THROW(traj.sample_segment(0, 1.6), std::invalid_argument);
  EXPECT_THROW(qs::Trajectory().sample(0.0), std::logic_error);
  EXPECT_EQ(qs::Trajectory().duration(), 0.0);
}

namespace {

/// The largest horizontal distance from the edges of the 2 m square at
/// 1.5 m, and from its height, of a path planned at 1 m/s and 1 m/s^2 from
/// its first corner round and back through the corners, each edge with
/// points at the fractions `along` of its length (the demo's path mission).
std::pair<double, double> off_the_square(const std::vector<double>& along) {
  const Vector3d c[5] = {{0, 0, 1.5}, {2, 0, 1.5}, {2, 2, 1.5}, {0, 2, 1.5}, {0, 0, 1.5}};
  qs::MinSnapProblem p;
  p.waypoints.push_back(at(0, 0, 1.5, 0.0));
  for (int e = 0; e < 4; ++e) {
    for (const double f : along) p.waypoints.push_back({c[e] + f * (c[e + 1] - c[e]), std::nullopt});
    p.waypoints.push_back({c[e + 1], std::nullopt});
  }
  p.limits = qs::KinematicLimits{1.0, 1.0};
  const qs::Trajectory traj = qs::plan_min_snap(p);
  double across = 0.0, height = 0.0;
  for (double t = 0.0; t <= traj.duration(); t += 0.005) {
    const Vector3d x = traj.sample(t).position;
    double d = 1e9;
    for (int e = 0; e < 4; ++e) {
      const Eigen::Vector2d a = c[e].head<2>(), b = c[e + 1].head<2>();
      const double s = std::clamp((x.head<2>() - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      d = std::min(d, (x.head<2>() - a - s * (b - a)).norm());
    }
    across = std::max(across, d);
    height = std::max(height, std::abs(x.z() - 1.5));
  }
  return {across, height};
}

}  // namespace

// Through a square's corners alone the path keeps its speed round them and
// swings about 1 m outside; points along the edges (each edge's time from
// its length) hold it to them: the demo's path mission.
TEST(MinSnap, PointsAlongASquaresEdgesKeepThePathOnThem) {
  const auto corners = off_the_square({});
  const auto midpoints = off_the_square({0.5});
  const auto along = off_the_square({0.1, 0.5, 0.9});
  std::printf("off the 2 m square: %.3f m through the corners alone, %.3f m with the midpoints, %.3f m with "
              "points at 0.1, 0.5, 0.9 of each edge\n",
              corners.first, midpoints.first, along.first);
  EXPECT_GT(corners.first, 0.5);
  EXPECT_LT(midpoints.first, 0.15);
  EXPECT_LT(along.first, 0.05);
  for (const auto& off : {corners, midpoints, along}) EXPECT_LT(off.second, 1e-9);  // a flat square stays flat
}

TEST(MinSnap, ManyWaypointsStayWaypointsAndContinuous) {
  // A long path (as from a planner's nav_msgs/Path): the sparse solve scales.
  qs::MinSnapProblem p;
  for (int j = 0; j <= 400; ++j) p.waypoints.push_back(at(0.5 * j, std::sin(0.3 * j), 1.0 + 0.2 * std::cos(0.7 * j)));
  p.limits = qs::KinematicLimits{3.0, 2.0};
  const qs::Trajectory traj = qs::plan_min_snap(p);
  ASSERT_EQ(traj.segment_count(), 400);
  for (int i = 0; i + 1 < traj.segment_count(); ++i) {
    const qs::TrajectorySample l = traj.sample_segment(i, traj.segment_durations()[i]);
    const qs::TrajectorySample r = traj.sample_segment(i + 1, 0.0);
    ASSERT_NEAR((l.position - p.waypoints[i + 1].position).norm(), 0.0, 1e-9);
    for (int q = 1; q <= 4; ++q) ASSERT_LE((derivative(l, q) - derivative(r, q)).norm(), 1e-8) << i << " " << q;
  }
}
