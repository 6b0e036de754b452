// The flight manager's transitions, flown closed-loop on the vehicle runtime
// without ROS: take-off, tracking, landing, timeouts, lost odometry, reset.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadrotor_sim/control/closed_loop.hpp"
#include "quadrotor_sim/control/flight_manager.hpp"
#include "quadrotor_sim/core/runtime/vehicle_list.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;
using qs::FlightState;
using qs::test::shipped;

#include "flight_test_util.hpp"

using qs::test::Flight;
using qs::test::config_file;


TEST(FlightManager, ShippedFileCarriesEveryThreshold) {
  const qs::FlightParams p = qs::load_flight_params(config_file());
  EXPECT_TRUE(p.auto_takeoff);
  EXPECT_EQ(p.takeoff_height, 1.0);
  EXPECT_EQ(p.odom_timeout, 0.5);
  EXPECT_EQ(p.velocity_timeout, 0.5);
  EXPECT_EQ(p.land_speed, 0.5);
  EXPECT_EQ(p.touchdown_time, 0.5);
}

TEST(FlightManager, TakesOffOnTheFirstOdometryAndReachesItsHeightWithinItsTimeout) {
  Flight f;
  EXPECT_EQ(f.manager.state(), FlightState::kWaitingForOdometry);
  EXPECT_FALSE(f.manager.update(0.0));  // nothing to send before odometry
  f.fly(0.01);
  EXPECT_EQ(f.manager.state(), FlightState::kTakingOff);
  EXPECT_TRUE(f.logged("taking off to 1.00 m"));
  const double t = f.fly_until(20.0, [&] { return f.manager.state() != FlightState::kTakingOff; });
  std::printf("take-off to 1 m: tracking after %.2f s\n", t);
  EXPECT_EQ(f.manager.state(), FlightState::kTracking);
  EXPECT_LT(t, f.manager.params().takeoff_timeout);
  EXPECT_NEAR(f.vehicle.state().position.z(), 1.0, f.manager.params().takeoff_tolerance);
  EXPECT_FALSE(f.logged("did not reach"));
  f.fly(5.0);
  EXPECT_NEAR(f.vehicle.state().position.z(), 1.0, 0.02);
}

TEST(FlightManager, ATakeOffThatCannotClimbEndsAtItsTimeoutWithAWarning) {
  // Four times the mass: the rotors give at most 3.6 times the nominal weight.
  qs::Airframe heavy = shipped("hummingbird_x");
  heavy.mass *= 4.0;
  qs::FlightParams p = qs::load_flight_params(config_file());
  p.takeoff_timeout = 2.0;
  Flight f(p, heavy);
  const double t = f.fly_until(10.0, [&] { return f.manager.state() == FlightState::kTracking; });
  EXPECT_NEAR(t, 0.01 + 2.0, 0.011);  // the first odometry at 0.01 s starts the clock
  EXPECT_TRUE(f.logged("warn: the take-off did not reach 1.00 m within 2.0 s"));
}

TEST(FlightManager, WithoutAutoTakeoffItIdlesUntilAskedThenLandsAndStops) {
  qs::FlightParams p = qs::load_flight_params(config_file());
  p.auto_takeoff = false;
  Flight f(p);
  EXPECT_FALSE(f.manager.takeoff().accepted);  // no odometry yet
  f.fly(1.0);
  EXPECT_EQ(f.manager.state(), FlightState::kIdle);
  EXPECT_EQ(*f.manager.update(f.world.time()), f.manager.cascade().idle_speeds());
  EXPECT_EQ(f.vehicle.state().position.z(), 0.0);
  EXPECT_FALSE(f.manager.land().accepted);  // not flying
  ASSERT_TRUE(f.manager.takeoff().accepted);
  f.fly(6.0);
  EXPECT_EQ(f.manager.state(), FlightState::kTracking);
  EXPECT_EQ(f.manager.takeoff().why, "already flying");
  ASSERT_TRUE(f.manager.land().accepted);
  EXPECT_EQ(f.manager.state(), FlightState::kLanding);
  // 1 m at 0.5 m/s: 2 s of descent, then 0.5 s still on the ground.
  const double t0 = f.world.time();
  const double t = f.fly_until(t0 + 10.0, [&] { return f.manager.state() == FlightState::kLanded; });
  std::printf("landing from 1 m: rotors stopped after %.2f s\n", t - t0);
  EXPECT_GT(t - t0, 1.0 / p.land_speed + p.touchdown_time);
  EXPECT_LT(t - t0, 1.0 / p.land_speed + p.touchdown_time + 1.5);
  EXPECT_TRUE(f.logged("landed: rotors stopped"));
  EXPECT_EQ(*f.manager.update(f.world.time()), f.manager.cascade().idle_speeds());
  f.fly(1.0);
  EXPECT_LT(f.vehicle.state().position.z(), 0.01);
  EXPECT_TRUE(f.manager.takeoff().accepted);  // and again
}

