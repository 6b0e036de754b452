// The barometer against the ISA troposphere, its bias's random walk, its
// mounting's height, and its row.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quadrotor_sim/core/sensors/barometer.hpp"
#include "sensor_test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

// ISA troposphere, geopotential altitude: 101325.0 Pa at 0 m, 89874.6 Pa
// at 1000 m (ICAO Doc 7488, table), 288.15 K and 281.65 K.
TEST(Barometer, ReadsTheStandardAtmosphere) {
  EXPECT_NEAR(qs::isa_pressure(0.0), 101325.0, 0.1);
  EXPECT_NEAR(qs::isa_pressure(1000.0), 89874.6, 0.1);
  EXPECT_NEAR(qs::isa_temperature(1000.0), 281.65, 1e-9);
  const qs::BarometerConfig c = qs::test::exact<qs::BarometerConfig>();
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

// In the suite the world origin is sensors.gps.reference's altitude: a
// sensor 0.5 m above the centre of mass of a body upside down at z = 100 m
// is at 488 + 99.5 m. The row: t, Pa, K.
TEST(Barometer, ReadsAtItsMountingAboveTheOriginsAltitude) {
  qs::BarometerConfig c = qs::test::exact<qs::BarometerConfig>();
  c.mounting.position = Vector3d(0.0, 0.0, 0.5);
  qs::SensorSuite suite = qs::test::alone<qs::BarometerSensor>(c);
  ASSERT_DOUBLE_EQ(suite.config().gps.altitude_m, 488.0);
  const qs::BarometerReading r =
      qs::test::sample<qs::BarometerSensor>(suite, qs::test::level_at(Vector3d(0.0, 0.0, 100.0), M_PI), 3);
  EXPECT_NEAR(r.pressure, qs::isa_pressure(587.5), 1e-9);
  EXPECT_NEAR(r.temperature, qs::isa_temperature(587.5), 1e-12);
  EXPECT_EQ(qs::test::row_of<qs::BarometerSensor>(suite, 0.1),
            (std::vector<double>{0.1 * 3, r.pressure, r.temperature}));
}
