#include "quadrotor_sim/control/geometric.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace quadrotor_sim {

Eigen::Matrix3d hat(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return Eigen::Vector3d(S(2, 1), S(0, 2), S(1, 0)); }

void GeometricStage::reset() { e_i_.setZero(); }

Eigen::Matrix3d GeometricStage::desired_attitude(const Eigen::Vector3d& b_3d, double psi_d) {
  // Lee et al. 2010, Sec. III: b_2d = (b_3d x b_1d) / |b_3d x b_1d|,
  // R_d = [b_2d x b_3d, b_2d, b_3d]: b_3d as asked, b_1d projected onto the
  // plane normal to it.
  const Eigen::Vector3d b_1d(std::cos(psi_d), std::sin(psi_d), 0.0);
  Eigen::Vector3d b_2d = b_3d.cross(b_1d);
  // b_3d along b_1d (thrust horizontal) never comes from the tilt limit;
  // kept well defined all the same.
  b_2d = b_2d.norm() > 1e-9 ? Eigen::Vector3d(b_2d.normalized()) : Eigen::Vector3d(-b_1d.y(), b_1d.x(), 0.0);
  Eigen::Matrix3d R_d;
  R_d << b_2d.cross(b_3d), b_2d, b_3d;
  return R_d;
}

Eigen::Vector3d GeometricStage::attitude_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d) {
  // Lee et al. 2010, eq. (10): e_R = 1/2 vee(R_d^T R - R^T R_d), the gradient
  // of Psi = 1/2 tr(I - R_d^T R). For R_d^T R = exp(theta hat(n)) it is
  // sin(theta) n, which vanishes again at theta = 180 deg: the undesired
  // equilibria that make the paper's result almost global. A body exactly
  // upside down would get no moment and stay so. Beyond kMaxErrorAngle the
  // error is therefore held at sin(kMaxErrorAngle) n (the gradient of a
  // Psi that keeps growing linearly in theta): unchanged within 90 deg, where
  // the paper's exponential stability holds, and turning back from any
  // attitude, about the axis of the shortest rotation.
  const Eigen::Matrix3d R_e = R_d.transpose() * R;
  const Eigen::Vector3d e_R = 0.5 * vee(R_e - R_e.transpose());
  const double cos_theta = std::clamp(0.5 * (R_e.trace() - 1.0), -1.0, 1.0);
  if (cos_theta >= std::cos(kMaxErrorAngle)) return e_R;
  // The axis from the quaternion: well defined also at 180 deg, where e_R is 0.
  const Eigen::AngleAxisd turn(R_e);
  return std::sin(kMaxErrorAngle) * turn.axis();
}

