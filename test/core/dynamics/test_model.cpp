// The model against closed forms, invariants and signs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quadrotor_sim/core/dynamics/allocation.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using qs::test::constant_rotors;
using qs::test::run_for;
using qs::test::shipped;

namespace {

qs::SimulatorOptions free_flight() {
  qs::SimulatorOptions o;
  o.ground = false;
  return o;
}

qs::SimulatorOptions attitude_only() {
  qs::SimulatorOptions o;
  o.model.attitude_only = true;
  return o;
}

}  // namespace

TEST(Model, FreeFallFollowsHalfGTSquared) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Simulator sim(a, free_flight());
  sim.reset(sim.rest_state(Vector3d(1.0, 2.0, 10.0)));
  const qs::Input u = constant_rotors(a, 0.0);
  for (int k = 1; k <= 2000; ++k) {
    ASSERT_EQ(sim.step(u, 0.001), qs::StepStatus::kOk);
    const double t = k * 0.001;
    // RK4 is exact for this quadratic.
    ASSERT_NEAR(sim.state().position.z(), 10.0 - a.gravity * t * t / 2, 1e-9) << t;
  }
  EXPECT_NEAR(sim.state().world_velocity().z(), -a.gravity * 2.0, 1e-9);
  EXPECT_NEAR(sim.state().position.x(), 1.0, 1e-12);
  EXPECT_NEAR(sim.state().position.y(), 2.0, 1e-12);
}

TEST(Model, ClimbWithLinearDragMatchesSeed002ClosedForm) {
  // Seed 002 "Plant only (open loop)": z'' + mu z' = u0, z(0) = z'(0) = 0,
  //   z(t)  = u0/mu (t - (1 - e^{-mu t}) / mu),
  //   z'(t) = u0/mu (1 - e^{-mu t}),
  // with u0 = T/m - g and mu = d/m.
  qs::Airframe a = shipped("hummingbird_x");
  a.drag_linear = Vector3d(0.3, 0.3, 0.5);
  qs::Simulator sim(a, free_flight());
  const qs::RotorVector Omega = qs::RotorVector::Constant(4, 500.0);
  qs::State x0 = sim.rest_state(Vector3d::Zero());
  x0.rotor_speeds = Omega;  // at speed from the start: constant thrust
  sim.reset(x0);
  qs::Input u;
  u.rotor_speed_commands = Omega;
  const double T = sim.model().rotor_wrench(Omega).thrust;
  const double m = a.mass, d = a.drag_linear.z();
  const double u0 = T / m - a.gravity, mu = d / m;
  ASSERT_GT(u0, 1.0);
  for (int k = 1; k <= 5000; ++k) {
    ASSERT_EQ(sim.step(u, 0.001), qs::StepStatus::kOk);
    const double t = k * 0.001;
    ASSERT_NEAR(sim.state().position.z(), u0 / mu * (t - (1 - std::exp(-mu * t)) / mu), 1e-9);
    ASSERT_NEAR(sim.state().velocity.z(), u0 / mu * (1 - std::exp(-mu * t)), 1e-9);
  }
}

TEST(Model, QuadraticDragOpposesAirSpeedAndWindPushes) {
  qs::Airframe a = shipped("hummingbird_x");
  a.drag_quadratic = Vector3d(0.2, 0.2, 0.2);
  const qs::Model model(a);
  qs::State x;
  x.rotor_speeds = qs::RotorVector::Zero(4);
  qs::Input u = constant_rotors(a, 0.0);
  x.velocity = Vector3d(3.0, 0.0, 0.0);
  // Body moving +x in still air: decelerates by e |v| v / m.
  EXPECT_NEAR(model.derivative(x, u).velocity.x(), -0.2 * 9.0 / a.mass, 1e-12);
  // At rest in a 3 m/s wind from the west (blowing towards +x): pushed +x.
  x.velocity.setZero();
  u.wind = Vector3d(3.0, 0.0, 0.0);
  EXPECT_NEAR(model.derivative(x, u).velocity.x(), 0.2 * 9.0 / a.mass, 1e-12);
}