TEST(FlightManager, AVelocityCommandTimesOutIntoAPositionHold) {
  Flight f;
  f.fly(6.0);
  ASSERT_EQ(f.manager.state(), FlightState::kTracking);
  ASSERT_TRUE(f.manager.velocity(Vector3d(1, 0, 0), 0.0, f.world.time()).accepted);
  EXPECT_FALSE(f.manager.velocity(Vector3d(std::nan(""), 0, 0), 0.0, f.world.time()).accepted);
  f.fly(0.4);
  EXPECT_EQ(f.manager.reference().level, qs::Level::kVelocity);
  EXPECT_STREQ(f.manager.level_flown(), "velocity");
  EXPECT_GT(f.vehicle.state().world_velocity().x(), 0.3);
  f.fly(0.2);  // past the 0.5 s timeout
  EXPECT_EQ(f.manager.reference().level, qs::Level::kPosition);
  EXPECT_TRUE(f.logged("no velocity command for 0.50 s: holding position"));
  const double x_held = f.manager.reference().position.x();
  f.fly(5.0);
  EXPECT_NEAR(f.vehicle.state().position.x(), x_held, 0.02);
}

TEST(FlightManager, LostOdometryStopsCommandingAndItsReturnResumesTheFlight) {
  Flight f;
  f.fly(6.0);
  f.manager.check_odometry_age(0.4);
  EXPECT_EQ(f.manager.state(), FlightState::kTracking);
  f.manager.check_odometry_age(0.6, "/uav2/odom");
  EXPECT_EQ(f.manager.state(), FlightState::kWaitingForOdometry);
  EXPECT_TRUE(f.logged("warn: no odometry on /uav2/odom for 0.50 s: stopped commanding until it comes back"));
  EXPECT_FALSE(f.manager.update(f.world.time()));
  f.fly(0.01);  // odometry again
  EXPECT_EQ(f.manager.state(), FlightState::kTracking);
  int takeoffs = 0;
  for (const std::string& l : f.log) takeoffs += l.find("taking off") != std::string::npos;
  EXPECT_EQ(takeoffs, 1);  // no second take-off
}

TEST(FlightManager, OdometryThatIsNotFiniteOrNotUnitIsRefused) {
  Flight f;
  EXPECT_FALSE(f.manager.measured(0.0, Vector3d(std::nan(""), 0, 0), Eigen::Quaterniond::Identity(),
                                  Vector3d::Zero(), Vector3d::Zero()).accepted);
  EXPECT_FALSE(f.manager.measured(0.0, Vector3d::Zero(), Eigen::Quaterniond(2, 0, 0, 0), Vector3d::Zero(),
                                  Vector3d::Zero()).accepted);
  EXPECT_EQ(f.manager.state(), FlightState::kWaitingForOdometry);
}

TEST(FlightManager, ASimulatorResetForgetsTheFlightAndTimeGoingBackStartsOver) {
  Flight f;
  f.fly(3.0);
  f.manager.simulator_reset();
  EXPECT_EQ(f.manager.state(), FlightState::kWaitingForOdometry);
  f.vehicle.reset();
  f.fly(0.01);
  EXPECT_EQ(f.manager.state(), FlightState::kTakingOff);  // auto take-off again
  // Odometry from before the last one: a restarted simulator.
  EXPECT_TRUE(f.manager.measured(0.0, Vector3d::Zero(), Eigen::Quaterniond::Identity(), Vector3d::Zero(),
                                 Vector3d::Zero()).why.find("starting over") != std::string::npos);
}

TEST(FlightManager, ASetpointScheduleAppliesEachRowAtItsTime) {
  Flight f;
  f.manager.set_schedule(qs::SetpointSchedule({{0.0, Vector3d(0, 0, 1), 0.0}, {3.0, Vector3d(1, 0, 1.5), 0.5}}));
  f.fly(2.99);
  EXPECT_EQ(f.manager.reference().position, Vector3d(0, 0, 1));
  f.fly(0.02);
  EXPECT_EQ(f.manager.reference().position, Vector3d(1, 0, 1.5));
  EXPECT_EQ(f.manager.reference().yaw, 0.5);
  f.fly(6.0);
  EXPECT_LT((f.vehicle.state().position - Vector3d(1, 0, 1.5)).norm(), 0.02);
  EXPECT_THROW(qs::SetpointSchedule({{1.0, Vector3d::Zero(), 0.0}, {1.0, Vector3d::Zero(), 0.0}}),
               qs::ControllerParamsError);
}