Wrench GeometricStage::update(const Params& P, const Measurement& m, const Desired& d, double dt, bool integrate) {
  const double mass = P.mass, g = P.gravity;
  const GeometricGains& k = P.gains;
  const Eigen::Vector3d e_3 = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d& R = m.R;
  const Eigen::Vector3d& Omega = m.body_rates;
  const Eigen::Matrix3d& J = P.inertia;

  // Tracking errors, Lee et al. 2010, eqs. (6)-(7): e_x = x - x_d, e_v = v - v_d.
  e_x_ = d.track_position ? Eigen::Vector3d(m.position - d.x_d) : Eigen::Vector3d::Zero();
  e_v_ = m.velocity - d.x_dot_d;
  // Far from x_d, e_x is bounded so that the velocity it asks for,
  // c_1 e_x with c_1 = k_x / k_v, stays within the speed limits: the law
  // then flies there at the limit instead of tilting as far as it may.
  Eigen::Vector3d c_1 = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) c_1(i) = k.k_v(i) > 0.0 ? k.k_x(i) / k.k_v(i) : 0.0;
  {
    const Eigen::Vector3d asked = c_1.cwiseProduct(e_x_);
    const Eigen::Vector3d bounded = PositionStage::limit({Eigen::Vector3d::Zero(), P.max_speed_xy, P.max_speed_z}, asked);
    for (int i = 0; i < 3; ++i) {
      if (asked(i) != 0.0) e_x_(i) *= bounded(i) / asked(i);
    }
  }
  v_c_ = d.x_dot_d - c_1.cwiseProduct(e_x_);
  // The integral term of the nonlinear PID form of the law (F. Goodarzi,
  // D. Lee and T. Lee, "Geometric nonlinear PID control of a quadrotor UAV
  // on SE(3)", ECC 2013): e_i = integral of (e_v + c_1 e_x) dt, bounded;
  // it takes out a constant force the model does not know (a payload, wind).
  if (integrate && dt > 0.0) {
    e_i_ += (e_v_ + c_1.cwiseProduct(e_x_)) * dt;
    for (int i = 0; i < 3; ++i) {
      const double most = k.k_i(i) > 0.0 ? k.i_limit(i) / k.k_i(i) : 0.0;
      e_i_(i) = std::clamp(e_i_(i), -most, most);
    }
  }

  // The desired force. Lee et al. 2010 (z down) ask for
  //   -k_x e_x - k_v e_v - m g e_3 + m x_ddot_d  =  -f R e_3,
  // from m x_ddot = m g e_3 - f R e_3. With z up, m x_ddot = -m g e_3 + f R e_3;
  // asking m e_x_ddot = -k_x e_x - k_v e_v - k_i e_i gives the thrust vector
  //   F_d = f R e_3 = -k_x e_x - k_v e_v - k_i e_i + m g e_3 + m x_ddot_d,
  // the gains here being per kg (k_x m is the paper's k_x). The commanded
  // acceleration F_d / m - g e_3 is limited in norm, the tilt of F_d too,
  // as in the cascade.
  a_ = d.x_ddot_d - k.k_x.cwiseProduct(e_x_) - k.k_v.cwiseProduct(e_v_) - k.k_i.cwiseProduct(e_i_);
  const double a_norm = a_.norm();
  if (a_norm > P.max_acceleration) a_ *= P.max_acceleration / a_norm;
  Eigen::Vector3d F_d = mass * a_;
  if (P.gravity_feedforward) F_d += mass * g * e_3;
  F_d += drag_force_compensation(P.drag, m);  // the drag the body feels at v, added back
  const double F_xy = std::hypot(F_d.x(), F_d.y());
  const double F_xy_max = std::max(F_d.z(), 0.0) * std::tan(P.max_tilt);
  const bool limited = F_xy > F_xy_max || a_norm > P.max_acceleration;
  if (F_xy > F_xy_max) F_d.head<2>() *= F_xy_max / F_xy;

  // b_3d = F_d / |F_d| (the paper's b_3d = -(...) / |...| with z up); with
  // no upward force asked, level.
  const Eigen::Vector3d b_3d = F_d.z() > 1e-9 * mass * g ? Eigen::Vector3d(F_d.normalized()) : e_3;
  // b_1d: Lee et al. leave it free (any direction not along b_3d). e_R
  // mixes the errors of tilt and heading: with a quarter turn asked for at
  // once, the body would tilt about a turned axis and the thrust swerve off
  // the direction asked for. So b_1d is the heading psi_d, or if that is
  // further from the current heading psi than kMaxHeadingError, the current
  // heading turned towards it by that much: within it the law is unchanged.
  // The current heading: that of R once levelled along the shortest way
  // (defined also beyond 90 deg of tilt, where the body's x axis may point
  // back).
  const Eigen::Matrix3d R_level = Eigen::Quaterniond::FromTwoVectors(R * e_3, e_3).toRotationMatrix() * R;
  const double psi = std::atan2(R_level(1, 0), R_level(0, 0));
  const double psi_e = std::remainder(d.psi_d - psi, 2.0 * M_PI);
  const double psi_c = std::abs(psi_e) <= kMaxHeadingError ? d.psi_d : psi + std::copysign(kMaxHeadingError, psi_e);
  R_d_ = desired_attitude(b_3d, psi_c);

  // Thrust, eq. (15) with z up: f = F_d . R e_3, the desired force along the
  // current body axis. Rotors give no negative thrust, and without thrust
  // they give no moment: f never goes below the cascade's floor.
  f_ = std::max(AccelerationStage::kMinThrustShare * mass * g, F_d.dot(R * e_3));

  // Attitude errors, eqs. (10)-(11): e_R (attitude_error()) and
  // e_Omega = Omega - R^T R_d Omega_d.
  e_R_ = attitude_error(R, R_d_);
  // Omega_d of R_d as the reference moves (F_d_dot = m x_dddot_d), none while
  // F_d is limited and does not follow it; Omega_dot_d = 0.
  const Eigen::Vector3d Omega_d =
      limited ? Eigen::Vector3d::Zero() : flat_body_rates(R_d_, F_d, mass * d.x_dddot_d, psi_c, d.psi_dot_d);
  const Eigen::Vector3d Omega_d_in_body = R.transpose() * R_d_ * Omega_d;
  e_Omega_ = Omega - Omega_d_in_body;

  // Moment, eq. (16):
  //   M = -k_R e_R - k_Omega e_Omega + Omega x J Omega
  //       - J (hat(Omega) R^T R_d Omega_d - R^T R_d Omega_dot_d),
  // with diagonal gain matrices, each axis's gain per kg m^2 of the inertia
  // about it (the paper's scalars k_R, k_Omega are positive-definite here).
  const Eigen::Vector3d J_axes = J.diagonal();
  const Eigen::Vector3d M = -J_axes.cwiseProduct(k.k_R).cwiseProduct(e_R_) -
                            J_axes.cwiseProduct(k.k_Omega).cwiseProduct(e_Omega_) + Omega.cross(J * Omega) -
                            J * (hat(Omega) * Omega_d_in_body);  // - R^T R_d Omega_dot_d, zero
  Wrench w;
  w.thrust = f_;
  w.torque = M;
  return w;
}

}  // namespace quadrotor_sim
