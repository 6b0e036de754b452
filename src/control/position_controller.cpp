#include "quadrotor_sim/control/position_controller.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace quadrotor_sim {
namespace {

/// The collective thrust floor, as a share of the weight.
constexpr double kMinThrustShare = 0.3;

/// Largest s in [0, 1] with lo <= a + s b <= hi for every entry.
double largest_scale(const RotorVector& a, const RotorVector& b, double lo, double hi) {
  double s = 1.0;
  for (int i = 0; i < a.size(); ++i) {
    if (b(i) > 0.0) s = std::min(s, (hi - a(i)) / b(i));
    if (b(i) < 0.0) s = std::min(s, (lo - a(i)) / b(i));
  }
  return std::max(s, 0.0);
}

/// Limits the horizontal norm and the vertical size of a vector.
Eigen::Vector3d limit_xy_z(const Eigen::Vector3d& v, double max_xy, double max_z) {
  Eigen::Vector3d out = v;
  const double xy = std::hypot(v.x(), v.y());
  if (xy > max_xy) out.head<2>() *= max_xy / xy;
  out.z() = std::clamp(v.z(), -max_z, max_z);
  return out;
}

}  // namespace

RotorVector desaturate(const Allocation& allocation, const Wrench& wrench, double lo, double hi,
                       double* roll_pitch_kept, double* yaw_kept) {
  // Omega^2 = A^-1 [T, tau_x, tau_y, tau_z]^T, split by what each part asks.
  const AllocationInverse& A_inv = allocation.inverse();
  const RotorVector u_thrust = A_inv.col(0) * wrench.thrust;
  const RotorVector u_roll_pitch = A_inv.col(1) * wrench.torque.x() + A_inv.col(2) * wrench.torque.y();
  const RotorVector u_yaw = A_inv.col(3) * wrench.torque.z();
  // Thrust first, then as much roll and pitch as fits, then as much yaw.
  const double s_rp = largest_scale(u_thrust, u_roll_pitch, lo, hi);
  const RotorVector base = u_thrust + s_rp * u_roll_pitch;
  const double s_yaw = largest_scale(base, u_yaw, lo, hi);
  if (roll_pitch_kept) *roll_pitch_kept = s_rp;
  if (yaw_kept) *yaw_kept = s_yaw;
  // What still does not fit (thrust beyond the rotors) is clipped.
  return (base + s_yaw * u_yaw).cwiseMax(lo).cwiseMin(hi);
}

PositionController::PositionController(const Airframe& airframe, const ControllerParams& params)
    : airframe_(airframe), params_(params), allocation_(airframe_) {
  out_.rotor_speeds = RotorVector::Constant(airframe_.rotor_count(), airframe_.min_speed);
}

void PositionController::reset() {
  velocity_pid_.reset();
  rate_pid_.reset();
  out_.roll_pitch_kept = out_.yaw_kept = 1.0;
  have_previous_ = false;
  accel_measured_.setZero();
  omega_dot_measured_.setZero();
}

