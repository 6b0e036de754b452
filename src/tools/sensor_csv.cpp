#include "sensor_csv.hpp"

#include <cstdio>

#include "command_line.hpp"

namespace quadrotor_sim::cli {

SensorCsv::SensorCsv(const std::string& prefix, const SensorSuite& suite) : files_(kSensorCount) {
  for (const SensorRow& row : sensor_rows()) {
    if (!suite.schedule().on(row.sensor)) continue;
    const std::string path = prefix + "." + sensor_key(row.sensor) + ".csv";
    auto& file = files_[static_cast<int>(row.sensor)];
    file = std::make_unique<std::ofstream>(path);
    if (!*file) bad("--sensors: cannot write '" + path + "'");
    for (std::size_t i = 0; i < row.csv_columns.size(); ++i) *file << (i ? "," : "") << row.csv_columns[i];
    *file << '\n';
    paths_.push_back(path);
  }
}

void SensorCsv::write_fresh(const SensorSuite& s, double dt) {
  for (const SensorRow& row : sensor_rows()) {
    const auto& file = files_[static_cast<int>(row.sensor)];
    if (!file || !s.fresh(row.sensor)) continue;
    values_.resize(row.columns.size());
    row.write(s, dt, values_.data());
    // t to 9 significant digits; the values to 17: the bits read back as they were.
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", values_[0]);
    *file << buf;
    for (std::size_t i = 1; i < values_.size(); ++i) {
      std::snprintf(buf, sizeof buf, ",%.17g", values_[i]);
      *file << buf;
    }
    *file << '\n';
  }
}

bool SensorCsv::good() const {
  for (const auto& f : files_) {
    if (f && !(f->flush())) return false;
  }
  return true;
}

}  // namespace quadrotor_sim::cli
