// Identification from a flight log: a flight of hummingbird_x_aero (every
// aerodynamic term on) flown closed-loop on the core World, logged with
// sensor noise, is identified back; the motor fit against its closed form;
// the log's CSV reader; the replay; the fitted YAML read back.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "quadrotor_sim/control/closed_loop.hpp"
#include "quadrotor_sim/control/flight_manager.hpp"
#include "quadrotor_sim/identification/identification.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;
using qs::test::shipped;

namespace {

/// The noise put on the logged odometry and IMU (1 sigma, white, Gaussian);
/// rotor speeds and commands are logged as they are (the ESC's telemetry and
/// the command sent).
struct LogNoise {
  double position = 0.01;   ///< m
  double attitude = 0.003;  ///< rad, per axis of a small rotation
  double velocity = 0.02;   ///< m/s
  double rates = 0.005;     ///< rad/s
  double accel = 0.05;      ///< m/s^2 (the IMU's white noise)
};

/// A velocity command (world, m/s) and yaw rate (rad/s) held for one leg.
struct Leg {
  Vector3d v;
  double yaw_rate;
};

/// `count` legs of random velocities: horizontal speeds up to 6 m/s, climbs
/// and descents up to 2 m/s (climbing below 2 m, descending above 10 m),
/// yaw rates up to 1.2 rad/s.
Leg random_leg(std::mt19937& rng, double z) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Leg leg{{6.0 * u(rng), 6.0 * u(rng), 2.0 * u(rng)}, 1.2 * u(rng)};
  if (z < 2.0) leg.v.z() = std::abs(leg.v.z());
  if (z > 10.0) leg.v.z() = -std::abs(leg.v.z());
  return leg;
}
/// Flies hummingbird_x_aero through `legs` random legs of 1 s after a
/// take-off to 3 m and logs every odometry step (100 Hz) with `noise`.
qs::FlightLog record_flight(const LogNoise& noise, unsigned seed, int legs) {
  const qs::Airframe truth = shipped("hummingbird_x_aero");
  qs::WorldOptions wo;
  wo.imu_rate = 100.0;  // with the odometry: the exact specific force, noise added below
  wo.status_rate = 0.0;
  qs::World world(wo);
  qs::VehicleOptions vo;
  vo.sensors.noise = false;
  qs::Vehicle& vehicle = world.add_vehicle(truth, vo);
  const std::string config = std::string(QS_CONFIG_DIR) + "/controller.yaml";
  qs::ControllerParams gains = qs::load_controller_params(config);
  gains.max_speed_xy = 8.0;
  gains.max_speed_z = 3.0;
  qs::FlightParams params = qs::load_flight_params(config);
  params.takeoff_height = 3.0;
  qs::FlightManager manager(truth, gains, params, [](qs::FlightManager::Severity, const std::string&) {});

  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto noisy = [&](double sigma) { return Vector3d(sigma * normal(rng), sigma * normal(rng), sigma * normal(rng)); };
  qs::FlightLog log;
  const double takeoff = 5.0, end = takeoff + legs;
  Leg leg{Vector3d::Zero(), 0.0};
  while (world.time() < end - 1e-9) {
    const double t = world.time();
    if (t >= takeoff && world.step_count() % 10 == 0) {
      if (world.step_count() % 1000 == 0) leg = random_leg(rng, vehicle.state().position.z());
      EXPECT_TRUE(manager.velocity(leg.v, leg.yaw_rate, t).accepted);
    }
    qs::step_closed_loop(world, {&manager});
    if (!world.odometry_due()) continue;
    const qs::State& x = vehicle.state();
    qs::FlightSample s;
    s.t = world.time();
    s.command = vehicle.held_command();
    s.rotor_speeds = x.rotor_speeds;
    s.position = x.position + noisy(noise.position);
    const Vector3d e = noisy(noise.attitude);
    s.attitude = (x.attitude * Eigen::Quaterniond(Eigen::AngleAxisd(e.norm(), e.normalized()))).normalized();
    s.velocity = x.velocity + noisy(noise.velocity);
    s.body_rates = x.body_rates + noisy(noise.rates);
    s.has_specific_force = true;
    EXPECT_TRUE(vehicle.sensors().fresh(qs::Sensor::kImu));
    s.specific_force = vehicle.sensors().imu().reading.linear_acceleration + noisy(noise.accel);
    log.samples.push_back(s);
  }
  return log;
}

