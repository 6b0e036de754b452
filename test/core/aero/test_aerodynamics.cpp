// The aerodynamic terms against closed forms written out here: one rotor's
// force and torque at a hub air speed, the whole model at a chosen state,
// the terminal speed of level flight with rotor drag, the ground-effect
// ratio, the spin-up torque at a motor step, the two motor time constants,
// and the keys.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "quadrotor_sim/core/aero/aerodynamics.hpp"
#include "quadrotor_sim/core/dynamics/attitude.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "test_util.hpp"
#include "core/aero/aero_wrench.hpp"  // private, under src/

namespace qs = quadrotor_sim;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using qs::test::frozen;
using qs::test::shipped;

namespace {

// RotorPy's Hummingbird figures (as in hummingbird_x_aero.yaml).
constexpr double k_d = 1.19e-4, k_z = 2.32e-4, k_h = 3.39e-3, k_flap = 1.0e-6;
constexpr double c_Dx = 0.5e-2, c_Dy = 0.6e-2, c_Dz = 1.0e-2;
constexpr double R_rotor = 0.1;

/// hummingbird_x with the chosen aerodynamic terms.
qs::Airframe with_aero(bool drag, bool lift, bool flap, bool parasitic, bool ground) {
  qs::Airframe a = frozen("hummingbird_x_drag_free");
  if (drag) a.aerodynamics.rotor_drag = Vector3d(k_d, k_d, k_z);
  if (lift) a.aerodynamics.translational_lift = k_h;
  if (flap) a.aerodynamics.flapping = k_flap;
  if (parasitic) a.aerodynamics.parasitic_drag = Vector3d(c_Dx, c_Dy, c_Dz);
  if (ground) a.aerodynamics.rotor_radius = R_rotor;
  return a;
}

qs::Airframe all_aero() { return with_aero(true, true, true, true, true); }

void expect_near(const Vector3d& got, const Vector3d& want, double tol, const std::string& what) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(got(k), want(k), tol * std::max(1.0, std::abs(want(k)))) << what << "(" << k << ")";
  }
}

/// r x F, written out.
Vector3d cross(const Vector3d& r, const Vector3d& F) {
  return {r.y() * F.z() - r.z() * F.y(), r.z() * F.x() - r.x() * F.z(), r.x() * F.y() - r.y() * F.x()};
}

qs::SimulatorOptions free_flight() {
  qs::SimulatorOptions o;
  o.ground = false;
  return o;
}

/// What rotor i alone adds at hub air speed v_i, height z_i and efficiency
/// eta_i: the whole wrench with every other rotor stopped (they add nothing),
/// the body level and still (every hub at v_i) and the parasitic drag, which
/// belongs to the body, taken out.
qs::BodyWrench one_rotor(const qs::AeroModel& aero, const qs::Airframe& a, int i, const Vector3d& v_i, double Omega_i,
                         double z_i, double eta_i) {
  const int n = a.rotor_count();
  qs::RotorVector Omega = qs::RotorVector::Zero(n), eta = qs::RotorVector::Zero(n);
  Omega(i) = Omega_i;
  eta(i) = eta_i;
  qs::BodyWrench w =
      aero.wrench(Matrix3d::Identity(), v_i, Vector3d::Zero(), z_i - a.rotors[i].position.z(), Omega, eta);
  w.force += v_i.norm() * a.aerodynamics.parasitic_drag.cwiseProduct(v_i);
  return w;
}

}  // namespace

