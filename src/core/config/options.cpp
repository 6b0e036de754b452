#include "quadrotor_sim/core/config/options.hpp"

#include <cmath>
#include <sstream>

#include "quadrotor_sim/core/config/config_error.hpp"

namespace quadrotor_sim {

bool OptionRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (low_open ? !(x > low) : !(x >= low)) return false;
  return x <= high;
}

std::string OptionRange::text() const {
  using options_detail::format_number;
  const bool bounded_low = std::isfinite(low);
  const bool bounded_high = std::isfinite(high);
  if (bounded_low && bounded_high) return "[" + format_number(low) + ", " + format_number(high) + "]";
  if (bounded_low) return (low_open ? "> " : ">= ") + format_number(low);
  if (bounded_high) return "<= " + format_number(high);
  return "";
}

const char* option_type_name(OptionType type) {
  switch (type) {
    case OptionType::kNumber: return "number";
    case OptionType::kInteger: return "integer";
    case OptionType::kBoolean: return "boolean";
    case OptionType::kText: return "string";
    case OptionType::kVector3: return "[x, y, z]";
    case OptionType::kYaml: return "YAML";
  }
  return "?";
}

namespace options_detail {

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(15);
  s << x;
  return s.str();
}

std::string default_text(const double& x) {
  // A launch file and the docs write a real number with its point: 0.5, 100.0, 1e+300.
  std::string text = format_number(x);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}
std::string default_text(const int& x) { return std::to_string(x); }
std::string default_text(const bool& x) { return x ? "true" : "false"; }
std::string default_text(const std::string& x) { return x; }
std::string default_text(const Eigen::Vector3d& x) {
  return "[" + default_text(x.x()) + ", " + default_text(x.y()) + ", " + default_text(x.z()) + "]";
}
std::string default_text(const std::optional<bool>& x) { return x ? default_text(*x) : ""; }
std::string default_text(const std::optional<std::uint32_t>& x) { return x ? std::to_string(*x) : ""; }

void check_finite(const std::string& where, const std::string& name, const Eigen::Vector3d& x) {
  if (!x.allFinite()) throw ConfigError(where + name + " must be finite");
}

void check_number(const std::string& where, const std::string& name, const OptionRange& range, double x) {
  if (range.contains(x)) return;
  const std::string wanted = range.text().empty() ? "a finite number" : range.text();
  std::ostringstream got;
  got << x;
  throw ConfigError(where + name + " must be " + wanted + ", got " + got.str());
}

}  // namespace options_detail
}  // namespace quadrotor_sim
