// The aerodynamic wrench of every rotor at once, as arrays over the rotors,
// for the model's stepping code (private: instantiated in
// src/core/dynamics/model.cpp and src/core/aero/aerodynamics.cpp). No ROS.
#pragma once

#include "quadrotor_sim/core/aero/aerodynamics.hpp"

namespace quadrotor_sim {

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
  // Each term for every rotor at once, as arrays over the rotors
  // (w_i = eta_i Omega_i), at hub i's air speed v_i = v_a + omega x r_i and
  // height z_i = z + e_up . r_i; a test holds the sum of the rotors taken
  // one at a time to the closed forms, and all of them to that sum.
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
  // F_i, the force at hub i (body frame).
  Rotors F_z;
  if (thrust_terms) {
    // Translational lift: T_i = k_f Omega_i^2 + k_h (v_i,x^2 + v_i,y^2)
    // along e_z (Mahony, Kumar and Corke 2012, "Multirotor aerial vehicles",
    // IEEE RAM, the induced-velocity drop in forward flight; coefficient
    // form as in RotorPy, Folk et al. 2023), and ground effect: T_i scaled
    // by the Cheeseman-Bennett ratio. Only what is added to k_f Omega_i^2
    // (the allocation's thrust) is kept:
    // dT_i = eta_i ((k_f Omega_i^2 + k_h (v_i,x^2 + v_i,y^2)) ratio_i - k_f Omega_i^2).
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
    // Rotor drag (blade H-force and induced drag): H_i = -w_i diag(k_d,
    // k_d, k_z) v_i at hub i (Kai et al. 2017, "Nonlinear feedback control
    // of quadrotors exploiting first-order drag effects"; Svacha et al. 2017;
    // Faessler et al. 2018; RotorPy's rotor drag and induced inflow).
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
    // Blade flapping: the disc tilts away from the hub's air speed (the
    // advancing blade flaps up, 90 deg later the front of the disc is high)
    // and the hub's stiffness passes the tilt to the body as the moment
    // k_flap w_i (v_i x e_z) = k_flap w_i (v_i,y, -v_i,x, 0) (Mahony, Kumar
    // and Corke 2012; RotorPy writes -k_flap Omega (v x e_z), which with e_z
    // up would pitch the nose into the wind). Forward air speed (+x) gives a
    // nose-up moment (-y).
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
