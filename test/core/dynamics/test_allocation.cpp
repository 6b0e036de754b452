// The allocation matrix from geometry: each rotor's torque signs, agreement
// with the seeds' own matrices for their layouts, the inverse, hover.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadrotor_sim/core/dynamics/allocation.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using qs::test::shipped;

TEST(Allocation, EachRotorAloneGivesTheTorqueItsPositionAndSpinImply) {
  for (const char* name : qs::test::kShippedAirframes) {
    const qs::Airframe a = shipped(name);
    const qs::Model model(a, {qs::AttitudeModel::kQuaternion, true});
    for (int i = 0; i < a.rotor_count(); ++i) {
      // Spin rotor i alone and look at the body's angular acceleration.
      qs::State x;
      x.rotor_speeds = qs::RotorVector::Zero(a.rotor_count());
      x.rotor_speeds(i) = 400.0;
      qs::Input u;
      u.rotor_speed_commands = x.rotor_speeds;
      const Eigen::Vector3d omega_dot = model.derivative(x, u).body_rates;
      const Eigen::Vector3d& r = a.rotors[i].position;
      // A rotor on the left (+y) lifts the left side: roll about +x goes
      // left side up, so positive. A rotor in front (+x) lifts the nose:
      // negative pitch about +y (which points left). A ccw rotor (seen from
      // above) pushes the body cw: negative yaw.
      EXPECT_EQ(omega_dot.x() > 0, r.y() > 0) << name << " rotor " << i + 1;
      EXPECT_EQ(omega_dot.y() < 0, r.x() > 0) << name << " rotor " << i + 1;
      EXPECT_EQ(omega_dot.z() < 0, a.rotors[i].spin == qs::Spin::kCcw) << name << " rotor " << i + 1;
      EXPECT_GT(std::abs(omega_dot.z()), 0.0);
    }
  }
}

TEST(Allocation, Seed001LayoutReproducesEquation13) {
  // tau = [b l sin(a) (-O1^2 + O2^2 + O3^2 - O4^2),
  //        b l cos(a) (-O1^2 - O2^2 + O3^2 + O4^2),
  //        k (O1^2 - O2^2 + O3^2 - O4^2)]           (seed 001 eq. 13)
  const qs::Airframe a = shipped("seed001");
  const qs::Allocation alloc(a);
  const double b = 2.980e-6, k = 1.140e-7, l = 0.225, alpha = M_PI / 4;
  Eigen::Matrix4d expected;
  expected << b, b, b, b,
              -b * l * std::sin(alpha), b * l * std::sin(alpha), b * l * std::sin(alpha), -b * l * std::sin(alpha),
              -b * l * std::cos(alpha), -b * l * std::cos(alpha), b * l * std::cos(alpha), b * l * std::cos(alpha),
              k, -k, k, -k;
  // The file stores l cos(alpha) to 4 digits (0.1591 m).
  EXPECT_LT((alloc.matrix() - expected).cwiseAbs().maxCoeff(), b * 1e-4);
}

TEST(Allocation, Seed003LayoutReproducesItsMixingMatrix) {
  // [F_T, tau_phi, tau_theta, tau_psi] = T [F1..F4], F_i = b_p O_i^2,
  // tau_i = d_p O_i^2, A = d_p / b_p (seed 003).
  const qs::Airframe a = shipped("seed003");
  const qs::Allocation alloc(a);
  const double b_p = a.thrust_coefficient, d_p = a.torque_coefficient;
  const double c = 0.17 / std::sqrt(2.0), A = d_p / b_p;
  Eigen::Matrix4d T;
  T << 1, 1, 1, 1,
       c, -c, -c, c,
       -c, -c, c, c,
       A, -A, A, -A;
  EXPECT_LT((alloc.matrix() - T * b_p).cwiseAbs().maxCoeff(), b_p * 1e-4);
}

TEST(Allocation, HummingbirdPlusIsTheMatrixRotorSsControllersAssume) {
  // RotorS's controllers build their allocation from hummingbird.yaml's
  // rotor_configuration: rotor i at `angle` on an arm l, `direction` +1 ccw
  // and -1 cw; rows roll sin(angle) l k_f, pitch -cos(angle) l k_f, yaw
  // -direction k_f c_m (c_m = 0.016 m), thrust k_f. Ours: thrust, roll,
  // pitch, yaw.
  const qs::Airframe a = shipped("hummingbird_plus");
  const qs::Allocation alloc(a);
  const double kf = 8.54858e-6, cm = 0.016, l = 0.17;
  const double angle[] = {0.0, M_PI / 2, M_PI, -M_PI / 2}, direction[] = {-1.0, 1.0, -1.0, 1.0};
  Eigen::Matrix4d expected;
  for (int i = 0; i < 4; ++i) {
    expected.col(i) << kf, std::sin(angle[i]) * l * kf, -std::cos(angle[i]) * l * kf, -direction[i] * kf * cm;
  }
  EXPECT_LT((alloc.matrix() - expected).cwiseAbs().maxCoeff(), kf * 1e-9);
  EXPECT_DOUBLE_EQ(a.mass, 0.716);  // RotorS's 0.68 kg body and four 0.009 kg rotors
}