TEST(Aerodynamics, OneRotorAtAHubAirSpeedGivesTheClosedFormForceAndTorque) {
  const qs::Airframe a = all_aero();
  const qs::AeroModel aero(a, true);
  const Vector3d r = a.rotors[1].position;  // front-left, (0.1202, 0.1202, 0)
  const Vector3d v_i(3.0, -2.0, 1.0);
  const double Omega = 500.0, z = 10.0, eta = 0.8;
  // By hand: H = -Omega (k_d v_x, k_d v_y, k_z v_z), translational lift
  // k_h (v_x^2 + v_y^2), the thrust k_f Omega^2 + lift scaled by the ground
  // effect 1 / (1 - (R / 4z)^2) less the k_f Omega^2 the allocation gives,
  // all times eta; the torque r x F plus eta k_flap Omega (v_y, -v_x, 0).
  const double T_0 = a.thrust_coefficient * Omega * Omega;
  const double ratio = 1.0 / (1.0 - (R_rotor / (4.0 * z)) * (R_rotor / (4.0 * z)));
  const double dT = ((T_0 + k_h * (3.0 * 3.0 + 2.0 * 2.0)) * ratio - T_0);
  const Vector3d F = eta * Vector3d(-Omega * k_d * 3.0, -Omega * k_d * -2.0, -Omega * k_z * 1.0 + dT);
  const Vector3d tau = cross(r, F) + eta * k_flap * Omega * Vector3d(-2.0, -3.0, 0.0);
  const qs::BodyWrench w = one_rotor(aero, a, 1, v_i, Omega, z, eta);
  expect_near(w.force, F, 1e-12, "force");
  expect_near(w.torque, tau, 1e-12, "torque");
  // Signs: the H-force opposes the air speed; forward air speed lifts the
  // disc's front, a nose-up moment (-y).
  EXPECT_LT(w.force.x(), 0.0);
  EXPECT_GT(w.force.y(), 0.0);
  const qs::Airframe flapping = with_aero(false, false, true, false, false);
  const qs::BodyWrench flap = one_rotor(qs::AeroModel(flapping, false), flapping, 1, Vector3d(5.0, 0.0, 0.0), Omega, z, 1.0);
  EXPECT_NEAR(flap.torque.y(), -k_flap * Omega * 5.0, 1e-18);
  EXPECT_LT(flap.torque.y(), 0.0);
  // A rotor at rest in still air adds nothing.
  const qs::Airframe most = with_aero(true, true, true, true, false);
  const qs::BodyWrench none = one_rotor(qs::AeroModel(most, false), most, 1, Vector3d::Zero(), Omega, z, 1.0);
  EXPECT_EQ(none.force, Vector3d::Zero());
  EXPECT_EQ(none.torque, Vector3d::Zero());
}

TEST(Aerodynamics, TheModelAddsEveryTermAtAChosenStateAndTheImuReadsIt) {
  const qs::Airframe on = all_aero();
  const qs::Airframe off = frozen("hummingbird_x_drag_free");
  const qs::Model model_on(on), model_off(off);
  qs::State x;
  x.position = Vector3d(1.0, -2.0, 0.4);  // in ground effect
  x.velocity = Vector3d(4.0, -1.0, 0.5);
  x.attitude = qs::quaternion_from_euler({0.2, -0.3, 0.7});
  x.body_rates = Vector3d(0.3, -0.2, 0.5);
  x.rotor_speeds.resize(4);
  x.rotor_speeds << 450.0, 470.0, 430.0, 460.0;
  qs::Input u;
  u.rotor_speed_commands = x.rotor_speeds;
  u.wind = Vector3d(1.0, 2.0, -0.5);

  // Expected, from the formulas (aerodynamics.cpp's, written out again).
  const Matrix3d R = x.attitude.toRotationMatrix();
  const Vector3d v_a = x.velocity - R.transpose() * u.wind;
  Vector3d F = Vector3d::Zero(), tau = Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vector3d r = on.rotors[i].position;
    const Vector3d v_i = v_a + cross(x.body_rates, r);
    const double Omega = x.rotor_speeds(i);
    const double z_i = x.position.z() + R(2, 0) * r.x() + R(2, 1) * r.y() + R(2, 2) * r.z();
    const double ratio = 1.0 / (1.0 - R_rotor * R_rotor / (16.0 * z_i * z_i));
    const double T_0 = on.thrust_coefficient * Omega * Omega;
    const double T = (T_0 + k_h * (v_i.x() * v_i.x() + v_i.y() * v_i.y())) * ratio;
    const Vector3d F_i(-Omega * k_d * v_i.x(), -Omega * k_d * v_i.y(), -Omega * k_z * v_i.z() + T - T_0);
    F += F_i;
    tau += cross(r, F_i) + k_flap * Omega * Vector3d(v_i.y(), -v_i.x(), 0.0);
  }
  const double speed = std::sqrt(v_a.x() * v_a.x() + v_a.y() * v_a.y() + v_a.z() * v_a.z());
  F -= speed * Vector3d(c_Dx * v_a.x(), c_Dy * v_a.y(), c_Dz * v_a.z());

  const qs::State dx_on = model_on.derivative(x, u), dx_off = model_off.derivative(x, u);
  expect_near(on.mass * (dx_on.velocity - dx_off.velocity), F, 1e-12, "force");
  expect_near(on.inertia.diagonal().cwiseProduct(dx_on.body_rates - dx_off.body_rates), tau, 1e-12, "torque");
  expect_near(on.mass * (model_on.specific_force(x, u) - model_off.specific_force(x, u)), F, 1e-12, "imu");
  // The force is not small here: the terms matter at 4 m/s.
  EXPECT_GT(F.norm(), 0.5);
}