TEST(FlightManager, ASetpointFileIsReadStrictly) {
  const std::string path = testing::TempDir() + std::to_string(getpid()) + "_setpoints.csv";  // cases run in parallel
  auto write = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      qs::load_setpoint_schedule(path);
    } catch (const qs::ControllerParamsError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(write("t,x,y,z,yaw\n0,0,0,1,0\n2.5,1,0,1,1.57\n"), "");
  EXPECT_NE(write("t,x,y,z\n0,0,0,1\n").find("line 1: expected the header t,x,y,z,yaw"), std::string::npos);
  EXPECT_NE(write("t,x,y,z,yaw\n0,0,0,one,0\n").find("line 2: 'one' is not a finite number"), std::string::npos);
  EXPECT_NE(write("t,x,y,z,yaw\n0,0,0,1\n").find("line 2: expected 5 values"), std::string::npos);
  EXPECT_NE(write("t,x,y,z,yaw\n2,0,0,1,0\n1,0,0,1,0\n").find("row 2"), std::string::npos);
  EXPECT_NE(write("t,x,y,z,yaw\n").find("no setpoint rows"), std::string::npos);
}

TEST(FlightParams, UnknownKeysAndBadValuesNameTheKey) {
  auto error = [](const std::string& text) {
    try {
      qs::parse_flight_params(text, "c.yaml");
    } catch (const qs::ControllerParamsError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("flight: {takeoff_height: 2}"), "");
  EXPECT_EQ(qs::parse_flight_params("flight: {takeoff_height: 2}", "c.yaml").takeoff_height, 2.0);
  EXPECT_NE(error("flight: {takeoff_hieght: 2}").find("flight.takeoff_hieght"), std::string::npos);
  EXPECT_NE(error("flight: {land_speed: -1}").find("'flight.land_speed': must be > 0"), std::string::npos);
  EXPECT_NE(error("flight: {auto_takeoff: maybe}").find("flight.auto_takeoff"), std::string::npos);
  EXPECT_NE(error("flight: 3").find("'flight'"), std::string::npos);
}

TEST(FlightManager, ABodyRateCommandSpinsTheVehicleThenTimesOutIntoAHold) {
  Flight f;
  f.fly(6.0);
  const double mg = f.vehicle.airframe().mass * f.vehicle.airframe().gravity;
  const double t0 = f.world.time();
  // Yaw at 1 rad/s, refreshed at 100 Hz for 2 s.
  while (f.world.time() < t0 + 2.0) {
    ASSERT_TRUE(f.manager.rates(Vector3d(0, 0, 1.0), mg, f.world.time()).accepted);
    f.fly(0.01);
  }
  EXPECT_EQ(f.manager.level(), qs::Level::kRates);
  EXPECT_STREQ(f.manager.level_flown(), "rates");
  EXPECT_NEAR(f.vehicle.state().body_rates.z(), 1.0, 0.05);
  f.fly(1.0);  // past rates_timeout
  EXPECT_EQ(f.manager.level(), qs::Level::kPosition);
  EXPECT_STREQ(f.manager.level_flown(), "position");
  EXPECT_TRUE(f.logged("no rates command for 0.50 s: holding position"));
  f.fly(4.0);
  EXPECT_LT(f.vehicle.state().body_rates.norm(), 0.01);
}

TEST(FlightManager, AnAttitudeCommandSettlesWithinTwoDegrees) {
  Flight f;
  f.fly(6.0);
  const double mg = f.vehicle.airframe().mass * f.vehicle.airframe().gravity;
  const Eigen::Quaterniond q_d(Eigen::AngleAxisd(0.2, Vector3d::UnitX()));
  const double t0 = f.world.time();
  while (f.world.time() < t0 + 1.5) {
    ASSERT_TRUE(f.manager.attitude(q_d, mg / std::cos(0.2), f.world.time()).accepted);
    f.fly(0.01);
  }
  const double angle = Eigen::AngleAxisd(q_d.conjugate() * f.vehicle.state().attitude).angle();
  EXPECT_LT(angle, 2.0 * M_PI / 180.0);
  EXPECT_FALSE(f.manager.attitude(Eigen::Quaterniond(0, 0, 0, 0), mg, f.world.time()).accepted);
  const qs::Verdict huge = f.manager.attitude(q_d, 1000.0, f.world.time());
  EXPECT_TRUE(huge.accepted);
  EXPECT_TRUE(huge.clamped);
  EXPECT_NE(huge.why.find("limited"), std::string::npos);
  EXPECT_EQ(f.manager.thrust_limited(), 1u);
  EXPECT_LE(f.manager.reference().thrust, 4 * 8.54858e-6 * 838.0 * 838.0 + 1e-9);
}

TEST(FlightManager, AnAccelerationCommandIntegratesToTheVelocity) {
  Flight f;
  f.fly(6.0);
  const double t0 = f.world.time();
  double vx_start = 0.0;
  while (f.world.time() < t0 + 2.0) {
    ASSERT_TRUE(f.manager.acceleration(Vector3d(1.0, 0, 0), f.world.time()).accepted);
    f.fly(0.01);
    // Once the body has tilted to it (0.5 s), the velocity grows at 1 m/s^2.
    if (std::abs(f.world.time() - (t0 + 0.5)) < 0.005) vx_start = f.vehicle.state().world_velocity().x();
  }
  const double dv = f.vehicle.state().world_velocity().x() - vx_start;
  std::printf("1 m/s^2 from 0.5 s to 2 s: %.3f m/s\n", dv);
  EXPECT_NEAR(dv, 1.5, 0.05 * 1.5);
  EXPECT_NEAR(f.vehicle.state().world_velocity().z(), 0.0, 0.05);
}

TEST(FlightManager, ATrajectoryIsFlownWithFeedForwardAndHeldAfterItsEnd) {
  Flight f;
  f.fly(6.0);
  // A straight line at 1 m/s along x from the hover point, 3 s.
  const double t0 = f.world.time() + 0.5;
  std::vector<qs::TrajectoryPoint> points;
  for (int i = 0; i <= 300; ++i) {
    qs::TrajectoryPoint p;
    p.t = t0 + 0.01 * i;
    const double s = 0.01 * i;
    // Smooth start and stop: x = 3 (10 u^3 - 15 u^4 + 6 u^5), u = s / 3.
    const double u = s / 3.0;
    p.position = Vector3d(3.0 * (10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5)), 0, 1.0);
    p.velocity = Vector3d((30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)), 0, 0);
    p.acceleration = Vector3d((60 * u - 180 * u * u + 120 * std::pow(u, 3)) / 3.0, 0, 0);
    points.push_back(p);
  }
  // Flown with and without its velocity and acceleration feed-forward.
  std::vector<qs::TrajectoryPoint> bare = points;
  for (qs::TrajectoryPoint& p : bare) p.velocity = p.acceleration = Vector3d::Zero();
  Flight g;
  g.fly(6.0);
  EXPECT_STREQ(f.manager.level_flown(), "position");  // the take-off
  ASSERT_TRUE(f.manager.trajectory(qs::TimedTrajectory(points)).accepted);
  ASSERT_TRUE(g.manager.trajectory(qs::TimedTrajectory(bare)).accepted);
  // A regression: the status named the position level it enters at.
  EXPECT_STREQ(f.manager.level_flown(), "trajectory");
  double worst = 0.0, worst_bare = 0.0;
  const qs::TimedTrajectory reference(points);
  // A sample's jerk is the slope of the acceleration between its points:
  // midway between two, the quintic's jerk (60 - 360 u + 360 u^2) / 9 to O(h^2).
  for (const double s : {0.505, 1.505, 2.205}) {
    const double u = s / 3.0;
    EXPECT_NEAR(reference.sample(t0 + s).jerk.x(), (60 - 360 * u + 360 * u * u) / 9.0, 1e-4) << s;
    EXPECT_EQ(reference.sample(t0 + s).jerk.y(), 0.0);
  }
  EXPECT_EQ(reference.sample(t0 + 3.5).jerk.norm(), 0.0);  // after the end: at rest
  f.fly_until(t0 + 3.0, [&] {
    g.fly(0.01);
    const Vector3d want = reference.sample(f.world.time()).position;
    worst = std::max(worst, (f.vehicle.state().position - want).norm());
    worst_bare = std::max(worst_bare, (g.vehicle.state().position - want).norm());
    return false;
  });
  std::printf("trajectory at up to 1.9 m/s: largest error %.4f m with feed-forward, %.4f m without\n", worst,
              worst_bare);
  EXPECT_LT(worst, 0.25 * worst_bare);
  f.fly(0.4);
  EXPECT_EQ(f.manager.active_trajectory() != nullptr, true);  // within trajectory_timeout of its end
  EXPECT_STREQ(f.manager.level_flown(), "trajectory");
  f.fly(0.2);
  EXPECT_EQ(f.manager.active_trajectory(), nullptr);
  EXPECT_STREQ(f.manager.level_flown(), "position");  // holding its last point
  EXPECT_TRUE(f.logged("the trajectory ended 0.50 s ago: holding its last point"));
  f.fly(3.0);
  EXPECT_LT((f.vehicle.state().position - Vector3d(3, 0, 1)).norm(), 0.02);
  EXPECT_THROW(qs::TimedTrajectory(std::vector<qs::TrajectoryPoint>()), std::invalid_argument);
  std::vector<qs::TrajectoryPoint> unsorted = {points[1], points[0]};
  EXPECT_THROW(qs::TimedTrajectory{unsorted}, std::invalid_argument);
}