/// The truth of each estimate's coefficient in an airframe.
double truth_of(const qs::Airframe& a, const std::string& name) {
  const qs::Aerodynamics& c = a.aerodynamics;
  if (name == "k_f") return a.thrust_coefficient;
  if (name == "k_m") return a.torque_coefficient;
  if (name == "tau_up") return a.time_constant;
  if (name == "tau_down") return a.time_constant_down;
  if (name == "k_h") return c.translational_lift;
  if (name == "k_flap") return c.flapping;
  if (name == "k_dx") return c.rotor_drag.x();
  if (name == "k_dy") return c.rotor_drag.y();
  if (name == "k_z") return c.rotor_drag.z();
  if (name == "c_Dx") return c.parasitic_drag.x();
  if (name == "c_Dy") return c.parasitic_drag.y();
  if (name == "c_Dz") return c.parasitic_drag.z();
  ADD_FAILURE() << "no truth for " << name;
  return 0.0;
}

/// hummingbird_x_aero with every fitted coefficient 30% off (and no
/// asymmetry): what identify starts from.
qs::Airframe wrong_prior() {
  qs::Airframe a = shipped("hummingbird_x_aero");
  a.thrust_coefficient *= 1.3;
  a.torque_coefficient *= 0.7;
  a.time_constant *= 1.3;
  a.time_constant_down = 0.0;
  a.aerodynamics.rotor_drag *= 0.7;
  a.aerodynamics.translational_lift *= 1.3;
  a.aerodynamics.flapping *= 1.3;
  a.aerodynamics.parasitic_drag *= 0.7;
  return a;
}

