// The IMU model: exact without noise, seeded noise repeatable, Kalibr's
// noise density and random walk recovered from the Allan deviation of a
// long stationary run, RotorS's Gauss-Markov bias, the lever arm and
// mounting, the deprecated per-sample sigma's mapping, and its row.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "quadrotor_sim/core/sensors/imu.hpp"
#include "quadrotor_sim/core/sensors/sensor_suite.hpp"
#include "sensor_test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

namespace {

const Vector3d kRest(0.0, 0.0, 9.81);

qs::ImuConfig quiet_imu() {
  qs::ImuConfig c;
  c.noise = false;
  return c;
}

qs::ImuTruth at_rest() { return {kRest, Vector3d::Zero(), Vector3d::Zero()}; }

// The overlapping Allan variance of samples y (interval dt) at cluster
// size m (tau = m dt), from the integral theta_k = dt sum_{i<k} y_i
// (IEEE Std 952-1997, annex C; the estimator of Kalibr's and
// allan_variance_ros's tools):
//   AVAR(tau) = 1 / (2 tau^2 (n - 2m)) sum_k (theta_{k+2m} - 2 theta_{k+m} + theta_k)^2
double allan_variance(const std::vector<double>& y, double dt, long m) {
  std::vector<double> theta(y.size() + 1, 0.0);
  for (std::size_t i = 0; i < y.size(); ++i) theta[i + 1] = theta[i] + y[i] * dt;
  const long n = static_cast<long>(theta.size()) - 1;
  const double tau = static_cast<double>(m) * dt;
  double sum = 0.0;
  for (long k = 0; k + 2 * m <= n; ++k) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
  }
  return sum / (2.0 * tau * tau * static_cast<double>(n - 2 * m + 1));
}

}  // namespace

TEST(Imu, NoNoiseReadsTheTruth) {
  qs::ImuModel imu(quiet_imu(), qs::NoiseStream(0, 1));
  const qs::ImuReading r = imu.measure({Vector3d(0.1, -0.2, 9.81), Vector3d(0.3, 0.0, -0.4), Vector3d::Zero()});
  EXPECT_EQ(r.linear_acceleration, Vector3d(0.1, -0.2, 9.81));
  EXPECT_EQ(r.angular_velocity, Vector3d(0.3, 0.0, -0.4));
}

TEST(Imu, SaturatesAtItsRange) {
  qs::ImuConfig c = quiet_imu();
  c.gyroscope.range = 2.0;
  c.accelerometer.range = 20.0;
  qs::ImuModel imu(c, qs::NoiseStream(0, 1));
  const qs::ImuReading r = imu.measure({Vector3d(30.0, -25.0, 9.81), Vector3d(3.0, -1.0, -4.0), Vector3d::Zero()});
  EXPECT_EQ(r.linear_acceleration, Vector3d(20.0, -20.0, 9.81));
  EXPECT_EQ(r.angular_velocity, Vector3d(2.0, -1.0, -2.0));
}

TEST(Imu, SameSeedSameNoiseOtherSeedOtherNoise) {
  qs::ImuConfig c;
  qs::ImuModel a(c, qs::NoiseStream(42, 1)), b(c, qs::NoiseStream(42, 1)), other(c, qs::NoiseStream(43, 1));
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const qs::ImuReading ra = a.measure(at_rest()), rb = b.measure(at_rest()), rc = other.measure(at_rest());
    ASSERT_EQ(ra.linear_acceleration, rb.linear_acceleration);
    ASSERT_EQ(ra.angular_velocity, rb.angular_velocity);
    differs = differs || ra.linear_acceleration != rc.linear_acceleration;
  }
  EXPECT_TRUE(differs);
}

