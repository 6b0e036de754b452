// RK4: the textbook order on a scalar ODE and on the full model, and the
// quaternion norm over a million steps.
#include <gtest/gtest.h>

#include <cmath>

#include "quadrotor_sim/core/dynamics/integrator.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"
#include "test_util.hpp"
#include "core/dynamics/state_sums.hpp"  // private, under src/

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

namespace {

// A tumbling, climbing, drifting flight: unequal rotors, drag, wind, no ground.
qs::State tumble(double h, double duration) {
  qs::Airframe a = qs::test::shipped("hummingbird_x");
  a.drag_linear = Vector3d(0.1, 0.1, 0.2);
  a.drag_quadratic = Vector3d(0.02, 0.02, 0.04);
  qs::SimulatorOptions o;
  o.ground = false;
  qs::Simulator sim(a, o);
  qs::State x0 = sim.rest_state(Vector3d(0, 0, 10), 0.2);
  x0.body_rates = Vector3d(0.5, -0.3, 0.8);
  x0.velocity = Vector3d(1.0, 0.5, -0.2);
  sim.reset(x0);
  qs::Input u;
  u.rotor_speed_commands.resize(4);
  u.rotor_speed_commands << 470.0, 430.0, 455.0, 440.0;
  u.wind = Vector3d(2.0, -1.0, 0.0);
  qs::test::run_for(sim, u, duration, h);
  return sim.state();
}

double distance(const qs::State& a, const qs::State& b) {
  return (a.position - b.position).norm() + (a.velocity - b.velocity).norm() +
         a.attitude.angularDistance(b.attitude) + (a.body_rates - b.body_rates).norm();
}

}  // namespace

TEST(Integrator, Rk4IsFourthOrderOnAScalarOde) {
  // x' = -x + sin(t), x(0) = 1: x(t) = 1.5 e^-t + (sin t - cos t) / 2.
  auto f = [](const Eigen::Matrix<double, 1, 1>& x, double t) {
    return Eigen::Matrix<double, 1, 1>(-x(0) + std::sin(t));
  };
  auto error = [&](double h) {
    Eigen::Matrix<double, 1, 1> x(1.0);
    double t = 0.0;
    const int n = static_cast<int>(std::lround(2.0 / h));
    for (int k = 0; k < n; ++k, t = k * h) x = qs::rk4_step(x, t, h, f);
    return std::abs(x(0) - (1.5 * std::exp(-2.0) + (std::sin(2.0) - std::cos(2.0)) / 2));
  };
  // The ratio tends to 2^4 = 16 as h -> 0 (15.5 at this h; 13.5 at h = 0.05).
  const double ratio = error(0.0125) / error(0.00625);
  EXPECT_GT(ratio, 14.5);
  EXPECT_LT(ratio, 17.0);
}

TEST(Integrator, FullModelErrorFallsSixteenfoldWhenTheStepHalves) {
  const double duration = 2.0;
  // Steps well inside the motor time constant (12.5 ms), where the error is
  // in its asymptotic regime.
  const qs::State reference = tumble(0.00025, duration);
  const double e1 = distance(tumble(0.004, duration), reference);
  const double e2 = distance(tumble(0.002, duration), reference);
  ASSERT_GT(e2, 0.0);
  const double ratio = e1 / e2;
  EXPECT_GT(ratio, 13.0) << e1 << " " << e2;
  EXPECT_LT(ratio, 19.0) << e1 << " " << e2;
}

TEST(Integrator, QuaternionStaysUnitOverAMillionSteps) {
  const qs::State x = tumble(0.001, 1000.0);  // 10^6 steps
  EXPECT_NEAR(x.attitude.norm(), 1.0, 1e-12);
  EXPECT_TRUE(x.all_finite());
}

