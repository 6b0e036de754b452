// Each stage of the cascade on its own, against its closed form, and the
// cascade entered below the position loop; the geometric law's stage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "quadrotor_sim/control/cascade.hpp"
#include "quadrotor_sim/control/geometric.hpp"
#include "quadrotor_sim/control/stages.hpp"
#include "quadrotor_sim/core/dynamics/attitude.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"
#include "test_util.hpp"
#include "control_test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;
using qs::test::shipped;
using qs::test::shipped_params;

namespace {

qs::Measurement level_at_rest() { return qs::measure(0.0, Vector3d::Zero(), Eigen::Quaterniond::Identity(), Vector3d::Zero(), Vector3d::Zero()); }

}  // namespace

TEST(Measurement, TakesTheBodyVelocityOfOdometryIntoTheWorld) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  const qs::Measurement m = qs::measure(1.5, Vector3d(1, 2, 3), q, Vector3d(1, 0, 0), Vector3d(0, 0, 0.3));
  EXPECT_NEAR((m.velocity - Vector3d(0, 1, 0)).norm(), 0.0, 1e-15);  // forward, heading +y
  EXPECT_EQ(m.t, 1.5);
  EXPECT_EQ(m.body_rates, Vector3d(0, 0, 0.3));
}

TEST(PositionStage, IsProportionalWithFeedForwardAndLimitsItsSpeed) {
  qs::PositionStage::Params P{Vector3d(1.0, 2.0, 3.0), 3.0, 1.0};
  const qs::PositionStage stage;
  const qs::Measurement m = level_at_rest();
  EXPECT_NEAR((stage.update(P, m, Vector3d(0.5, 0.25, 0.1), Vector3d(0.1, 0, 0)) - Vector3d(0.6, 0.5, 0.3)).norm(),
              0.0, 1e-15);
  const Vector3d far = stage.update(P, m, Vector3d(30, 40, -10), Vector3d::Zero());
  EXPECT_NEAR(far.head<2>().norm(), 3.0, 1e-12);
  EXPECT_NEAR(far.x() / far.y(), 30.0 / 80.0, 1e-12);  // direction kept
  EXPECT_EQ(far.z(), -1.0);
}

TEST(VelocityStage, IntegratesTheErrorAndLimitsTheNorm) {
  qs::VelocityStage::Params P;
  P.pid.kp = Vector3d(2, 2, 2);
  P.pid.ki = Vector3d(1, 1, 1);
  P.pid.integral_limit = Vector3d(10, 10, 10);
  P.max_acceleration = 100.0;
  qs::VelocityStage stage;
  const qs::Measurement m = level_at_rest();
  Vector3d a;
  for (int k = 0; k < 10; ++k) a = stage.update(P, m, Vector3d(1, 0, 0), Vector3d(0, 0, 0.5), 0.1, true);
  // kp e + ki (10 x 0.1) e + a_ff
  EXPECT_NEAR((a - Vector3d(2.0 + 1.0, 0.0, 0.5)).norm(), 0.0, 1e-12);
  P.max_acceleration = 1.0;
  EXPECT_NEAR(stage.update(P, m, Vector3d(1, 0, 0), Vector3d::Zero(), 0.1, false).norm(), 1.0, 1e-12);
}

TEST(AccelerationStage, TiltsTheThrustAlongTheAccelerationAndLimitsTheTilt) {
  qs::AccelerationStage::Params P{0.5, 9.81, 35.0 * M_PI / 180.0, true};
  const qs::AccelerationStage stage;
  const qs::Measurement m = level_at_rest();
  const qs::AttitudeCommand hover = stage.update(P, m, Vector3d::Zero(), 0.3);
  EXPECT_NEAR(hover.thrust, 0.5 * 9.81, 1e-12);
  EXPECT_NEAR(qs::euler_from_quaternion(hover.attitude).psi, 0.3, 1e-12);
  // a = (3, 0, 0): tilt atan(3 / g) about -y... the body z leans towards +x.
  const qs::AttitudeCommand fwd = stage.update(P, m, Vector3d(3, 0, 0), 0.0);
  const Vector3d z_b = fwd.attitude * Vector3d::UnitZ();
  EXPECT_NEAR(std::atan2(z_b.x(), z_b.z()), std::atan2(3.0, 9.81), 1e-12);
  // Level now, so the thrust along the current body z is only F_z.
  EXPECT_NEAR(fwd.thrust, 0.5 * 9.81, 1e-12);
  const qs::AttitudeCommand steep = stage.update(P, m, Vector3d(30, 0, 0), 0.0);
  const Vector3d z_s = steep.attitude * Vector3d::UnitZ();
  EXPECT_NEAR(std::acos(z_s.z()), P.max_tilt, 1e-12);
  // Falling: the thrust never goes below its floor.
  EXPECT_NEAR(stage.update(P, m, Vector3d(0, 0, -50), 0.0).thrust, 0.3 * 0.5 * 9.81, 1e-12);
}

