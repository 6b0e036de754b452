// The sensors on the World's schedule: rates on the step grid, delays,
// determinism, and a rate the physics cannot give named by its key.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "quadrotor_sim/core/runtime/world.hpp"
#include "quadrotor_sim/core/sensors/sensor_suite.hpp"
#include "test_util.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;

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
    if (s.fresh(qs::Sensor::kMagnetometer)) out.push_back(s.magnetometer().reading.magnetic_field.x());
    if (s.fresh(qs::Sensor::kBarometer)) out.push_back(s.barometer().reading.pressure);
    if (s.fresh(qs::Sensor::kRangefinder)) out.push_back(s.rangefinder().reading.range);
    if (s.fresh(qs::Sensor::kNoisyOdometry)) out.push_back(s.noisy_odometry().reading.position.x());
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