TEST(FlightManager, SwitchingLevelsMidFlightNeverLeavesTheRotorLimits) {
  Flight f;
  f.fly(6.0);
  const double mg = f.vehicle.airframe().mass * f.vehicle.airframe().gravity;
  const double max = f.vehicle.airframe().max_speed, min = f.vehicle.airframe().min_speed;
  auto check = [&] {
    const qs::RotorVector& w = f.vehicle.rotor_commands();
    return w.allFinite() && w.maxCoeff() <= max && w.minCoeff() >= min;
  };
  for (int round = 0; round < 3; ++round) {
    f.manager.pose(Vector3d(1, 1, 2), 1.0);
    for (int k = 0; k < 100; ++k) {
      f.fly(0.01);
      ASSERT_TRUE(check());
    }
    for (int k = 0; k < 100; ++k) {
      f.manager.rates(Vector3d(2.0, -1.0, 3.0), 1.5 * mg, f.world.time());
      f.fly(0.01);
      ASSERT_TRUE(check());
    }
    f.manager.trajectory(qs::TimedTrajectory({{f.world.time(), Vector3d(0, 0, 1.5), Vector3d(3, 0, 0), Vector3d(9, 9, 9), 2.0},
                                              {f.world.time() + 1.0, Vector3d(2, 0, 1.5), Vector3d::Zero(), Vector3d::Zero(), -2.0}}));
    for (int k = 0; k < 100; ++k) {
      f.fly(0.01);
      ASSERT_TRUE(check());
    }
  }
  f.manager.pose(Vector3d(0, 0, 2), 0.0);
  f.fly(8.0);
  EXPECT_LT((f.vehicle.state().position - Vector3d(0, 0, 2)).norm(), 0.05);
}