TEST(Model, ExactHoverHoldsForTenSeconds) {
  for (const char* name : qs::test::kShippedAirframes) {
    const qs::Airframe a = shipped(name);
    qs::Simulator sim(a);
    qs::State x0 = sim.rest_state(Vector3d(0.0, 0.0, 2.0), 0.3);
    const qs::RotorVector hover = sim.model().allocation().hover_speeds(a);
    x0.rotor_speeds = hover;
    sim.reset(x0);
    qs::Input u;
    u.rotor_speed_commands = hover;
    run_for(sim, u, 10.0, 0.001);
    EXPECT_LT((sim.state().position - Vector3d(0.0, 0.0, 2.0)).norm(), 1e-6) << name;
    EXPECT_LT(sim.state().attitude.angularDistance(x0.attitude), 1e-9) << name;
    EXPECT_LT(sim.state().body_rates.norm(), 1e-9) << name;
  }
}

TEST(Model, MotorStepFollowsFirstOrderLag) {
  const qs::Airframe a = shipped("seed001");  // tau_m = 0.05 s
  qs::Simulator sim(a, attitude_only());
  const qs::Input u = constant_rotors(a, 600.0);
  for (int k = 1; k <= 300; ++k) {
    ASSERT_EQ(sim.step(u, 0.001), qs::StepStatus::kOk);
    const double t = k * 0.001;
    // RK4's error on the exponential: about 1e-9 relative here.
    ASSERT_NEAR(sim.state().rotor_speeds(0), 600.0 * (1 - std::exp(-t / a.time_constant)), 1e-6);
  }
}

TEST(Model, ARotorSpinningDownStopsInsteadOfHoldingASubnormalSpeed) {
  // The lag's exact decay towards a zero command, in floating point, went
  // on through the subnormal numbers and stayed at 9.4e-323 rad/s after
  // about 9 s (hummingbird_x, tau_m = 12.5 ms): every later step computed
  // on subnormals, several times slower on x86. Each spin-down (command
  // timeout) ended so.
  const qs::Airframe a = shipped("hummingbird_x");
  for (const bool asymmetric : {false, true}) {
    qs::Airframe b = a;
    if (asymmetric) b.time_constant_down = 2 * a.time_constant;
    qs::Simulator sim(b, attitude_only());
    qs::State x = sim.state();
    x.rotor_speeds.setConstant(453.0);
    sim.reset(x);
    const qs::Input stop = constant_rotors(b, 0.0);
    const double tau = asymmetric ? b.time_constant_down : b.time_constant;
    for (int k = 0; k < 30000; ++k) {
      ASSERT_EQ(sim.step(stop, 0.001), qs::StepStatus::kOk);
      if (k == 999) {
        // It follows the lag all the way down: after 1 s, e^(-1 s / tau)
        // of the start (e^-80, e^-40), RK4's error 3e-5 of it.
        const double expected = 453.0 * std::exp(-1.0 / tau);
        ASSERT_NEAR(sim.state().rotor_speeds(0), expected, 1e-4 * expected);
      }
      for (int i = 0; i < b.rotor_count(); ++i) {
        const double Omega = sim.state().rotor_speeds(i);
        ASSERT_NE(std::fpclassify(Omega), FP_SUBNORMAL) << "step " << k << ": " << Omega;
        ASSERT_GE(Omega, 0.0);
      }
    }
    EXPECT_EQ(sim.state().rotor_speeds(0), 0.0);
  }
}

