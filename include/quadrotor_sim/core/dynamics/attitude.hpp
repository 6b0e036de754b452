// Attitude conventions and conversions of the quadrotor_sim core (no ROS).
//
// Conventions (REP 103): the world frame is ENU, the body frame FLU. A
// quaternion is Hamilton (w, x, y, z) and rotates body vectors into the
// world: v_world = R(q) v_body. Euler angles are z-y-x (yaw psi about world z,
// then pitch theta about the new y, then roll phi about the new x), so
// R = Rz(psi) Ry(theta) Rx(phi).
//
// Seeds quoted in comments live in the project's seed documents:
//   seed 001: quaternion attitude and RK4 (eq. 1, 7, 10, 11, 13, table 1)
//   seed 002: frames, body-frame Newton-Euler, closed-form responses
//   seed 003: X-quad mixing matrix, body-frame dynamics, gyroscopic effect
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace quadrotor_sim {

/// z-y-x Euler angles in radians.
struct Euler {
  double phi = 0.0;    ///< roll, about body x
  double theta = 0.0;  ///< pitch, about the intermediate y
  double psi = 0.0;    ///< yaw, about world z
};

/// Thrown when an Euler-angle map is evaluated at (or numerically at) the
/// gimbal-lock singularity theta = +-pi/2, where it has no finite value.
class SingularAttitudeError : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

/// |cos(theta)| below this counts as the singularity of seed 001 eq. (1).
constexpr double kGimbalLockCosine = 1e-9;

/// Radians per degree, for the parameters given in degrees.
constexpr double kRadPerDeg = M_PI / 180.0;

/// Rotation body -> world from z-y-x Euler angles (seed 002, "DCM" slide).
Eigen::Matrix3d rotation_from_euler(const Euler& e);

/// z-y-x Euler angles of a rotation matrix; theta in [-pi/2, pi/2],
/// phi and psi in (-pi, pi]. At theta = +-pi/2 (gimbal lock) phi is set to 0
/// and the whole rotation goes to psi, so the result stays finite.
Euler euler_from_rotation(const Eigen::Matrix3d& R);

/// Unit quaternion body -> world from z-y-x Euler angles.
Eigen::Quaterniond quaternion_from_euler(const Euler& e);

/// z-y-x Euler angles of a unit quaternion (same ranges as above).
Euler euler_from_quaternion(const Eigen::Quaterniond& q);

/// The heading alone: euler_from_quaternion(q).psi, the same bits, without
/// the work theta and phi take.
double heading_from_quaternion(const Eigen::Quaterniond& q);

/// The level attitude at heading psi: quaternion_from_euler({0, 0, psi}),
/// the same bits, with one sine and cosine instead of three.
Eigen::Quaterniond quaternion_from_heading(double psi);

/// Euler-angle rates from body rates omega = (p, q, r) (seed 001 eq. 1,
/// seed 002 "euler_rate_from_body_angular_velocity").
/// Throws SingularAttitudeError at |cos(theta)| < kGimbalLockCosine.
Eigen::Vector3d euler_rate_from_body_rate(const Euler& e,
                                          const Eigen::Vector3d& omega);

/// Body rates from Euler-angle rates: the inverse map of seed 001 eq. 1
/// (seed 003 "omega = C eta_dot"). Defined at every attitude.
Eigen::Vector3d body_rate_from_euler_rate(const Euler& e,
                                          const Eigen::Vector3d& euler_rate);

/// Quaternion kinematics q_dot = 1/2 q (x) (0, omega) (seed 001 eq. 7).
/// Returned as a (non-unit) quaternion holding the four derivatives.
/// Always inlined: each RK4 stage of the model evaluates it.
inline Eigen::Quaterniond quaternion_derivative(const Eigen::Quaterniond& q,
                                                                       const Eigen::Vector3d& omega) {
  const double q0 = q.w(), q1 = q.x(), q2 = q.y(), q3 = q.z();
  const double P = omega.x(), Q = omega.y(), R = omega.z();
  // seed 001 eq. (7) is q_dot = M(q) (0, P, Q, R)^T; the seed omits the
  // factor 1/2 of the quaternion kinematics q_dot = 1/2 q (x) (0, omega),
  // which is restored here (without it the body turns twice as fast).
  return Eigen::Quaterniond(0.5 * (-q1 * P - q2 * Q - q3 * R),
                            0.5 * (q0 * P - q3 * Q + q2 * R),
                            0.5 * (q3 * P + q0 * Q - q1 * R),
                            0.5 * (-q2 * P + q1 * Q + q0 * R));
}

/// |q|^2 times the world's up axis in the body frame of q / |q| (the third
/// row of its rotation matrix R(q / |q|), whose entries are quadratic in q
/// over |q|^2: seed 001's R(q) for the unit quaternion), and |q|^2 in n: no
/// division and no square root, for a stage's non-unit quaternion.
inline Eigen::Vector3d scaled_up_axis(const Eigen::Quaterniond& q, double& n) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  n = w * w + x * x + y * y + z * z;
  return Eigen::Vector3d(2.0 * (x * z - w * y), 2.0 * (y * z + w * x), (w * w + z * z) - (x * x + y * y));
}

/// Wraps an angle to (-pi, pi].
double wrap_angle(double angle);

}  // namespace quadrotor_sim