// Ten hours at rest at 100 Hz. Allan deviation (Kalibr wiki, "IMU Noise
// Model"; IEEE Std 952-1997): white noise of density N gives
// sigma_A(tau)^2 = N^2 / tau, a random walk of K gives K^2 tau / 3: at
// tau = 1 s sigma_A = N (the walk's share there is 0.2 %), and at
// tau = 100 s K = sqrt(3 / tau (sigma_A^2 - N^2 / tau)).
TEST(Imu, AllanDeviationRecoversNoiseDensityAndRandomWalk) {
  qs::ImuConfig c;
  c.rate = 100.0;
  c.gyroscope = {1e-3, 1e-4, 0.01, 0.0, Vector3d(0.001, 0.0, -0.002), 0.0};
  c.accelerometer = {4e-3, 4e-4, 0.1, 0.0, Vector3d(0.0, 0.05, 0.0), 0.0};
  qs::ImuModel imu(c, qs::NoiseStream(7, 1));
  // Means over 1 s (100 samples): the Allan variance at tau = m s is that
  // of these at cluster size m.
  const long seconds = 10L * 3600L, per_second = 100;
  std::vector<std::vector<double>> gyro(3, std::vector<double>(seconds)), accel(3, std::vector<double>(seconds));
  for (long j = 0; j < seconds; ++j) {
    Vector3d g = Vector3d::Zero(), a = Vector3d::Zero();
    for (long k = 0; k < per_second; ++k) {
      const qs::ImuReading r = imu.measure(at_rest());
      g += r.angular_velocity;
      a += r.linear_acceleration;
    }
    for (int i = 0; i < 3; ++i) {
      gyro[i][j] = g(i) / per_second;
      accel[i][j] = a(i) / per_second;
    }
  }
  const double tau = 100.0;
  for (int i = 0; i < 3; ++i) {
    for (const auto& [y, axis] : {std::make_pair(&gyro[i], &c.gyroscope), std::make_pair(&accel[i], &c.accelerometer)}) {
      const double N = std::sqrt(allan_variance(*y, 1.0, 1));
      const double K = std::sqrt(3.0 / tau * (allan_variance(*y, 1.0, 100) - std::pow(axis->noise_density, 2) / tau));
      EXPECT_NEAR(N / axis->noise_density, 1.0, 0.10) << "axis " << i;
      EXPECT_NEAR(K / axis->random_walk, 1.0, 0.10) << "axis " << i;
      std::printf("allan axis %d: N %.4g (%.4g), K %.4g (%.4g)\n", i, N, axis->noise_density, K, axis->random_walk);
    }
  }
}

// At rest the accelerometer reads +g on z (REP 103: z up) plus its bias:
// a minute at 200 Hz, the mean within 4 standard errors of g + bias.
TEST(Imu, MeanAtRestIsPlusGOnZWithinTheBias) {
  qs::ImuConfig c;  // the MPU-6000 defaults
  qs::ImuModel imu(c, qs::NoiseStream(3, 1));
  const int n = 12000;
  Vector3d sum = Vector3d::Zero(), bias_sum = Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    sum += imu.measure(at_rest()).linear_acceleration;
    bias_sum += imu.accelerometer().bias();
  }
  const Vector3d mean = sum / n, bias = bias_sum / n;
  const double se = imu.accelerometer().sigma_d() / std::sqrt(static_cast<double>(n));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mean(i), kRest(i) + bias(i), 4.0 * se) << i;
  EXPECT_LE(std::abs(mean.z() - 9.81), std::abs(bias.z()) + 4.0 * se);
  EXPECT_GT(std::abs(bias.z()), 0.0);
}

// RotorS's Gauss-Markov bias, driven by the random walk K with correlation
// time tau, settles at the standard deviation K sqrt(tau / 2).
TEST(Imu, GaussMarkovBiasSettlesAtItsStationarySigma) {
  qs::ImuAxisConfig g{0.0, 2e-3, 0.0, 0.0, Vector3d::Zero(), 20.0};
  qs::NoiseStream stream(11, 1);
  qs::ImuTriad triad(g, 0.01, true, stream);
  double sum2 = 0.0;
  long count = 0;
  for (long k = 0; k < 4000000; ++k) {
    triad.measure(Vector3d::Zero(), stream);
    if (k > 20000) {
      sum2 += triad.bias().squaredNorm();
      count += 3;
    }
  }
  EXPECT_NEAR(std::sqrt(sum2 / count) / (2e-3 * std::sqrt(10.0)), 1.0, 0.10);
}