TEST(Allocation, InverseIsARightInverseAndRoundTripsWrenches) {
  for (const char* name : qs::test::kShippedAirframes) {
    const qs::Allocation alloc(shipped(name));
    const Eigen::Matrix4d I = alloc.matrix() * alloc.inverse();
    EXPECT_LT((I - Eigen::Matrix4d::Identity()).norm(), 1e-9) << name;
    qs::Wrench w;
    w.thrust = 7.0;
    w.torque = Eigen::Vector3d(0.05, -0.02, 0.01);
    const qs::Wrench back = alloc.wrench(alloc.squared_speeds(w));
    EXPECT_NEAR(back.thrust, 7.0, 1e-9);
    EXPECT_LT((back.torque - w.torque).norm(), 1e-12);
  }
}

TEST(Allocation, HoverSpeedsBalanceWeightWithNoTorque) {
  for (const char* name : qs::test::kShippedAirframes) {
    const qs::Airframe a = shipped(name);
    const qs::Allocation alloc(a);
    const qs::RotorVector Omega = alloc.hover_speeds(a);
    const qs::Wrench w = alloc.wrench(Omega.array().square().matrix());
    EXPECT_NEAR(w.thrust, a.mass * a.gravity, 1e-9) << name;
    EXPECT_LT(w.torque.norm(), 1e-12) << name;
    // Symmetric X layouts: the textbook sqrt(m g / (4 k_f)).
    EXPECT_NEAR(Omega(0), std::sqrt(a.mass * a.gravity / (4 * a.thrust_coefficient)), 1e-6);
  }
  // The default airframe hovers near the middle of its speed range.
  const qs::Airframe a = shipped("hummingbird_x");
  const double middle = qs::Allocation(a).hover_speeds(a)(0) / a.max_speed;
  EXPECT_GT(middle, 0.4);
  EXPECT_LT(middle, 0.6);
}

TEST(Allocation, HealthyEfficienciesGiveTheHealthyInverse) {
  for (const char* name : qs::test::kAirframesWithOwnGains) {
    const qs::Airframe a = shipped(name);
    const qs::Allocation healthy(a);
    const qs::Allocation same(a, qs::RotorVector::Ones(a.rotor_count()));
    EXPECT_FALSE(same.yaw_given_up()) << name;
    EXPECT_EQ(same.rank(), 4) << name;
    EXPECT_TRUE(same.lost_axes().empty()) << name;
    EXPECT_LT((same.inverse() - healthy.inverse()).cwiseAbs().maxCoeff(),
              1e-9 * healthy.inverse().cwiseAbs().maxCoeff()) << name;
  }
}

