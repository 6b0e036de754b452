// The vehicle runtime: the integer step clock, event rates as step divisors,
// command hold and timeout, the timed wrench, rotor efficiency, reset, the
// restart after a refused step, and collisions between vehicles.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "quadrotor_sim/core/runtime/vehicle_list.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;
using qs::test::shipped;

namespace {

qs::WorldOptions quiet(double dt = 0.001) {
  qs::WorldOptions o;
  o.dt = dt;
  o.odom_rate = 100.0;
  o.imu_rate = 0.0;
  o.status_rate = 0.0;
  return o;
}

qs::VehicleOptions in_the_air(const Vector3d& p) {
  qs::VehicleOptions o;
  o.initial_position = p;
  o.simulator.ground = false;
  return o;
}

void run(qs::World& w, double seconds) {
  const long steps = std::lround(seconds / w.dt());
  for (long k = 0; k < steps; ++k) w.step();
}

std::string config_error(double rate, double dt) {
  try {
    qs::Cadence(rate, dt, "odom_rate");
  } catch (const qs::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(World, TimeIsTheStepCountTimesDtNotARunningSum) {
  qs::World w(quiet(0.001));
  qs::Vehicle& v = w.add_vehicle(shipped("hummingbird_x"), {});
  double sum = 0.0;
  bool sum_drifted = false;
  for (long k = 1; k <= 100000; ++k) {
    w.step();
    sum += 0.001;
    ASSERT_EQ(w.time(), static_cast<double>(k) * 0.001);
    ASSERT_EQ(v.time(), w.time());
    ASSERT_EQ(v.simulator().time(), w.time());
    sum_drifted = sum_drifted || sum != w.time();
  }
  EXPECT_TRUE(sum_drifted);  // what a running sum would have given instead
  EXPECT_EQ(w.step_count(), 100000);
}

TEST(World, EventsFallDueOnStepDivisors) {
  qs::WorldOptions o = quiet(0.001);
  o.odom_rate = 100.0;
  o.imu_rate = 250.0;
  o.status_rate = 0.0;  // off
  qs::World w(o);
  w.add_vehicle(shipped("hummingbird_x"), {});
  int odom = 0, imu = 0, status = 0;
  for (int k = 1; k <= 1000; ++k) {
    w.step();
    odom += w.odometry_due();
    imu += w.imu_due();
    status += w.status_due();
    if (w.odometry_due()) {
      EXPECT_EQ(k % 10, 0);
    }
  }
  EXPECT_EQ(odom, 100);
  EXPECT_EQ(imu, 250);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(qs::Cadence(50.0, 0.002, "x").period(), 10);
  EXPECT_FALSE(qs::Cadence(0.0, 0.001, "x").on());
}

// A rate that does not divide the physics rate: each output at the first
// step at or after its nominal time n / rate, so the long-run count is
// exact and no output is later than one step.
TEST(Cadence, OutputsFallOnTheFirstStepAtOrAfterEachNominalTime) {
  struct Case {
    double rate, dt;
  };
  for (const Case c : {Case{10.0, 0.003}, Case{30.0, 0.001}, Case{200.0, 0.0003}, Case{100.0, 0.0007},
                       Case{10.0, 0.0498666}, Case{333.0, 0.001}, Case{1000.0 / 3.0, 0.001}}) {
    const qs::Cadence cadence(c.rate, c.dt, "x");
    EXPECT_EQ(cadence.period(), c.rate == 1000.0 / 3.0 ? 3 : 0) << c.rate << " Hz, dt " << c.dt;
    const long steps = std::lround(50.0 / c.dt);  // 50 s
    long n = 0;  // outputs so far: the next nominal time is n / rate
    for (long k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) * c.dt;
      if (!cadence.due(k)) continue;
      const double nominal = static_cast<double>(n) / c.rate;
      // At or after its nominal time, and less than a step late.
      ASSERT_GE(t, nominal - 1e-9) << c.rate << " Hz, dt " << c.dt << ", step " << k;
      ASSERT_LT(t - nominal, c.dt - 1e-12) << c.rate << " Hz, dt " << c.dt << ", step " << k;
      ++n;
    }
    // Every nominal time in [0, 50 s] had its output: exactly floor(50 rate) + 1.
    EXPECT_EQ(n, static_cast<long>(std::floor(50.0 * c.rate + 1e-9)) + 1) << c.rate << " Hz, dt " << c.dt;
  }
}

TEST(Cadence, ADividingRateIsEveryPeriodStepsAsBefore) {
  for (const double dt : {0.001, 0.002, 0.0005, 0.0001}) {
    const qs::Cadence cadence(100.0, dt, "x");
    const long period = std::lround(0.01 / dt);
    ASSERT_EQ(cadence.period(), period) << dt;
    for (long k = 0; k < 100000; ++k) ASSERT_EQ(cadence.due(k), k % period == 0) << dt << " " << k;
  }
  // The physics rate itself: every step.
  const qs::Cadence every(1000.0, 0.001, "x");
  for (long k = 0; k < 10; ++k) EXPECT_TRUE(every.due(k));
}

TEST(Cadence, DelaysAreRoundedUpToWholeSteps) {
  EXPECT_EQ(qs::delay_in_steps(0.1, 0.001, "gps.delay"), 100);
  EXPECT_EQ(qs::delay_in_steps(0.1, 0.003, "gps.delay"), 34);  // 99.9 ms -> 102 ms
  EXPECT_EQ(qs::delay_in_steps(0.0, 0.003, "gps.delay"), 0);
  EXPECT_THROW(qs::delay_in_steps(-0.1, 0.001, "gps.delay"), qs::ConfigError);
}

TEST(World, TheImuFallsDueWhenOneVehicleHasItOnAndNeverWhenNoneHas) {
  // The world keeps which vehicles sampled their IMU only when one of them
  // has it on: the one with it on counts, those without do not.
  for (const bool collisions : {false, true}) {
    for (const bool any_on : {false, true}) {
      qs::WorldOptions o = quiet(0.001);
      o.imu_rate = 250.0;
      o.collisions = collisions;
      qs::World w(o);
      qs::VehicleOptions off = in_the_air(Vector3d(0, 0, 10));
      off.sensors.enabled = false;
      w.add_vehicle(shipped("hummingbird_x"), off);
      qs::VehicleOptions last = in_the_air(Vector3d(5, 0, 10));
      last.sensors.enabled = any_on;
      w.add_vehicle(shipped("hummingbird_x"), last);
      int imu = 0;
      for (int k = 1; k <= 1000; ++k) {
        w.step();
        imu += w.imu_due();
        // Due exactly when the second vehicle's IMU sampled, every 4th step.
        EXPECT_EQ(w.imu_due(), w.vehicle(1).sensors().fresh(qs::Sensor::kImu)) << k;
        EXPECT_EQ(w.imu_due(), any_on && k % 4 == 0) << k;
      }
      EXPECT_EQ(imu, any_on ? 250 : 0) << "collisions " << collisions;
    }
  }
}

TEST(World, ARateAboveThePhysicsRateIsAnErrorThatSaysWhatToChange) {
  EXPECT_EQ(config_error(30.0, 0.001), "");  // does not divide: sampled on the step grid
  const std::string e = config_error(2000.0, 0.001);
  EXPECT_NE(e.find("odom_rate: 2000 Hz is above the physics rate 1000 Hz (dt 0.001 s)"), std::string::npos) << e;
  EXPECT_NE(e.find("lower odom_rate to at most 1000 Hz, or make dt at most 0.0005 s"), std::string::npos) << e;
  EXPECT_NE(config_error(-1.0, 0.001).find("must be >= 0"), std::string::npos);
  qs::WorldOptions o = quiet();
  o.imu_rate = 1500.0;
  EXPECT_THROW(qs::World{o}, qs::ConfigError);
  o = quiet();
  o.imu_rate = 333.0;  // does not divide 1 kHz: a World all the same
  EXPECT_NO_THROW(qs::World{o});
  o = quiet();
  o.dt = 0.0;
  EXPECT_THROW(qs::World{o}, qs::ConfigError);
}

TEST(Vehicle, HoldsACommandThenTimesOutAndSpinsDown) {
  qs::World w(quiet());
  qs::VehicleOptions vo = in_the_air(Vector3d(0, 0, 10));
  vo.command_timeout = 0.2005;
  qs::Vehicle& v = w.add_vehicle(shipped("hummingbird_x"), vo);
  const qs::RotorVector hover = v.model().allocation().hover_speeds(v.airframe());
  ASSERT_TRUE(v.command(hover).accepted);
  int timeouts_reported = 0;
  long k_timeout = -1;
  for (int k = 0; k < 500; ++k) {
    w.step();
    if (v.last_step().timed_out) {
      ++timeouts_reported;
      k_timeout = k;
    }
  }
  EXPECT_EQ(timeouts_reported, 1);
  // Commanded at t = 0: the step from t = 0.201 s is the first past 0.2005 s.
  EXPECT_EQ(k_timeout, 201);
  EXPECT_EQ(v.counters().commands.timeouts, 1u);
  EXPECT_TRUE(v.rotors_timed_out());
  EXPECT_TRUE(v.rotor_commands().isZero(0.0));
  const qs::Verdict again = v.command(hover);
  EXPECT_TRUE(again.resumed);
  w.step();
  EXPECT_FALSE(v.rotors_timed_out());
  EXPECT_EQ(v.rotor_commands(), hover);
}

TEST(Vehicle, BadCommandsAreRejectedWholeAndTheLastGoodOneStays) {
  qs::World w(quiet());
  qs::Vehicle& v = w.add_vehicle(shipped("hummingbird_x"), in_the_air(Vector3d(0, 0, 10)));
  const std::vector<double> good = {400, 410, 420, 430};
  ASSERT_TRUE(v.command(good).accepted);
  const qs::Verdict short_one = v.command(std::vector<double>{400, 400, 400});
  EXPECT_FALSE(short_one.accepted);
  EXPECT_NE(short_one.why.find("3 speeds: the airframe has 4 rotors"), std::string::npos);
  const qs::Verdict nan = v.command(std::vector<double>{400, std::nan(""), 400, 400});
  EXPECT_FALSE(nan.accepted);
  EXPECT_NE(nan.why.find("rotor 2"), std::string::npos);
  const qs::Verdict fast = v.command(std::vector<double>{400, 400, 400, 5000});
  EXPECT_TRUE(fast.accepted);
  EXPECT_TRUE(fast.clamped);
  w.step();
  EXPECT_EQ(v.rotor_commands()(3), v.airframe().max_speed);
  EXPECT_EQ(v.counters().commands.rejected, 2u);
  EXPECT_EQ(v.counters().commands.clamped, 1u);
  EXPECT_EQ(v.counters().commands.received, 2u);
}

TEST(Vehicle, ATimedWrenchActsForItsDurationOnly) {
  // Rotors off, no ground: free fall plus F/m for 0.1 s, exactly.
  const qs::Airframe a = shipped("hummingbird_x");
  qs::World w(quiet());
  qs::Vehicle& v = w.add_vehicle(a, in_the_air(Vector3d(0, 0, 100)));
  ASSERT_TRUE(v.apply_wrench(Vector3d(0, 0, 2.0), Vector3d::Zero(), 0.1).accepted);
  EXPECT_FALSE(v.apply_wrench(Vector3d(std::nan(""), 0, 0), Vector3d::Zero(), 1.0).accepted);
  EXPECT_FALSE(v.apply_wrench(Vector3d::Zero(), Vector3d::Zero(), -1.0).accepted);
  EXPECT_EQ(v.counters().inputs_rejected(), 2u);
  run(w, 0.3);
  const double vz = v.state().world_velocity().z();
  EXPECT_NEAR(vz, 2.0 / a.mass * 0.1 - a.gravity * 0.3, 1e-9);
}

TEST(Vehicle, ARotorOutSaysWhenTheAllocationLosesRankAndWhichAxis) {
  qs::World w(quiet());
  qs::Vehicle& quad = w.add_vehicle(shipped("crazyflie_2_1"), in_the_air(Vector3d(0, 0, 10)));
  // Half a rotor: the rank stays 4, nothing lost.
  qs::Verdict v = quad.set_rotor_efficiency(2, 0.5);
  ASSERT_TRUE(v.accepted);
  EXPECT_EQ(v.why, "rotor 2 gives 50 % of its thrust");
  // Rotor 2 out: three rotors command thrust, roll and pitch, not yaw.
  v = quad.set_rotor_efficiency(2, 0.0);
  ASSERT_TRUE(v.accepted);
  EXPECT_EQ(v.why,
            "rotor 2 gives 0 % of its thrust: the allocation has lost rank (3 of 4): "
            "yaw can no longer be commanded independently");
  // Two neighbours out as well: rank 2, yaw and one tilt axis lost.
  v = quad.set_rotor_efficiency(3, 0.0);
  EXPECT_NE(v.why.find("lost rank (2 of 4): yaw, "), std::string::npos) << v.why;
  // A hexarotor keeps rank 4 with one rotor out.
  qs::Vehicle& hex = w.add_vehicle(shipped("firefly"), in_the_air(Vector3d(5, 0, 10)));
  v = hex.set_rotor_efficiency(1, 0.0);
  EXPECT_EQ(v.why, "rotor 1 gives 0 % of its thrust");
}

TEST(Vehicle, RotorEfficiencyScalesThatRotorAndResetRestoresIt) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::World w(quiet());
  qs::VehicleOptions vo = in_the_air(Vector3d(0, 0, 100));
  vo.start_at_hover = true;
  qs::Vehicle& v = w.add_vehicle(a, vo);
  EXPECT_FALSE(v.set_rotor_efficiency(0, 0.5).accepted);
  EXPECT_FALSE(v.set_rotor_efficiency(5, 0.5).accepted);
  EXPECT_FALSE(v.set_rotor_efficiency(1, 1.5).accepted);
  ASSERT_TRUE(v.set_rotor_efficiency(1, 0.0).accepted);
  run(w, 0.1);
  // Rotor 1 (front right, cw) gives nothing: three quarters of the weight
  // held, the body falls at g/4 at first, and rolls right, pitches down.
  EXPECT_LT(v.state().world_velocity().z(), -0.2 * a.gravity * 0.1);
  EXPECT_GT(std::abs(v.state().body_rates.x()), 0.1);
  v.reset();
  run(w, 0.1);
  EXPECT_NEAR(v.state().position.z(), 100.0, 1e-9);  // hovering again, all four rotors whole
  EXPECT_LT(v.state().body_rates.norm(), 1e-9);
}

TEST(Vehicle, ResetGoesBackToTheInitialStateCommandAndStillAir) {
  qs::World w(quiet());
  qs::VehicleOptions vo;
  vo.initial_position = Vector3d(1, 2, 0);
  vo.initial_yaw = 0.5;
  qs::Vehicle& v = w.add_vehicle(shipped("hummingbird_x"), vo);
  v.command(std::vector<double>(4, 700.0));
  v.set_wind(Vector3d(3, 0, 0));
  run(w, 1.0);
  ASSERT_GT(v.state().position.z(), 0.5);
  v.reset();
  EXPECT_EQ(v.state().position, Vector3d(1, 2, 0));
  EXPECT_NEAR(qs::euler_from_quaternion(v.state().attitude).psi, 0.5, 1e-12);
  EXPECT_TRUE(v.rotor_commands().isZero(0.0));
  run(w, 1.0);
  EXPECT_EQ(v.state().position, Vector3d(1, 2, 0));  // on the ground, rotors stopped
  EXPECT_DOUBLE_EQ(w.time(), 2.0);
}

TEST(Vehicle, ARefusedStepRestartsFromTheInitialStateOrStaysAtTheLastGoodOne) {
  for (const bool restart : {true, false}) {
    qs::World w(quiet());
    qs::VehicleOptions vo = in_the_air(Vector3d(0, 0, 5));
    vo.restart_on_failure = restart;
    qs::Vehicle& v = w.add_vehicle(shipped("hummingbird_x"), vo);
    run(w, 0.05);
    const qs::State before = v.state();
    // A finite force so large that the step overflows to Inf.
    ASSERT_TRUE(v.apply_wrench(Vector3d(1e308, 0, 0), Vector3d(1e308, 1e308, 1e308), 1.0).accepted);
    w.step();
    EXPECT_TRUE(v.last_step().failed);
    EXPECT_NE(v.last_step().error.find("last good state"), std::string::npos);
    EXPECT_TRUE(v.state().all_finite());
    if (restart) {
      EXPECT_EQ(v.counters().non_finite_resets, 1u);
      EXPECT_EQ(v.state().position, Vector3d(0, 0, 5));
      w.step();  // the wrench went with the restart
      EXPECT_FALSE(v.last_step().failed);
    } else {
      EXPECT_EQ(v.counters().non_finite_resets, 0u);
      EXPECT_EQ(v.state().position, before.position);
    }
  }
}

TEST(World, VehiclesFlyingAtEachOtherCollideAndCountIt) {
  qs::WorldOptions o = quiet();
  o.collisions = true;
  qs::World w(o);
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Vehicle& left = w.add_vehicle(a, in_the_air(Vector3d(0, 0, 50)));
  qs::Vehicle& right = w.add_vehicle(a, in_the_air(Vector3d(1.5, 0, 50)));
  qs::State x = left.state();
  x.velocity = Vector3d(2, 0, 0);
  left.place(x);
  x = right.state();
  x.velocity = Vector3d(-2, 0, 0);
  right.place(x);
  int touching_steps = 0;
  for (int k = 0; k < 500; ++k) {
    w.step();
    touching_steps += !w.collisions().empty();
    // Never closer than two radii after a step.
    ASSERT_GE((right.state().position - left.state().position).norm(), 2 * o.spheres.radius - 1e-9);
  }
  EXPECT_GE(touching_steps, 1);
  EXPECT_EQ(left.counters().collisions, static_cast<unsigned long>(touching_steps));
  EXPECT_EQ(right.counters().collisions, left.counters().collisions);
  EXPECT_LT(left.state().world_velocity().x(), 0.0);  // bounced back
  // They close at 4 m/s (stopped rotors: no rotor drag), ContactConfig's
  // crash speed: both crash (at the edge, so not asserted; nothing above
  // depends on it, their rotors being stopped from the start). The crash
  // speed's own tests: AVehicleImpactAtTheCrashSpeedCrashesBoth and after.
}

namespace {

/// Two hovering drag-free drones (the hover held, no aerodynamic term: they
/// keep their horizontal speed exactly) 1 m apart on the x axis, flying at
/// each other at `speed` m/s each.
struct HeadOn {
  qs::World world;
  qs::Vehicle* left = nullptr;
  qs::Vehicle* right = nullptr;
  HeadOn(double speed, const std::string& world_file = "") : world([&] {
    qs::WorldOptions o = quiet();
    o.collisions = true;
    o.world = world_file;
    return o;
  }()) {
    const qs::Airframe a = qs::test::frozen("hummingbird_x_drag_free");
    for (const double x : {0.0, 1.0}) {
      qs::VehicleOptions v = in_the_air(Vector3d(x, 0, 50));
      v.start_at_hover = true;
      v.command_timeout = 1e300;
      v.sensors.enabled = false;
      qs::Vehicle& vehicle = world.add_vehicle(a, v);
      qs::State s = vehicle.state();
      s.velocity = Vector3d(x == 0.0 ? speed : -speed, 0, 0);  // level: the body frame is the world's
      vehicle.place(s);
    }
    left = &world.vehicle(0);
    right = &world.vehicle(1);
  }
};

}  // namespace

// Each vehicle of a touching pair keeps the contact, as a world contact
// is kept. Head-on at 1 m/s each (e = 0.5: parting at 1 m/s, never
// touching again): one contact begun each, on the step the spheres first
// overlap; normals opposite, along the line of centres, from the other
// towards each; the point between them; the impact speed the closing speed,
// 2 m/s; below the crash speed of 4 m/s, no crash.
TEST(World, AContactBetweenVehiclesIsKeptByEachAsItBegins) {
  HeadOn f(1.0);
  int began_left = 0, began_right = 0, steps_touching = 0;
  qs::VehicleContact l, r;
  for (int k = 0; k < 1000; ++k) {
    f.world.step();
    ASSERT_LE(f.left->vehicle_contacts().size(), 1u);
    ASSERT_EQ(f.left->vehicle_contacts().size(), f.right->vehicle_contacts().size());
    ASSERT_EQ(f.world.collisions().size(), f.left->vehicle_contacts().size());
    if (f.left->vehicle_contacts().empty()) continue;
    ++steps_touching;
    const qs::VehicleContact& cl = f.left->vehicle_contacts()[0];
    const qs::VehicleContact& cr = f.right->vehicle_contacts()[0];
    EXPECT_EQ(f.left->last_step().vehicle_contact_began, cl.began);
    EXPECT_EQ(f.world.collisions()[0].began, cl.began);
    if (cl.began) {
      ++began_left;
      l = cl;
    }
    if (cr.began) {
      ++began_right;
      r = cr;
    }
  }
  EXPECT_EQ(began_left, 1);
  EXPECT_EQ(began_right, 1);
  EXPECT_EQ(steps_touching, 1);
  EXPECT_EQ(l.other, 1);
  EXPECT_EQ(r.other, 0);
  EXPECT_NEAR(l.normal.x(), -1.0, 1e-12);  // from the right one towards the left one
  EXPECT_NEAR(r.normal.x(), 1.0, 1e-12);
  EXPECT_NEAR(l.normal.tail<2>().norm(), 0.0, 1e-12);
  EXPECT_EQ(l.point, r.point);
  EXPECT_NEAR(l.point.x(), 0.5, 1e-9);  // equal masses pushed apart alike: the midpoint
  EXPECT_NEAR(l.impact_speed, 2.0, 1e-6);
  EXPECT_NEAR(r.impact_speed, 2.0, 1e-6);
  EXPECT_FALSE(l.crashed || r.crashed);
  EXPECT_FALSE(f.left->crashed() || f.right->crashed());
  EXPECT_EQ(f.left->counters().collisions, 1u);
  EXPECT_EQ(f.left->counters().crashes, 0u);
  // Parting at e 2 = 1 m/s, the hover held.
  EXPECT_NEAR(f.right->state().world_velocity().x() - f.left->state().world_velocity().x(), 1.0, 1e-6);
  EXPECT_FALSE(f.left->rotor_commands().isZero(0.0));
}

// At 3 m/s each they close at 6 m/s, above ContactConfig's 4 m/s (no world
// file): both crash, their rotors stop until reset.
TEST(World, AVehicleImpactAtTheCrashSpeedCrashesBoth) {
  HeadOn f(3.0);
  double impact = 0.0;
  int crashed_steps = 0;
  for (int k = 0; k < 1000; ++k) {
    f.world.step();
    crashed_steps += f.left->last_step().crashed;
    for (const qs::VehicleContact& c : f.left->vehicle_contacts()) {
      if (c.began) {
        impact = c.impact_speed;
        EXPECT_TRUE(c.crashed);
        EXPECT_TRUE(f.right->vehicle_contacts()[0].crashed);
      }
    }
  }
  EXPECT_NEAR(impact, 6.0, 1e-6);
  EXPECT_EQ(crashed_steps, 1);
  for (qs::Vehicle* v : {f.left, f.right}) {
    EXPECT_TRUE(v->crashed());
    EXPECT_EQ(v->counters().crashes, 1u);
    EXPECT_TRUE(v->rotor_commands().isZero(0.0));
    EXPECT_TRUE(v->state().rotor_speeds.isZero(0.0));
  }
  f.left->reset();
  EXPECT_FALSE(f.left->crashed());
  EXPECT_TRUE(f.right->crashed());
  f.world.step();
  EXPECT_FALSE(f.left->rotor_commands().isZero(0.0));  // the hover command again
}

// With a world file its contact.crash_speed is the vehicles' too: 1.5 m/s,
// and the head-on at 1 m/s each (2 m/s) crashes both.
TEST(World, AWorldFilesCrashSpeedIsTheVehiclesToo) {
  const std::string path = qs::test::scratch("slow_crash.yaml");
  std::ofstream(path) << "shapes: []\ncontact: {crash_speed: 1.5}\n";
  HeadOn f(1.0, path);
  EXPECT_EQ(f.world.geometry().contact.crash_speed, 1.5);
  for (int k = 0; k < 1000; ++k) f.world.step();
  EXPECT_TRUE(f.left->crashed());
  EXPECT_TRUE(f.right->crashed());
  EXPECT_EQ(f.right->counters().crashes, 1u);
}

TEST(World, VehiclesWithoutCollisionsDoNotInfluenceEachOther) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::World alone(quiet()), pair(quiet());
  qs::Vehicle& solo = alone.add_vehicle(a, in_the_air(Vector3d(0, 0, 5)));
  qs::Vehicle& first = pair.add_vehicle(a, in_the_air(Vector3d(0, 0, 5)));
  pair.add_vehicle(a, in_the_air(Vector3d(0.1, 0, 5)));  // overlapping, but collisions are off
  const std::vector<double> cmd = {450, 440, 450, 440};
  solo.command(cmd);
  first.command(cmd);
  run(alone, 1.0);
  run(pair, 1.0);
  EXPECT_EQ(solo.state().position, first.state().position);
  EXPECT_EQ(solo.state().attitude.coeffs(), first.state().attitude.coeffs());
}