TEST(AttitudeStage, ARollErrorConvergesAsTheClosedForm) {
  // Rates followed exactly: theta_dot = -2 K sin(theta / 2), whose solution
  // is tan(theta / 4) = tan(theta_0 / 4) exp(-K t).
  qs::AttitudeStage::Params P{Vector3d(8, 8, 3), Vector3d(100, 100, 100)};
  const qs::AttitudeStage stage;
  const double theta0 = 1.0, h = 1e-5;
  Eigen::Quaterniond q(Eigen::AngleAxisd(theta0, Vector3d::UnitX()));
  for (int k = 1; k <= 50000; ++k) {
    const qs::Measurement m = qs::measure(0.0, Vector3d::Zero(), q, Vector3d::Zero(), Vector3d::Zero());
    const Vector3d omega = stage.update(P, m, Eigen::Quaterniond::Identity());
    ASSERT_NEAR(omega.y(), 0.0, 1e-12);
    ASSERT_NEAR(omega.z(), 0.0, 1e-12);
    // Exact rotation over h at constant omega.
    q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * h, omega.normalized()))).normalized();
    if (k % 10000 == 0) {
      const double t = k * h;
      const double theta = 2.0 * std::atan2(q.x(), q.w());
      const double expected = 4.0 * std::atan(std::tan(theta0 / 4) * std::exp(-P.kp.x() * t));
      EXPECT_NEAR(theta, expected, 1e-4 * theta0) << t;
    }
  }
}

TEST(AttitudeStage, LimitsTheRates) {
  qs::AttitudeStage::Params P{Vector3d(8, 8, 3), Vector3d(1, 2, 0.5)};
  const qs::AttitudeStage stage;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(1.0, Vector3d(1, 1, 1).normalized()));
  const qs::Measurement m = qs::measure(0.0, Vector3d::Zero(), q, Vector3d::Zero(), Vector3d::Zero());
  const Vector3d omega = stage.update(P, m, Eigen::Quaterniond::Identity());
  EXPECT_EQ(omega.cwiseAbs(), Vector3d(1, 2, 0.5));
}

TEST(RateStage, AProportionalRateLoopIsFirstOrderWithTimeConstantOneOverKp) {
  // Rates integrated exactly from the torque (J omega_dot = tau - omega x J
  // omega, about one axis): omega_k = omega_d (1 - (1 - K h)^k).
  qs::RateStage::Params P;
  P.pid.kp = Vector3d(20, 20, 8);
  P.inertia = Vector3d(0.007, 0.007, 0.012).asDiagonal();
  qs::RateStage stage;
  const double h = 0.001, omega_d = 1.0;
  Vector3d omega = Vector3d::Zero();
  for (int k = 1; k <= 200; ++k) {
    const qs::Measurement m = qs::measure(0.0, Vector3d::Zero(), Eigen::Quaterniond::Identity(), Vector3d::Zero(), omega);
    const Vector3d tau = stage.update(P, m, Vector3d(omega_d, 0, 0), h, true);
    omega += h * P.inertia.inverse() * (tau - omega.cross(P.inertia * omega));
    ASSERT_NEAR(omega.x(), omega_d * (1.0 - std::pow(1.0 - P.pid.kp.x() * h, k)), 1e-12) << k;
  }
}

