// The magnetometer: the WMM's field elements in the world, turned into the
// body by its attitude, and its row.
#include <gtest/gtest.h>

#include <vector>

#include "quadrotor_sim/core/sensors/magnetometer.hpp"
#include "sensor_test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// Yawing the body by psi turns the world field by -psi in the body frame.
TEST(Magnetometer, YawRotatesTheFieldByMinusPsiInTheBody) {
  const qs::MagnetometerConfig c = qs::test::exact<qs::MagnetometerConfig>();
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

// Sampled in the suite: the body's attitude (rolled 180 deg, the vertical
// field's sign flips) and the fixed bias, then the row t, bx, by, bz.
TEST(Magnetometer, SamplesTheBodysAttitudeAndItsRowIsTheField) {
  qs::MagnetometerConfig c;
  c.sigma = 0.0;
  c.bias = Vector3d(1e-6, 0.0, 0.0);
  qs::SensorSuite suite = qs::test::alone<qs::MagnetometerSensor>(c);
  const Vector3d m =
      qs::test::sample<qs::MagnetometerSensor>(suite, qs::test::level_at(Vector3d::Zero(), M_PI), 4).magnetic_field;
  const Vector3d world = qs::magnetic_field_enu(3.0, 63.5, 48e-6);
  EXPECT_NEAR((m - Vector3d(world.x() + 1e-6, -world.y(), -world.z())).norm(), 0.0, 1e-18);
  EXPECT_EQ(qs::test::row_of<qs::MagnetometerSensor>(suite, 0.5), (std::vector<double>{2.0, m.x(), m.y(), m.z()}));
}
