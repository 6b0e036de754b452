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

#include "quadrotor_sim/core/airframe.hpp"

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
  /// Eigen::Dynamic), Omega and eta one entry per rotor.
  template <int N>
  BodyWrench wrench(const Eigen::Matrix3d& R, const Eigen::Vector3d& v_a, const Eigen::Vector3d& omega,
                    double z, const double* Omega, const double* eta) const;

 private:
  void add_rotor(const Eigen::Vector3d& r_i, const Eigen::Vector3d& v_i, double Omega_i, double z_i,
                 double eta_i, Eigen::Vector3d& F, Eigen::Vector3d& tau) const;
  /// Per rotor (column i), for the sums of wrench(): 1, r_i (3) and the 6
  /// entries (xx, yy, zz, xy, xz, yz) of the symmetric
  /// M_i = [r_i]x diag(k_d, k_d, k_z) [r_i]x, the rotor drag's torque from
  /// the rates, r_i x (K (omega x r_i)) = M_i omega. Column by column, so
  /// that the sums are the columns scaled and added.
  enum Row { kOne, kRx, kRy, kRz, kMxx, kMyy, kMzz, kMxy, kMxz, kMyz, kRows };
  Eigen::Matrix<double, kRows, kMaxRotors> rotor_numbers_ = Eigen::Matrix<double, kRows, kMaxRotors>::Zero();
  /// r_i again, row by row: (r_x, r_y, r_z) each an array over the rotors.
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
  bool active_ = false;
};

// Inlined into the model's stages: a call through the shared library
// spilled every live register around it.
template <int N>
[[gnu::always_inline]] inline BodyWrench AeroModel::wrench(const Eigen::Matrix3d& R, const Eigen::Vector3d& v_a,
                                                           const Eigen::Vector3d& omega, double z,
                                                           const double* Omega_in, const double* eta_in) const {
  // The same terms as add_rotor() for every rotor, with the sums over the
  // rotors taken once (the terms linear in the hub air speed
  // v_i = v_a + omega x r_i need only S = sum_i w_i and P = sum_i w_i r_i,
  // w_i = eta_i Omega_i), as arrays over the rotors; a test holds the two
  // equal to 1e-12.
  using Rotors = Eigen::Array<double, N, 1, 0, N == Eigen::Dynamic ? kMaxRotors : N, 1>;
  const int n = n_;
  const Eigen::Map<const Rotors> Omega(Omega_in, n), eta(eta_in, n);
  const auto numbers = rotor_numbers_.template leftCols<N>(n);
  const auto rotor_positions = r_rows_.template leftCols<N>(n);
  const auto r_x = rotor_positions.row(0).transpose().array();
  const auto r_y = rotor_positions.row(1).transpose().array();
  const auto r_z = rotor_positions.row(2).transpose().array();
  const double p = omega.x(), q = omega.y(), r = omega.z();

  const Rotors w = eta * Omega;  // w_i = eta_i Omega_i
  // The ground effect's division and the parasitic drag's square root come
  // first and their results are used last, so that the terms between them
  // run while they are under way.
  Rotors ratio;  // T_IGE / T_OGE at each hub, 1 without the ground effect
  if (ground_) {
    // The ratio as ground_effect_ratio() gives it at the hub height
    // z_i = z + e_z . r_i (e_z: world up in the body frame).
    const Rotors z_i = (z + R(2, 0) * r_x + R(2, 1) * r_y + R(2, 2) * r_z).max(z_min_);
    ratio = z_i * z_i / (z_i * z_i - R_squared_over_16_);
  } else {
    ratio.setOnes(n);
  }
  const double speed = parasitic_ ? v_a.norm() : 0.0;  // |v_a|

  Eigen::Vector3d F = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
  // S, P and sum_i w_i M_i at once: the rotor numbers times w, one product
  // over whole columns (aligned) rather than two over their halves.
  const Eigen::Matrix<double, kRows, 1> sums = numbers * w.matrix();
  const double S = sums(kOne);
  const Eigen::Vector3d P(sums(kRx), sums(kRy), sums(kRz));
  // sum_i w_i v_i = S v_a + omega x P.
  const Eigen::Vector3d wv = S * v_a + omega.cross(P);
  if (rotor_drag_) {
    // Rotor drag, sum_i H_i = -K sum_i w_i v_i; its torque
    // sum_i r_i x H_i = -P x (K v_a) + (sum_i w_i M_i) omega.
    const double M_xx = sums(kMxx), M_yy = sums(kMyy), M_zz = sums(kMzz);
    const double M_xy = sums(kMxy), M_xz = sums(kMxz), M_yz = sums(kMyz);
    F -= k_rotor_.cwiseProduct(wv);
    tau += Eigen::Vector3d(M_xx * p + M_xy * q + M_xz * r, M_xy * p + M_yy * q + M_yz * r,
                           M_xz * p + M_yz * q + M_zz * r) -
           P.cross(k_rotor_.cwiseProduct(v_a));
  }
  if (flapping_) {
    // Blade flapping, sum_i k_flap w_i (v_i x e_z) = k_flap (wv_y, -wv_x, 0).
    tau.x() += k_flap_ * wv.y();
    tau.y() -= k_flap_ * wv.x();
  }
  if (thrust_terms_) {
    // Translational lift and ground effect on rotor i, as in add_rotor():
    // T_i = eta_i ((k_f Omega_i^2 + k_h (v_i,x^2 + v_i,y^2)) ratio_i - k_f Omega_i^2).
    const Rotors v_x = v_a.x() + q * r_z - r * r_y;
    const Rotors v_y = v_a.y() + r * r_x - p * r_z;
    const Rotors T_0 = k_f_ * Omega * Omega;
    const Rotors T_lift = k_h_ * (v_x * v_x + v_y * v_y);
    const Rotors T_i = eta * ((T_0 + T_lift) * ratio - T_0);
    // sum_i T_i e_z and sum_i r_i x (T_i e_z) = sum_i T_i (r_i,y, -r_i,x, 0).
    F.z() += T_i.sum();
    tau.x() += (T_i * r_y).sum();
    tau.y() -= (T_i * r_x).sum();
  }
  if (parasitic_) {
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