/// t90 of the rate loop with the motor lag, linearised about hover: the
/// torque follows its command with the lag tau_m, so
///   tau_m omega'' + omega' + K_p omega = K_p omega_d.
double predicted_t90(double K_p, double tau_m) {
  double omega = 0.0, omega_dot = 0.0, t = 0.0;
  const double h = 1e-6;
  while (omega < 0.9) {
    const double omega_ddot = (K_p * (1.0 - omega) - omega_dot) / tau_m;
    omega_dot += h * omega_ddot;
    omega += h * omega_dot;
    t += h;
  }
  return t;
}

TEST(RateStage, OnTheVehicleARateStepReaches90PercentInTheTimeTheGainPredicts) {
  // The cascade entered at the rate level flies the simulated airframe.
  const qs::Airframe a = shipped("hummingbird_x");
  qs::ControllerParams p = shipped_params();
  p.rate.ki.setZero();
  qs::Cascade cascade(a, p);
  qs::WorldOptions o;
  o.odom_rate = 1000.0;
  o.imu_rate = 0.0;
  o.status_rate = 0.0;
  qs::World w(o);
  qs::VehicleOptions vo;
  vo.initial_position = Vector3d(0, 0, 10);
  vo.simulator.ground = false;
  vo.start_at_hover = true;
  qs::Vehicle& v = w.add_vehicle(a, vo);
  qs::Reference r;
  r.level = qs::Level::kRates;
  r.body_rates = Vector3d(1.0, 0, 0);
  r.thrust = a.mass * a.gravity;
  double t90 = -1.0;
  while (w.time() < 0.5 && t90 < 0.0) {
    const qs::ControlOutput& out = cascade.update(qs::measure(w.time(), v.state()), r, w.dt());
    EXPECT_NEAR(out.wrench.thrust, r.thrust, 1e-12);
    v.command(out.rotor_speeds);
    w.step();
    if (v.state().body_rates.x() >= 0.9) t90 = w.time();
  }
  const double predicted = predicted_t90(p.rate.kp.x(), a.time_constant);
  std::printf("rate step: 90 %% at %.4f s, predicted %.4f s (without the motor lag ln(10) / K_p = %.4f s)\n",
              t90, predicted, std::log(10.0) / p.rate.kp.x());
  EXPECT_NEAR(t90, predicted, 0.1 * predicted);
}

TEST(MixerStage, GivesTheWrenchBackThroughTheAllocation) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::MixerStage mixer(a);
  qs::Wrench w;
  w.thrust = 1.2 * a.mass * a.gravity;
  w.torque = Vector3d(0.01, -0.02, 0.003);
  const qs::RotorVector Omega = mixer.update(w);
  const qs::Wrench back = mixer.allocation().wrench(Omega.cwiseAbs2());
  EXPECT_NEAR(back.thrust, w.thrust, 1e-9);
  EXPECT_NEAR((back.torque - w.torque).norm(), 0.0, 1e-12);
  EXPECT_EQ(mixer.roll_pitch_kept(), 1.0);
  EXPECT_EQ(mixer.yaw_kept(), 1.0);
}

TEST(Cascade, EnteredAtTheAttitudeLevelSkipsTheOuterLoops) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Cascade cascade(a, shipped_params());
  qs::Reference r;
  r.level = qs::Level::kAttitude;
  r.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Vector3d::UnitX()));
  r.thrust = 5.0;
  const qs::ControlOutput& out = cascade.update(level_at_rest(), r, 0.004);
  EXPECT_EQ(out.wrench.thrust, 5.0);
  EXPECT_GT(out.rate_command.x(), 0.0);  // roll towards +x
  EXPECT_NEAR(out.rate_command.y(), 0.0, 1e-12);
  r.level = qs::Level::kWrench;
  r.wrench.thrust = 6.0;
  r.wrench.torque = Vector3d(0, 0, 0.001);
  const qs::ControlOutput& direct = cascade.update(level_at_rest(), r, 0.004);
  EXPECT_NEAR(cascade.allocation().wrench(direct.rotor_speeds.cwiseAbs2()).thrust, 6.0, 1e-9);
  r.thrust = std::nan("");
  EXPECT_EQ(cascade.update(level_at_rest(), r, 0.004).rotor_speeds, cascade.idle_speeds());
}

// The geometric law on SE(3) (geometric.hpp).

