// The GPS against closed forms (GeographicLib's geodesic), its error's
// Gauss-Markov statistics, its antenna's lever arm, and its row.
#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "quadrotor_sim/core/sensors/gps.hpp"
#include "sensor_test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

TEST(Gps, AtTheReferenceWithoutNoiseReadsTheReference) {
  const qs::GpsConfig c = qs::test::exact<qs::GpsConfig>();
  qs::GpsModel gps(c, qs::NoiseStream(0, 2));
  const qs::GpsReading r = gps.measure(Vector3d::Zero(), Vector3d(1.0, 2.0, 3.0));
  EXPECT_NEAR(r.latitude, c.latitude_deg, 1e-9);
  EXPECT_NEAR(r.longitude, c.longitude_deg, 1e-9);
  EXPECT_NEAR(r.altitude, c.altitude_m, 1e-6);
  EXPECT_EQ(r.velocity, Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(r.position_variance, Vector3d::Zero());
}

// 100 m north (world +y, ENU) against GeographicLib's geodesic direct
// problem (Karney, J. Geodesy 2013), a path independent of LocalCartesian:
// the tangent-plane point and the geodesic's end differ by (s/R)^3, 1e-15 rad.
TEST(Gps, AHundredMetresNorthMovesTheLatitudeByTheGeodesicAmount) {
  qs::GpsConfig c = qs::test::exact<qs::GpsConfig>();
  c.latitude_deg = -33.8688;
  c.longitude_deg = 151.2093;
  c.altitude_m = 0.0;
  qs::GpsModel gps(c, qs::NoiseStream(0, 2));
  const qs::GpsReading r = gps.measure(Vector3d(0.0, 100.0, 0.0), Vector3d::Zero());
  double lat2 = 0.0, lon2 = 0.0;
  GeographicLib::Geodesic::WGS84().Direct(c.latitude_deg, c.longitude_deg, 0.0, 100.0, lat2, lon2);
  EXPECT_NEAR(r.latitude, lat2, 1e-10);
  EXPECT_NEAR(r.longitude, c.longitude_deg, 1e-12);
  EXPECT_GT(r.latitude - c.latitude_deg, 8e-4);  // ~ 100 m / 111 km per deg
  // The tangent plane rises above the ellipsoid by s^2 / (2 R): 0.8 mm.
  EXPECT_NEAR(r.altitude, 100.0 * 100.0 / (2.0 * 6.36e6), 2e-5);
}

// The horizontal error, a first-order Gauss-Markov process: its standard
// deviation sigma, its autocorrelation at one time constant exp(-1)
// (Maybeck 1979, sec. 4.14), each within 10 %; 40000 s at 10 Hz.
TEST(Gps, ErrorIsGaussMarkovWithItsSigmaAndTimeConstant) {
  qs::GpsConfig c;
  c.horizontal = {2.0, 5.0};
  c.vertical = {3.0, 5.0};
  qs::GpsModel gps(c, qs::NoiseStream(5, 2));
  const long n = 400000, lag = 50;  // tau / dt
  std::vector<double> e(n), u(n);
  for (long k = 0; k < n; ++k) {
    gps.measure(Vector3d::Zero(), Vector3d::Zero());
    e[k] = gps.error().x();
    u[k] = gps.error().z();
  }
  for (const auto& [x, sigma] : {std::make_pair(&e, 2.0), std::make_pair(&u, 3.0)}) {
    double mean = 0.0;
    for (double v : *x) mean += v / n;
    double c0 = 0.0, c1 = 0.0;
    for (long k = 0; k < n; ++k) c0 += ((*x)[k] - mean) * ((*x)[k] - mean) / n;
    for (long k = 0; k + lag < n; ++k) c1 += ((*x)[k] - mean) * ((*x)[k + lag] - mean) / (n - lag);
    EXPECT_NEAR(std::sqrt(c0) / sigma, 1.0, 0.10);
    EXPECT_NEAR(c1 / c0 / std::exp(-1.0), 1.0, 0.10);
    std::printf("gps sigma %.4g (%.4g), rho(tau) %.4f (%.4f)\n", std::sqrt(c0), sigma, c1 / c0, std::exp(-1.0));
  }
}

// Yawed 90 deg, flying forward at 1 m/s (body x: world +y) and yawing at
// 1 rad/s, with the antenna 0.5 m ahead: the antenna is at p + R r =
// (0, 0.5, 10) and moves at R (v + omega x r) = R (1, 0.5, 0) = (-0.5, 1, 0).
TEST(Gps, SamplesItsAntennaOffTheCentreOfMass) {
  qs::GpsConfig c = qs::test::exact<qs::GpsConfig>();
  c.mounting.position = Vector3d(0.5, 0.0, 0.0);
  qs::SensorSuite suite = qs::test::alone<qs::GpsSensor>(c);
  qs::State x = qs::test::level_at(Vector3d(0.0, 0.0, 10.0), 0.0, M_PI / 2.0);
  x.velocity = Vector3d(1.0, 0.0, 0.0);
  x.body_rates = Vector3d(0.0, 0.0, 1.0);
  const qs::GpsReading r = qs::test::sample<qs::GpsSensor>(suite, x);
  EXPECT_NEAR((r.velocity - Vector3d(-0.5, 1.0, 0.0)).norm(), 0.0, 1e-12);
  const Vector3d g = suite.gps_model().geodetic(Vector3d(0.0, 0.5, 10.0));
  EXPECT_NEAR(r.latitude, g(0), 1e-12);
  EXPECT_NEAR(r.longitude, g(1), 1e-12);
  EXPECT_NEAR(r.altitude, g(2), 1e-9);
  EXPECT_GT(r.latitude - c.latitude_deg, 4e-6);  // 0.5 m north
}

// The row: t = step dt, then latitude, longitude, altitude and the ENU velocity.
TEST(Gps, ItsRowIsTheTimeThenTheFix) {
  qs::SensorSuite suite = qs::test::alone<qs::GpsSensor>(qs::GpsConfig());
  qs::State x = qs::test::level_at(Vector3d(3.0, -4.0, 20.0));
  x.velocity = Vector3d(0.5, -1.5, 2.0);
  const qs::GpsReading r = qs::test::sample<qs::GpsSensor>(suite, x, 7);
  EXPECT_EQ(
      qs::test::row_of<qs::GpsSensor>(suite, 0.25),
      (std::vector<double>{1.75, r.latitude, r.longitude, r.altitude, r.velocity.x(), r.velocity.y(), r.velocity.z()}));
  EXPECT_NE(r.velocity, x.velocity);  // with its noise
}
