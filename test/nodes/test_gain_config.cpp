// The controller's values in dynamic_reconfigure: one parameter per value of
// controller.yaml, with the file's names, units and ranges, so that values
// pushed at start-up come back unchanged whatever they are.
#include <gtest/gtest.h>

#include <dynamic_reconfigure/config_tools.h>

#include <cmath>
#include <string>

#include "quadrotor_sim/core/dynamics/attitude.hpp"
#include "quadrotor_sim/nodes/controller/gain_config.hpp"

namespace qs = quadrotor_sim;

namespace {

qs::ControllerParams shipped_params() {
  return qs::load_controller_params(std::string(QS_CONFIG_DIR) + "/controller.yaml");
}

/// Every value of the table, each different and inside its range.
qs::ControllerParams asymmetric() {
  qs::ControllerParams p = shipped_params();
  p.gravity_feedforward = false;
  int count = 0;
  for (const qs::ControllerKey& k : qs::controller_keys()) {
    if (k.axes != qs::ControllerKey::Axes::FLAG) count += k.size();
  }
  // Value n of `count` at the fraction 0.1 + 0.8 n / count of its range.
  int n = 0;
  for (const qs::ControllerKey& k : qs::controller_keys()) {
    if (k.axes == qs::ControllerKey::Axes::FLAG) continue;
    double* values = k.numbers(p);
    for (int i = 0; i < k.size(); ++i, ++n) {
      values[i] = k.scale * (k.lo + (k.hi - k.lo) * (0.1 + 0.8 * n / count));
    }
  }
  return p;
}

double value_of(const dynamic_reconfigure::Config& msg, const std::string& name) {
  double x = std::nan("");
  EXPECT_TRUE(dynamic_reconfigure::ConfigTools::getParameter(msg, name, x)) << name;
  return x;
}

}  // namespace

TEST(GainConfig, AsymmetricGainsSurviveTheRoundTrip) {
  qs::ControllerParams p = shipped_params();
  p.velocity.kp = Eigen::Vector3d(3.0, 3.5, 4.0);
  p.rate.kp = Eigen::Vector3d(20.0, 25.0, 8.0);
  p.attitude_p = Eigen::Vector3d(8.0, 9.0, 3.0);
  p.max_rate = Eigen::Vector3d(220.0, 200.0, 120.0) * qs::kRadPerDeg;
  const qs::ControllerConfig c = qs::config_from_params(p);
  EXPECT_DOUBLE_EQ(c.velocity_p_x, 3.0);
  EXPECT_DOUBLE_EQ(c.velocity_p_y, 3.5);
  EXPECT_DOUBLE_EQ(c.rate_p_roll, 20.0);
  EXPECT_DOUBLE_EQ(c.rate_p_pitch, 25.0);
  EXPECT_DOUBLE_EQ(c.attitude_p_pitch, 9.0);
  EXPECT_DOUBLE_EQ(c.limits_max_rate_deg_pitch, 200.0);
  const qs::ControllerParams back = qs::params_from_config(c, qs::ControllerParams{});
  EXPECT_EQ(back.velocity.kp, p.velocity.kp);
  EXPECT_EQ(back.rate.kp, p.rate.kp);
  EXPECT_EQ(back.attitude_p, p.attitude_p);
  EXPECT_TRUE(back.max_rate.isApprox(p.max_rate, 1e-12));
}

TEST(GainConfig, EveryValueSurvivesTheRoundTripAndTheClamp) {
  const qs::ControllerParams p = asymmetric();
  qs::ControllerConfig c = qs::config_from_params(p);
  c.__clamp__();  // what the server does to every config it is given
  qs::ControllerParams back = qs::params_from_config(c, qs::ControllerParams{});
  EXPECT_EQ(back.gravity_feedforward, p.gravity_feedforward);
  qs::ControllerParams expected = p;
  for (const qs::ControllerKey& k : qs::controller_keys()) {
    if (k.axes == qs::ControllerKey::Axes::FLAG) continue;
    for (int i = 0; i < k.size(); ++i) {
      EXPECT_NEAR(k.numbers(back)[i], k.numbers(expected)[i], 1e-12 * std::abs(k.numbers(expected)[i]))
          << k.parameter_name(i);
    }
  }
}

TEST(GainConfig, NamesRangesAndDefaultsAreThoseOfTheFile) {
  dynamic_reconfigure::Config min, max, dflt;
  qs::ControllerConfig::__getMin__().__toMessage__(min);
  qs::ControllerConfig::__getMax__().__toMessage__(max);
  qs::ControllerConfig::__getDefault__().__toMessage__(dflt);
  dynamic_reconfigure::Config shipped;
  qs::config_from_params(shipped_params()).__toMessage__(shipped);
  std::size_t count = 0;
  for (const qs::ControllerKey& k : qs::controller_keys()) {
    if (k.axes == qs::ControllerKey::Axes::FLAG) {
      ++count;
      continue;
    }
    for (int i = 0; i < k.size(); ++i, ++count) {
      const std::string name = k.parameter_name(i);
      EXPECT_EQ(value_of(min, name), k.lo) << name;
      EXPECT_EQ(value_of(max, name), k.hi) << name;
      EXPECT_NEAR(value_of(dflt, name), value_of(shipped, name), 1e-9) << name;
    }
  }
  EXPECT_EQ(count, min.doubles.size() + min.bools.size());
  EXPECT_EQ(qs::controller_keys().at(1).key, std::string("velocity.p"));
  EXPECT_EQ(qs::controller_keys().at(1).parameter_name(1), "velocity_p_y");
  EXPECT_EQ(qs::controller_keys().back().parameter_name(0), "gravity_feedforward");
}

TEST(GainConfig, AnOpenBoundFromDynamicReconfigureIsRefused) {
  qs::ControllerConfig c = qs::config_from_params(shipped_params());
  c.limits_max_tilt_deg = 90.0;  // the end of its slider
  try {
    qs::validate_controller_params(qs::params_from_config(c, shipped_params()), "dynamic_reconfigure");
    FAIL() << "expected a ControllerParamsError";
  } catch (const qs::ControllerParamsError& e) {
    EXPECT_NE(std::string(e.what()).find("dynamic_reconfigure: key 'limits.max_tilt_deg': must be below 90"),
              std::string::npos)
        << e.what();
  }
}
