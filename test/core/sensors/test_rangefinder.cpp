// The rangefinder: the beam against the ground plane and the world's
// shapes (the nearer), REP 117's infinities,
// and its row.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "quadrotor_sim/core/geometry/scene.hpp"
#include "quadrotor_sim/core/sensors/rangefinder.hpp"
#include "sensor_test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

// Pointing down (the default mounting): h / cos(phi) at roll phi; +Inf
// beyond max_range and when the beam misses the ground, -Inf below
// min_range (REP 117).
TEST(Rangefinder, ReadsHeightOverCosineOfTiltWithinRange) {
  qs::SensorSuite suite = qs::test::alone<qs::RangefinderSensor>(qs::test::exact<qs::RangefinderConfig>(), 0.5, true);
  const auto range = [&](const qs::State& x) { return qs::test::sample<qs::RangefinderSensor>(suite, x).range; };
  const double inf = std::numeric_limits<double>::infinity();
  for (double phi : {0.0, 0.2, -0.5, 1.0}) {
    EXPECT_NEAR(range(qs::test::level_at(Vector3d(1, 2, 3.5), phi, 0.7)), 3.0 / std::cos(phi), 1e-12) << phi;
  }
  EXPECT_EQ(range(qs::test::level_at(Vector3d(0, 0, 13.0))), inf);
  EXPECT_EQ(range(qs::test::level_at(Vector3d(0, 0, 0.6))), -inf);
  EXPECT_EQ(range(qs::test::level_at(Vector3d(0, 0, 3.0), 2.0)), inf);  // pointing up
}

// Without a ground plane nothing is in range; the row: t, the range.
TEST(Rangefinder, WithoutGroundReadsPlusInfinityAndItsRowIsTheRange) {
  qs::SensorSuite suite = qs::test::alone<qs::RangefinderSensor>(qs::test::exact<qs::RangefinderConfig>(), 0.0, false);
  const qs::RangeReading r = qs::test::sample<qs::RangefinderSensor>(suite, qs::test::level_at(Vector3d(0, 0, 2.0)), 9);
  EXPECT_EQ(r.range, std::numeric_limits<double>::infinity());
  EXPECT_EQ(qs::test::row_of<qs::RangefinderSensor>(suite, 0.002), (std::vector<double>{9 * 0.002, r.range}));
}

// Over a box 1 m tall on the ground the beam reads the box's top; beside
// it, the ground; under the box's top but for min_range, -Inf (REP 117).
TEST(Rangefinder, OverABoxReadsItsTop) {
  qs::WorldGeometry w;
  qs::Shape box;
  box.type = qs::ShapeType::kBox;
  box.name = "box";
  box.position = Vector3d(0.0, 0.0, 0.5);
  box.size = Vector3d(2.0, 2.0, 1.0);
  w.shapes = {box};
  w.entries = 1;
  const qs::Scene scene(w);
  qs::SensorSuite suite =
      qs::test::alone<qs::RangefinderSensor>(qs::test::exact<qs::RangefinderConfig>(), 0.0, true, &scene);
  const auto range = [&](const Vector3d& p, double roll = 0.0) {
    return qs::test::sample<qs::RangefinderSensor>(suite, qs::test::level_at(p, roll)).range;
  };
  EXPECT_NEAR(range(Vector3d(0.3, -0.4, 3.0)), 2.0, 1e-12);
  EXPECT_NEAR(range(Vector3d(0.3, -0.4, 3.0), 0.3), 2.0 / std::cos(0.3), 1e-12);
  EXPECT_NEAR(range(Vector3d(5.0, 0.0, 3.0)), 3.0, 1e-12);  // beside it: the ground
  EXPECT_EQ(range(Vector3d(0.0, 0.0, 1.1)), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(range(Vector3d(0.0, 0.0, 3.0), 2.0), std::numeric_limits<double>::infinity());  // up: nothing
}
