// Helpers shared by the sensors' tests: a state, an exact configuration, a
// suite with one sensor alone on every step, its sample and its row.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "quadrotor_sim/core/sensors/sensor_suite.hpp"

namespace quadrotor_sim::test {

/// At p, level but for a roll about x then a yaw about z.
inline State level_at(const Eigen::Vector3d& p, double roll = 0.0, double yaw = 0.0) {
  State x;
  x.position = p;
  x.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  return x;
}

/// A sensor's default configuration without noise (exact readings).
template <typename Config>
Config exact() {
  Config c;
  c.noise = false;
  return c;
}

/// The physics step of alone(): 1 ms.
constexpr double kAloneDt = 0.001;

/// A suite with only the sensor whose traits are S on, configured as `c`
/// (its delay too), sampling every step of kAloneDt; `scene`: the world's
/// shapes it sees (nullptr: none).
template <typename S>
SensorSuite alone(const typename S::Config& c, double ground_height = 0.0, bool ground = true,
                  const Scene* scene = nullptr) {
  SensorsConfig sensors;
  for (int i = 0; i < kSensorCount; ++i) sensor_common(sensors, static_cast<Sensor>(i)).enabled = false;
  config_of<S>(sensors) = c;
  config_of<S>(sensors).enabled = true;
  config_of<S>(sensors).rate = 1.0 / kAloneDt;
  return SensorSuite(sensors, schedule_sensors(sensors, kAloneDt, "test"), ground_height, ground, scene);
}

/// Samples `suite` at step k in state x (at rest otherwise) and returns S's
/// latest reading, expecting it fresh.
template <typename S>
typename S::Reading sample(SensorSuite& suite, const State& x, long k = 1) {
  SensorTruth truth;
  truth.state = &x;
  suite.sample(k, truth);
  EXPECT_TRUE(suite.fresh(SensorOf<S>::value)) << "step " << k;
  return suite.slot<S>().last().reading;
}

/// S's row of `suite`'s latest reading (sensor_rows()), its time at steps of dt.
template <typename S>
std::vector<double> row_of(const SensorSuite& suite, double dt) {
  for (const SensorRow& r : sensor_rows()) {
    if (r.sensor != SensorOf<S>::value) continue;
    std::vector<double> out(r.columns.size());
    r.write(suite, dt, out.data());
    return out;
  }
  ADD_FAILURE() << "no row";
  return {};
}

}  // namespace quadrotor_sim::test
