#include "quadrotor_sim/control/controller_params.hpp"

#include <cmath>

#include "quadrotor_sim/core/yaml_reader.hpp"

namespace quadrotor_sim {
namespace {

using Reader = YamlReader<ControllerParamsError>;

Eigen::Vector3d vec(const Reader& in, const YAML::Node& map, const std::string& name,
                    const std::string& key) {
  return in.vector3(in.child(map, name, key, true), key);
}

PidGains pid(const Reader& in, const YAML::Node& root, const std::string& name) {
  const YAML::Node m = in.child(root, name, name, true);
  PidGains g;
  g.kp = vec(in, m, "p", name + ".p");
  g.ki = vec(in, m, "i", name + ".i");
  g.kd = vec(in, m, "d", name + ".d");
  g.integral_limit = vec(in, m, "i_limit", name + ".i_limit");
  return g;
}

constexpr double kDeg = M_PI / 180.0;

}  // namespace

ControllerParams parse_controller_params(const std::string& yaml_text, const std::string& source) {
  const Reader in(source);
  const YAML::Node root = load_yaml_mapping<ControllerParamsError>(yaml_text, source, "controller keys");
  ControllerParams p;
  p.position_p = vec(in, in.child(root, "position", "position", true), "p", "position.p");
  p.velocity = pid(in, root, "velocity");
  p.attitude_p = vec(in, in.child(root, "attitude", "attitude", true), "p", "attitude.p");
  p.rate = pid(in, root, "rate");
  const YAML::Node limits = in.child(root, "limits", "limits", true);
  p.max_tilt = in.number(limits, "max_tilt_deg", "limits.max_tilt_deg") * kDeg;
  p.max_speed_xy = in.number(limits, "max_speed_xy", "limits.max_speed_xy");
  p.max_speed_z = in.number(limits, "max_speed_z", "limits.max_speed_z");
  p.max_acceleration = in.number(limits, "max_acceleration", "limits.max_acceleration");
  p.max_rate = vec(in, limits, "max_rate_deg", "limits.max_rate_deg") * kDeg;
  p.gravity_feedforward =
      in.boolean(in.child(root, "gravity_feedforward", "gravity_feedforward", true), "gravity_feedforward");
  validate_controller_params(p, source);
  return p;
}

void validate_controller_params(const ControllerParams& p, const std::string& source) {
  const Reader in(source);
  auto non_negative = [&](const Eigen::Vector3d& v, const std::string& key) {
    if (!v.allFinite() || v.minCoeff() < 0.0) in.fail(key, "must be >= 0");
  };
  auto positive = [&](double x, const std::string& key) {
    if (!(std::isfinite(x) && x > 0.0)) in.fail(key, "must be > 0, got " + format_number(x));
  };
  non_negative(p.position_p, "position.p");
  for (const auto& [g, name] : {std::pair<const PidGains&, std::string>{p.velocity, "velocity"},
                                std::pair<const PidGains&, std::string>{p.rate, "rate"}}) {
    non_negative(g.kp, name + ".p");
    non_negative(g.ki, name + ".i");
    non_negative(g.kd, name + ".d");
    non_negative(g.integral_limit, name + ".i_limit");
  }
  non_negative(p.attitude_p, "attitude.p");
  positive(p.max_tilt, "limits.max_tilt_deg");
  if (p.max_tilt >= M_PI / 2) in.fail("limits.max_tilt_deg", "must be below 90");
  positive(p.max_speed_xy, "limits.max_speed_xy");
  positive(p.max_speed_z, "limits.max_speed_z");
  positive(p.max_acceleration, "limits.max_acceleration");
  if (!p.max_rate.allFinite() || p.max_rate.minCoeff() <= 0.0) in.fail("limits.max_rate_deg", "must be > 0");
}

ControllerParams load_controller_params(const std::string& path) {
  return parse_controller_params(read_text_file<ControllerParamsError>(path, "controller file"), path);
}

}  // namespace quadrotor_sim