TEST(Model, RotorCommandsAreLimitedToTheSpeedRange) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Simulator sim(a, attitude_only());
  run_for(sim, constant_rotors(a, 5000.0), 1.0, 0.001);
  EXPECT_NEAR(sim.state().rotor_speeds.maxCoeff(), a.max_speed, 1e-6);
  EXPECT_LE(sim.state().rotor_speeds.maxCoeff(), a.max_speed);
  run_for(sim, constant_rotors(a, -100.0), 1.0, 0.001);
  EXPECT_GE(sim.state().rotor_speeds.minCoeff(), a.min_speed);
}

TEST(Model, TorqueFreeAsymmetricBodyKeepsEnergyAndAngularMomentum) {
  // Full (non-diagonal) inertia, no torque: E = 1/2 w^T J w and the world
  // angular momentum L = R J w are constant (seed 001 eq. 11 with tau = 0).
  qs::Airframe a = shipped("seed001");
  a.inertia << 0.010, 0.001, -0.0005,
               0.001, 0.020, 0.0008,
              -0.0005, 0.0008, 0.030;
  qs::Simulator sim(a, attitude_only());
  qs::State x0 = sim.rest_state(Vector3d::Zero());
  x0.body_rates = Vector3d(1.0, 0.2, -0.5);
  sim.reset(x0);
  const Matrix3d& J = a.inertia;
  auto energy = [&](const qs::State& x) { return 0.5 * x.body_rates.dot(J * x.body_rates); };
  auto momentum = [&](const qs::State& x) { return Vector3d(x.attitude * (J * x.body_rates)); };
  const double E0 = energy(sim.state());
  const Vector3d L0 = momentum(sim.state());
  run_for(sim, constant_rotors(a, 0.0), 100.0, 0.001);
  EXPECT_LT(std::abs(energy(sim.state()) - E0) / E0, 1e-9);
  EXPECT_LT((momentum(sim.state()) - L0).norm() / L0.norm(), 1e-9);
  // And it did tumble: the body rates changed.
  EXPECT_GT((sim.state().body_rates - x0.body_rates).norm(), 0.1);
}

TEST(Model, GyroscopicTermHasThePrecessionSign) {
  // Net rotor momentum h = J_r sum(s_i Omega_i) e_z. A roll rate p then
  // gives -omega x h = (0, p h, 0): a pitch acceleration of p h / I_yy.
  qs::Airframe a = shipped("hummingbird_x");
  a.rotor_inertia = 1e-4;
  qs::Airframe no_gyro = a;
  no_gyro.rotor_inertia = 0.0;
  const qs::Model with(a), without(no_gyro);
  qs::State x;
  x.body_rates = Vector3d(2.0, 0.0, 0.0);
  x.rotor_speeds = qs::RotorVector::Zero(4);
  x.rotor_speeds(1) = 500.0;  // rotor 2: ccw
  qs::Input u;
  u.rotor_speed_commands = x.rotor_speeds;
  const double delta =
      with.derivative(x, u).body_rates.y() - without.derivative(x, u).body_rates.y();
  const double h = 1e-4 * 500.0;
  EXPECT_NEAR(delta, 2.0 * h / a.inertia(1, 1), 1e-12);
  EXPECT_GT(delta, 0.0);
  // A cw rotor reverses it.
  x.rotor_speeds(1) = 0.0;
  x.rotor_speeds(0) = 500.0;
  u.rotor_speed_commands = x.rotor_speeds;
  EXPECT_LT(with.derivative(x, u).body_rates.y() - without.derivative(x, u).body_rates.y(), 0.0);
}

