// Typed reads from a YAML document that turn every problem into one error
// naming the file and the dotted key (used by the airframe and controller
// loaders). Internal to quadrotor_sim; no ROS.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace quadrotor_sim {

inline std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// Reads typed values out of one YAML document and turns every problem into
// an Error that names the file and the dotted key; also checks the ranges of
// values read, with the same kind of message.
template <typename Error>
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(source_ + ": key '" + key + "': " + what);
  }

  /// Every key of `map` is one of `known`, or throws naming `key`.KEY.
  void check_keys(const YAML::Node& map, const std::string& key, const std::vector<std::string>& known) const {
    for (const auto& kv : map) {
      const std::string name = kv.first.Scalar();
      bool found = false;
      for (const std::string& k : known) found = found || k == name;
      if (!found) fail(key.empty() ? name : key + "." + name, "unknown key");
    }
  }

  YAML::Node child(const YAML::Node& map, const std::string& name,
                   const std::string& key, bool required) const {
    if (!map.IsMap()) fail(key, "expected a mapping");
    const YAML::Node node = map[name];
    if (!node && required) fail(key, "missing");
    return node;
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail(key, "must be finite, got " + node.Scalar());
    return value;
  }

  double number(const YAML::Node& map, const std::string& name,
                const std::string& key) const {
    return number(child(map, name, key, true), key);
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(key, "expected a list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key) const {
    const std::vector<double> v = numbers(node, key);
    if (v.size() != 3) fail(key, "expected 3 numbers, got " + std::to_string(v.size()));
    return {v[0], v[1], v[2]};
  }

  Eigen::Vector3d vector3(const YAML::Node& map, const std::string& name,
                          const std::string& key) const {
    return vector3(child(map, name, key, true), key);
  }

  void positive(double x, const std::string& key) const {
    if (!(std::isfinite(x) && x > 0.0)) fail(key, "must be > 0, got " + format_number(x));
  }
  void positive(const Eigen::Vector3d& v, const std::string& key) const {
    for (int k = 0; k < 3; ++k) positive(v(k), key);
  }
  void non_negative(double x, const std::string& key) const {
    if (!(std::isfinite(x) && x >= 0.0)) fail(key, "must be >= 0, got " + format_number(x));
  }
  void non_negative(const Eigen::Vector3d& v, const std::string& key) const {
    for (int k = 0; k < 3; ++k) non_negative(v(k), key);
  }

  bool boolean(const YAML::Node& node, const std::string& key) const {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false");
    }
  }

 private:
  std::string source_;
};

/// Parses YAML text into a mapping node or throws Error naming the source.
template <typename Error>
YAML::Node load_yaml_mapping(const std::string& yaml_text, const std::string& source,
                             const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw Error(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw Error(source + ": expected a YAML mapping of " + what);
  return root;
}

/// The whole text of a file, or throws Error.
template <typename Error>
std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream file(path);
  if (!file) throw Error(path + ": cannot open the " + what);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace quadrotor_sim
