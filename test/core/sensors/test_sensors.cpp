// The GPS, magnetometer, barometer, rangefinder and noisy odometry against
// closed forms (GeographicLib's geodesic, the ISA, h / cos(phi)), the GPS
// error's Gauss-Markov statistics, and the sensors on the World's schedule:
// rates as step divisors, delays, determinism.
#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "quadrotor_sim/core/sensors/sensor_suite.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

qs::GpsConfig exact_gps() {
  qs::GpsConfig c;
  c.noise = false;
  return c;
}

qs::State level_at(const Vector3d& p, double roll = 0.0, double yaw = 0.0) {
  qs::State x;
  x.position = p;
  x.attitude = Quaterniond(AngleAxisd(yaw, Vector3d::UnitZ()) * AngleAxisd(roll, Vector3d::UnitX()));
  return x;
}

}  // namespace

TEST(Gps, AtTheReferenceWithoutNoiseReadsTheReference) {
  const qs::GpsConfig c = exact_gps();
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
  qs::GpsConfig c = exact_gps();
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

// Yawing the body by psi turns the world field by -psi in the body frame.
TEST(Magnetometer, YawRotatesTheFieldByMinusPsiInTheBody) {
  qs::MagnetometerConfig c;
  c.noise = false;
  qs::MagnetometerModel mag(c, qs::NoiseStream(0, 3));
  const Vector3d level = mag.measure(Quaterniond::Identity());
  EXPECT_NEAR((level - qs::magnetic_field_enu(3.0, 63.5, 48e-6)).norm(), 0.0, 1e-18);
  EXPECT_NEAR(level.norm(), 48e-6, 1e-18);
  EXPECT_LT(level.z(), 0.0);  // northern hemisphere: the field points down
  for (double psi : {0.3, -1.2, 2.9}) {
    const Vector3d m = mag.measure(Quaterniond(AngleAxisd(psi, Vector3d::UnitZ())));
    const Vector3d expected = AngleAxisd(-psi, Vector3d::UnitZ()) * level;
    EXPECT_NEAR((m - expected).norm() / 48e-6, 0.0, 1e-12) << psi;
  }
  // Declination 0, inclination 0: the field points north (world +y).
  EXPECT_NEAR((qs::magnetic_field_enu(0.0, 0.0, 1.0) - Vector3d::UnitY()).norm(), 0.0, 1e-15);
}

// ISA troposphere, geopotential altitude: 101325.0 Pa at 0 m, 89874.6 Pa
// at 1000 m (ICAO Doc 7488, table), 288.15 K and 281.65 K.
TEST(Barometer, ReadsTheStandardAtmosphere) {
  EXPECT_NEAR(qs::isa_pressure(0.0), 101325.0, 0.1);
  EXPECT_NEAR(qs::isa_pressure(1000.0), 89874.6, 0.1);
  EXPECT_NEAR(qs::isa_temperature(1000.0), 281.65, 1e-9);
  qs::BarometerConfig c;
  c.noise = false;
  qs::BarometerModel at_sea_level(c, 0.0, qs::NoiseStream(0, 4));
  EXPECT_NEAR(at_sea_level.measure(0.0).pressure, 101325.0, 0.1);
  EXPECT_NEAR(at_sea_level.measure(1000.0).pressure, 89874.6, 0.1);
  qs::BarometerModel high(c, 900.0, qs::NoiseStream(0, 4));
  EXPECT_NEAR(high.measure(100.0).pressure, 89874.6, 0.1);
  EXPECT_NEAR(high.measure(100.0).temperature, 281.65, 1e-9);
}

// The bias walks as sigma_b sqrt(t): over 10 000 runs of 100 s its spread
// is 0.1 Pa/sqrt(s) * 10 s^(1/2) = 1 Pa within 5 %.
TEST(Barometer, BiasRandomWalksAtItsRate) {
  qs::BarometerConfig c;
  c.sigma = 0.0;
  c.bias_random_walk = 0.1;
  c.rate = 50.0;
  double sum2 = 0.0;
  const int runs = 10000;
  for (int i = 0; i < runs; ++i) {
    qs::BarometerModel baro(c, 0.0, qs::NoiseStream(static_cast<std::uint32_t>(i), 4));
    for (int k = 0; k < 5000; ++k) baro.measure(0.0);
    sum2 += baro.bias() * baro.bias();
  }
  EXPECT_NEAR(std::sqrt(sum2 / runs), 1.0, 0.05);
}

// Pointing down (the default mounting): h / cos(phi) at roll phi; +Inf
// beyond max_range and when the beam misses the ground, -Inf below
// min_range (REP 117).
TEST(Rangefinder, ReadsHeightOverCosineOfTiltWithinRange) {
  qs::RangefinderConfig c;
  c.enabled = true;
  c.noise = false;
  qs::SensorsConfig sensors;
  sensors.rangefinder = c;
  qs::SensorSchedule schedule;
  schedule.cadence[static_cast<int>(qs::Sensor::kRangefinder)] = qs::Cadence(1000.0, 0.001, "rangefinder");
  qs::SensorSuite suite(sensors, schedule, 0.5, true);
  const auto range = [&](const qs::State& x) {
    qs::SensorTruth truth;
    truth.state = &x;
    suite.sample(1, truth);
    EXPECT_TRUE(suite.fresh(qs::Sensor::kRangefinder));
    return suite.range().reading.range;
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (double phi : {0.0, 0.2, -0.5, 1.0}) {
    EXPECT_NEAR(range(level_at(Vector3d(1, 2, 3.5), phi, 0.7)), 3.0 / std::cos(phi), 1e-12) << phi;
  }
  EXPECT_EQ(range(level_at(Vector3d(0, 0, 13.0))), inf);
  EXPECT_EQ(range(level_at(Vector3d(0, 0, 0.6))), -inf);
  EXPECT_EQ(range(level_at(Vector3d(0, 0, 3.0), 2.0)), inf);  // pointing up
}

namespace {

// Every sensor on, at `dt` physics, their readings after `steps` steps of a
// vehicle hovering in the air, as one string of numbers.
std::vector<double> record(std::uint32_t seed, long steps) {
  qs::WorldOptions o;
  o.dt = 0.001;
  o.status_rate = 0.0;
  qs::World w(o);
  qs::Airframe a = qs::test::shipped("hummingbird_x");
  a.sensors.rangefinder.enabled = a.sensors.noisy_odometry.enabled = true;
  a.sensors.gps.delay = 0.2;
  qs::VehicleOptions vo;
  vo.initial_position = Vector3d(0, 0, 2);
  vo.start_at_hover = true;
  vo.command_timeout = 100.0;
  vo.sensors.seed = seed;
  qs::Vehicle& v = w.add_vehicle(a, vo);
  std::vector<double> out;
  for (long k = 0; k < steps; ++k) {
    w.step();
    const qs::SensorSuite& s = v.sensors();
    if (s.fresh(qs::Sensor::kImu)) {
      for (int i = 0; i < 3; ++i) out.push_back(s.imu().reading.angular_velocity(i));
    }
    if (s.fresh(qs::Sensor::kGps)) {
      out.push_back(s.gps().reading.latitude);
      EXPECT_EQ(s.gps().step + 200, w.step_count());  // 0.2 s late
    }
    if (s.fresh(qs::Sensor::kMagnetometer)) out.push_back(s.magnetic_field().reading.x());
    if (s.fresh(qs::Sensor::kBarometer)) out.push_back(s.barometer().reading.pressure);
    if (s.fresh(qs::Sensor::kRangefinder)) out.push_back(s.range().reading.range);
    if (s.fresh(qs::Sensor::kNoisyOdometry)) out.push_back(s.odometry().reading.position.x());
    bool any = false;
    for (int i = 0; i < qs::kSensorCount; ++i) any = any || s.fresh(static_cast<qs::Sensor>(i));
    EXPECT_EQ(s.any_fresh(), any) << "step " << k;
  }
  return out;
}

}  // namespace

// Rates: 200 + 10 (less the 0.2 s delay) + 100 + 50 + 100 + 100 samples in
// a second; the same seed the same readings, another seed others.
TEST(SensorSuite, FallsDueOnItsRatesAndIsDeterministic) {
  const std::vector<double> a = record(1, 1000), b = record(1, 1000), c = record(2, 1000);
  EXPECT_EQ(a.size(), 200u * 3 + 8 + 100 + 50 + 100 + 100);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// The IMU at 200 Hz is the fastest sensor: one step in five has a reading,
// and a suite with every sensor off never has one.
TEST(SensorSuite, AnyFreshIsTrueOnTheStepsWithAReading) {
  const auto steps_with_a_reading = [](bool enabled) {
    qs::World w(qs::WorldOptions{});
    qs::VehicleOptions vo;
    vo.sensors.enabled = enabled;
    qs::Vehicle& v = w.add_vehicle(qs::test::shipped("hummingbird_x"), vo);
    int n = 0;
    for (int k = 0; k < 1000; ++k) {
      w.step();
      n += v.sensors().any_fresh() ? 1 : 0;
    }
    return n;
  };
  EXPECT_EQ(steps_with_a_reading(true), 200);
  EXPECT_EQ(steps_with_a_reading(false), 0);
}

TEST(SensorSuite, ARateAboveThePhysicsRateNamesTheKey) {
  qs::World w(qs::WorldOptions{});
  qs::Airframe a = qs::test::shipped("hummingbird_x");
  a.sensors.magnetometer.rate = 3000.0;
  try {
    w.add_vehicle(a, {});
    FAIL() << "no error";
  } catch (const qs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hummingbird_x.yaml: sensors.magnetometer.rate: 3000 Hz is above the "
                                         "physics rate 1000 Hz"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(w.size(), 0);
}

// Rates that do not divide the physics rate and delays that are not whole
// steps: each sample at the first step at or after its nominal time, each
// delayed reading released at the first step at or after its delay, so the
// long-run rates are exact.
TEST(SensorSuite, RatesThatDoNotDivideThePhysicsRateSampleOnTheStepGrid) {
  qs::WorldOptions o;
  o.dt = 0.003;  // 333.3 Hz: divides none of the default rates
  qs::World w(o);
  qs::Airframe a = qs::test::shipped("hummingbird_x");
  a.sensors.imu.rate = 200.0;
  a.sensors.gps.enabled = true;
  a.sensors.gps.rate = 10.0;
  a.sensors.gps.delay = 0.1;  // 33.3 steps: released after 34
  a.sensors.magnetometer.enabled = true;
  a.sensors.magnetometer.rate = 100.0;
  qs::Vehicle& v = w.add_vehicle(a, {});
  long imu = 0, gps = 0, mag = 0;
  long first_gps_step = -1;
  const long steps = 3000;  // 9 s
  for (long k = 1; k <= steps; ++k) {
    w.step();
    const qs::SensorSuite& s = v.sensors();
    if (s.fresh(qs::Sensor::kImu)) {
      ++imu;
      EXPECT_EQ(s.imu().step, k);
    }
    if (s.fresh(qs::Sensor::kGps)) {
      ++gps;
      if (first_gps_step < 0) first_gps_step = k;
      EXPECT_EQ(k - s.gps().step, 34) << k;  // measured 34 steps before
    }
    mag += s.fresh(qs::Sensor::kMagnetometer);
  }
  // Outputs at the nominal times n / rate in (0, 9 s]: 200 x 9, 100 x 9. The
  // GPS's n-th is measured at step ceil(33.33 n) and released 34 steps on:
  // by step 3000 for n <= 88.
  EXPECT_EQ(imu, 1800);
  EXPECT_EQ(mag, 900);
  EXPECT_EQ(gps, 88);
  EXPECT_EQ(first_gps_step, 34 + 34);  // measured at 0.1 s (step 34 = 0.102 s), released 34 steps on
}
