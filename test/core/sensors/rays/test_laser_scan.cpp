// The 2D laser scanner: in a box room every beam reads the closed-form
// distance to the wall it meets, REP 117's infinities, and its keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "../sensor_test_util.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/sensors/rays/laser_scan.hpp"
#include "ray_test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A room x in [-a, a], y in [-b, b]: four walls 1 m thick, 10 m tall.
qs::Scene room(double a, double b) {
  return qs::test::scene_of({qs::test::box(Vector3d(a + 0.5, 0, 0), Vector3d(1, 2 * b + 2, 10)),
                             qs::test::box(Vector3d(-a - 0.5, 0, 0), Vector3d(1, 2 * b + 2, 10)),
                             qs::test::box(Vector3d(0, b + 0.5, 0), Vector3d(2 * a + 2, 1, 10)),
                             qs::test::box(Vector3d(0, -b - 0.5, 0), Vector3d(2 * a + 2, 1, 10))});
}

/// From (x0, y0) along the world angle phi to the walls of room(a, b).
double room_distance(double a, double b, double x0, double y0, double phi) {
  double s = kInf;
  const double c = std::cos(phi), si = std::sin(phi);
  if (c > 0) s = std::min(s, (a - x0) / c);
  if (c < 0) s = std::min(s, (-a - x0) / c);
  if (si > 0) s = std::min(s, (b - y0) / si);
  if (si < 0) s = std::min(s, (-b - y0) / si);
  return s;
}

}  // namespace

// Yawed by psi at (x0, y0) in the room: beam i at angle_min + i
// angle_increment reads the distance to the wall along psi plus its angle.
TEST(LaserScan, InABoxRoomReadsTheClosedFormDistances) {
  qs::LaserScanConfig c = qs::test::exact<qs::LaserScanConfig>();
  c.samples = 361;
  c.angle_min = -M_PI;
  c.angle_max = M_PI;
  const double a = 3.0, b = 2.0, x0 = 0.7, y0 = -0.4, psi = 0.3;
  const qs::Scene scene = room(a, b);
  qs::SensorSuite suite = qs::test::alone<qs::LaserScanSensor>(c, 0.0, false, &scene);
  const qs::LaserScanReading r =
      qs::test::sample<qs::LaserScanSensor>(suite, qs::test::level_at(Vector3d(x0, y0, 1.0), 0.0, psi));
  ASSERT_EQ(r.ranges.size(), 361u);
  EXPECT_DOUBLE_EQ(c.angle_increment(), 2 * M_PI / 360);
  for (int i = 0; i < 361; ++i) {
    const double theta = c.angle_min + i * c.angle_increment();
    EXPECT_NEAR(r.ranges[i], room_distance(a, b, x0, y0, psi + theta), 1e-5) << i;
  }
}

// REP 117: past max_range +inf, nearer than min_range -inf; with noise,
// the ranges scatter by sigma.
TEST(LaserScan, MinAndMaxRangeGiveMinusAndPlusInfinity) {
  qs::LaserScanConfig c = qs::test::exact<qs::LaserScanConfig>();
  c.samples = 3;
  c.angle_min = -0.1;
  c.angle_max = 0.1;
  c.min_range = 0.5;
  c.max_range = 5.0;
  const qs::State x = qs::test::level_at(Vector3d(0, 0, 1));
  for (const auto& [wall, expected] : {std::pair{0.3, -kInf}, std::pair{8.0, kInf}}) {
    const qs::Scene scene = qs::test::scene_of({qs::test::box(Vector3d(wall + 0.5, 0, 0), Vector3d(1, 10, 10))});
    qs::SensorSuite suite = qs::test::alone<qs::LaserScanSensor>(c, 0.0, false, &scene);
    for (const float s : qs::test::sample<qs::LaserScanSensor>(suite, x).ranges) EXPECT_EQ(s, expected) << wall;
  }
  qs::SensorSuite nothing = qs::test::alone<qs::LaserScanSensor>(c, 0.0, false);
  for (const float s : qs::test::sample<qs::LaserScanSensor>(nothing, x).ranges) EXPECT_EQ(s, kInf);
}

TEST(LaserScan, KeysAreStrictAndChecked) {
  const auto error_of = [](const std::string& section) { return qs::test::sensor_error("laser_scan", section); };
  EXPECT_EQ(error_of("{sample: 3}").rfind("test.yaml: key 'sensors.laser_scan.sample': unknown key", 0), 0u)
      << error_of("{sample: 3}");
  EXPECT_EQ(error_of("{samples: 0}").rfind("test.yaml: key 'sensors.laser_scan.samples': must be >= 1", 0), 0u);
  EXPECT_NE(error_of("{angle_min: 1, angle_max: 0}").find("sensors.laser_scan.angle_max"), std::string::npos);
  EXPECT_EQ(error_of("{samples: 10, angle_min: -1, angle_max: 1}"), "");
}