TEST(Integrator, TheOnePassFinalSumGivesTheBitsOfTheFourPasses) {
  // rk4_step with a sum that also takes the four k_i at once (as the
  // simulator's does) against the same sum taken four times: every member
  // bit for bit, in both attitude models (the quaternion model integrates
  // the quaternion, the Euler model the Euler angles).
  for (const qs::AttitudeModel attitude : {qs::AttitudeModel::kQuaternion, qs::AttitudeModel::kEuler}) {
    SCOPED_TRACE(attitude == qs::AttitudeModel::kEuler ? "Euler" : "quaternion");
    qs::Airframe a = qs::test::shipped("hummingbird_x");
    a.drag_linear = Vector3d(0.1, 0.1, 0.2);
    qs::ModelOptions options;
    options.attitude_model = attitude;
    const qs::Model model(a, options);
    qs::State x = qs::State();
    x.position = Vector3d(0.3, -1.7, 10.1);
    x.velocity = Vector3d(1.1, 0.45, -0.2);
    x.attitude = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
    x.body_rates = Vector3d(0.5, -0.3, 0.8);
    x.rotor_speeds.resize(4);
    x.rotor_speeds << 470.0, 430.0, 455.0, 440.0;
    x.euler = Vector3d(0.1, -0.2, 0.3);
    qs::Input in;
    in.rotor_speed_commands.resize(4);
    in.rotor_speed_commands << 600.0, 300.0, 500.0, 350.0;
    in.wind = Vector3d(2.0, -1.0, 0.5);
    const auto f = [&](const qs::State& s, double) { return model.derivative(s, in); };
    struct FourPasses {
      void operator()(const qs::State& s, const qs::State& k, double h, qs::State& y) const {
        qs::scaled_sum(s, k, h, y);
      }
    };
    struct OnePass : FourPasses {
      int* calls;
      using FourPasses::operator();
      void operator()(const qs::State& s, const qs::State& k1, const qs::State& k2, const qs::State& k3,
                      const qs::State& k4, double h, qs::State& y) const {
        ++*calls;
        qs::rk4_sum(s, k1, k2, k3, k4, h, y);
      }
    };
    int one_pass_calls = 0;
    const OnePass one_pass{{}, &one_pass_calls};
    qs::State four = x, one = x;
    for (int k = 0; k < 200; ++k) {
      four = qs::rk4_step(four, k * 0.003, 0.003, f, FourPasses{});
      one = qs::rk4_step(one, k * 0.003, 0.003, f, one_pass);
    }
    EXPECT_EQ(one_pass_calls, 200);  // rk4_step took the one-pass sum
    EXPECT_EQ(one.position, four.position);
    EXPECT_EQ(one.velocity, four.velocity);
    EXPECT_EQ(one.attitude.coeffs(), four.attitude.coeffs());
    EXPECT_EQ(one.body_rates, four.body_rates);
    EXPECT_EQ(one.rotor_speeds, four.rotor_speeds);
    EXPECT_EQ(one.euler, four.euler);
    EXPECT_GT((one.position - x.position).norm(), 0.5);  // it flew
    EXPECT_GT(attitude == qs::AttitudeModel::kEuler ? (one.euler - x.euler).norm()
                                                     : one.attitude.angularDistance(x.attitude),
              0.5);  // and turned
    // And the one pass is the textbook sum, x + h/6 (k1 + 2 k2 + 2 k3 + k4),
    // for each member.
    const qs::State k1 = f(x, 0.0);
    qs::State y;
    qs::scaled_sum(x, k1, 0.0015, y);
    const qs::State k2 = f(y, 0.0);
    qs::scaled_sum(x, k2, 0.0015, y);
    const qs::State k3 = f(y, 0.0);
    qs::scaled_sum(x, k3, 0.003, y);
    const qs::State k4 = f(y, 0.0);
    const qs::State next = qs::rk4_step(x, 0.0, 0.003, f, one_pass);
    const auto textbook = [&](auto member) {
      return (member(x) + 0.003 / 6 * (member(k1) + 2 * member(k2) + 2 * member(k3) + member(k4))).eval();
    };
    EXPECT_NEAR((next.position - textbook([](const qs::State& s) { return s.position; })).norm(), 0.0, 1e-14);
    EXPECT_NEAR((next.velocity - textbook([](const qs::State& s) { return s.velocity; })).norm(), 0.0, 1e-15);
    EXPECT_NEAR((next.attitude.coeffs() - textbook([](const qs::State& s) { return s.attitude.coeffs(); })).norm(),
                0.0, 1e-15);
    EXPECT_NEAR((next.body_rates - textbook([](const qs::State& s) { return s.body_rates; })).norm(), 0.0, 1e-15);
    EXPECT_NEAR((next.rotor_speeds - textbook([](const qs::State& s) { return s.rotor_speeds; })).norm(), 0.0,
                1e-12);
    EXPECT_NEAR((next.euler - textbook([](const qs::State& s) { return s.euler; })).norm(), 0.0, 1e-15);
  }
}