TEST(GeometricStage, AtHoverTheThrustIsTheWeightAndTheMomentZero) {
  const qs::Airframe a = shipped("hummingbird_x");
  const qs::ControllerParams p = shipped_params();
  const qs::GeometricStage::Params P{a.mass,         a.gravity,     a.inertia,          p.geometric,          p.max_tilt,
                                     p.max_speed_xy, p.max_speed_z, p.max_acceleration, p.gravity_feedforward};
  qs::GeometricStage stage;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Vector3d::UnitZ()));
  const qs::Measurement m = qs::measure(0.0, Vector3d(1, 2, 3), q, Vector3d::Zero(), Vector3d::Zero());
  qs::GeometricStage::Desired d;
  d.x_d = Vector3d(1, 2, 3);
  d.psi_d = 0.7;
  for (int k = 0; k < 10; ++k) {
    const qs::Wrench w = stage.update(P, m, d, 0.004, true);
    EXPECT_NEAR(w.thrust, a.mass * a.gravity, 1e-9);
    EXPECT_NEAR(w.torque.norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR((stage.R_d() - m.R).norm(), 0.0, 1e-12);
  EXPECT_NEAR(stage.e_R().norm(), 0.0, 1e-15);
  EXPECT_EQ(stage.e_i().norm(), 0.0);
}

TEST(GeometricStage, TheDesiredAttitudeAndThrustAreThoseOfTheAccelerationStage) {
  // The paper's b_3d, R_d and f = F_d . R e_3, with z up, against the
  // cascade's acceleration stage: with only the feed-forward x_ddot_d they
  // ask for the same attitude and thrust, tilt limit and floor included.
  const qs::Airframe a = shipped("hummingbird_x");
  const qs::ControllerParams p = shipped_params();
  qs::GeometricStage::Params P{a.mass,         a.gravity,     a.inertia,          qs::GeometricGains{}, p.max_tilt,
                               p.max_speed_xy, p.max_speed_z, 50.0,               true};
  const qs::AccelerationStage::Params A{a.mass, a.gravity, p.max_tilt, true};
  // Tilted 0.3 rad from heading 0.5 rad; psi_d within the heading step.
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.3, Vector3d(1, -2, 0).normalized()) *
                               Eigen::AngleAxisd(0.5, Vector3d::UnitZ());
  const qs::Measurement m = qs::measure(0.0, Vector3d::Zero(), q, Vector3d::Zero(), Vector3d::Zero());
  const double psi = 0.5 + 0.2;
  for (const Vector3d& acc : {Vector3d(0, 0, 0), Vector3d(2, -1, 0.5), Vector3d(30, 0, 0), Vector3d(0, 0, -20)}) {
    qs::GeometricStage stage;
    qs::GeometricStage::Desired d;
    d.x_ddot_d = acc;
    d.psi_d = psi;
    const qs::Wrench w = stage.update(P, m, d, 0.004, true);
    const qs::AttitudeCommand at = qs::AccelerationStage().update(A, m, acc, psi);
    EXPECT_NEAR(w.thrust, at.thrust, 1e-12) << acc.transpose();
    EXPECT_NEAR((stage.R_d() - at.attitude.toRotationMatrix()).norm(), 0.0, 1e-12) << acc.transpose();
  }
}

TEST(GeometricStage, TheAttitudeErrorIsSinThetaAndHeldBeyondNinetyDegrees) {
  const Eigen::Matrix3d R_d = Eigen::AngleAxisd(0.4, Vector3d::UnitZ()).toRotationMatrix();
  const Vector3d n = Vector3d(1, 2, -0.5).normalized();
  for (double deg : {1.0, 30.0, 89.0, 90.0, 120.0, 170.0, 180.0}) {
    const double theta = deg * M_PI / 180.0;
    // R = R_d exp(theta hat(n)): e_R = sin(theta) n (body), up to 90 deg.
    const Eigen::Matrix3d R = R_d * Eigen::AngleAxisd(theta, n).toRotationMatrix();
    const Vector3d e_R = qs::GeometricStage::attitude_error(R, R_d);
    const Vector3d expected = (deg <= 90.0 ? std::sin(theta) : 1.0) * n;
    EXPECT_NEAR((e_R - expected).norm(), 0.0, 1e-9) << deg;
    // The paper's own form below 90 deg.
    if (deg <= 90.0) {
      EXPECT_NEAR((e_R - 0.5 * qs::vee(R_d.transpose() * R - R.transpose() * R_d)).norm(), 0.0, 1e-15) << deg;
    }
  }
}

