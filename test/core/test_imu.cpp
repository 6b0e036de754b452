// The IMU model: exact without noise, seeded noise repeatable, its
// statistics those configured.
#include <gtest/gtest.h>

#include <cmath>

#include "quadrotor_sim/core/imu.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

TEST(Imu, NoNoiseReadsTheTruth) {
  qs::ImuModel imu;
  const qs::ImuReading r = imu.measure(Vector3d(0.1, -0.2, 9.81), Vector3d(0.3, 0.0, -0.4));
  EXPECT_EQ(r.linear_acceleration, Vector3d(0.1, -0.2, 9.81));
  EXPECT_EQ(r.angular_velocity, Vector3d(0.3, 0.0, -0.4));
}

TEST(Imu, SameSeedSameNoiseOtherSeedOtherNoise) {
  qs::ImuNoise noise;
  noise.accel_noise = 0.1;
  noise.gyro_noise = 0.01;
  noise.seed = 42;
  qs::ImuModel a(noise), b(noise);
  noise.seed = 43;
  qs::ImuModel c(noise);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const qs::ImuReading ra = a.measure(Vector3d::Zero(), Vector3d::Zero());
    const qs::ImuReading rb = b.measure(Vector3d::Zero(), Vector3d::Zero());
    const qs::ImuReading rc = c.measure(Vector3d::Zero(), Vector3d::Zero());
    ASSERT_EQ(ra.linear_acceleration, rb.linear_acceleration);
    ASSERT_EQ(ra.angular_velocity, rb.angular_velocity);
    differs = differs || ra.linear_acceleration != rc.linear_acceleration;
  }
  EXPECT_TRUE(differs);
}

TEST(Imu, NoiseAndBiasHaveTheConfiguredStatistics) {
  qs::ImuNoise noise;
  noise.accel_noise = 0.2;
  noise.gyro_noise = 0.05;
  noise.accel_bias = Vector3d(0.1, 0.0, -0.3);
  noise.gyro_bias = Vector3d(0.0, 0.02, 0.0);
  qs::ImuModel imu(noise);
  const int n = 200000;
  Vector3d sum_a = Vector3d::Zero(), sum_a2 = Vector3d::Zero(), sum_g = Vector3d::Zero(),
           sum_g2 = Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const qs::ImuReading r = imu.measure(Vector3d(0, 0, 9.81), Vector3d::Zero());
    const Vector3d a = r.linear_acceleration - Vector3d(0, 0, 9.81);
    sum_a += a;
    sum_a2 += a.cwiseProduct(a);
    sum_g += r.angular_velocity;
    sum_g2 += r.angular_velocity.cwiseProduct(r.angular_velocity);
  }
  const Vector3d mean_a = sum_a / n, mean_g = sum_g / n;
  // Standard error of the mean: sigma / sqrt(n) = 4.5e-4 and 1.1e-4.
  EXPECT_LT((mean_a - noise.accel_bias).cwiseAbs().maxCoeff(), 3e-3);
  EXPECT_LT((mean_g - noise.gyro_bias).cwiseAbs().maxCoeff(), 1e-3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(sum_a2(k) / n - mean_a(k) * mean_a(k)), 0.2, 0.004);
    EXPECT_NEAR(std::sqrt(sum_g2(k) / n - mean_g(k) * mean_g(k)), 0.05, 0.001);
  }
}