TEST(FlightManager, WaypointsAreFlownAlongAMinimumSnapPathWithinTheLimits) {
  Flight f;
  f.fly(6.0);
  const std::vector<qs::Waypoint> path = {{Vector3d(2, 0, 1.5), std::nullopt}, {Vector3d(2, 2, 1.0), 1.0}};
  const qs::Verdict o = f.manager.waypoints(path, f.world.time());
  ASSERT_TRUE(o.accepted) << o.why;
  ASSERT_NE(f.manager.active_trajectory(), nullptr);
  EXPECT_STREQ(f.manager.level_flown(), "trajectory");
  const qs::TimedTrajectory planned = *f.manager.active_trajectory();
  double v_max = 0.0;
  for (const qs::TrajectoryPoint& p : planned.points()) v_max = std::max(v_max, p.velocity.norm());
  EXPECT_LE(v_max, f.manager.params().waypoint_speed + 1e-6);
  EXPECT_LT((planned.points().back().position - Vector3d(2, 2, 1.0)).norm(), 1e-9);
  f.fly(planned.end_time() - f.world.time() + 3.0);
  EXPECT_LT((f.vehicle.state().position - Vector3d(2, 2, 1.0)).norm(), 0.02);
  EXPECT_NEAR(qs::euler_from_quaternion(f.vehicle.state().attitude).psi, 1.0, 0.02);
  EXPECT_FALSE(f.manager.waypoints({}, f.world.time()).accepted);
  EXPECT_FALSE(f.manager.waypoints({{Vector3d(std::nan(""), 0, 0), std::nullopt}}, f.world.time()).accepted);
}