TEST(VehicleList, ParsesEntriesAndNamesWhatIsWrong) {
  const auto list = qs::parse_vehicle_list(
      YAML::Load("[{ns: a, initial_yaw: 1, initial_position: [2, 0, 0]}, {ns: b, airframe: f.yaml}]"), "~vehicles");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].ns, "a");
  EXPECT_EQ(list[0].initial_yaw, 1.0);
  EXPECT_EQ(*list[0].initial_position, Vector3d(2, 0, 0));
  EXPECT_EQ(list[1].airframe, "f.yaml");
  EXPECT_FALSE(list[1].initial_position);
  auto error = [](const std::string& text) {
    try {
      qs::parse_vehicle_list(YAML::Load(text), "~vehicles");
    } catch (const qs::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("[{ns: a, initial_yaw: north}]").find("~vehicles[0].initial_yaw must be a number"),
            std::string::npos);
  EXPECT_NE(error("[{ns: a}, {ns: b, initial_position: [1, 2]}]").find("~vehicles[1].initial_position"),
            std::string::npos);
  EXPECT_NE(error("[{ns: a, inital_yaw: 1}]").find("~vehicles[0].inital_yaw: unknown key; did you mean 'initial_yaw'?"), std::string::npos);
  EXPECT_NE(error("[]").find("non-empty list"), std::string::npos);
  const auto grid = qs::swarm_grid(5, 2.0);
  ASSERT_EQ(grid.size(), 5u);
  EXPECT_EQ(grid[4].ns, "uav5");
  EXPECT_EQ(*grid[4].initial_position, Vector3d(2.0, 2.0, 0.0));  // 3 per row
}