TEST(GeometricStage, TheAttitudeErrorConvergesExponentiallyFrom170DegreesOfTilt) {
  // Lee et al. 2010: the attitude's error converges exponentially from
  // almost any attitude. The rigid body alone (J Omega_dot = M - Omega x J
  // Omega, R_dot = R hat(Omega), integrated in small steps), held at x_d so
  // that R_d is level: from 170 deg of roll or of pitch it turns back, and once
  // within 90 deg (where e_R is the paper's) |e_R| falls at least as fast as
  // exp(-lambda t), lambda = k_Omega / 2 - margin, the decay of the linearised
  // theta'' + k_Omega theta' + k_R theta = 0.
  const qs::Airframe a = shipped("hummingbird_x");
  const qs::ControllerParams p = shipped_params();
  const qs::GeometricStage::Params P{a.mass,         a.gravity,     a.inertia,          p.geometric,          p.max_tilt,
                                     p.max_speed_xy, p.max_speed_z, p.max_acceleration, p.gravity_feedforward};
  const Eigen::Matrix3d& J = a.inertia;
  const double h = 1e-4;
  for (int i = 0; i < 2; ++i) {
    const Vector3d axis = Vector3d::Unit(i);  // roll, then pitch
    qs::GeometricStage stage;
    const qs::GeometricStage::Desired d;  // x_d = 0, psi_d = 0
    Eigen::Matrix3d R = Eigen::AngleAxisd(170.0 * M_PI / 180.0, axis).toRotationMatrix();
    Vector3d Omega = Vector3d::Zero();
    double t_90 = -1.0, e_90 = 0.0, theta_previous = M_PI;
    double C = 0.0;  // the least C with |e_R(t)| <= C |e_R(t_90)| exp(-lambda (t - t_90))
    const double lambda = 0.5 * p.geometric.k_Omega.dot(axis) - 1.0;
    for (int k = 0; k <= 30000; ++k) {
      const double t = k * h;
      const qs::Measurement m = qs::measure(t, Vector3d::Zero(), Eigen::Quaterniond(R), Vector3d::Zero(), Omega);
      const qs::Wrench w = stage.update(P, m, d, h, true);
      const double theta = Eigen::AngleAxisd(stage.R_d().transpose() * R).angle();
      // Straight back (the small overshoot of the damped turn aside).
      if (theta_previous > 5.0 * M_PI / 180.0) {
        ASSERT_LE(theta, theta_previous + 1e-12) << t;
      }
      theta_previous = theta;
      const double e_R = stage.e_R().norm();
      if (t_90 < 0.0 && theta < M_PI / 2) {
        t_90 = t;
        e_90 = e_R;
      }
      if (t_90 >= 0.0 && e_R > 1e-9) C = std::max(C, e_R / (e_90 * std::exp(-lambda * (t - t_90))));
      const Vector3d Omega_dot = J.inverse() * (w.torque - Omega.cross(J * Omega));
      R = R * Eigen::AngleAxisd(Omega.norm() * h, Omega.norm() > 0.0 ? Vector3d(Omega.normalized()) : axis)
                  .toRotationMatrix();
      Omega += h * Omega_dot;
    }
    std::printf("from 170 deg: within 90 deg at %.3f s, then |e_R| <= %.2f |e_R(t_90)| exp(-%.0f (t - t_90))\n", t_90, C,
                lambda);
    EXPECT_GT(t_90, 0.0);
    EXPECT_LT(t_90, 0.5);
    EXPECT_LT(C, 2.0);
    EXPECT_LT(theta_previous, 1e-6);  // after 3 s
  }
}