TEST(Aerodynamics, LevelFlightWithRotorDragReachesTheClosedFormTerminalSpeed) {
  // Pitched by theta with rotor drag alone, equal rotors: in the world
  // frame m v_dot = T (s, 0, c) - 4 Omega R K R^T v - m g e_z, K = diag(k_d,
  // k_d, k_z), which settles at v = (V, 0, 0) when
  //   T = m g (k_d c^2 + k_z s^2) / (c k_d),  V = m g tan(theta) / (4 Omega k_d).
  const qs::Airframe a = with_aero(true, false, false, false, false);
  const double theta = 10.0 * M_PI / 180.0, c = std::cos(theta), s = std::sin(theta);
  const double m = a.mass, g = a.gravity;
  const double T = m * g * (k_d * c * c + k_z * s * s) / (c * k_d);
  const double Omega = std::sqrt(T / (4.0 * a.thrust_coefficient));
  const double V = m * g * std::tan(theta) / (4.0 * Omega * k_d);
  EXPECT_NEAR(V, 5.62, 0.01);  // the size of it: 5.6 m/s at 10 deg

  qs::Simulator sim(a, free_flight());
  qs::State x = sim.rest_state(Vector3d(0.0, 0.0, 100.0));
  x.attitude = qs::quaternion_from_euler({0.0, theta, 0.0});
  x.rotor_speeds = qs::RotorVector::Constant(4, Omega);
  // At the terminal state nothing accelerates.
  qs::State at_V = x;
  at_V.velocity = x.attitude.conjugate() * Vector3d(V, 0.0, 0.0);
  const qs::Input u = qs::test::constant_rotors(a, Omega);
  const qs::State dx = sim.model().derivative(at_V, u);
  EXPECT_LT(dx.velocity.norm(), 1e-12);
  EXPECT_LT(dx.body_rates.norm(), 1e-12);
  // From rest it gets there: the slowest mode is m / (4 Omega k_d) = 3.3 s.
  sim.reset(x);
  qs::test::run_for(sim, u, 60.0, 0.002);
  const Vector3d v_world = sim.state().world_velocity();
  EXPECT_NEAR(v_world.x(), V, 1e-5 * V);
  EXPECT_NEAR(v_world.y(), 0.0, 1e-9);
  EXPECT_NEAR(v_world.z(), 0.0, 1e-5);
  EXPECT_LT(sim.state().attitude.angularDistance(x.attitude), 1e-9);
}