// At r = (0.1, 0, 0) turning at omega about z: the centripetal omega^2 r
// inwards; alpha about z adds alpha r along y; a sensor yawed 90 deg sees
// body x as its -y.
TEST(Imu, MeasuresAtItsLeverArmInItsOwnFrame) {
  qs::ImuConfig c = quiet_imu();
  c.mounting.position = Vector3d(0.1, 0.0, 0.0);
  qs::ImuModel imu(c, qs::NoiseStream(0, 1));
  const qs::ImuReading r = imu.measure({kRest, Vector3d(0, 0, 2.0), Vector3d(0, 0, 3.0)});
  EXPECT_NEAR((r.linear_acceleration - Vector3d(-0.4, 0.3, 9.81)).norm(), 0.0, 1e-12);
  c.mounting.rpy = Vector3d(0.0, 0.0, M_PI / 2.0);
  qs::ImuModel yawed(c, qs::NoiseStream(0, 1));
  const qs::ImuReading s = yawed.measure({kRest, Vector3d(0.5, 0, 2.0), Vector3d(0, 0, 3.0)});
  // body (x, y, z) -> sensor (y, -x, z)
  EXPECT_NEAR((s.angular_velocity - Vector3d(0.0, -0.5, 2.0)).norm(), 0.0, 1e-12);
}

// ~imu/gyro_noise and ~imu/accel_noise were standard deviations per sample:
// as densities sigma / sqrt(rate) they give the same per-sample sigma.
TEST(Imu, DeprecatedPerSampleSigmaMapsToItsNoiseDensity) {
  qs::SensorOverrides o;
  o.accel_noise = 0.2;
  o.gyro_noise = 0.05;
  o.accel_bias = Vector3d(0.1, 0.0, -0.3);
  o.seed = 9;
  qs::SensorsConfig c = qs::apply_overrides(qs::SensorsConfig(), o, 200.0);
  EXPECT_DOUBLE_EQ(c.imu.accelerometer.noise_density, 0.2 / std::sqrt(200.0));
  EXPECT_EQ(c.seed, 9u);
  c.imu.accelerometer.random_walk = c.imu.gyroscope.random_walk = 0.0;
  c.imu.accelerometer.turn_on_bias_sigma = c.imu.gyroscope.turn_on_bias_sigma = 0.0;
  qs::ImuModel imu(c.imu, qs::NoiseStream(c.seed, 1));
  const int n = 200000;
  Vector3d sum = Vector3d::Zero(), sum2 = Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const Vector3d a = imu.measure(at_rest()).linear_acceleration - kRest;
    sum += a;
    sum2 += a.cwiseProduct(a);
  }
  const Vector3d mean = sum / n;
  EXPECT_LT((mean - Vector3d(0.1, 0.0, -0.3)).cwiseAbs().maxCoeff(), 3e-3);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::sqrt(sum2(i) / n - mean(i) * mean(i)), 0.2, 0.004);
}

// Sampled in the suite: the step's specific force and rates, exact without
// noise; the row: t, the specific force (ax, ay, az), the rates (gx, gy, gz).
TEST(Imu, ItsRowIsTheTimeThenTheSpecificForceAndTheRates) {
  qs::SensorSuite suite = qs::test::alone<qs::ImuSensor>(quiet_imu());
  qs::State x;
  x.body_rates = Vector3d(0.1, -0.2, 0.3);
  qs::SensorTruth truth;
  truth.state = &x;
  truth.specific_force = Vector3d(0.5, 0.0, 9.81);
  suite.sample(6, truth);
  ASSERT_TRUE(suite.fresh(qs::Sensor::kImu));
  EXPECT_EQ(qs::test::row_of<qs::ImuSensor>(suite, qs::test::kAloneDt),
            (std::vector<double>{6 * qs::test::kAloneDt, 0.5, 0.0, 9.81, 0.1, -0.2, 0.3}));
}
