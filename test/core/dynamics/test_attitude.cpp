// Attitude conversions: round trips, orthonormality, the Euler-rate map and
// its singularity, quaternion kinematics, ENU/NED and FLU/FRD.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "quadrotor_sim/core/dynamics/attitude.hpp"
#include "quadrotor_sim/core/dynamics/frames.hpp"

namespace qs = quadrotor_sim;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

// Grid of attitudes, dense in pitch near +-90 deg.
std::vector<qs::Euler> attitude_grid() {
  std::vector<double> thetas;
  for (int k = -8; k <= 8; ++k) thetas.push_back(k * (M_PI / 2) / 8 * 0.999);
  for (double d : {1e-2, 1e-4, 1e-6}) {
    thetas.push_back(M_PI / 2 - d);
    thetas.push_back(-M_PI / 2 + d);
  }
  std::vector<qs::Euler> grid;
  for (int i = -6; i <= 6; ++i) {
    for (double theta : thetas) {
      for (int k = -6; k <= 6; ++k) grid.push_back({i * M_PI / 6.5, theta, k * M_PI / 6.5});
    }
  }
  return grid;
}

// z-y-x composition with Eigen's own angle-axis rotations: an independent
// way to the same matrix.
Matrix3d reference_rotation(const qs::Euler& e) {
  return (AngleAxisd(e.psi, Vector3d::UnitZ()) * AngleAxisd(e.theta, Vector3d::UnitY()) *
          AngleAxisd(e.phi, Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

TEST(Attitude, RotationMatchesAngleAxisCompositionAndIsOrthonormal) {
  for (const qs::Euler& e : attitude_grid()) {
    const Matrix3d R = qs::rotation_from_euler(e);
    EXPECT_LT((R - reference_rotation(e)).norm(), 1e-14);
    EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    const Matrix3d Rq = qs::quaternion_from_euler(e).toRotationMatrix();
    EXPECT_LT((Rq - R).norm(), 1e-14);
    EXPECT_NEAR(qs::quaternion_from_euler(e).norm(), 1.0, 1e-15);
  }
}

TEST(Attitude, EulerRoundTripsThroughMatrixAndQuaternion) {
  for (const qs::Euler& e : attitude_grid()) {
    const Matrix3d R = qs::rotation_from_euler(e);
    const qs::Euler back = qs::euler_from_rotation(R);
    // Angles are unique away from gimbal lock: compare them...
    if (std::abs(std::cos(e.theta)) > 1e-3) {
      EXPECT_NEAR(back.theta, e.theta, 1e-12);
      EXPECT_NEAR(qs::wrap_angle(back.phi - e.phi), 0.0, 1e-12);
      EXPECT_NEAR(qs::wrap_angle(back.psi - e.psi), 0.0, 1e-12);
    }
    // ...and everywhere the rotation they describe must be the same.
    // Near theta = 90 deg, 1e-6 rad from it, phi and psi are ill-conditioned
    // (error ~ eps / cos(theta)) while the rotation is not.
    EXPECT_LT((qs::rotation_from_euler(back) - R).norm(), 1e-9);
    const qs::Euler via_q = qs::euler_from_quaternion(qs::quaternion_from_euler(e));
    EXPECT_LT((qs::rotation_from_euler(via_q) - R).norm(), 1e-9);
  }
}

TEST(Attitude, GimbalLockStaysFiniteAndExact) {
  for (double theta : {M_PI / 2, -M_PI / 2}) {
    for (double phi : {-2.0, 0.3, 1.0}) {
      const qs::Euler e{phi, theta, 0.7};
      const Matrix3d R = qs::rotation_from_euler(e);
      const qs::Euler back = qs::euler_from_rotation(R);
      ASSERT_TRUE(std::isfinite(back.phi) && std::isfinite(back.theta) && std::isfinite(back.psi));
      EXPECT_NEAR(back.theta, theta, 1e-7);
      EXPECT_LT((qs::rotation_from_euler(back) - R).norm(), 1e-7);
    }
  }
}

TEST(Attitude, TheHeadingAloneIsTheSameBitsAsTheFullEulerAngles) {
  // heading_from_quaternion() and quaternion_from_heading() stand in for
  // euler_from_quaternion().psi and quaternion_from_euler({0, 0, psi}) in
  // the ground contact, every step of a vehicle at rest: they must give the
  // same bits, so that no trajectory changes.
  const auto same_bits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  std::vector<Quaterniond> attitudes;
  for (const qs::Euler& e : attitude_grid()) attitudes.push_back(qs::quaternion_from_euler(e));
  for (double theta : {M_PI / 2, -M_PI / 2}) attitudes.push_back(qs::quaternion_from_euler({0.4, theta, -1.1}));
  attitudes.push_back(Quaterniond(0.0, 1.0, 0.0, 0.0));  // upside down
  attitudes.push_back(Quaterniond(0.0, 0.0, 0.0, 1.0));  // yaw pi
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 20000; ++k) {
    attitudes.push_back(Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized());
  }
  int locked = 0;
  for (const Quaterniond& q : attitudes) {
    const double psi = qs::euler_from_quaternion(q).psi;
    ASSERT_TRUE(same_bits(qs::heading_from_quaternion(q), psi)) << q.coeffs().transpose();
    const Matrix3d R = q.toRotationMatrix();
    if (std::hypot(R(0, 0), R(1, 0)) <= 1e-12) ++locked;
  }
  EXPECT_GT(locked, 0);  // the gimbal lock's branch was taken too
  std::vector<double> headings = {0.0, -0.0, M_PI, -M_PI, M_PI / 2, -M_PI / 2, 1e-300};
  std::uniform_real_distribution<double> uniform(-M_PI, M_PI);
  for (int k = 0; k < 20000; ++k) headings.push_back(uniform(rng));
  for (double psi : headings) {
    const Quaterniond a = qs::quaternion_from_heading(psi), b = qs::quaternion_from_euler({0.0, 0.0, psi});
    for (int i = 0; i < 4; ++i) ASSERT_TRUE(same_bits(a.coeffs()(i), b.coeffs()(i))) << "psi " << psi << ", " << i;
  }
}

TEST(Attitude, TheScaledUpAxisOfANonUnitQuaternionIsItsRotationsThirdRowTimesItsSquaredNorm) {
  // An RK4 stage's quaternion is slightly off unit length; here far off
  // (|q|^2 from 0.36 to 2.25), so that a missing factor shows.
  for (const qs::Euler& e : attitude_grid()) {
    for (const double scale : {0.6, 1.0, 1.5}) {
      const Quaterniond unit = qs::quaternion_from_euler(e);
      const Quaterniond q(scale * unit.coeffs());
      double n = 0.0;
      const Vector3d up_n = qs::scaled_up_axis(q, n);
      EXPECT_NEAR(n, scale * scale, 1e-14);
      const Vector3d up = q.normalized().toRotationMatrix().row(2).transpose();
      EXPECT_LT((up_n / n - up).norm(), 1e-14) << e.phi << " " << e.theta << " " << e.psi << " x" << scale;
    }
  }
}

TEST(Attitude, EulerRateAndBodyRateAreInverse) {
  const Vector3d omega(0.3, -1.2, 2.5);
  for (const qs::Euler& e : attitude_grid()) {
    if (std::abs(std::cos(e.theta)) < 1e-5) continue;
    const Vector3d eta_dot = qs::euler_rate_from_body_rate(e, omega);
    const Vector3d back = qs::body_rate_from_euler_rate(e, eta_dot);
    EXPECT_LT((back - omega).norm(), 1e-9 * (1.0 + eta_dot.norm()));
  }
}

TEST(Attitude, EulerRatesMatchFiniteDifferenceOfTheAttitude) {
  // R(t + dt) = R(t) exp([omega] dt): its Euler angles move by eta_dot dt.
  const qs::Euler e{0.4, -0.6, 1.1};
  const Vector3d omega(0.5, -0.2, 0.9);
  const double dt = 1e-6;
  const Matrix3d R1 = qs::rotation_from_euler(e) *
                      AngleAxisd(omega.norm() * dt, omega.normalized()).toRotationMatrix();
  const qs::Euler e1 = qs::euler_from_rotation(R1);
  const Vector3d fd((e1.phi - e.phi) / dt, (e1.theta - e.theta) / dt, (e1.psi - e.psi) / dt);
  EXPECT_LT((fd - qs::euler_rate_from_body_rate(e, omega)).norm(), 1e-5);
}

TEST(Attitude, EulerRateReportsTheSingularityInsteadOfNaN) {
  const Vector3d omega(0.1, 0.2, 0.3);
  EXPECT_THROW(qs::euler_rate_from_body_rate({0.1, M_PI / 2, 0.0}, omega), qs::SingularAttitudeError);
  EXPECT_THROW(qs::euler_rate_from_body_rate({0.1, -M_PI / 2, 0.0}, omega), qs::SingularAttitudeError);
  // Close to it, but not at it: large and finite.
  const Vector3d near = qs::euler_rate_from_body_rate({0.1, M_PI / 2 - 1e-6, 0.0}, omega);
  EXPECT_TRUE(near.allFinite());
  EXPECT_GT(near.norm(), 1e4);
  // The inverse map is defined at the singularity.
  EXPECT_TRUE(qs::body_rate_from_euler_rate({0.1, M_PI / 2, 0.0}, omega).allFinite());
}

TEST(Attitude, QuaternionDerivativeIsHalfQTimesOmega) {
  // For constant body rate, q(t) = q0 (x) exp(omega t / 2): compare with a
  // central difference of that exact solution.
  const Quaterniond q0 = qs::quaternion_from_euler({0.3, -0.4, 2.0});
  const Vector3d omega(1.0, -2.0, 0.5);
  auto q_at = [&](double t) {
    return q0 * Quaterniond(AngleAxisd(omega.norm() * t, omega.normalized()));
  };
  const double dt = 1e-5;
  const Eigen::Vector4d fd = (q_at(dt).coeffs() - q_at(-dt).coeffs()) / (2 * dt);
  const Eigen::Vector4d qd = qs::quaternion_derivative(q0, omega).coeffs();
  EXPECT_LT((fd - qd).norm(), 1e-9);
  // It keeps the norm: q . q_dot = 0.
  EXPECT_NEAR(q0.coeffs().dot(qd), 0.0, 1e-15);
}

TEST(Attitude, WrapAngle) {
  EXPECT_DOUBLE_EQ(qs::wrap_angle(0.5), 0.5);
  EXPECT_NEAR(qs::wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(qs::wrap_angle(-3 * M_PI / 2), M_PI / 2, 1e-15);
  EXPECT_NEAR(qs::wrap_angle(M_PI), M_PI, 1e-15);
  EXPECT_NEAR(qs::wrap_angle(-M_PI), M_PI, 1e-15);
  EXPECT_NEAR(qs::wrap_angle(20 * M_PI + 0.1), 0.1, 1e-12);
}

TEST(Frames, EnuNedAndFluFrdVectors) {
  const Vector3d v(1.0, 2.0, 3.0);
  EXPECT_EQ(qs::ned_from_enu(v), Vector3d(2.0, 1.0, -3.0));
  EXPECT_EQ(qs::frd_from_flu(v), Vector3d(1.0, -2.0, -3.0));
  EXPECT_EQ(qs::enu_from_ned(qs::ned_from_enu(v)), v);
  EXPECT_EQ(qs::flu_from_frd(qs::frd_from_flu(v)), v);
}

TEST(Frames, AttitudeConversionAgreesWithVectorConversions) {
  for (const qs::Euler& e : attitude_grid()) {
    const Quaterniond q_enu_flu = qs::quaternion_from_euler(e);
    const Quaterniond q_ned_frd = qs::ned_frd_from_enu_flu(q_enu_flu);
    const Vector3d b(0.3, -0.7, 1.9);  // a body vector in FLU
    // Rotating then converting equals converting then rotating.
    EXPECT_LT((q_ned_frd * qs::frd_from_flu(b) - qs::ned_from_enu(q_enu_flu * b)).norm(), 1e-13);
    EXPECT_LT(qs::enu_flu_from_ned_frd(q_ned_frd).angularDistance(q_enu_flu), 1e-7);
  }
}

TEST(Frames, HeadingEastIsYawZeroInEnuAndNinetyInNed) {
  // REP 103: yaw 0 faces east (ENU x). In NED, facing east is yaw +90 deg.
  const Quaterniond q_ned = qs::ned_frd_from_enu_flu(Quaterniond::Identity());
  const qs::Euler e = qs::euler_from_quaternion(q_ned);
  EXPECT_NEAR(e.phi, 0.0, 1e-12);
  EXPECT_NEAR(e.theta, 0.0, 1e-12);
  EXPECT_NEAR(e.psi, M_PI / 2, 1e-12);
  // Roll keeps its value, pitch changes sign (nose up is negative pitch in
  // FLU, positive in FRD) and yaw psi becomes pi/2 - psi.
  const qs::Euler e_enu{0.2, -0.3, 0.4};
  const qs::Euler e_ned = qs::euler_from_quaternion(
      qs::ned_frd_from_enu_flu(qs::quaternion_from_euler(e_enu)));
  EXPECT_NEAR(e_ned.phi, 0.2, 1e-12);
  EXPECT_NEAR(e_ned.theta, 0.3, 1e-12);
  EXPECT_NEAR(e_ned.psi, M_PI / 2 - 0.4, 1e-12);
}
