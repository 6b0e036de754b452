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

  /// What rotor i adds to its thrust k_f Omega_i^2 along e_z, at hub air
  /// speed v_i (body, m/s), speed Omega_i (rad/s), hub height z_i above the
  /// ground (m, used by the ground effect only) and efficiency eta_i: the
  /// force at the hub and its torque about the centre of mass, the flapping
  /// moment included.
  BodyWrench rotor(int i, const Eigen::Vector3d& v_i, double Omega_i, double z_i, double eta_i) const;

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
  template <int N>
  BodyWrench wrench(const Eigen::Vector3d& up_n, double n_up, const Eigen::Vector3d& v_a,
                    const Eigen::Vector3d& omega, double z, const double* Omega, const double* eta) const;

 private:
  void add_rotor(const Eigen::Vector3d& r_i, const Eigen::Vector3d& v_i, double Omega_i, double z_i,
                 double eta_i, Eigen::Vector3d& F, Eigen::Vector3d& tau) const;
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

// Inlined into the model's stages: a call through the shared library
// spilled every live register around it.
template <int N>
[[gnu::always_inline]] inline BodyWrench AeroModel::wrench(const Eigen::Vector3d& up_n, double n_up,
                                                           const Eigen::Vector3d& v_a, const Eigen::Vector3d& omega,
                                                           double z, const double* Omega, const double* eta) const {
  // Most airframes have their hubs in one plane through the centre of mass:
  // a sixth of the work is in the terms of r_i,z. An airframe that models
  // the rotors' aerodynamics at all usually sets every term, and that set
  // runs without a test of each term's flag.
  if (all_terms_ && planar_) return wrench_as<N, true, true>(up_n, n_up, v_a, omega, z, Omega, eta);
  return planar_ ? wrench_as<N, true, false>(up_n, n_up, v_a, omega, z, Omega, eta)
                 : wrench_as<N, false, false>(up_n, n_up, v_a, omega, z, Omega, eta);
}

