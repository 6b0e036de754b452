// Strict private parameters: every one read through this, so a value of the
// wrong type or range stops the node with an error naming the parameter
// (as the airframe loader does for its keys), and a private parameter that
// nothing reads is reported with the nearest known name.
#pragma once

#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <climits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "quadrotor_sim/core/config/options.hpp"

namespace quadrotor_sim {

class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& pnh) : pnh_(pnh) {}

  /// An int or a double (YAML and roslaunch write 1 for 1.0); finite.
  double number(const std::string& name, double fallback);
  double positive(const std::string& name, double fallback);      ///< > 0
  double non_negative(const std::string& name, double fallback);  ///< >= 0
  int integer(const std::string& name, int fallback, int at_least);
  bool boolean(const std::string& name, bool fallback);
  std::string text(const std::string& name, const std::string& fallback);
  Eigen::Vector3d vector3(const std::string& name, const Eigen::Vector3d& fallback);
  /// Any value (a list, a mapping, or YAML text in a string) as YAML, for a
  /// ROS-free parser; none if unset.
  std::optional<YAML::Node> yaml(const std::string& name);
  bool has(const std::string& name) const { return pnh_.hasParam(name); }
  /// Marks names as known without reading them (set by others, such as
  /// dynamic_reconfigure).
  void allow(const std::vector<std::string>& names) { read_.insert(names.begin(), names.end()); }

  /// Throws std::runtime_error listing every private parameter that was
  /// neither read nor allowed, each with the nearest known name.
  void reject_unknown() const;

  /// "~name" as the node resolves it, for messages.
  std::string display(const std::string& name) const { return "~" + name; }
  /// The full name ("/uav1/simulator/name"), for warnings: which node's.
  std::string resolved(const std::string& name) const { return pnh_.resolveName(name); }

 private:
  bool get(const std::string& name, XmlRpc::XmlRpcValue& v);
  [[noreturn]] void fail(const std::string& name, const std::string& what, const XmlRpc::XmlRpcValue& v) const;

  ros::NodeHandle pnh_;
  std::set<std::string> read_;
};

/// Reads each row of `table` that is set, as a private parameter of its
/// name and its row's type, into `options` (a row not set keeps the value
/// options has), then checks them all (check_options): the error names the
/// parameter. Rows of YAML (bound to nothing) are the caller's to read.
/// Every row's name is a known parameter (reject_unknown).
template <typename Options>
void read_options(ParamReader& params, const std::vector<Option<Options>>& table, Options& options) {
  for (const Option<Options>& row : table) {
    params.allow({row.name});  // known, for the nearest name of a misspelt one
    if (!params.has(row.name)) continue;
    const std::string& n = row.name;
    std::visit(
        [&](auto field) {
          using F = decltype(field);
          if constexpr (std::is_same_v<F, double& (*)(Options&)>) {
            field(options) = params.number(n, 0.0);
          } else if constexpr (std::is_same_v<F, int& (*)(Options&)>) {
            field(options) = params.integer(n, 0, INT_MIN);
          } else if constexpr (std::is_same_v<F, bool& (*)(Options&)> ||
                               std::is_same_v<F, std::optional<bool>& (*)(Options&)>) {
            field(options) = params.boolean(n, false);
          } else if constexpr (std::is_same_v<F, std::string& (*)(Options&)>) {
            field(options) = params.text(n, "");
          } else if constexpr (std::is_same_v<F, Eigen::Vector3d& (*)(Options&)>) {
            field(options) = params.vector3(n, Eigen::Vector3d::Zero());
          } else if constexpr (std::is_same_v<F, std::optional<std::uint32_t>& (*)(Options&)>) {
            field(options) = static_cast<std::uint32_t>(params.integer(n, 0, 0));
          }
        },
        row.field);
  }
  check_options(table, options, "parameter ~");
}

/// An XmlRpc value (a parameter) as a YAML node: numbers, booleans,
/// strings, lists and mappings, at any depth.
YAML::Node to_yaml(const XmlRpc::XmlRpcValue& v);

}  // namespace quadrotor_sim