TEST(Allocation, RefusesEfficienciesOfTheWrongCountOrOutsideZeroToOne) {
  const qs::Airframe a = shipped("firefly");
  const auto message = [&](const qs::RotorVector& eta) {
    try {
      qs::Allocation(a, eta);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(qs::RotorVector::Ones(4)).find("4 efficiencies for 6 rotors"), std::string::npos)
      << message(qs::RotorVector::Ones(4));
  qs::RotorVector eta = qs::RotorVector::Ones(6);
  for (const double bad : {std::nan(""), -0.1, 1.5, std::numeric_limits<double>::infinity()}) {
    eta(2) = bad;
    EXPECT_NE(message(eta).find("rotor 3's efficiency must be in [0, 1]"), std::string::npos) << bad;
  }
  eta(2) = 0.0;
  EXPECT_EQ(message(eta), "");
}

namespace {

/// The airframe's allocation with rotor `out` (from 0) failed.
qs::Allocation with_rotor_out(const qs::Airframe& a, int out) {
  qs::RotorVector eta = qs::RotorVector::Ones(a.rotor_count());
  eta(out) = 0.0;
  return qs::Allocation(a, eta);
}

}  // namespace

TEST(Allocation, AHexarotorWithARotorOutGivesUpYawAndHoversOnTheOtherFive) {
  // RotorS's Firefly (alternating spins): with one rotor out the rank stays
  // 4, but the rank-4 hover stops the opposite rotor (squared speed 0, at
  // its limit), so no torque is left in one direction: yaw is given up.
  const qs::Airframe a = shipped("firefly");
  for (int out = 0; out < 6; ++out) {
    const qs::Allocation alloc = with_rotor_out(a, out);
    EXPECT_EQ(alloc.rank(), 4) << out;
    EXPECT_TRUE(alloc.yaw_given_up()) << out;
    // Thrust, roll and pitch exact; the yaw column a pure yaw torque.
    const Eigen::Matrix4d I = alloc.matrix() * alloc.inverse();
    EXPECT_LT((I.topRows<3>() - Eigen::Matrix4d::Identity().topRows<3>()).cwiseAbs().maxCoeff(), 1e-9) << out;
    EXPECT_LT((I.col(3) - Eigen::Vector4d::UnitW()).cwiseAbs().maxCoeff(), 1e-9) << out;
    // The hover: nothing from the failed rotor, m g from the five, all
    // within range, the opposite rotor slowest (447.1 rad/s).
    const qs::RotorVector Omega = alloc.hover_speeds(a);
    EXPECT_EQ(Omega(out), 0.0) << out;
    EXPECT_NEAR(alloc.wrench(Omega.array().square().matrix()).thrust, a.mass * a.gravity, 1e-9) << out;
    int slowest = (out + 1) % 6;
    for (int i = 0; i < 6; ++i) {
      if (i != out && Omega(i) < Omega(slowest)) slowest = i;
    }
    EXPECT_EQ(slowest, (out + 3) % 6) << out;
    EXPECT_NEAR(Omega(slowest), 447.1, 0.1) << out;
    EXPECT_LT(Omega.maxCoeff(), a.max_speed) << out;
  }
}

TEST(Allocation, AQuadrotorWithARotorOutLosesYaw) {
  const qs::Airframe a = shipped("crazyflie_2_1");
  const qs::Allocation one_out = with_rotor_out(a, 1);
  EXPECT_EQ(one_out.rank(), 3);
  ASSERT_EQ(one_out.lost_axes().size(), 1u);
  EXPECT_EQ(one_out.lost_axes()[0], qs::Axis::kYaw);
  EXPECT_TRUE(one_out.yaw_given_up());
  EXPECT_TRUE(one_out.inverse().col(3).isZero(0.0));
  // Thrust and tilt from the three: the diagonal pair carries the weight,
  // the rotor opposite the failed one stops (Mueller and D'Andrea 2014).
  const qs::RotorVector Omega = one_out.hover_speeds(a);
  EXPECT_EQ(Omega(1), 0.0);
  EXPECT_NEAR(Omega(3), 0.0, 0.1);  // sqrt of a rounding-sized square
  EXPECT_NEAR(Omega(0), std::sqrt(a.mass * a.gravity / (2 * a.thrust_coefficient)), 1e-6);
  EXPECT_NEAR(Omega(2), Omega(0), 1e-6);
  // Two neighbours out (front-right and rear-right): rank 2, yaw and roll lost.
  qs::RotorVector eta = qs::RotorVector::Ones(4);
  eta(0) = eta(1) = 0.0;
  const std::vector<qs::Axis> lost = qs::Allocation(a, eta).lost_axes();
  ASSERT_EQ(lost.size(), 2u);
  EXPECT_EQ(lost[0], qs::Axis::kYaw);
  EXPECT_EQ(lost[1], qs::Axis::kRoll);
}

TEST(Allocation, AFlatOctocopterWithARotorOutKeepsYaw) {
  // Seven rotors of alternating spins still hold the hover with every
  // rotor turning: the rank-4 inverse stays, nothing is given up.
  const qs::Airframe a = shipped("octo_x_500");
  for (int out = 0; out < 8; ++out) {
    const qs::Allocation alloc = with_rotor_out(a, out);
    EXPECT_FALSE(alloc.yaw_given_up()) << out;
    const Eigen::Matrix4d I = alloc.matrix() * alloc.inverse();
    EXPECT_LT((I - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-9) << out;
    const qs::RotorVector Omega = alloc.hover_speeds(a);
    for (int i = 0; i < 8; ++i) {
      if (i == out) continue;
      EXPECT_GT(Omega(i), 0.3 * Omega.maxCoeff()) << out << " " << i;
    }
  }
}