TEST(Aerodynamics, GroundEffectIsSixteenFifteenthsAtOneRadiusAndCappedNearContact) {
  const qs::AeroModel aero(with_aero(false, false, false, false, true), true);
  EXPECT_NEAR(aero.ground_effect_ratio(R_rotor), 16.0 / 15.0, 1e-15);
  EXPECT_NEAR(aero.ground_effect_ratio(2 * R_rotor), 64.0 / 63.0, 1e-15);
  // Held at z = R/2 and below: 1 / (1 - 1/4) = 4/3, also on and under the ground.
  for (const double z : {R_rotor / 2, R_rotor / 4, 0.0, -1.0}) {
    EXPECT_NEAR(aero.ground_effect_ratio(z), 4.0 / 3.0, 1e-15) << z;
  }
  EXPECT_LT(aero.ground_effect_ratio(R_rotor / 2 + 1e-9), 4.0 / 3.0);

  // The model, level at hub height R over a ground plane at 2 m: thrust x 16/15.
  qs::Airframe a = with_aero(false, false, false, false, true);
  a.ground_height = 2.0;
  const qs::Model model(a);
  qs::State x;
  x.position = Vector3d(0.0, 0.0, 2.0 + R_rotor);
  x.rotor_speeds = qs::RotorVector::Constant(4, 450.0);
  qs::Input u = qs::test::constant_rotors(a, 450.0);
  const double T = 4 * a.thrust_coefficient * 450.0 * 450.0;
  EXPECT_NEAR(model.specific_force(x, u).z() * a.mass, T * 16.0 / 15.0, 1e-12 * T);
  // Rolled right (+x) near the ground: the right hubs are lower and lift
  // more, which rolls it back (-x).
  x.attitude = qs::quaternion_from_euler({0.2, 0.0, 0.0});
  EXPECT_LT(model.derivative(x, u).body_rates.x(), -1.0);
  // Without the ground plane there is no ground effect.
  qs::Simulator no_ground(a, free_flight());
  no_ground.reset(x);
  EXPECT_EQ(no_ground.specific_force(u).z() * a.mass,
            qs::Simulator(frozen("hummingbird_x_drag_free"), free_flight()).model().specific_force(x, u).z() * a.mass);
}

TEST(Aerodynamics, SpinUpTorqueAtAMotorStepIsJrTimesTheRotorsAcceleration) {
  qs::Airframe a = frozen("hummingbird_x_drag_free");
  a.spin_up_torque = true;
  const qs::Model model(a), model_off(frozen("hummingbird_x_drag_free"));
  qs::State x;
  x.rotor_speeds = model.allocation().hover_speeds(a);
  qs::Input u;
  u.rotor_speed_commands = x.rotor_speeds;
  u.rotor_speed_commands(0) += 100.0;  // rotors 1 and 3, both cw (s = -1)
  u.rotor_speed_commands(2) += 100.0;
  // -J_r sum_i s_i Omega_dot_i with Omega_dot = 100 / tau_m on the two cw
  // rotors: +2 J_r 100 / tau_m = 0.1227 N m about +z at once.
  const double expected = 2.0 * a.rotor_inertia * 100.0 / a.time_constant;
  EXPECT_NEAR(expected, 0.1227, 1e-4);
  const double Izz = a.inertia(2, 2);
  EXPECT_NEAR(model.derivative(x, u).body_rates.z() * Izz, expected, 1e-12);
  EXPECT_NEAR(model_off.derivative(x, u).body_rates.z() * Izz, 0.0, 1e-12);
  // About 4.5 times the drag-torque change the new speeds bring later.
  const double Omega = x.rotor_speeds(0);
  const double drag_change = 2.0 * a.torque_coefficient * ((Omega + 100) * (Omega + 100) - Omega * Omega);
  EXPECT_NEAR(expected / drag_change, 4.46, 0.01);
}

