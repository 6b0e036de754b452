// A hand-written fixed-size RK4 of the default airframe's model
// (config/airframes/hummingbird_x.yaml), the yardstick of the core
// benchmark's `core_vs_fixed_rk4_ratio`: N rotors known at compile time,
// fixed-size Eigen only, no allocation, no switches for terms that airframe
// does not have. The physics is the core's (docs/physics.md), written again
// here in one piece: rigid body with quaternion attitude, thrust k_f Omega^2,
// reaction torques k_m Omega^2, the rotors' gyroscopic term, first-order
// motor lag, rotor limits, quaternion renormalisation, the ground plane and
// non-finite rejection. test/core/test_fixed_rk4.cpp holds it equal to the
// core to 1e-12. A benchmark reference, not part of the simulator.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quadrotor_sim/core/airframe.hpp"

namespace quadrotor_sim::bench {

template <int N>
class FixedRk4 {
 public:
  using Rotors = Eigen::Matrix<double, N, 1>;

  /// The integrated state (attitude q = (w, x, y, z), body -> world).
  struct State {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< world ENU, m
    Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< body FLU, m/s
    Eigen::Vector4d q = Eigen::Vector4d(1, 0, 0, 0);  ///< (w, x, y, z)
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< body, rad/s
    Rotors Omega = Rotors::Zero();                    ///< rad/s
  };

  /// The airframe's figures; throws std::invalid_argument for an airframe
  /// with a term this model leaves out (it models the default airframe).
  explicit FixedRk4(const Airframe& a) {
    const bool plain = a.rotor_count() == N && a.inertia.isDiagonal(0.0) && a.drag_linear.isZero(0.0) &&
                       a.drag_quadratic.isZero(0.0) && a.time_constant_down == 0.0 && !a.spin_up_torque &&
                       a.aerodynamics.rotor_drag.isZero(0.0) && a.aerodynamics.translational_lift == 0.0 &&
                       a.aerodynamics.flapping == 0.0 && a.aerodynamics.parasitic_drag.isZero(0.0) &&
                       a.aerodynamics.rotor_radius == 0.0;
    if (!plain) throw std::invalid_argument(a.source + ": not the default airframe's model");
    m_ = a.mass;
    g_ = a.gravity;
    J_ = a.inertia.diagonal();
    J_r_ = a.rotor_inertia;
    k_f_ = a.thrust_coefficient;
    k_m_ = a.torque_coefficient;
    tau_m_ = a.time_constant;
    Omega_min_ = a.min_speed;
    Omega_max_ = a.max_speed;
    ground_ = a.ground_enabled;
    z_ground_ = a.ground_height;
    for (int i = 0; i < N; ++i) {
      r_x_[i] = a.rotors[i].position.x();
      r_y_[i] = a.rotors[i].position.y();
      s_[i] = spin_sign(a.rotors[i].spin);
    }
  }

  const State& state() const { return x_; }
  /// Puts the body in state x (rotor speeds clamped, attitude normalised).
  void reset(const State& x) {
    x_ = x;
    x_.q.normalize();
    x_.Omega = x_.Omega.cwiseMax(Omega_min_).cwiseMin(Omega_max_);
    if (ground_ && x_.p.z() <= z_ground_) ground_contact(x_);
  }

  /// One RK4 step of h with the commands held; false (state kept) if it
  /// gave a non-finite state.
  bool step(const Rotors& Omega_cmd_in, double h) {
    const Rotors Omega_cmd = Omega_cmd_in.cwiseMax(Omega_min_).cwiseMin(Omega_max_);
    // Classic RK4 (seed 001 eq. 10).
    State k1, k2, k3, k4, y;
    f(x_, Omega_cmd, k1);
    axpy(x_, k1, h / 2, y);
    f(y, Omega_cmd, k2);
    axpy(x_, k2, h / 2, y);
    f(y, Omega_cmd, k3);
    axpy(x_, k3, h, y);
    f(y, Omega_cmd, k4);
    State n = x_;
    add(n, k1, h / 6);
    add(n, k2, 2 * h / 6);
    add(n, k3, 2 * h / 6);
    add(n, k4, h / 6);
    n.q.normalize();
    n.Omega = n.Omega.cwiseMax(Omega_min_).cwiseMin(Omega_max_);
    const bool finite = n.p.allFinite() && n.v.allFinite() && n.q.allFinite() && n.omega.allFinite() &&
                        n.Omega.allFinite();
    if (!finite) return false;
    if (ground_ && n.p.z() < z_ground_) ground_contact(n);
    x_ = n;
    return true;
  }

