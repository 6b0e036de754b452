// Strict private parameters: every one read through this, so a value of the
// wrong type or range stops the node with an error naming the parameter
// (as the airframe loader does for its keys), and a private parameter that
// nothing reads is reported with the nearest known name.
#pragma once

#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>
#include <vector>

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

/// An XmlRpc value (a parameter) as a YAML node: numbers, booleans,
/// strings, lists and mappings, at any depth.
YAML::Node to_yaml(const XmlRpc::XmlRpcValue& v);

}  // namespace quadrotor_sim
