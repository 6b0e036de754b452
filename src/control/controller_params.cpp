#include "quadrotor_sim/control/controller_params.hpp"

#include <cmath>

#include "quadrotor_sim/core/attitude.hpp"
#include "quadrotor_sim/core/yaml_reader.hpp"

namespace quadrotor_sim {
namespace {

using Reader = YamlReader<ControllerParamsError>;

PidGains pid(const Reader& in, const YAML::Node& root, const std::string& name) {
  const YAML::Node m = in.child(root, name, name, true);
  PidGains g;
  g.kp = in.vector3(m, "p", name + ".p");
  g.ki = in.vector3(m, "i", name + ".i");
  g.kd = in.vector3(m, "d", name + ".d");
  g.integral_limit = in.vector3(m, "i_limit", name + ".i_limit");
  return g;
}

}  // namespace

ControllerParams parse_controller_params(const std::string& yaml_text, const std::string& source) {
  const Reader in(source);
  const YAML::Node root = load_yaml_mapping<ControllerParamsError>(yaml_text, source, "controller keys");
  ControllerParams p;
  p.position_p = in.vector3(in.child(root, "position", "position", true), "p", "position.p");
  p.velocity = pid(in, root, "velocity");
  p.attitude_p = in.vector3(in.child(root, "attitude", "attitude", true), "p", "attitude.p");
  p.rate = pid(in, root, "rate");
  const YAML::Node limits = in.child(root, "limits", "limits", true);
  p.max_tilt = in.number(limits, "max_tilt_deg", "limits.max_tilt_deg") * kRadPerDeg;
  p.max_speed_xy = in.number(limits, "max_speed_xy", "limits.max_speed_xy");
  p.max_speed_z = in.number(limits, "max_speed_z", "limits.max_speed_z");
  p.max_acceleration = in.number(limits, "max_acceleration", "limits.max_acceleration");
  p.max_rate = in.vector3(limits, "max_rate_deg", "limits.max_rate_deg") * kRadPerDeg;
  p.gravity_feedforward =
      in.boolean(in.child(root, "gravity_feedforward", "gravity_feedforward", true), "gravity_feedforward");
  validate_controller_params(p, source);
  return p;
}

void validate_controller_params(const ControllerParams& p, const std::string& source) {
  const Reader in(source);
  in.non_negative(p.position_p, "position.p");
  for (const auto& [g, name] : {std::pair<const PidGains&, std::string>{p.velocity, "velocity"},
                                std::pair<const PidGains&, std::string>{p.rate, "rate"}}) {
    in.non_negative(g.kp, name + ".p");
    in.non_negative(g.ki, name + ".i");
    in.non_negative(g.kd, name + ".d");
    in.non_negative(g.integral_limit, name + ".i_limit");
  }
  in.non_negative(p.attitude_p, "attitude.p");
  in.positive(p.max_tilt, "limits.max_tilt_deg");
  if (p.max_tilt >= M_PI / 2) in.fail("limits.max_tilt_deg", "must be below 90");
  in.positive(p.max_speed_xy, "limits.max_speed_xy");
  in.positive(p.max_speed_z, "limits.max_speed_z");
  in.positive(p.max_acceleration, "limits.max_acceleration");
  in.positive(p.max_rate, "limits.max_rate_deg");
}

ControllerParams load_controller_params(const std::string& path) {
  return parse_controller_params(read_text_file<ControllerParamsError>(path, "controller file"), path);
}

}  // namespace quadrotor_sim
