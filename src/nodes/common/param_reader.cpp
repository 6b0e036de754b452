#include "quadrotor_sim/nodes/common/param_reader.hpp"

#include "quadrotor_sim/core/config/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace quadrotor_sim {
namespace {

const char* type_name(const XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: return "a boolean";
    case XmlRpc::XmlRpcValue::TypeInt: return "an integer";
    case XmlRpc::XmlRpcValue::TypeDouble: return "a number";
    case XmlRpc::XmlRpcValue::TypeString: return "a string";
    case XmlRpc::XmlRpcValue::TypeArray: return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct: return "a mapping";
    default: return "a value of another type";
  }
}

std::string shown(const XmlRpc::XmlRpcValue& v) {
  std::string s = type_name(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) s += " '" + static_cast<std::string>(XmlRpc::XmlRpcValue(v)) + "'";
  return s;
}

bool as_number(const XmlRpc::XmlRpcValue& value, double& out) {
  XmlRpc::XmlRpcValue v = value;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    out = static_cast<int>(v);
    return true;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    out = static_cast<double>(v);
    return std::isfinite(out);
  }
  return false;
}

}  // namespace

bool ParamReader::get(const std::string& name, XmlRpc::XmlRpcValue& v) {
  read_.insert(name);
  return pnh_.getParam(name, v);
}

void ParamReader::fail(const std::string& name, const std::string& what, const XmlRpc::XmlRpcValue& v) const {
  throw std::runtime_error("parameter " + display(name) + " must be " + what + ", got " + shown(v));
}

double ParamReader::number(const std::string& name, double fallback) {
  XmlRpc::XmlRpcValue v;
  if (!get(name, v)) return fallback;
  double x = 0.0;
  if (!as_number(v, x)) fail(name, "a finite number", v);
  return x;
}

double ParamReader::positive(const std::string& name, double fallback) {
  const double x = number(name, fallback);
  if (!(x > 0.0)) throw std::runtime_error("parameter " + display(name) + " must be > 0, got " + std::to_string(x));
  return x;
}

double ParamReader::non_negative(const std::string& name, double fallback) {
  const double x = number(name, fallback);
  if (!(x >= 0.0)) throw std::runtime_error("parameter " + display(name) + " must be >= 0, got " + std::to_string(x));
  return x;
}

int ParamReader::integer(const std::string& name, int fallback, int at_least) {
  XmlRpc::XmlRpcValue v;
  int x = fallback;
  if (get(name, v)) {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) fail(name, "an integer", v);
    x = static_cast<int>(v);
  }
  if (x < at_least) {
    throw std::runtime_error("parameter " + display(name) + " must be >= " + std::to_string(at_least) + ", got " +
                             std::to_string(x));
  }
  return x;
}

bool ParamReader::boolean(const std::string& name, bool fallback) {
  XmlRpc::XmlRpcValue v;
  if (!get(name, v)) return fallback;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) fail(name, "true or false", v);
  return static_cast<bool>(v);
}

std::string ParamReader::text(const std::string& name, const std::string& fallback) {
  XmlRpc::XmlRpcValue v;
  if (!get(name, v)) return fallback;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString) fail(name, "a string", v);
  return static_cast<std::string>(v);
}

Eigen::Vector3d ParamReader::vector3(const std::string& name, const Eigen::Vector3d& fallback) {
  XmlRpc::XmlRpcValue v;
  if (!get(name, v)) return fallback;
  Eigen::Vector3d out;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
    // From the command line (_name:=[1,2,3]) a list arrives as text: read it as YAML.
    YAML::Node n;
    try {
      n = YAML::Load(static_cast<std::string>(v));
    } catch (const YAML::Exception&) {
      fail(name, "a list of 3 finite numbers", v);
    }
    bool ok = n.IsSequence() && n.size() == 3;
    for (int k = 0; ok && k < 3; ++k) {
      try {
        out(k) = n[k].as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
      ok = ok && std::isfinite(out(k));
    }
    if (!ok) fail(name, "a list of 3 finite numbers", v);
    return out;
  }
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != 3) fail(name, "a list of 3 finite numbers", v);
  for (int k = 0; k < 3; ++k) {
    if (!as_number(v[k], out(k))) fail(name, "a list of 3 finite numbers", v);
  }
  return out;
}

std::optional<YAML::Node> ParamReader::yaml(const std::string& name) {
  XmlRpc::XmlRpcValue v;
  if (!get(name, v)) return std::nullopt;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString) return to_yaml(v);
  // A string is YAML text: roscpp sets `_name:={a: 1}` on the command line
  // as the string "{a: 1}", where roslaunch's rosparam gives a mapping.
  try {
    return YAML::Load(static_cast<std::string>(v));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("parameter ~" + name + " is not valid YAML: " + e.msg);
  }
}

void ParamReader::reject_unknown() const {
  std::vector<std::string> names;
  if (!ros::param::getParamNames(names)) return;
  const std::string prefix = pnh_.getNamespace() + "/";
  const std::vector<std::string> known(read_.begin(), read_.end());
  std::string unknown;
  for (const std::string& full : names) {
    if (full.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = full.substr(prefix.size());
    // A parameter of a mapping (~imu/accel_noise) counts as read when its
    // mapping or itself was.
    bool is_read = false;
    for (std::string part = rest;; part = part.substr(0, part.rfind('/'))) {
      if (read_.count(part)) {
        is_read = true;
        break;
      }
      if (part.find('/') == std::string::npos) break;
    }
    if (is_read) continue;
    const std::string near = nearest_key(rest, known);
    unknown += (unknown.empty() ? "" : "; ") + display(rest) + (near.empty() ? "" : " (did you mean " + display(near) + "?)");
  }
  if (!unknown.empty()) throw std::runtime_error("unknown parameter: " + unknown);
}

YAML::Node to_yaml(const XmlRpc::XmlRpcValue& value) {
  XmlRpc::XmlRpcValue v = value;
  YAML::Node n;
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: n = static_cast<bool>(v); break;
    case XmlRpc::XmlRpcValue::TypeInt: n = static_cast<int>(v); break;
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(v));
      n = std::string(buf);
      break;
    }
    case XmlRpc::XmlRpcValue::TypeString: n = static_cast<std::string>(v); break;
    case XmlRpc::XmlRpcValue::TypeArray:
      n = YAML::Node(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) n.push_back(to_yaml(v[i]));
      break;
    case XmlRpc::XmlRpcValue::TypeStruct:
      n = YAML::Node(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it) n[it->first] = to_yaml(it->second);
      break;
    default: break;
  }
  return n;
}

}  // namespace quadrotor_sim