TEST(Model, Seed001Section5PitchFallsAsTheClosedFormAndRollYawStayZero) {
  // O^2 = (110, 110, 90, 90): tau = (0, b l cos(a) (-40), 0) and, with
  // I_xx = I_yy and omega on y only, omega x J omega = 0, so
  // theta(t) = 1/2 (tau_y / I_yy) t^2 exactly: monotonically falling.
  const qs::Airframe a = shipped("seed001");
  qs::Simulator sim(a, attitude_only());
  qs::State x0 = sim.rest_state(Vector3d::Zero());
  qs::RotorVector O2(4);
  O2 << 110, 110, 90, 90;
  x0.rotor_speeds = O2.cwiseSqrt();
  sim.reset(x0);
  qs::Input u;
  u.rotor_speed_commands = O2.cwiseSqrt();
  const double tau_y = sim.model().allocation().matrix().row(2).dot(O2);
  const double alpha = tau_y / a.inertia(1, 1);
  ASSERT_LT(alpha, 0.0);
  double last_theta = 0.0;
  for (int k = 1; k <= 25000; ++k) {  // 25 s: theta reaches -1.22 rad
    ASSERT_EQ(sim.step(u, 0.001), qs::StepStatus::kOk);
    const double t = k * 0.001;
    const qs::Euler e = qs::euler_from_quaternion(sim.state().attitude);
    ASSERT_NEAR(e.theta, 0.5 * alpha * t * t, 1e-9);
    ASSERT_LT(e.theta, last_theta);
    ASSERT_NEAR(e.phi, 0.0, 1e-12);
    ASSERT_NEAR(e.psi, 0.0, 1e-12);
    last_theta = e.theta;
  }
  EXPECT_LT(last_theta, -1.2);
  EXPECT_EQ(sim.state().position, Vector3d::Zero());  // translation frozen
}

TEST(Model, Seed001Section5MixedSpeedsTurnAboutAFixedAxis) {
  // O^2 = (110, 120, 90, 80): tau = (b l sin(a) 20, b l cos(a) (-60), 0).
  // omega stays along J^-1 tau (I_xx = I_yy, no tau_z), so the body turns
  // about that fixed axis n by beta(t) = 1/2 |J^-1 tau| t^2.
  const qs::Airframe a = shipped("seed001");
  qs::Simulator sim(a, attitude_only());
  qs::State x0 = sim.rest_state(Vector3d::Zero());
  qs::RotorVector O2(4);
  O2 << 110, 120, 90, 80;
  x0.rotor_speeds = O2.cwiseSqrt();
  sim.reset(x0);
  qs::Input u;
  u.rotor_speed_commands = O2.cwiseSqrt();
  const qs::Wrench w = sim.model().allocation().wrench(O2);
  EXPECT_GT(w.torque.x(), 0.0);
  EXPECT_LT(w.torque.y(), 0.0);
  EXPECT_NEAR(w.torque.z(), 0.0, 1e-18);
  const Vector3d alpha = a.inertia.inverse() * w.torque;
  run_for(sim, u, 10.0, 0.001);
  const double t = 10.0;
  const Quaterniond expected(Eigen::AngleAxisd(0.5 * alpha.norm() * t * t, alpha.normalized()));
  EXPECT_LT(sim.state().attitude.angularDistance(expected), 1e-9);
  EXPECT_LT((sim.state().body_rates - alpha * t).norm(), 1e-9);
}