TEST(Aerodynamics, SpinUpAndSpinDownFollowTheirOwnTimeConstants) {
  qs::Airframe a = frozen("hummingbird_x_drag_free");
  a.time_constant_down = 0.025;
  const double tau_up = a.time_constant, tau_down = a.time_constant_down;
  qs::SimulatorOptions o = free_flight();
  o.model.attitude_only = true;
  qs::Simulator sim(a, o), symmetric(frozen("hummingbird_x_drag_free"), o);
  qs::State x = sim.rest_state(Vector3d::Zero());
  x.rotor_speeds = qs::RotorVector::Constant(4, 400.0);
  x.rotor_speeds(0) = 300.0;
  x.rotor_speeds(1) = 500.0;
  sim.reset(x);
  symmetric.reset(x);
  const qs::Input u = qs::test::constant_rotors(a, 400.0);
  const double h = 1e-4;
  for (int k = 1; k <= 1000; ++k) {
    ASSERT_EQ(sim.step(u, h), qs::StepStatus::kOk);
    ASSERT_EQ(symmetric.step(u, h), qs::StepStatus::kOk);
    const double t = k * h;
    // Omega(t) = Omega_cmd + (Omega_0 - Omega_cmd) exp(-t / tau).
    ASSERT_NEAR(sim.state().rotor_speeds(0), 400.0 - 100.0 * std::exp(-t / tau_up), 1e-7) << t;
    ASSERT_NEAR(sim.state().rotor_speeds(1), 400.0 + 100.0 * std::exp(-t / tau_down), 1e-7) << t;
    ASSERT_NEAR(symmetric.state().rotor_speeds(1), 400.0 + 100.0 * std::exp(-t / tau_up), 1e-7) << t;
    ASSERT_EQ(sim.state().rotor_speeds(2), 400.0);
  }
}

TEST(Aerodynamics, WithEveryTermOffTheFlightIsBitIdentical) {
  // Zero coefficients, an empty section and no section fly the same bits
  // (the trajectory tests of test_model and test_integrator hold the rest).
  const std::string base = std::string(QS_TEST_AIRFRAME_DIR) + "/hummingbird_x_drag_free.yaml";
  const std::string text = qs::read_text_file<qs::AirframeError>(base, "airframe");
  const qs::Airframe absent = qs::parse_airframe(text, "absent");
  const qs::Airframe empty = qs::parse_airframe(text + "aerodynamics: {}\n", "empty");
  const qs::Airframe zeros = qs::parse_airframe(
      text + "aerodynamics: {rotor_drag: [0, 0, 0], translational_lift: 0, flapping: 0, "
             "parasitic_drag: [0, 0, 0]}\n",
      "zeros");
  EXPECT_FALSE(qs::Model(zeros).aerodynamics().active());
  qs::Simulator a(absent, free_flight()), b(empty, free_flight()), c(zeros, free_flight());
  qs::Input u = qs::test::constant_rotors(absent, 470.0);
  u.rotor_speed_commands(0) = 480.0;
  u.wind = Vector3d(2.0, -1.0, 0.3);
  for (qs::Simulator* sim : {&a, &b, &c}) {
    qs::State x = sim->rest_state(Vector3d(0, 0, 1));
    x.velocity = Vector3d(3.0, 1.0, -0.5);
    x.body_rates = Vector3d(0.4, -0.1, 0.2);
    sim->reset(x);
  }
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(a.step(u, 0.001), qs::StepStatus::kOk);
    ASSERT_EQ(b.step(u, 0.001), qs::StepStatus::kOk);
    ASSERT_EQ(c.step(u, 0.001), qs::StepStatus::kOk);
  }
  for (const qs::Simulator* sim : {&b, &c}) {
    EXPECT_EQ(sim->state().position, a.state().position);
    EXPECT_EQ(sim->state().velocity, a.state().velocity);
    EXPECT_EQ(sim->state().attitude.coeffs(), a.state().attitude.coeffs());
    EXPECT_EQ(sim->state().body_rates, a.state().body_rates);
    EXPECT_EQ(sim->state().rotor_speeds, a.state().rotor_speeds);
  }
}

