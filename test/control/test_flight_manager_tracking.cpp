// The flight manager tracking a figure eight, and holding its position in a
// wind, flown closed-loop on the vehicle runtime without ROS.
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

namespace {

/// RMS position error of a 2 m/s figure eight, x = A sin(w t), y = A/2 sin(2 w t),
/// sent as points every 20 ms (as test_levels.py sends it), flown from a hover.
double figure_eight_rms(bool geometric, bool feed_forward) {
  qs::ControllerParams gains = qs::load_controller_params(config_file());
  gains.geometric_law = geometric;
  Flight f;
  f.manager.cascade().set_params(gains);
  f.fly(6.0);
  const double A = 2.0, w = 2.0 / (2.0 * std::sqrt(2.0)), z = f.vehicle.state().position.z();
  const Vector3d start = f.vehicle.state().position;
  const double t0 = f.world.time() + 0.5;
  std::vector<qs::TrajectoryPoint> points;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.02 * i;
    qs::TrajectoryPoint p;
    p.t = t0 + t;
    p.position = start + Vector3d(A * std::sin(w * t), A / 2 * std::sin(2 * w * t), 0.0);
    if (feed_forward) {
      p.velocity = Vector3d(A * w * std::cos(w * t), A * w * std::cos(2 * w * t), 0.0);
      p.acceleration = Vector3d(-A * w * w * std::sin(w * t), -2 * A * w * w * std::sin(2 * w * t), 0.0);
    }
    points.push_back(p);
  }
  EXPECT_TRUE(f.manager.trajectory(qs::TimedTrajectory(points)).accepted);
  double sum = 0.0;
  int n = 0;
  f.fly_until(t0 + 20.0, [&] {
    const double t = f.world.time() - t0;
    if (t < 2.0) return false;
    const Vector3d want = start + Vector3d(A * std::sin(w * t), A / 2 * std::sin(2 * w * t), z - start.z());
    sum += (f.vehicle.state().position - want).squaredNorm();
    ++n;
    return false;
  });
  EXPECT_GT(n, 1000);
  return std::sqrt(sum / n);
}

}  // namespace

// Issue: a figure eight at 2 m/s peak speed tracked within 5 cm RMS with
// feed-forward, under either attitude law; without it for comparison.
TEST(FlightManager, AFigureEightAtTwoMetresPerSecondIsTrackedWithinFiveCentimetres) {
  for (const bool geometric : {false, true}) {
    const double rms = figure_eight_rms(geometric, true);
    const double bare = figure_eight_rms(geometric, false);
    std::printf("figure eight at 2 m/s (%s law): RMS %.4f m with feed-forward, %.4f m without\n",
                geometric ? "geometric" : "pid", rms, bare);
    EXPECT_LT(rms, 0.05);
    EXPECT_LT(rms, 0.1 * bare);
  }
}

// The default airframe feels the wind through RotorS's rotor drag: a 5 m/s
// wind moves an open-loop hover at least 0.1 m in 5 s, and the controller
// holds its setpoint within 0.2 m in it.
TEST(Wind, MovesTheDefaultAirframeAndTheControllerHoldsItWithinTwentyCentimetres) {
  const qs::Airframe a = shipped("hummingbird_x");
  ASSERT_TRUE(qs::feels_wind(a));
  const auto open_loop_hover = [&](const Vector3d& wind) {
    qs::World w(Flight::options());
    qs::VehicleOptions o;
    o.initial_position = Vector3d(0, 0, 1);
    o.start_at_hover = true;
    o.command_timeout = 1e300;
    o.simulator.ground = false;
    qs::Vehicle& v = w.add_vehicle(a, o);
    EXPECT_TRUE(v.set_wind(wind).accepted);
    while (w.time() < 5.0 - 1e-9) w.step();
    return Vector3d(v.state().position);
  };
  const Vector3d calm = open_loop_hover(Vector3d::Zero());
  const Vector3d windy = open_loop_hover(Vector3d(5, 0, 0));
  EXPECT_GE((windy - calm).norm(), 0.1) << windy.transpose() << " vs " << calm.transpose();
  EXPECT_GT(windy.x(), calm.x() + 0.1);  // downwind

  Flight f;
  f.manager.set_schedule(qs::SetpointSchedule({{0.0, Vector3d(0, 0, 1), 0.0}}));
  f.fly(5.0);  // take off and settle in calm air
  f.vehicle.set_wind(Vector3d(5, 0, 0));
  double worst = 0.0;
  f.fly_until(20.0, [&] {
    worst = std::max(worst, (f.vehicle.state().position - Vector3d(0, 0, 1)).norm());
    return false;
  });
  EXPECT_LT(worst, 0.2);
  EXPECT_GT(worst, 0.005);  // it did feel the wind
}

// An airframe without drag or aerodynamics accepts the wind and says it
// cannot feel it, naming the airframe and the keys.
TEST(Wind, AnAirframeThatCannotFeelItSaysSo) {
  qs::Airframe a = shipped("hummingbird_x");
  a.aerodynamics = qs::Aerodynamics{};
  a.source = "bare.yaml";
  EXPECT_FALSE(qs::feels_wind(a));
  qs::World w(Flight::options());
  qs::Vehicle& v = w.add_vehicle(a, {});
  const qs::Verdict windy = v.set_wind(Vector3d(5, 0, 0));
  EXPECT_TRUE(windy.accepted);
  EXPECT_TRUE(windy.unfelt);
  EXPECT_NE(windy.why.find("bare.yaml has no drag and no aerodynamics"), std::string::npos) << windy.why;
  EXPECT_NE(windy.why.find("drag.linear, drag.quadratic or aerodynamics.rotor_drag"), std::string::npos);
  EXPECT_FALSE(v.set_wind(Vector3d::Zero()).unfelt);  // no wind: nothing to say
  EXPECT_EQ(qs::unfelt_wind({&v}, qs::WindConfig{}).size(), 0u);
  qs::WindConfig blowing;
  blowing.mean = Vector3d(1, 0, 0);
  qs::Vehicle& twin = w.add_vehicle(a, {});
  EXPECT_EQ(qs::unfelt_wind({&v, &twin}, blowing).size(), 1u);  // one line for the airframe
  a.drag_linear = Vector3d(0.1, 0.1, 0.1);
  EXPECT_TRUE(qs::feels_wind(a));
  EXPECT_EQ(qs::wind_not_felt(a), "");
}