TEST(Model, EulerAttitudeDepartsNearPitch90WhileQuaternionReturns) {
  // Seed 001 section 4: constant body rate, Euler against quaternion. The
  // rate (0, 1, 0) rad/s turns the body once in 2 pi s, so the exact
  // attitude returns to its start. 126 RK4 steps of 0.05 s make one period.
  // From (0.1, pi/2 - 0.1, 0) the pitch passes within 0.6 deg of 90 deg,
  // where the Euler rates reach about 100 rad/s.
  const qs::Airframe a = shipped("seed001");
  const double period = 2 * M_PI;
  const double h = period / 126;
  auto run = [&](qs::AttitudeModel model, const qs::Euler& start) {
    qs::SimulatorOptions o = attitude_only();
    o.model.attitude_model = model;
    qs::Simulator sim(a, o);
    qs::State x0 = sim.rest_state(Vector3d::Zero());
    x0.attitude = qs::quaternion_from_euler(start);
    x0.euler = Vector3d(start.phi, start.theta, start.psi);
    x0.body_rates = Vector3d(0.0, 1.0, 0.0);
    sim.reset(x0);
    const long steps = std::lround(period / h);
    for (long k = 0; k < steps; ++k) {
      const qs::StepStatus status = sim.step(constant_rotors(a, 0.0), h);
      EXPECT_EQ(status, qs::StepStatus::kOk) << sim.last_error();
      if (status != qs::StepStatus::kOk) break;
    }
    return sim.state().attitude.angularDistance(x0.attitude);
  };
  const qs::Euler mild{0.1, M_PI / 4, 0.0}, steep{0.1, M_PI / 2 - 0.1, 0.0};
  // From (0.1, pi/4, 0) both come back (seed: "the same result").
  EXPECT_LT(run(qs::AttitudeModel::kQuaternion, mild), 1e-6);
  EXPECT_LT(run(qs::AttitudeModel::kEuler, mild), 1e-3);
  // From (0.1, pi/2 - 0.1, 0) the Euler model departs near the singularity.
  EXPECT_LT(run(qs::AttitudeModel::kQuaternion, steep), 1e-6);
  EXPECT_GT(run(qs::AttitudeModel::kEuler, steep), 0.1);
}

TEST(Model, RestsOnTheGroundWithoutSinking) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Simulator sim(a);
  const qs::Input idle = constant_rotors(a, 0.0);
  for (int k = 0; k < 10000; ++k) {
    ASSERT_EQ(sim.step(idle, 0.001), qs::StepStatus::kOk);
    ASSERT_EQ(sim.state().position.z(), 0.0);
    ASSERT_TRUE(sim.on_ground());
  }
  EXPECT_TRUE(sim.state().velocity.isZero());
  // Thrust below weight: still resting.
  const double hover = sim.model().allocation().hover_speeds(a)(0);
  run_for(sim, constant_rotors(a, 0.95 * hover), 2.0, 0.001);
  EXPECT_EQ(sim.state().position.z(), 0.0);
}

TEST(Model, DropsOntoTheGroundWithoutBouncing) {
  qs::Airframe a = shipped("hummingbird_x");
  a.ground_height = 0.5;
  qs::Simulator sim(a);
  qs::State x0 = sim.rest_state(Vector3d(0.0, 0.0, 1.5), 0.4);
  x0.velocity = Vector3d(1.0, 0.0, 0.0);
  x0.attitude = qs::quaternion_from_euler({0.2, -0.1, 0.4});
  sim.reset(x0);
  const qs::Input idle = constant_rotors(a, 0.0);
  bool landed = false;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(sim.step(idle, 0.001), qs::StepStatus::kOk);
    ASSERT_GE(sim.state().position.z(), 0.5);
    if (landed) { ASSERT_EQ(sim.state().position.z(), 0.5) << "bounced"; }
    landed = landed || sim.on_ground();
  }
  ASSERT_TRUE(landed);
  EXPECT_TRUE(sim.state().velocity.isZero());
  EXPECT_TRUE(sim.state().body_rates.isZero());
  // Settled level at its heading.
  const qs::Euler e = qs::euler_from_quaternion(sim.state().attitude);
  EXPECT_NEAR(e.phi, 0.0, 1e-12);
  EXPECT_NEAR(e.theta, 0.0, 1e-12);
  EXPECT_NEAR(e.psi, 0.4, 1e-6);
}

TEST(Model, LiftsOffWhenThrustExceedsWeight) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Simulator sim(a);
  const double hover = sim.model().allocation().hover_speeds(a)(0);
  run_for(sim, constant_rotors(a, 1.1 * hover), 2.0, 0.001);
  EXPECT_FALSE(sim.on_ground());
  EXPECT_GT(sim.state().position.z(), 0.5);
  EXPECT_GT(sim.state().world_velocity().z(), 0.0);
  // Nearly level (the 4 rotors are balanced): it goes straight up.
  EXPECT_LT(std::hypot(sim.state().position.x(), sim.state().position.y()), 1e-9);
}