TEST(Aerodynamics, ThePlainPathAndTheExtendedPathAgreeWhereNoTermIsOn) {
  // Model::derivative_as<Rotors, false> leaves the extended terms out of
  // the code; with none of them set it must give the extended path's bits.
  const qs::Airframe a = frozen("hummingbird_x_drag_free");
  const qs::Model model(a);
  EXPECT_FALSE(model.extended());
  using Rotors = Eigen::Matrix<double, 4, 1>;
  qs::BasicState<Rotors> x;
  x.position = Vector3d(0.3, -0.2, 0.4);
  x.velocity = Vector3d(3.0, 1.0, -0.5);
  x.attitude = qs::quaternion_from_euler({0.2, -0.1, 0.7});
  x.body_rates = Vector3d(0.4, -0.1, 0.2);
  x.rotor_speeds = Rotors(450.0, 470.0, 430.0, 460.0);
  qs::Input in = qs::test::constant_rotors(a, 480.0);
  in.wind = Vector3d(2.0, -1.0, 0.3);
  const Rotors Omega_cmd(480.0, 400.0, 480.0, 500.0);
  const qs::StageInput<Rotors> u(in, Omega_cmd);
  qs::BasicState<Rotors> plain, extended;
  model.derivative_as<Rotors, false>(x, u, plain);
  model.derivative_as<Rotors, true>(x, u, extended);
  EXPECT_EQ(plain.position, extended.position);
  EXPECT_EQ(plain.velocity, extended.velocity);
  EXPECT_EQ(plain.attitude.coeffs(), extended.attitude.coeffs());
  EXPECT_EQ(plain.body_rates, extended.body_rates);
  EXPECT_EQ(plain.rotor_speeds, extended.rotor_speeds);
  // Each extended key alone selects the extended path, and the ground
  // effect only over a ground plane.
  qs::Airframe spin_up = a, slow_down = a, ground = a;
  spin_up.spin_up_torque = true;
  slow_down.time_constant_down = 0.025;
  ground.aerodynamics.rotor_radius = R_rotor;
  EXPECT_TRUE(qs::Model(spin_up).extended());
  EXPECT_TRUE(qs::Model(slow_down).extended());
  qs::Model over_ground(ground);
  EXPECT_TRUE(over_ground.extended());
  over_ground.set_ground_plane(false);
  EXPECT_FALSE(over_ground.extended());
  EXPECT_TRUE(qs::Model(shipped("hummingbird_x_aero")).extended());
}

TEST(Aerodynamics, TheAeroAirframeHasEveryTermOnOverTheDefaultOne) {
  const qs::Airframe x = frozen("hummingbird_x_drag_free"), aero = shipped("hummingbird_x_aero");
  EXPECT_EQ(aero.mass, x.mass);
  EXPECT_EQ(aero.inertia, x.inertia);
  EXPECT_EQ(aero.thrust_coefficient, x.thrust_coefficient);
  EXPECT_EQ(aero.time_constant, x.time_constant);
  EXPECT_EQ(aero.rotor_inertia, x.rotor_inertia);
  EXPECT_EQ(aero.aerodynamics.rotor_drag, Vector3d(k_d, k_d, k_z));
  EXPECT_EQ(aero.aerodynamics.translational_lift, k_h);
  EXPECT_EQ(aero.aerodynamics.flapping, k_flap);
  EXPECT_EQ(aero.aerodynamics.parasitic_drag, Vector3d(0.5e-2, 0.5e-2, 1.0e-2));
  EXPECT_EQ(aero.aerodynamics.rotor_radius, 0.1);
  EXPECT_EQ(aero.time_constant_down, 0.025);
  EXPECT_TRUE(aero.spin_up_torque);
  EXPECT_TRUE(qs::Model(aero).aerodynamics().active());
  EXPECT_FALSE(qs::Model(x).aerodynamics().active());
  EXPECT_EQ(x.time_constant_down, 0.0);
  EXPECT_FALSE(x.spin_up_torque);
}