/// `f` throws an IdentificationError whose message contains `says`.
template <typename F>
void expect_error(F&& f, const std::string& says) {
  try {
    f();
    ADD_FAILURE() << "no error; expected: " << says;
  } catch (const qs::IdentificationError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

unsigned seed() {
  const char* s = std::getenv("QS_IDENT_SEED");
  return s ? static_cast<unsigned>(std::atoi(s)) : 7u;
}

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "qs_ident_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace

TEST(Identification, ANoisyAeroFlightIsIdentifiedBackWithin2PercentOnEveryExcitedCoefficient) {
  const qs::FlightLog log = record_flight(LogNoise{}, seed(), 40);
  ASSERT_GT(log.samples.size(), 2000u);
  double top_speed = 0.0;
  for (const qs::FlightSample& s : log.samples) top_speed = std::max(top_speed, s.velocity.norm());
  std::printf("flight: %zu samples at 100 Hz, top speed %.2f m/s\n", log.samples.size(), top_speed);
  EXPECT_GT(top_speed, 5.0);

  const qs::Airframe truth = shipped("hummingbird_x_aero");
  const qs::Identification fit = qs::identify(log, wrong_prior());
  EXPECT_TRUE(fit.force_from_imu);
  for (const qs::Estimate& e : fit.estimates) {
    const double t = truth_of(truth, e.name);
    std::printf("%-8s truth %.6g  fitted %.6g +- %.3g (%.3f%%)  error %+.3f%%  %s\n", e.name.c_str(), t, e.value,
                e.standard_error, 100.0 * e.relative_error(), 100.0 * (e.value - t) / t,
                e.excited ? "excited" : "not excited");
    if (e.excited) {
      EXPECT_NEAR(e.value, t, 0.02 * t) << e.name;
    }
  }
  // What this flight excites (the threshold: 1% relative standard error),
  // and what it does not: the parasitic drag, about a tenth of the rotor
  // drag at these speeds, keeps the prior's (wrong) value.
  for (const char* name : {"k_f", "k_m", "tau_up", "tau_down", "k_dx", "k_dy", "k_z", "k_h", "k_flap"}) {
    EXPECT_TRUE(fit.estimate(name).excited) << name;
  }
  const qs::Airframe prior = wrong_prior();
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_FALSE(fit.estimate(std::string("c_D") + "xyz"[axis]).excited);
    EXPECT_EQ(fit.airframe.aerodynamics.parasitic_drag(axis), prior.aerodynamics.parasitic_drag(axis));
  }

  // Replay, 0.5 s windows: the fitted model against the log, and the same
  // airframe without its aerodynamic terms for comparison.
  const qs::ReplayError fitted = qs::replay(log, fit.airframe, 0.5);
  qs::Airframe no_aero = fit.airframe;
  no_aero.aerodynamics = qs::Aerodynamics{};
  const qs::ReplayError plain = qs::replay(log, no_aero, 0.5);
  std::printf("replay 0.5 s windows (%d): fitted rms %.4f m, %.4f rad (max %.4f m); without aero %.4f m, %.4f rad\n",
              fitted.windows, fitted.rms_position, fitted.rms_attitude, fitted.max_position, plain.rms_position,
              plain.rms_attitude);
  EXPECT_GE(fitted.windows, 80);
  EXPECT_LT(fitted.rms_position, 0.04);
  EXPECT_LT(fitted.rms_attitude, 0.015);
  EXPECT_LT(fitted.rms_attitude, 0.2 * plain.rms_attitude);
  EXPECT_LT(fitted.rms_position, 0.5 * plain.rms_position);

  // The YAML loads back with the fitted values.
  const std::string path = scratch("fitted.yaml");
  std::ofstream(path) << qs::airframe_yaml(fit);
  const qs::Airframe back = qs::load_airframe(path);
  EXPECT_NEAR(back.thrust_coefficient, fit.airframe.thrust_coefficient, 1e-8 * fit.airframe.thrust_coefficient);
  EXPECT_NEAR(back.time_constant_down, fit.airframe.time_constant_down, 1e-8);
  EXPECT_NEAR(back.aerodynamics.rotor_drag.z(), fit.airframe.aerodynamics.rotor_drag.z(), 1e-12);
  EXPECT_EQ(back.aerodynamics.rotor_radius, truth.aerodynamics.rotor_radius);
  EXPECT_EQ(back.spin_up_torque, truth.spin_up_torque);
  std::remove(path.c_str());
}

TEST(Identification, ALogTooShortOrNotMatchingTheAirframeIsRefusedWithItsReason) {
  const qs::Airframe a = shipped("hummingbird_x_aero");
  qs::FlightLog log = record_flight(LogNoise{}, 1, 0);
  log.samples.resize(10);
  expect_error([&] { qs::identify(log, a); }, "the log has 10 samples; at least 26 are needed");
  qs::FlightLog three = record_flight(LogNoise{}, 1, 0);
  three.samples[5].rotor_speeds.resize(3);
  EXPECT_THROW(qs::identify(three, a), qs::IdentificationError);
  // Only the take-off's 5 s, all under 3 m: enough to fit; on the ground only: refused.
  qs::FlightLog ground = record_flight(LogNoise{}, 1, 0);
  for (qs::FlightSample& s : ground.samples) s.position.z() = 0.0;
  EXPECT_THROW(qs::identify(ground, a), qs::IdentificationError);
  EXPECT_THROW(qs::replay(ground, a, 0.0), qs::IdentificationError);
}

TEST(Identification, TheCsvReaderNamesTheMissingColumnAndTheBadLine) {
  const std::string path = scratch("log.csv");
  std::ofstream(path) << "t,x,y,z,qw,qx,qy,qz,u,v,w,p,q,r,rotor1,rotor2,rotor3,rotor4\n";
  expect_error([&] { qs::load_flight_log_csv(path, 4); }, "line 1: no column 'cmd1'");
  std::ofstream(path) << "t,x,y,z,qw,qx,qy,qz,u,v,w,p,q,r,rotor1,cmd1\n0,0,0,1,1,0,0,0,0,0,0,0,0,0,400,410\n"
                      << "0.01,0,0,1,1,0,0,0,1,0,0,0,0,0,nan,410\n";
  expect_error([&] { qs::load_flight_log_csv(path, 1); }, "line 3: 'nan' is not a finite number");
  std::ofstream(path) << "t,x,y,z,qw,qx,qy,qz,u,v,w,p,q,r,rotor1,cmd1\n0,0,0,1,1,0,0,0,0,0,0,0,0,0,400,410\n"
                      << "0.01,0,0,1.5,1,0,0,0,1,0,0,0,0,0,404,410\n";
  const qs::FlightLog log = qs::load_flight_log_csv(path, 1);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(log.samples[1].position.z(), 1.5);
  EXPECT_EQ(log.samples[1].velocity.x(), 1.0);
  EXPECT_EQ(log.samples[1].rotor_speeds(0), 404.0);
  EXPECT_EQ(log.samples[1].command(0), 410.0);
  std::remove(path.c_str());
}