 private:
  /// x_dot = f(x, u) of the rigid body with rotors.
  void f(const State& x, const Rotors& Omega_cmd, State& dx) const {
    // R(q) of the normalised quaternion.
    const Eigen::Vector4d q = x.q / x.q.norm();
    const double w = q(0), a = q(1), b = q(2), c = q(3);
    const double R00 = 1 - 2 * (b * b + c * c), R01 = 2 * (a * b - w * c), R02 = 2 * (a * c + w * b);
    const double R10 = 2 * (a * b + w * c), R11 = 1 - 2 * (a * a + c * c), R12 = 2 * (b * c - w * a);
    const double R20 = 2 * (a * c - w * b), R21 = 2 * (b * c + w * a), R22 = 1 - 2 * (a * a + b * b);

    // T = k_f sum Omega_i^2, tau = sum r_i x (0, 0, k_f Omega_i^2) - s_i k_m
    // Omega_i^2 e_z (seed 001 eq. 13), Omega_r = sum s_i Omega_i (seed 003 M_G).
    double T = 0, tau_x = 0, tau_y = 0, tau_z = 0, Omega_r = 0;
    for (int i = 0; i < N; ++i) {
      const double Omega2 = x.Omega(i) * x.Omega(i);
      T += k_f_ * Omega2;
      tau_x += k_f_ * r_y_[i] * Omega2;
      tau_y -= k_f_ * r_x_[i] * Omega2;
      tau_z -= s_[i] * k_m_ * Omega2;
      Omega_r += s_[i] * x.Omega(i);
    }
    // Omega_dot = (Omega_cmd - Omega) / tau_m (motor lag).
    dx.Omega = (Omega_cmd - x.Omega) / tau_m_;

    const Eigen::Vector3d& v = x.v;
    const Eigen::Vector3d& omega = x.omega;
    // v_dot = T e_z / m + R^T (0, 0, -g) - omega x v (seed 002 "Body Frame").
    dx.v = Eigen::Vector3d(0, 0, T / m_) - g_ * Eigen::Vector3d(R20, R21, R22) - omega.cross(v);
    // p_dot = R v (seed 003 "Kinematics").
    dx.p = Eigen::Vector3d(R00 * v.x() + R01 * v.y() + R02 * v.z(), R10 * v.x() + R11 * v.y() + R12 * v.z(),
                           R20 * v.x() + R21 * v.y() + R22 * v.z());
    // J omega_dot = tau - omega x (J omega + J_r Omega_r e_z) (seed 001 eq. 11, seed 003 M_G).
    const Eigen::Vector3d L = J_.cwiseProduct(omega) + Eigen::Vector3d(0, 0, J_r_ * Omega_r);
    dx.omega = (Eigen::Vector3d(tau_x, tau_y, tau_z) - omega.cross(L)).cwiseQuotient(J_);
    // q_dot = 1/2 q (x) (0, omega) (seed 001 eq. 7), of the stage's q.
    const double q0 = x.q(0), q1 = x.q(1), q2 = x.q(2), q3 = x.q(3);
    const double P = omega.x(), Q = omega.y(), Rr = omega.z();
    dx.q = 0.5 * Eigen::Vector4d(-q1 * P - q2 * Q - q3 * Rr, q0 * P - q3 * Q + q2 * Rr,
                                 q3 * P + q0 * Q - q1 * Rr, -q2 * P + q1 * Q + q0 * Rr);
  }

  /// y = x + h k.
  static void axpy(const State& x, const State& k, double h, State& y) {
    y.p = x.p + h * k.p;
    y.v = x.v + h * k.v;
    y.q = x.q + h * k.q;
    y.omega = x.omega + h * k.omega;
    y.Omega = x.Omega + h * k.Omega;
  }
  /// y += h k.
  static void add(State& y, const State& k, double h) { axpy(y, k, h, y); }

  /// Resting on the ground plane: at its height, still, level at its heading.
  void ground_contact(State& x) const {
    const double w = x.q(0), a = x.q(1), b = x.q(2), c = x.q(3);
    // psi = atan2(R10, R00) of the unit quaternion.
    const double psi = std::atan2(2 * (a * b + w * c), 1 - 2 * (b * b + c * c));
    x.p.z() = z_ground_;
    x.v.setZero();
    x.omega.setZero();
    x.q = Eigen::Vector4d(std::cos(psi / 2), 0, 0, std::sin(psi / 2));
  }

  State x_;
  double m_ = 0, g_ = 0, J_r_ = 0, k_f_ = 0, k_m_ = 0, tau_m_ = 0, Omega_min_ = 0, Omega_max_ = 0, z_ground_ = 0;
  Eigen::Vector3d J_ = Eigen::Vector3d::Ones();
  double r_x_[N] = {}, r_y_[N] = {}, s_[N] = {};
  bool ground_ = false;
};

}  // namespace quadrotor_sim::bench
