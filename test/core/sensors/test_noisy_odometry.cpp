// The noisy odometry: exact at its mounting without noise, its white noise's
// standard deviations, its delay in whole steps, and its row.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quadrotor_sim/core/sensors/noisy_odometry.hpp"
#include "sensor_test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

// A body at (1, 2, 3) rolled 0.3 rad and yawed 1 rad, moving and turning.
qs::State moving() {
  qs::State x = qs::test::level_at(Vector3d(1.0, 2.0, 3.0), 0.3, 1.0);
  x.velocity = Vector3d(0.5, -0.2, 0.1);
  x.body_rates = Vector3d(0.1, 0.2, -0.4);
  return x;
}

}  // namespace

// Mounted at r, yawed 90 deg (R_bs): the pose of the sensor frame, p + R r
// and q R_bs, and its twist in that frame, R_sb (v + omega x r) and R_sb omega.
TEST(NoisyOdometry, WithoutNoiseReadsThePoseAndTwistAtItsMounting) {
  qs::NoisyOdometryConfig c = qs::test::exact<qs::NoisyOdometryConfig>();
  c.mounting.position = Vector3d(0.1, 0.0, -0.05);
  c.mounting.rpy = Vector3d(0.0, 0.0, M_PI / 2.0);
  qs::SensorSuite suite = qs::test::alone<qs::NoisyOdometrySensor>(c);
  const qs::State x = moving();
  const qs::OdometryReading r = qs::test::sample<qs::NoisyOdometrySensor>(suite, x);
  const Matrix3d R = x.attitude.toRotationMatrix();
  const Matrix3d R_bs = AngleAxisd(M_PI / 2.0, Vector3d::UnitZ()).toRotationMatrix();
  const Vector3d r_b = c.mounting.position;
  EXPECT_NEAR((r.position - (x.position + R * r_b)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(r.orientation.angularDistance(Quaterniond(R * R_bs)), 0.0, 1e-7);
  EXPECT_NEAR((r.velocity - R_bs.transpose() * (x.velocity + x.body_rates.cross(r_b))).norm(), 0.0, 1e-14);
  // body (x, y, z) -> sensor (y, -x, z)
  EXPECT_NEAR((r.angular_velocity - Vector3d(0.2, -0.1, -0.4)).norm(), 0.0, 1e-14);
}

// 20000 samples: each error's standard deviation is its sigma within 3 %
// (the orientation's, the small rotation's angle per axis).
TEST(NoisyOdometry, NoiseHasItsStandardDeviations) {
  qs::NoisyOdometryConfig c;
  c.position_sigma = 0.01;
  c.orientation_sigma = 0.02;
  c.velocity_sigma = 0.03;
  c.angular_velocity_sigma = 0.04;
  qs::NoisyOdometryModel model(c, qs::NoiseStream(8, 6));
  qs::OdometryReading truth;
  truth.orientation = Quaterniond(AngleAxisd(0.7, Vector3d(1.0, 2.0, 3.0).normalized()));
  const int n = 20000;
  Eigen::Vector4d sum2 = Eigen::Vector4d::Zero();
  for (int k = 0; k < n; ++k) {
    const qs::OdometryReading r = model.measure(truth);
    const AngleAxisd delta(truth.orientation.conjugate() * r.orientation);
    sum2(0) += r.position.squaredNorm();
    sum2(1) += (delta.angle() * delta.axis()).squaredNorm();
    sum2(2) += r.velocity.squaredNorm();
    sum2(3) += r.angular_velocity.squaredNorm();
  }
  const Eigen::Vector4d sigma = (sum2 / (3.0 * n)).cwiseSqrt();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(sigma(i) / model.sigmas()(i), 1.0, 0.03) << i;
  EXPECT_EQ(model.sigmas(), Eigen::Vector4d(0.01, 0.02, 0.03, 0.04));
}

// A delay of 0.0205 s is 21 whole steps of 1 ms: the reading measured at
// step k comes out at step k + 21, none before the first. The row: t (when
// it was measured), the world pose (qw first) and the twist.
TEST(NoisyOdometry, ItsDelayHoldsEachReadingBackWholeStepsAndItsRowIsThePoseAndTwist) {
  qs::NoisyOdometryConfig c = qs::test::exact<qs::NoisyOdometryConfig>();
  c.delay = 0.0205;
  qs::SensorSuite suite = qs::test::alone<qs::NoisyOdometrySensor>(c);
  qs::SensorTruth truth;
  qs::State x = moving();
  truth.state = &x;
  for (long k = 0; k <= 40; ++k) {
    x.position.x() = static_cast<double>(k);
    suite.sample(k, truth);
    EXPECT_EQ(suite.fresh(qs::Sensor::kNoisyOdometry), k >= 21) << k;
    if (k >= 21) {
      EXPECT_EQ(suite.noisy_odometry().step, k - 21);
    }
  }
  const qs::OdometryReading& r = suite.noisy_odometry().reading;
  EXPECT_EQ(r.position.x(), 19.0);
  const Quaterniond& q = r.orientation;
  EXPECT_EQ(qs::test::row_of<qs::NoisyOdometrySensor>(suite, qs::test::kAloneDt),
            (std::vector<double>{19 * qs::test::kAloneDt, r.position.x(), r.position.y(), r.position.z(), q.w(), q.x(),
                                 q.y(), q.z(), r.velocity.x(), r.velocity.y(), r.velocity.z(), r.angular_velocity.x(),
                                 r.angular_velocity.y(), r.angular_velocity.z()}));
}