TEST(Model, NonFiniteStateIsReportedAndNotPropagated) {
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Simulator sim(a, free_flight());
  sim.reset(sim.rest_state(Vector3d(0, 0, 5)));
  run_for(sim, constant_rotors(a, 0.0), 0.1, 0.001);
  const qs::State before = sim.state();
  const double t_before = sim.time();
  qs::Input bad = constant_rotors(a, 0.0);
  bad.external_force = Vector3d(std::nan(""), 0.0, 0.0);
  EXPECT_EQ(sim.step(bad, 0.001), qs::StepStatus::kNonFinite);
  EXPECT_NE(sim.last_error().find("non-finite"), std::string::npos);
  EXPECT_NE(sim.last_error().find("last good state"), std::string::npos);
  EXPECT_EQ(sim.state().position, before.position);
  EXPECT_EQ(sim.time(), t_before);
  EXPECT_TRUE(sim.state().all_finite());
  // It keeps working with good input.
  EXPECT_EQ(sim.step(constant_rotors(a, 0.0), 0.001), qs::StepStatus::kOk);
}

TEST(Model, FiniteCheckFindsNanOrInfInEveryMemberAndNotInHugeNumbers) {
  qs::State x;
  x.rotor_speeds = qs::RotorVector::Constant(4, 400.0);
  EXPECT_TRUE(x.all_finite());
  // Finite numbers whose plain sum would overflow to Inf are finite.
  qs::State huge = x;
  huge.position = Vector3d::Constant(1e308);
  huge.velocity = Vector3d::Constant(1e308);
  EXPECT_TRUE(huge.all_finite());
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (const double b : bad) {
    for (int member = 0; member < 6; ++member) {
      qs::State y = x;
      switch (member) {
        case 0: y.position.z() = b; break;
        case 1: y.velocity.y() = b; break;
        case 2: y.attitude.x() = b; break;
        case 3: y.body_rates.x() = b; break;
        case 4: y.rotor_speeds(3) = b; break;
        default: y.euler.z() = b; break;
      }
      EXPECT_FALSE(y.all_finite()) << "member " << member << " = " << b;
    }
  }
  // A step to Inf is refused like one to NaN, the last good state kept.
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Simulator sim(a, free_flight());
  sim.reset(sim.rest_state(Vector3d(0, 0, 5)));
  const qs::State before = sim.state();
  qs::Input push = constant_rotors(a, 0.0);
  push.external_force = Vector3d(0.0, 0.0, 1e308);
  EXPECT_EQ(sim.step(push, 1e10), qs::StepStatus::kNonFinite);
  EXPECT_EQ(sim.state().position, before.position);
}

TEST(Model, ExternalForceAndTorqueAreInTheWorldFrame) {
  const qs::Airframe a = shipped("hummingbird_x");
  const qs::Model model(a);
  qs::State x;
  x.rotor_speeds = qs::RotorVector::Zero(4);
  x.attitude = qs::quaternion_from_euler({0.0, 0.0, M_PI / 2});  // facing north
  qs::Input u = constant_rotors(a, 0.0);
  u.external_force = Vector3d(2.0, 0.0, a.mass * a.gravity);  // east, and weight cancelled
  // East is body -y when facing north.
  const qs::State dx = model.derivative(x, u);
  EXPECT_LT((dx.velocity - Vector3d(0.0, -2.0 / a.mass, 0.0)).norm(), 1e-12);
  u.external_torque = Vector3d(0.0, 0.0, 0.1);  // about world up = body up
  EXPECT_NEAR(model.derivative(x, u).body_rates.z(), 0.1 / a.inertia(2, 2), 1e-12);
}

