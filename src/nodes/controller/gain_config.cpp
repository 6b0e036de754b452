#include "quadrotor_sim/nodes/controller/gain_config.hpp"

#include <dynamic_reconfigure/config_tools.h>

#include <stdexcept>

namespace quadrotor_sim {
namespace {

using dynamic_reconfigure::ConfigTools;

/// Throws unless the generated config has exactly the table's parameters.
void check_names(const dynamic_reconfigure::Config& msg) {
  std::size_t count = 0;
  for (const ControllerKey& k : controller_keys()) {
    for (int i = 0; i < k.size(); ++i, ++count) {
      const std::string name = k.parameter_name(i);
      bool b = false;
      double x = 0.0;
      const bool found = k.axes == ControllerKey::Axes::FLAG ? ConfigTools::getParameter(msg, name, b)
                                                             : ConfigTools::getParameter(msg, name, x);
      if (!found) throw std::logic_error("ControllerConfig has no parameter " + name);
    }
  }
  if (count != msg.doubles.size() + msg.bools.size() || !msg.ints.empty() || !msg.strs.empty()) {
    throw std::logic_error("ControllerConfig has parameters that controller_keys.def does not list");
  }
}

template <typename T>
void set(dynamic_reconfigure::Config& msg, const std::string& name, T value) {
  for (auto& entry : ConfigTools::getVectorForType(msg, value)) {
    if (entry.name == name) entry.value = value;
  }
}

}  // namespace

ControllerParams params_from_config(const ControllerConfig& c, const ControllerParams& base) {
  dynamic_reconfigure::Config msg;
  c.__toMessage__(msg);
  check_names(msg);
  ControllerParams p = base;
  for (const ControllerKey& k : controller_keys()) {
    if (k.axes == ControllerKey::Axes::FLAG) {
      ConfigTools::getParameter(msg, k.parameter_name(0), *k.flag(p));
      continue;
    }
    double* values = k.numbers(p);
    for (int i = 0; i < k.size(); ++i) {
      double x = 0.0;
      ConfigTools::getParameter(msg, k.parameter_name(i), x);
      values[i] = k.scale * x;
    }
  }
  return p;
}

ControllerConfig config_from_params(const ControllerParams& params) {
  ControllerConfig c = ControllerConfig::__getDefault__();
  dynamic_reconfigure::Config msg;
  c.__toMessage__(msg);
  check_names(msg);
  ControllerParams p = params;  // the table reads through non-const accessors
  for (const ControllerKey& k : controller_keys()) {
    if (k.axes == ControllerKey::Axes::FLAG) {
      set(msg, k.parameter_name(0), *k.flag(p));
      continue;
    }
    const double* values = k.numbers(p);
    for (int i = 0; i < k.size(); ++i) set(msg, k.parameter_name(i), values[i] / k.scale);
  }
  c.__fromMessage__(msg);
  return c;
}

}  // namespace quadrotor_sim
