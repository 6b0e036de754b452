#include "quadrotor_sim/core/aero/aerodynamics.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "quadrotor_sim/core/dynamics/allocation.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "core/aero/aero_wrench.hpp"

namespace quadrotor_sim {

const std::vector<std::string>& aerodynamic_rotor_keys() {
  static const std::vector<std::string> keys{"time_constant_down", "spin_up_torque"};
  return keys;
}

void parse_aerodynamics(const YamlReader<AirframeError>& in, const YAML::Node& root, Airframe& a) {
  const YAML::Node rotors = in.child(root, "rotors", "rotors", true);
  if (const YAML::Node down = rotors["time_constant_down"]) {
    a.time_constant_down = in.number(down, "rotors.time_constant_down");
    in.positive(a.time_constant_down, "rotors.time_constant_down");
  }
  if (const YAML::Node spin_up = rotors["spin_up_torque"]) {
    a.spin_up_torque = in.boolean(spin_up, "rotors.spin_up_torque");
  }

  const YAML::Node aero = in.child(root, "aerodynamics", "aerodynamics", false);
  if (!aero) return;
  in.check_keys(aero, "aerodynamics",
                {"rotor_drag", "translational_lift", "flapping", "parasitic_drag", "ground_effect"});
  Aerodynamics& c = a.aerodynamics;
  if (const YAML::Node n = aero["rotor_drag"]) c.rotor_drag = in.vector3(n, "aerodynamics.rotor_drag");
  if (const YAML::Node n = aero["translational_lift"]) {
    c.translational_lift = in.number(n, "aerodynamics.translational_lift");
  }
  if (const YAML::Node n = aero["flapping"]) c.flapping = in.number(n, "aerodynamics.flapping");
  if (const YAML::Node n = aero["parasitic_drag"]) {
    c.parasitic_drag = in.vector3(n, "aerodynamics.parasitic_drag");
  }
  if (const YAML::Node ground = aero["ground_effect"]) {
    if (ground.IsNull()) in.fail("aerodynamics.ground_effect.rotor_radius", "missing");
    in.check_keys(ground, "aerodynamics.ground_effect", {"rotor_radius"});
    c.rotor_radius = in.number(ground, "rotor_radius", "aerodynamics.ground_effect.rotor_radius");
    in.positive(c.rotor_radius, "aerodynamics.ground_effect.rotor_radius");
  }
}

void validate_aerodynamics(const Airframe& a) {
  const YamlReader<AirframeError> in(a.source);
  const Aerodynamics& c = a.aerodynamics;
  in.non_negative(a.time_constant_down, "rotors.time_constant_down");
  in.non_negative(c.rotor_drag, "aerodynamics.rotor_drag");
  in.non_negative(c.translational_lift, "aerodynamics.translational_lift");
  in.non_negative(c.flapping, "aerodynamics.flapping");
  in.non_negative(c.parasitic_drag, "aerodynamics.parasitic_drag");
  in.non_negative(c.rotor_radius, "aerodynamics.ground_effect.rotor_radius");
}

AeroModel::AeroModel(const Airframe& a, bool ground_plane) {
  const Aerodynamics& c = a.aerodynamics;
  for (const RotorGeometry& g : a.rotors) r_.push_back(g.position);
  k_f_ = a.thrust_coefficient;
  k_rotor_ = c.rotor_drag;
  k_h_ = c.translational_lift;
  k_flap_ = c.flapping;
  c_D_ = c.parasitic_drag;
  const double R = c.rotor_radius;
  R_squared_over_16_ = R * R / 16.0;
  z_min_ = R / 2.0;
  rotor_drag_ = !k_rotor_.isZero(0.0);
  lift_ = k_h_ > 0.0;
  flapping_ = k_flap_ > 0.0;
  parasitic_ = !c_D_.isZero(0.0);
  ground_ = R > 0.0 && ground_plane && a.ground_enabled;
  thrust_terms_ = lift_ || ground_;
  n_ = static_cast<int>(r_.size());
  planar_ = true;
  for (int i = 0; i < n_; ++i) {
    r_rows_.col(i) = r_[i];
    planar_ = planar_ && r_[i].z() == 0.0;
  }
  active_ = rotor_drag_ || lift_ || flapping_ || parasitic_ || ground_;
  all_terms_ = rotor_drag_ && lift_ && flapping_ && parasitic_ && ground_;
}

// One rotor's terms, added to F and tau (body frame), with their sources:
// rotor() gives them for one rotor, and wrench() computes the same for all
// rotors at once as arrays over them (a test holds the two equal).
BodyWrench AeroModel::wrench(const Eigen::Matrix3d& R, const Eigen::Vector3d& v_a,
                             const Eigen::Vector3d& omega, double z, const RotorVector& Omega,
                             const RotorVector& eta) const {
  return wrench<Eigen::Dynamic>(R.row(2).transpose(), 1.0, v_a, omega, z, Omega.data(), eta.data());
}

Eigen::Vector3d hover_linear_drag(const Airframe& a) {
  const double sum_Omega = Allocation(a).hover_speeds(a).sum();
  return a.drag_linear + sum_Omega * a.aerodynamics.rotor_drag;
}

}  // namespace quadrotor_sim