TEST(Aerodynamics, BadKeysAreRefusedNamingTheKey) {
  const std::string text =
      qs::read_text_file<qs::AirframeError>(std::string(QS_TEST_AIRFRAME_DIR) + "/hummingbird_x_drag_free.yaml", "airframe");
  const auto error_of = [&](const std::string& extra, const std::string& rotors_extra = "") {
    std::string yaml = text;
    if (!rotors_extra.empty()) {
      const std::string at = "  time_constant: 0.0125";
      yaml.replace(yaml.find(at), at.size(), at + "\n" + rotors_extra);
    }
    try {
      qs::parse_airframe(yaml + extra, "test.yaml");
    } catch (const qs::AirframeError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::pair<std::string, std::string> cases[] = {
      {"aerodynamics: {rotor_darg: [1, 1, 1]}",
       "test.yaml: key 'aerodynamics.rotor_darg': unknown key; did you mean 'rotor_drag'?"},
      {"aerodynamics: {rotor_drag: [1.0e-4, -1.0e-4, 1.0e-4]}",
       "test.yaml: key 'aerodynamics.rotor_drag': must be >= 0, got -0.0001"},
      {"aerodynamics: {rotor_drag: [1.0e-4, 1.0e-4]}",
       "test.yaml: key 'aerodynamics.rotor_drag': expected 3 numbers, got 2"},
      {"aerodynamics: {translational_lift: -1}", "test.yaml: key 'aerodynamics.translational_lift': must be >= 0, got -1"},
      {"aerodynamics: {flapping: fast}", "test.yaml: key 'aerodynamics.flapping': expected a number, got 'fast'"},
      {"aerodynamics: {parasitic_drag: [0, 0, -1]}", "test.yaml: key 'aerodynamics.parasitic_drag': must be >= 0, got -1"},
      {"aerodynamics: {ground_effect: {rotor_radius: 0}}",
       "test.yaml: key 'aerodynamics.ground_effect.rotor_radius': must be > 0, got 0"},
      {"aerodynamics: {ground_effect: {rotor_radus: 0.1}}",
       "test.yaml: key 'aerodynamics.ground_effect.rotor_radus': unknown key; did you mean 'rotor_radius'?"},
      {"aerodynamics: {ground_effect: 0.1}", "test.yaml: key 'aerodynamics.ground_effect': expected a mapping"},
      {"aerodynamics: [1, 2]", "test.yaml: key 'aerodynamics': expected a mapping"},
      {"aerodinamics: {flapping: 1.0e-6}", "test.yaml: key 'aerodinamics': unknown key; did you mean 'aerodynamics'?"},
  };
  for (const auto& [extra, message] : cases) {
    const std::string got = error_of(extra + "\n");
    EXPECT_NE(got.find(message), std::string::npos) << extra << " -> " << got;
  }
  const std::pair<std::string, std::string> rotor_cases[] = {
      {"  time_constant_down: 0", "test.yaml: key 'rotors.time_constant_down': must be > 0, got 0"},
      {"  time_constant_dwn: 0.025", "test.yaml: key 'rotors.time_constant_dwn': unknown key; did you mean 'time_constant_down'?"},
      {"  spin_up_torque: maybe", "test.yaml: key 'rotors.spin_up_torque': expected true or false"},
      {"  spin_up_torqe: true", "test.yaml: key 'rotors.spin_up_torqe': unknown key; did you mean 'spin_up_torque'?"},
  };
  for (const auto& [extra, message] : rotor_cases) {
    const std::string got = error_of("", extra);
    EXPECT_NE(got.find(message), std::string::npos) << extra << " -> " << got;
  }
  // Airframes built in code are checked too.
  qs::Airframe a = frozen("hummingbird_x_drag_free");
  a.aerodynamics.flapping = -1.0;
  EXPECT_THROW(qs::validate_airframe(a), qs::AirframeError);
}

/// The wrench with the rotor count known at compile time, for 4 and 6.
/// The attitude given as the up axis scaled by n_up (a stage's non-unit
/// quaternion has n_up = |q|^2).
qs::BodyWrench fixed_count_wrench(const qs::AeroModel& aero, int n, const Matrix3d& R, double n_up,
                                  const Vector3d& v_a, const Vector3d& omega, double z, const qs::RotorVector& Omega,
                                  const qs::RotorVector& eta) {
  const Vector3d up_n = n_up * R.row(2).transpose();
  if (n == 4) return aero.wrench<4>(up_n, n_up, v_a, omega, z, Omega.data(), eta.data());
  return aero.wrench<6>(up_n, n_up, v_a, omega, z, Omega.data(), eta.data());
}

// The whole-vehicle wrench works on arrays over the rotors, with the terms
// in r_i,z left out when every hub is in the x-y plane; it must equal the
// rotors taken one at a time, each at its own hub air speed v_a + omega x
// r_i and height z + e_up . r_i (one_rotor, held to the closed forms above),
// plus the parasitic drag,
// at any state, for every set of terms on, for hubs in the plane and off
// it, for four and six rotors, with the rotor count known at compile time
// and not (that one given the up axis scaled by 1, 1.3 and 1.6).
TEST(Aerodynamics, TheSummedWrenchEqualsTheRotorsOneByOne) {
  for (int terms = 1; terms < 32; ++terms) {
    for (const int n : {4, 6}) {
      for (const bool planar : {true, false}) {
        qs::Airframe a = with_aero(terms & 1, terms & 2, terms & 4, terms & 8, terms & 16);
        if (n == 6) {
          // A hexarotor: hubs every 60 deg at 0.17 m, spins alternating.
          a.rotors.clear();
          for (int i = 0; i < 6; ++i) {
            const double angle = M_PI / 6.0 + i * M_PI / 3.0;
            qs::RotorGeometry g;
            g.position = 0.17 * Vector3d(std::cos(angle), std::sin(angle), 0.0);
            g.spin = i % 2 == 0 ? qs::Spin::kCcw : qs::Spin::kCw;
            a.rotors.push_back(g);
          }
        }
        if (!planar) {
          a.rotors[0].position.z() = 0.03;
          a.rotors[2].position.z() = -0.02;
        }
        const qs::AeroModel aero(a, true);
        for (int trial = 0; trial < 3; ++trial) {
          const Vector3d v_a(1.5 - trial, 0.7 * trial - 1.0, 0.3 * trial + 0.2);
          const Vector3d omega(0.4 * trial - 0.9, 1.1 - 0.5 * trial, 0.6);
          const Matrix3d R = Eigen::AngleAxisd(0.3 * trial + 0.1, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
          const double z = 0.05 + 0.1 * trial;
          qs::RotorVector Omega(n), eta(n);
          for (int i = 0; i < n; ++i) {
            Omega(i) = 400.0 + 15.0 * i + 10.0 * trial;
            eta(i) = i % 3 == 1 ? 0.8 : 1.0;
          }
          qs::BodyWrench want;
          for (int i = 0; i < n; ++i) {
            const Vector3d r_i = a.rotors[i].position;
            const Vector3d v_i = v_a + omega.cross(r_i);
            const qs::BodyWrench w = one_rotor(aero, a, i, v_i, Omega(i), z + R.row(2).dot(r_i), eta(i));
            want.force += w.force;
            want.torque += w.torque;
          }
          want.force -= v_a.norm() * a.aerodynamics.parasitic_drag.cwiseProduct(v_a);
          const std::string at = "terms " + std::to_string(terms) + ", " + std::to_string(n) + " rotors, " +
                                 (planar ? "planar" : "hubs off the plane") + ", trial " + std::to_string(trial);
          const qs::BodyWrench got = aero.wrench(R, v_a, omega, z, Omega, eta);
          expect_near(got.force, want.force, 1e-12, "force, " + at);
          expect_near(got.torque, want.torque, 1e-12, "torque, " + at);
          const qs::BodyWrench fixed = fixed_count_wrench(aero, n, R, 1.0 + 0.3 * trial, v_a, omega, z, Omega, eta);
          expect_near(fixed.force, want.force, 1e-12, "force, fixed count, " + at);
          expect_near(fixed.torque, want.torque, 1e-12, "torque, fixed count, " + at);
          EXPECT_GT(want.force.norm() + want.torque.norm(), 1e-6) << at;
        }
      }
    }
  }
}
