#include "quadrotor_sim/core/dynamics/attitude.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace quadrotor_sim {

Eigen::Matrix3d rotation_from_euler(const Euler& e) {
  using std::cos;
  using std::sin;
  const double c_phi = cos(e.phi), s_phi = sin(e.phi);
  const double c_theta = cos(e.theta), s_theta = sin(e.theta);
  const double c_psi = cos(e.psi), s_psi = sin(e.psi);
  Eigen::Matrix3d R;
  // seed 002, "座標変換" slide: ground_vector_from_body, R = Rz(psi) Ry(theta) Rx(phi)
  R << c_theta * c_psi, s_phi * s_theta * c_psi - c_phi * s_psi, c_phi * s_theta * c_psi + s_phi * s_psi,
       c_theta * s_psi, s_phi * s_theta * s_psi + c_phi * c_psi, c_phi * s_theta * s_psi - s_phi * c_psi,
       -s_theta,        s_phi * c_theta,                         c_phi * c_theta;
  return R;
}

namespace {

/// |cos(theta)| at or below which euler_from_rotation() takes the gimbal
/// lock's branch.
constexpr double kLockedCosine = 1e-12;

/// psi of the matrix above given c_theta = cos(theta) >= 0: R21/R11 =
/// tan(psi); at gimbal lock only phi -/+ psi is defined, and all of it
/// goes to psi.
double heading_given(const Eigen::Matrix3d& R, double c_theta) {
  return c_theta > kLockedCosine ? std::atan2(R(1, 0), R(0, 0)) : std::atan2(-R(0, 1), R(1, 1));
}

}  // namespace

Euler euler_from_rotation(const Eigen::Matrix3d& R) {
  // Inverse of the matrix above: R31 = -sin(theta), R32/R33 = tan(phi),
  // R21/R11 = tan(psi).
  Euler e;
  const double s_theta = std::clamp(-R(2, 0), -1.0, 1.0);
  e.theta = std::asin(s_theta) + 0.0;  // + 0.0 turns -0 into 0
  const double c_theta = std::hypot(R(0, 0), R(1, 0));
  e.phi = c_theta > kLockedCosine ? std::atan2(R(2, 1), R(2, 2)) : 0.0;
  e.psi = heading_given(R, c_theta);
  return e;
}

double heading_from_quaternion(const Eigen::Quaterniond& q) {
  assert(std::abs(q.squaredNorm() - 1.0) < 1e-6 && "unit quaternion expected");
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return heading_given(R, std::hypot(R(0, 0), R(1, 0)));
}

Eigen::Quaterniond quaternion_from_heading(double psi) {
  // quaternion_from_euler() below at phi = theta = 0: cos 0 = 1 and sin 0 = 0
  // leave (cos(psi/2), +0, +0, sin(psi/2)) exactly, cos(psi/2) >= 0 for psi
  // in [-pi, pi].
  return Eigen::Quaterniond(std::cos(psi / 2), 0.0, 0.0, std::sin(psi / 2));
}

Eigen::Quaterniond quaternion_from_euler(const Euler& e) {
  using std::cos;
  using std::sin;
  // q = q_z(psi) (x) q_y(theta) (x) q_x(phi), the quaternion of R = Rz Ry Rx.
  const double c_phi = cos(e.phi / 2), s_phi = sin(e.phi / 2);
  const double c_theta = cos(e.theta / 2), s_theta = sin(e.theta / 2);
  const double c_psi = cos(e.psi / 2), s_psi = sin(e.psi / 2);
  return Eigen::Quaterniond(c_psi * c_theta * c_phi + s_psi * s_theta * s_phi,
                            c_psi * c_theta * s_phi - s_psi * s_theta * c_phi,
                            c_psi * s_theta * c_phi + s_psi * c_theta * s_phi,
                            s_psi * c_theta * c_phi - c_psi * s_theta * s_phi);
}

Euler euler_from_quaternion(const Eigen::Quaterniond& q) {
  assert(std::abs(q.squaredNorm() - 1.0) < 1e-6 && "unit quaternion expected");
  return euler_from_rotation(q.toRotationMatrix());
}

Eigen::Vector3d euler_rate_from_body_rate(const Euler& e,
                                          const Eigen::Vector3d& omega) {
  using std::cos;
  using std::sin;
  const double c_phi = cos(e.phi), s_phi = sin(e.phi);
  const double c_theta = cos(e.theta), s_theta = sin(e.theta);
  if (std::abs(c_theta) < kGimbalLockCosine) {
    throw SingularAttitudeError(
        "Euler-angle rates are undefined at pitch = +-90 deg (theta = " +
        std::to_string(e.theta) + " rad): use the quaternion attitude");
  }
  const double t_theta = s_theta / c_theta;
  const double p = omega.x(), q = omega.y(), r = omega.z();
  // seed 001 eq. (1), seed 002 "euler_rate_from_body_angular_velocity"
  const double phi_dot = p + s_phi * t_theta * q + c_phi * t_theta * r;
  const double theta_dot = c_phi * q - s_phi * r;
  const double psi_dot = (s_phi / c_theta) * q + (c_phi / c_theta) * r;
  return {phi_dot, theta_dot, psi_dot};
}

Eigen::Vector3d body_rate_from_euler_rate(const Euler& e,
                                          const Eigen::Vector3d& euler_rate) {
  using std::cos;
  using std::sin;
  const double c_phi = cos(e.phi), s_phi = sin(e.phi);
  const double c_theta = cos(e.theta), s_theta = sin(e.theta);
  const double phi_dot = euler_rate.x(), theta_dot = euler_rate.y(),
               psi_dot = euler_rate.z();
  // seed 003 "omega = C eta_dot": omega = e_x phi_dot + Rx^T e_y theta_dot
  //                                      + Rx^T Ry^T e_z psi_dot
  const double p = phi_dot - s_theta * psi_dot;
  const double q = c_phi * theta_dot + s_phi * c_theta * psi_dot;
  const double r = -s_phi * theta_dot + c_phi * c_theta * psi_dot;
  return {p, q, r};
}

double wrap_angle(double angle) {
  const double two_pi = 2.0 * M_PI;
  double a = std::fmod(angle + M_PI, two_pi);
  if (a <= 0.0) a += two_pi;
  return a - M_PI;
}

}  // namespace quadrotor_sim
