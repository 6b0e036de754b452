// The offline runner's sensor output: one CSV per sensor that is on, a row
// per reading (the sensor's row of the core, sensor_rows()), stamped with
// the step it was measured at. No ROS.
#pragma once

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "quadrotor_sim/core/sensors/sensor_suite.hpp"

namespace quadrotor_sim::cli {

class SensorCsv {
 public:
  /// Opens PREFIX.<sensor>.csv for each sensor of `suite` that is on and
  /// writes its header; throws UsageError naming a file it cannot write.
  SensorCsv(const std::string& prefix, const SensorSuite& suite);
  /// Writes a row for each sensor with a fresh reading (after a World step).
  void write_fresh(const SensorSuite& suite, double dt);
  /// Whether every file took every row.
  bool good() const;
  /// The files, in the order of the sensors.
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  std::vector<std::unique_ptr<std::ofstream>> files_;  ///< by sensor; null: off
  std::vector<std::string> paths_;
  std::vector<double> values_;  ///< the row being written
};

}  // namespace quadrotor_sim::cli