const ControlOutput& PositionController::update(const State& x, const Setpoint& sp, double dt,
                                                bool integrate) {
  const ControllerParams& P = params_;
  const double m = airframe_.mass;
  const double g = airframe_.gravity;
  const Eigen::Matrix3d& J = airframe_.inertia;
  assert(m > 0.0 && "mass must be positive");
  if (!(x.position.allFinite() && x.velocity.allFinite() && x.attitude.coeffs().allFinite() &&
        x.body_rates.allFinite() && sp.position.allFinite() && sp.velocity.allFinite() &&
        std::isfinite(sp.yaw) && std::isfinite(dt))) {
    // Never pass NaN on: stop the rotors and forget the integrals.
    reset();
    out_.rotor_speeds.setConstant(airframe_.min_speed);
    return out_;
  }
  const Eigen::Quaterniond q = x.attitude.normalized();
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d v_world = R * x.velocity;  // p_dot = R v
  const Eigen::Vector3d& omega = x.body_rates;
  // Measured derivatives for the D terms (finite differences of the
  // measurements, so a setpoint step gives no derivative kick).
  if (dt > 0.0 && have_previous_) {
    accel_measured_ = (v_world - v_previous_) / dt;
    omega_dot_measured_ = (omega - omega_previous_) / dt;
  }
  if (dt > 0.0 || !have_previous_) {
    v_previous_ = v_world;
    omega_previous_ = omega;
    have_previous_ = true;
  }

  // Position loop: v_cmd = K_p (p_d - p), limited in speed.
  Eigen::Vector3d v_cmd = sp.mode == Setpoint::Mode::kPosition
                              ? Eigen::Vector3d(P.position_p.cwiseProduct(sp.position - x.position))
                              : sp.velocity;
  v_cmd = limit_xy_z(v_cmd, P.max_speed_xy, P.max_speed_z);

  // Velocity loop: a_cmd = PID(v_cmd - v), derivative on the measured velocity.
  // The integral stops while the output saturates (anti-windup).
  const bool integrate_outer = integrate && dt > 0.0 && out_.roll_pitch_kept >= 1.0;
  Eigen::Vector3d a_cmd =
      velocity_pid_.update(P.velocity, v_cmd - v_world, accel_measured_, dt, integrate_outer);
  const double a_norm = a_cmd.norm();
  if (a_norm > P.max_acceleration) a_cmd *= P.max_acceleration / a_norm;

  // Thrust vector F = m (a_cmd + g e_up): gravity feed-forward, so no
  // steady-state offset is left for an integrator to remove (with P alone
  // seed 002 finds the altitude settling at z_d - g / K).
  Eigen::Vector3d F = m * a_cmd;
  if (P.gravity_feedforward) F.z() += m * g;
  // Tilt limit: the horizontal part may not exceed F_z tan(max_tilt).
  const double F_xy = std::hypot(F.x(), F.y());
  const double F_xy_max = std::max(F.z(), 0.0) * std::tan(P.max_tilt);
  if (F_xy > F_xy_max) F.head<2>() *= F_xy_max / F_xy;  // F_xy > F_xy_max >= 0

  // Desired attitude: body z along F (e_z_d), heading from the setpoint yaw.
  const Eigen::Vector3d z_b = F.z() > 1e-9 * m * g ? Eigen::Vector3d(F.normalized()) : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x_c(std::cos(sp.yaw), std::sin(sp.yaw), 0.0);
  const Eigen::Vector3d y_b = z_b.cross(x_c).normalized();
  const Eigen::Vector3d x_b = y_b.cross(z_b);
  Eigen::Matrix3d R_d;
  R_d << x_b, y_b, z_b;
  const Eigen::Quaterniond q_d(R_d);
  // Collective thrust: F along the current body z, but never below a floor:
  // without collective thrust the rotors cannot make torque, and a body on
  // its side or upside down (F . e_z <= 0) could not turn back.
  const Eigen::Vector3d e_z = R.col(2);  // the current body z axis
  const double T = std::max(kMinThrustShare * m * g, F.dot(e_z));

  // Attitude loop on the quaternion error, tilt first (the tilt-prioritised
  // law of Brescianini and D'Andrea, 2018, as PX4 also flies it): with one
  // error for all axes and a weaker yaw gain, a large yaw error would pull
  // the thrust axis off the direction asked for (a fast leg with a quarter
  // turn then swerves and sinks). No Euler angles.
  // q_red = q_tilt (x) q: the shortest rotation taking the body z axis e_z
  // onto e_z_d = z_b, applied to the current attitude (desired tilt, current
  // heading).
  const Eigen::Quaterniond q_red = Eigen::Quaterniond::FromTwoVectors(e_z, z_b) * q;
  // What is left, q_red^-1 (x) q_d, turns about the body z axis by psi_e;
  // only the share w_yaw = K_yaw / K_roll (at most 1) of it is asked for,
  // and the yaw axis gets the gain max(K_roll, K_yaw): small yaw errors see
  // K_yaw as before, large ones no longer dominate the tilt.
  const double K_roll = P.attitude_p.x(), K_yaw = P.attitude_p.z();
  const double w_yaw = K_roll > 0.0 ? std::min(1.0, K_yaw / K_roll) : 1.0;
  Eigen::Quaterniond q_mix = q_red.conjugate() * q_d;
  if (q_mix.w() < 0.0) q_mix.coeffs() *= -1.0;
  const double psi_e = 2.0 * std::atan2(q_mix.z(), q_mix.w());
  const Eigen::Quaterniond q_d_mixed =
      q_red * Eigen::Quaterniond(Eigen::AngleAxisd(w_yaw * psi_e, Eigen::Vector3d::UnitZ()));
  // q_e = q^-1 (x) q_d_mixed: omega_cmd = K 2 vec(q_e). Its w is cos(.)cos(.) >= 0 by
  // construction; the sign flip only guards against rounding.
  Eigen::Quaterniond q_e = q.conjugate() * q_d_mixed;
  if (q_e.w() < 0.0) q_e.coeffs() *= -1.0;
  const Eigen::Vector3d K_att(K_roll, P.attitude_p.y(), std::max(K_roll, K_yaw));
  Eigen::Vector3d omega_cmd = K_att.cwiseProduct(2.0 * q_e.vec());
  omega_cmd = omega_cmd.cwiseMax(-P.max_rate).cwiseMin(P.max_rate);

  // Rate loop: alpha = PID(omega_cmd - omega); tau = J alpha + omega x J omega
  // (seed 001 eq. 11 solved for tau, without the rotor gyroscopic term).
  const bool integrate_inner = integrate && dt > 0.0 && out_.yaw_kept >= 1.0;
  const Eigen::Vector3d alpha =
      rate_pid_.update(P.rate, omega_cmd - omega, omega_dot_measured_, dt, integrate_inner);
  Wrench w;
  w.thrust = T;
  w.torque = J * alpha + omega.cross(J * omega);

  // Rotor speeds through the airframe's allocation inverse, desaturated.
  const double lo = airframe_.min_speed * airframe_.min_speed;
  const double hi = airframe_.max_speed * airframe_.max_speed;
  const RotorVector Omega_sq = desaturate(allocation_, w, lo, hi, &out_.roll_pitch_kept, &out_.yaw_kept);
  out_.rotor_speeds = Omega_sq.cwiseSqrt();
  out_.velocity_command = v_cmd;
  out_.acceleration_command = a_cmd;
  out_.attitude_command = q_d;
  out_.rate_command = omega_cmd;
  out_.wrench = w;
  assert(out_.rotor_speeds.allFinite());
  return out_;
}

}  // namespace quadrotor_sim
