// The aerodynamic terms of an airframe beyond thrust k_f Omega^2 and per-axis
// drag: rotor drag, translational lift, blade flapping, parasitic drag and
// ground effect (docs/physics.md "Aerodynamics"), and the loader of their
// keys. No ROS.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "quadrotor_sim/core/dynamics/airframe.hpp"

namespace YAML {
class Node;
}

namespace quadrotor_sim {

template <typename Error>
class YamlReader;

/// The keys of `rotors` that parse_aerodynamics reads.
const std::vector<std::string>& aerodynamic_rotor_keys();

/// Reads the airframe document's `aerodynamics` mapping and the keys
/// rotors.time_constant_down and rotors.spin_up_torque into `a`; each one
/// absent leaves its term off. Unknown keys are refused.
void parse_aerodynamics(const YamlReader<AirframeError>& in, const YAML::Node& root, Airframe& a);

/// Checks the values parse_aerodynamics reads (for airframes built in code).
void validate_aerodynamics(const Airframe& a);

/// The drag that is linear in the body's air velocity, linearised at hover
/// (N/(m/s), body axes): D = drag.linear + (sum_i Omega_i,hover) (k_d, k_d, k_z),
/// the rotor drag H_i = -Omega_i diag(k_d, k_d, k_z) v_i summed over the
/// rotors with each at its hover speed and every hub at the body's velocity.
/// The body then feels about -R diag(D) R^T v (Faessler, Franchi and
/// Scaramuzza, "Differential Flatness of Quadrotor Dynamics Subject to Rotor
/// Drag", RA-L 2018, eq. 2, their D).
Eigen::Vector3d hover_linear_drag(const Airframe& a);

/// A force and a torque in the body frame, the torque about the centre of mass.
struct BodyWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< N m
};

/// The aerodynamic terms of one airframe, with what is constant computed once.
class AeroModel {
 public:
  /// `ground_plane`: the body flies over the airframe's ground plane, so the
  /// ground effect (if its key is set) acts near it.
  AeroModel(const Airframe& airframe, bool ground_plane);

  /// Any term on. When false, wrench() is zero and need not be called.
  bool active() const { return active_; }

  /// Cheeseman-Bennett thrust ratio 1 / (1 - (R / 4z)^2) at hub height z (m)
  /// above the ground, with z held at R/2 or more (ratio at most 4/3).
  double ground_effect_ratio(double z) const {
    // T_IGE / T_OGE = 1 / (1 - (R / 4z)^2), the image-rotor model of
    // Cheeseman and Bennett 1955 (ARC R&M 3021). It diverges at z = R/4 and
    // the model is not meant for z < R/2: below R/2 the hub is taken at R/2,
    // which caps the ratio at 1 / (1 - 1/4) = 4/3. Written z^2 / (z^2 -
    // (R/4)^2): one division.
    const double z_used = std::max(z, z_min_);
    const double z2 = z_used * z_used;
    return z2 / (z2 - R_squared_over_16_);
  }

  /// Every term at once: the rotors' at body air speed v_a, rates omega and
  /// rotation R (body -> world) with the centre of mass at height z above
  /// the ground, and the parasitic drag.
  BodyWrench wrench(const Eigen::Matrix3d& R, const Eigen::Vector3d& v_a, const Eigen::Vector3d& omega,
                    double z, const RotorVector& Omega, const RotorVector& eta) const;
  /// The same with the rotor count N known at compile time (4, 6, 8 or
  /// Eigen::Dynamic), Omega and eta one entry per rotor, and the attitude
  /// as the world's up axis in the body frame scaled by any n_up > 0: up_n
  /// = n_up R^T e_z (R's third row times n_up). The quaternion model passes
  /// n_up = |q|^2 of its stage's non-unit quaternion, whose up_n needs no
  /// division (scaled_up_axis in core/dynamics/attitude.hpp).
  /// Defined in src/core/aero/aero_wrench.hpp, for the model's stepping code.
  template <int N>
  BodyWrench wrench(const Eigen::Vector3d& up_n, double n_up, const Eigen::Vector3d& v_a,
                    const Eigen::Vector3d& omega, double z, const double* Omega, const double* eta) const;

 private:
  /// wrench<N>() with Planar: every hub in the body's x-y plane (r_i,z = 0),
  /// the terms in r_i,z left out; with AllTerms: every term on, known at
  /// compile time, so that no term's flag is tested.
  template <int N, bool Planar, bool AllTerms>
  BodyWrench wrench_as(const Eigen::Vector3d& up_n, double n_up, const Eigen::Vector3d& v_a,
                       const Eigen::Vector3d& omega, double z, const double* Omega, const double* eta) const;
  /// r_i row by row: (r_x, r_y, r_z) each an array over the rotors.
  Eigen::Matrix<double, 3, kMaxRotors, Eigen::RowMajor> r_rows_ =
      Eigen::Matrix<double, 3, kMaxRotors, Eigen::RowMajor>::Zero();
  int n_ = 0;  ///< rotors

  std::vector<Eigen::Vector3d> r_;  ///< r_i, rotor positions, body, m
  double k_f_ = 0.0;
  Eigen::Vector3d k_rotor_ = Eigen::Vector3d::Zero();  ///< (k_d, k_d, k_z)
  double k_h_ = 0.0;
  double k_flap_ = 0.0;
  Eigen::Vector3d c_D_ = Eigen::Vector3d::Zero();
  double R_squared_over_16_ = 0.0;  ///< (R/4)^2 of the ground effect
  double z_min_ = 0.0;              ///< R/2: the lowest hub height the ground effect uses
  bool rotor_drag_ = false, lift_ = false, flapping_ = false, parasitic_ = false, ground_ = false;
  bool thrust_terms_ = false;  ///< lift_ or ground_: the thrust changes
  bool planar_ = false;        ///< every r_i,z = 0
  bool all_terms_ = false;     ///< every term on
  bool active_ = false;
};

}  // namespace quadrotor_sim
