#include "quadrotor_sim/core/sensors/sensor.hpp"

#include <cmath>
#include <utility>

#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"

namespace quadrotor_sim {
namespace {

using Reader = YamlReader<AirframeError>;

}  // namespace

Eigen::Matrix3d Mounting::rotation() const {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

SensorYaml::SensorYaml(YAML::Node map, std::string path, std::string source)
    : map_(std::move(map)), path_(std::move(path)), source_(std::move(source)) {}

void SensorYaml::number(const char* name, double& out) const {
  if (const YAML::Node n = map_[name]) out = Reader(source_).number(n, key(name));
}

void SensorYaml::vector3(const char* name, Eigen::Vector3d& out) const {
  if (const YAML::Node n = map_[name]) out = Reader(source_).vector3(n, key(name));
}

void SensorYaml::boolean(const char* name, bool& out) const {
  if (const YAML::Node n = map_[name]) out = Reader(source_).boolean(n, key(name));
}

void SensorYaml::integer(const char* name, int& out) const {
  const YAML::Node n = map_[name];
  if (!n) return;
  const double x = Reader(source_).number(n, key(name));
  if (x != std::floor(x) || std::abs(x) > 1e9) Reader(source_).fail(key(name), "expected a whole number, got " + format_number(x));
  out = static_cast<int>(x);
}

void SensorYaml::numbers(const char* name, std::vector<double>& out) const {
  if (const YAML::Node n = map_[name]) out = Reader(source_).numbers(n, key(name));
}

std::optional<SensorYaml> SensorYaml::mapping(const char* name, const std::vector<std::string>& known) const {
  const YAML::Node n = map_[name];
  if (!n) return std::nullopt;
  Reader(source_).check_keys(n, key(name), known);
  return SensorYaml(n, key(name), source_);
}

SensorYaml SensorYaml::child(const char* name) const { return SensorYaml(map_[name], key(name), source_); }

std::string SensorYaml::key(const std::string& name) const { return key_path(path_, name); }

void SensorYaml::read_sensor(SensorCommon& c, const std::vector<Number>& numbers, std::vector<std::string> others,
                             const std::function<void(const SensorYaml&)>& read_others) const {
  if (!map_) return;
  std::vector<std::string> known = {"enabled", "rate", "noise", "mounting"};
  known.insert(known.end(), others.begin(), others.end());
  for (const Number& k : numbers) known.push_back(k.name);
  Reader(source_).check_keys(map_, path_, known);
  boolean("enabled", c.enabled);
  number("rate", c.rate);
  boolean("noise", c.noise);
  if (const std::optional<SensorYaml> m = mapping("mounting", {"position", "rpy"})) {
    m->vector3("position", c.mounting.position);
    m->vector3("rpy", c.mounting.rpy);
  }
  for (const Number& k : numbers) number(k.name, *k.field);
  if (read_others) read_others(*this);
}

SensorCheck::SensorCheck(std::string path, std::string source) : path_(std::move(path)), source_(std::move(source)) {}

std::string SensorCheck::key(const std::string& name) const { return key_path(path_, name); }

SensorCheck SensorCheck::inner(const std::string& name) const { return SensorCheck(key(name), source_); }

void SensorCheck::fail(const std::string& name, const std::string& what) const {
  Reader(source_).fail(key(name), what);
}

void SensorCheck::positive(double x, const std::string& name) const { Reader(source_).positive(x, key(name)); }

void SensorCheck::non_negative(double x, const std::string& name) const { Reader(source_).non_negative(x, key(name)); }

void SensorCheck::finite(double x, const std::string& name) const {
  if (!std::isfinite(x)) fail(name, "must be finite");
}

void SensorCheck::range_limits(double min_range, double max_range) const {
  non_negative(min_range, "min_range");
  positive(max_range, "max_range");
  if (min_range >= max_range) {
    fail("max_range", "must be greater than " + key("min_range") + " (" + format_number(min_range) + ")");
  }
}

void SensorCheck::finite(const Eigen::Vector3d& v, const std::string& name) const {
  if (!v.allFinite()) fail(name, "must be finite");
}

void SensorCheck::common(const SensorCommon& c) const {
  positive(c.rate, "rate");
  finite(c.mounting.position, "mounting.position");
  finite(c.mounting.rpy, "mounting.rpy");
}

void write_pose_twist(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const Eigen::Vector3d& v,
                      const Eigen::Vector3d& omega, double* row) {
  write_vector3(p, row);
  row[3] = q.w();
  row[4] = q.x();
  row[5] = q.y();
  row[6] = q.z();
  write_vector3(v, row + 7);
  write_vector3(omega, row + 10);
}

}  // namespace quadrotor_sim