TEST(Cascade, UnderTheGeometricLawAReferenceBelowVelocityFliesTheSharedStages) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::ControllerParams p = shipped_params();
  qs::Cascade pid(a, p);
  p.geometric_law = true;
  qs::Cascade geometric(a, p);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.2, Vector3d(1, 1, 0).normalized()));
  const qs::Measurement m = qs::measure(0.0, Vector3d(0, 0, 1), q, Vector3d(0.1, 0, 0), Vector3d(0.1, -0.2, 0.3));
  qs::Reference r;
  r.thrust = 6.0;
  r.acceleration = Vector3d(1, 0, 0);
  r.body_rates = Vector3d(0.5, 0, 0);
  r.wrench.thrust = 6.0;
  for (qs::Level level : {qs::Level::kAcceleration, qs::Level::kAttitude, qs::Level::kRates, qs::Level::kWrench}) {
    r.level = level;
    const qs::ControlOutput by_pid = pid.update(m, r, 0.004);
    const qs::ControlOutput& by_geometric = geometric.update(m, r, 0.004);
    EXPECT_EQ(by_geometric.rotor_speeds, by_pid.rotor_speeds) << qs::level_name(level);
    EXPECT_EQ(by_geometric.attitude_error, Vector3d::Zero()) << qs::level_name(level);
  }
  // A position reference: the geometric law, whose e_R is the attitude's error.
  r.level = qs::Level::kPosition;
  r.position = Vector3d(0, 0, 1);
  const qs::ControlOutput& out = geometric.update(m, r, 0.004);
  EXPECT_GT(out.attitude_error.norm(), 0.1);
  EXPECT_NE(out.rotor_speeds, pid.update(m, r, 0.004).rotor_speeds);
}

// Mellinger and Kumar 2011: the desired attitude's body rates from the jerk
// and the yaw rate, against the numerical derivative of R_d itself,
// omega = vee(R_d^T dR_d/dt), along a thrust vector and heading that move.
TEST(FlatBodyRates, AreTheRatesOfTheDesiredAttitudeAsTheThrustAndHeadingMove) {
  const qs::AccelerationStage stage;
  qs::AccelerationStage::Params P{0.716, 9.81, 80.0 * M_PI / 180.0, true};
  const qs::Measurement level = qs::measure(0.0, qs::State{});
  // a(t), psi(t) smooth; the stage builds R_d from a and psi.
  auto a_of = [](double t) { return Vector3d(2.0 * std::sin(1.3 * t), -1.5 * std::cos(0.7 * t), 0.8 * std::sin(t)); };
  auto j_of = [](double t) { return Vector3d(2.6 * std::cos(1.3 * t), 1.05 * std::sin(0.7 * t), 0.8 * std::cos(t)); };
  auto psi_of = [](double t) { return 0.4 + 0.9 * std::sin(0.5 * t); };
  auto psi_dot_of = [](double t) { return 0.45 * std::cos(0.5 * t); };
  auto R_d_at = [&](double t) { return stage.update(P, level, a_of(t), psi_of(t)).attitude.toRotationMatrix(); };
  for (const double t : {0.0, 0.7, 1.9, 3.1}) {
    const double h = 1e-6;
    const Eigen::Matrix3d R_d = R_d_at(t);
    const Eigen::Matrix3d R_dot = (R_d_at(t + h) - R_d_at(t - h)) / (2.0 * h);
    const Vector3d numeric = qs::vee(R_d.transpose() * R_dot);
    const Vector3d flat = stage.update(P, level, a_of(t), psi_of(t), j_of(t), psi_dot_of(t)).body_rates;
    EXPECT_LT((flat - numeric).norm(), 1e-6) << "t = " << t;
    EXPECT_GT(flat.head<2>().norm(), 0.05);  // the test moves the thrust
    EXPECT_GT(std::abs(flat.z()), 1e-3);      // and turns the heading
  }
  // The attitude stage adds the feed-forward, turned into the body frame:
  // on the desired attitude exactly, the command is the feed-forward alone.
  const qs::AttitudeStage attitude;
  const qs::AttitudeStage::Params A{Vector3d(8, 8, 3), Vector3d::Constant(10.0)};
  qs::State x;
  x.attitude = Eigen::Quaterniond(R_d_at(0.7));
  const Vector3d omega_d(0.3, -0.2, 0.1);
  const Vector3d cmd = attitude.update(A, qs::measure(0.0, x), x.attitude, omega_d);
  EXPECT_LT((cmd - omega_d).norm(), 1e-12);
}