// The World on a pool of threads gives the same bits whatever their
// count: a swarm flying at each other in pairs, with collisions, wind
// turbulence and noisy sensors (each vehicle its own streams), stepped on
// 1, 2 and 3 threads.
TEST(World, OneTwoOrThreeThreadsGiveTheSameBits) {
  struct Run {
    std::vector<qs::State> states;
    std::vector<unsigned long> collisions;
    std::vector<Vector3d> imu;
    bool imu_seen = false;
  };
  const auto fly = [](int threads) {
    qs::WorldOptions o = quiet();
    o.collisions = true;
    o.threads = threads;
    o.imu_rate = 200.0;
    qs::World w(o);
    EXPECT_EQ(w.threads(), threads);
    const qs::Airframe a = shipped("hummingbird_x");
    for (int i = 0; i < 10; ++i) {
      qs::VehicleOptions v = in_the_air(Vector3d(1.5 * (i % 2), 2.0 * (i / 2), 50));
      v.wind.mean = Vector3d(1, 0, 0);
      v.wind.turbulence.enabled = true;
      v.wind.turbulence.intensity = Vector3d(1, 1, 1);
      qs::Vehicle& vehicle = w.add_vehicle(a, v);
      qs::State x = vehicle.state();
      x.velocity = Vector3d(i % 2 ? -2 : 2, 0, 0);  // pairs flying at each other
      vehicle.place(x);
    }
    Run r;
    for (int k = 0; k < 1500; ++k) {
      w.step();
      r.imu_seen = r.imu_seen || w.imu_due();
    }
    for (int i = 0; i < w.size(); ++i) {
      r.states.push_back(w.vehicle(i).state());
      r.collisions.push_back(w.vehicle(i).counters().collisions);
      r.imu.push_back(w.vehicle(i).sensors().imu().reading.linear_acceleration);
    }
    return r;
  };
  const Run one = fly(1);
  for (const int threads : {2, 3}) {
    const Run r = fly(threads);
    for (std::size_t i = 0; i < one.states.size(); ++i) {
      EXPECT_EQ(r.states[i].position, one.states[i].position) << threads << " threads, vehicle " << i;
      EXPECT_EQ(r.states[i].velocity, one.states[i].velocity) << threads << " threads, vehicle " << i;
      EXPECT_EQ(r.states[i].attitude.coeffs(), one.states[i].attitude.coeffs()) << i;
      EXPECT_EQ(r.states[i].rotor_speeds, one.states[i].rotor_speeds) << i;
      EXPECT_EQ(r.collisions[i], one.collisions[i]) << i;
      EXPECT_EQ(r.imu[i], one.imu[i]) << i;
    }
    EXPECT_EQ(r.imu_seen, one.imu_seen);
  }
  EXPECT_TRUE(one.imu_seen);
  for (const unsigned long c : one.collisions) EXPECT_GE(c, 1u);  // every one of them collided
  EXPECT_THROW(qs::World([] {
                 qs::WorldOptions o;
                 o.threads = 0;
                 return o;
               }()),
               qs::ConfigError);
}