template <int N, bool Planar, bool AllTerms>
[[gnu::always_inline]] inline BodyWrench AeroModel::wrench_as(const Eigen::Vector3d& up_n, double n_up,
                                                              const Eigen::Vector3d& v_a, const Eigen::Vector3d& omega,
                                                              double z, const double* Omega_in,
                                                              const double* eta_in) const {
  // The same terms as add_rotor() for every rotor, as arrays over the
  // rotors (w_i = eta_i Omega_i); a test holds the two equal to 1e-12.
  using Rotors = Eigen::Array<double, N, 1, 0, N == Eigen::Dynamic ? kMaxRotors : N, 1>;
  const bool rotor_drag = AllTerms || rotor_drag_, thrust_terms = AllTerms || thrust_terms_,
             flapping = AllTerms || flapping_, parasitic = AllTerms || parasitic_, ground = AllTerms || ground_;
  const int n = n_;
  const Eigen::Map<const Rotors> Omega(Omega_in, n), eta(eta_in, n);
  // r_i's coordinates, each an array over the rotors (rows of r_rows_).
  const Eigen::Map<const Rotors> r_x(r_rows_.data(), n), r_y(r_rows_.data() + kMaxRotors, n),
      r_z(r_rows_.data() + 2 * kMaxRotors, n);
  const double p = omega.x(), q = omega.y(), r = omega.z();

  const Rotors w = eta * Omega;  // w_i = eta_i Omega_i
  // The ground effect's division and the parasitic drag's square root come
  // first and their results are used last, so that the terms between them
  // run while they are under way.
  Rotors ratio;  // T_IGE / T_OGE at each hub, 1 without the ground effect
  if (ground) {
    // The ratio as ground_effect_ratio() gives it at the hub height
    // z_i = z + e_up . r_i, written with h_i = n z_i = n z + up_n . r_i
    // (e_up = up_n / n): z_i^2 / (z_i^2 - (R/4)^2) = h_i^2 / (h_i^2 - (R/4)^2 n^2),
    // z_i held at R/2 or more as h_i at n R/2. One division, after none.
    const Rotors h_i = Planar ? Rotors((z * n_up + up_n.x() * r_x + up_n.y() * r_y).max(z_min_ * n_up))
                              : Rotors((z * n_up + up_n.x() * r_x + up_n.y() * r_y + up_n.z() * r_z)
                                           .max(z_min_ * n_up));
    ratio = h_i * h_i / (h_i * h_i - R_squared_over_16_ * (n_up * n_up));
  } else {
    ratio.setOnes(n);
  }
  const double speed = parasitic ? v_a.norm() : 0.0;  // |v_a|

  // The air speed at each hub, v_i = v_a + omega x r_i, its x and y parts
  // (what the thrust terms and the flapping read).
  const Rotors v_x = Planar ? Rotors(v_a.x() - r * r_y) : Rotors(v_a.x() + q * r_z - r * r_y);
  const Rotors v_y = Planar ? Rotors(v_a.y() + r * r_x) : Rotors(v_a.y() + r * r_x - p * r_z);
  // F_i, the force at hub i (body frame), as add_rotor() writes it.
  Rotors F_z;
  if (thrust_terms) {
    // Translational lift and ground effect on rotor i:
    // T_i = eta_i ((k_f Omega_i^2 + k_h (v_i,x^2 + v_i,y^2)) ratio_i - k_f Omega_i^2).
    const Rotors T_0 = k_f_ * Omega * Omega;
    const Rotors T_lift = k_h_ * (v_x * v_x + v_y * v_y);
    F_z = eta * ((T_0 + T_lift) * ratio - T_0);
  } else {
    F_z.setZero(n);
  }
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
  // Each hub's moments about body x and about body -y, summed once at the
  // end: tau_x = sum_i M_x,i, tau_y = -sum_i M_y,i.
  Rotors M_x, M_y;
  if (rotor_drag) {
    // Rotor drag, H_i = -w_i diag(k_d, k_d, k_z) v_i at hub i.
    const Rotors v_z = v_a.z() + p * r_y - q * r_x;
    const Rotors F_x = -(w * (k_rotor_.x() * v_x));
    const Rotors F_y = -(w * (k_rotor_.y() * v_y));
    F_z -= w * (k_rotor_.z() * v_z);
    // sum_i of the in-plane forces and their moments r_i x (F_x,i, F_y,i, 0).
    F.x() = F_x.sum();
    F.y() = F_y.sum();
    tau.z() = (r_x * F_y - r_y * F_x).sum();
    // The moments of the hubs' vertical forces, r_i x (F_z,i e_z) = F_z,i
    // (r_i,y, -r_i,x, 0), with those of the in-plane ones off the plane.
    M_x = Planar ? Rotors(r_y * F_z) : Rotors(r_y * F_z - r_z * F_y);
    M_y = Planar ? Rotors(r_x * F_z) : Rotors(r_x * F_z - r_z * F_x);
  } else {
    M_x = r_y * F_z;
    M_y = r_x * F_z;
  }
  F.z() = F_z.sum();
  if (flapping) {
    // Blade flapping, sum_i k_flap w_i (v_i x e_z) = k_flap sum_i w_i (v_i,y, -v_i,x, 0).
    const Rotors k = k_flap_ * w;
    M_x += k * v_y;
    M_y += k * v_x;
  }
  tau.x() = M_x.sum();
  tau.y() = -M_y.sum();
  if (parasitic) {
    // Parasitic (body) drag in norm form, D = -|v_a| diag(c_Dx, c_Dy, c_Dz)
    // v_a at the centre of mass (RotorPy, Folk et al. 2023).
    F -= speed * c_D_.cwiseProduct(v_a);
  }
  BodyWrench total;
  total.force = F;
  total.torque = tau;
  return total;
}

}  // namespace quadrotor_sim