TEST(Model, AFailingRotorLosesItsShareAndTipsTheBodyItsWay) {
  // Rotor 1 of the default airframe (front-right, cw) at half efficiency, the
  // others at hover: thrust falls by 1/8 of the weight, the right side and the
  // nose drop (positive roll and pitch in FLU), and its cw rotor's +z reaction
  // torque is halved, so the body yaws the other way (negative).
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Model model(a);
  const qs::RotorVector hover = qs::Allocation(a).hover_speeds(a);
  qs::State x;
  x.rotor_speeds = hover;
  qs::Input u;
  u.rotor_speed_commands = hover;
  EXPECT_LT(model.derivative(x, u).body_rates.norm(), 1e-9);
  model.set_rotor_efficiency(0, 0.5);
  EXPECT_NEAR(model.rotor_wrench(hover).thrust, a.mass * a.gravity * 7.0 / 8.0, 1e-9);
  const Vector3d omega_dot = model.derivative(x, u).body_rates;
  EXPECT_GT(omega_dot.x(), 0.0);
  EXPECT_GT(omega_dot.y(), 0.0);
  EXPECT_LT(omega_dot.z(), 0.0);
  // A dead rotor gives nothing.
  model.set_rotor_efficiency(0, 0.0);
  qs::RotorVector only_first = qs::RotorVector::Zero(4);
  only_first(0) = 500.0;
  EXPECT_EQ(model.rotor_wrench(only_first).thrust, 0.0);
}

TEST(Model, ARotorCountWithoutFixedStorageStepsTheSameFlight) {
  // Simulator::step runs 4, 6 and 8 rotors in fixed-size storage and any
  // other count in RotorVector. A fifth rotor at the centre that never
  // turns adds nothing (no thrust, torque or momentum), so the five-rotor
  // airframe, stepped in RotorVector, flies the four-rotor one's tumbling,
  // climbing flight; only the order of the sums over the rotors differs.
  const qs::Airframe a = shipped("hummingbird_x");
  qs::Airframe b = a;
  b.rotors.push_back(qs::RotorGeometry{});
  qs::validate_airframe(b);
  ASSERT_EQ(b.rotor_count(), 5);
  qs::SimulatorOptions o;
  o.ground = false;
  qs::Simulator four(a, o), five(b, o);
  qs::State x = four.rest_state(Eigen::Vector3d(0, 0, 10), 0.3);
  x.body_rates = Eigen::Vector3d(0.4, -0.2, 0.6);
  x.velocity = Eigen::Vector3d(1.0, 0.5, -0.3);
  four.reset(x);
  x.rotor_speeds.resize(5);
  x.rotor_speeds.setZero();
  five.reset(x);
  qs::Input u4;
  u4.rotor_speed_commands.resize(4);
  u4.rotor_speed_commands << 470.0, 430.0, 455.0, 440.0;
  u4.wind = Eigen::Vector3d(2.0, -1.0, 0.0);
  qs::Input u5 = u4;
  u5.rotor_speed_commands.resize(5);
  u5.rotor_speed_commands << 470.0, 430.0, 455.0, 440.0, 0.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(four.step(u4, 0.001), qs::StepStatus::kOk);
    ASSERT_EQ(five.step(u5, 0.001), qs::StepStatus::kOk);
  }
  const qs::State& p = four.state();
  const qs::State& q = five.state();
  EXPECT_GT(std::abs(p.position.z() - 10.0), 0.5);  // it went somewhere
  EXPECT_LT((p.position - q.position).norm(), 1e-9);
  EXPECT_LT((p.velocity - q.velocity).norm(), 1e-9);
  EXPECT_LT(p.attitude.angularDistance(q.attitude), 1e-9);
  EXPECT_LT((p.body_rates - q.body_rates).norm(), 1e-9);
  EXPECT_LT((p.rotor_speeds - q.rotor_speeds.head<4>()).norm(), 1e-9);
  EXPECT_EQ(q.rotor_speeds(4), 0.0);
}
