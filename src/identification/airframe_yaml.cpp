// A fit written as an airframe file's keys, each with its standard error.
#include "quadrotor_sim/identification/identification.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "quadrotor_sim/core/aero/aerodynamics.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"

namespace quadrotor_sim {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;


// ---------------------------------------------------------------------------

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string vector3(const Vector3d& v) { return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]"; }

/// "+- se" of an estimate, or why the prior's value stayed.
std::string note(const Identification& fit, const std::string& name) {
  for (const Estimate& e : fit.estimates) {
    if (e.name != name) continue;
    if (e.excited) return name + " +- " + number(e.standard_error);
    return name + " from the prior (not excited: estimate " + number(e.value) + " +- " + number(e.standard_error) + ")";
  }
  return name + " from the prior";
}

}  // namespace

std::string airframe_yaml(const Identification& fit) {
  const Airframe& a = fit.airframe;
  const Aerodynamics& c = a.aerodynamics;
  std::ostringstream y;
  y << "# Identified from a flight log by quadrotor_sim_identify (README \"Identification\n"
       "# from a flight log\"); prior: "
    << a.source
    << ".\n# Fitted values carry their standard error (1 sigma) in the comment; mass,\n"
       "# inertia, geometry, rotor inertia and per-axis drag are the prior's.\n";
  y << "mass: " << number(a.mass) << "\n";
  if (a.inertia.isDiagonal(0.0)) {
    y << "inertia: " << vector3(a.inertia.diagonal()) << "\n";
  } else {
    y << "inertia: [";
    for (int i = 0; i < 9; ++i) y << (i ? ", " : "") << number(a.inertia(i / 3, i % 3));
    y << "]\n";
  }
  y << "gravity: " << number(a.gravity) << "\n";
  if (!a.drag_linear.isZero(0.0) || !a.drag_quadratic.isZero(0.0)) {
    y << "drag: {linear: " << vector3(a.drag_linear) << ", quadratic: " << vector3(a.drag_quadratic) << "}\n";
  }
  y << "ground: {enabled: " << (a.ground_enabled ? "true" : "false") << ", height: " << number(a.ground_height)
    << "}\n";
  y << "rotors:\n";
  y << "  thrust_coefficient: " << number(a.thrust_coefficient) << "  # N/(rad/s)^2, " << note(fit, "k_f") << "\n";
  y << "  torque_coefficient: " << number(a.torque_coefficient) << "  # N m/(rad/s)^2, " << note(fit, "k_m") << "\n";
  y << "  time_constant: " << number(a.time_constant) << "  # s, " << note(fit, "tau_up") << "\n";
  if (a.time_constant_down > 0.0) {
    y << "  time_constant_down: " << number(a.time_constant_down) << "  # s, " << note(fit, "tau_down") << "\n";
  }
  y << "  min_speed: " << number(a.min_speed) << "\n";
  y << "  max_speed: " << number(a.max_speed) << "\n";
  if (a.rotor_inertia > 0.0) y << "  inertia: " << number(a.rotor_inertia) << "\n";
  if (a.spin_up_torque) y << "  spin_up_torque: true\n";
  y << "  layout:\n";
  for (const RotorGeometry& r : a.rotors) {
    y << "    - {position: " << vector3(r.position) << ", spin: " << (r.spin == Spin::kCw ? "cw" : "ccw") << "}\n";
  }
  y << "aerodynamics:\n";
  y << "  rotor_drag: " << vector3(c.rotor_drag) << "  # N/((m/s)(rad/s)), " << note(fit, "k_dx") << ", "
    << note(fit, "k_dy") << ", " << note(fit, "k_z") << "\n";
  y << "  translational_lift: " << number(c.translational_lift) << "  # N/(m/s)^2, " << note(fit, "k_h") << "\n";
  y << "  flapping: " << number(c.flapping) << "  # N m/((m/s)(rad/s)), " << note(fit, "k_flap") << "\n";
  y << "  parasitic_drag: " << vector3(c.parasitic_drag) << "  # N/(m/s)^2, " << note(fit, "c_Dx") << ", "
    << note(fit, "c_Dy") << ", " << note(fit, "c_Dz") << "\n";
  if (c.rotor_radius > 0.0) y << "  ground_effect: {rotor_radius: " << number(c.rotor_radius) << "}  # m, the prior's\n";
  return y.str();
}


}  // namespace quadrotor_sim
