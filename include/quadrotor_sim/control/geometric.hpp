// The geometric tracking law on SE(3) of T. Lee, M. Leok and N. H.
// McClamroch, "Geometric tracking control of a quadrotor UAV on SE(3)",
// 49th IEEE Conference on Decision and Control, 2010, pp. 5420-5425: an
// alternative to the PID cascade's position ... rate stages (no ROS). From
// the position and attitude errors it gives the wrench (collective thrust f
// and moment M) at once; the shared MixerStage turns it into rotor speeds.
//
// Frames: the paper's inertial e_3 and body b_3 point down, gravity is
// +m g e_3 and the thrust -f R e_3. Here the world is ENU and the body FLU,
// both z up: m x_ddot = -m g e_3 + f R e_3. The signs below follow from
// that equation (see geometric.cpp); the errors keep the paper's sign,
// e_x = x - x_d.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "quadrotor_sim/control/controller_params.hpp"
#include "quadrotor_sim/control/stages.hpp"

namespace quadrotor_sim {

/// hat(a) b = a x b.
Eigen::Matrix3d hat(const Eigen::Vector3d& a);
/// The inverse of hat on skew-symmetric matrices.
Eigen::Vector3d vee(const Eigen::Matrix3d& S);

class GeometricStage {
 public:
  struct Params {
    double mass = 0.0;                                   ///< m, kg (the controller's model)
    double gravity = 0.0;                                ///< g, m/s^2
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   ///< J, kg m^2
    GeometricGains gains;                                ///< per kg and per kg m^2
    double max_tilt = 0.0;                               ///< rad, angle of b_3d from vertical
    double max_speed_xy = 0.0;                           ///< m/s, bound of (k_x / k_v) e_x, horizontal norm
    double max_speed_z = 0.0;                            ///< m/s, the same vertically
    double max_acceleration = 0.0;                       ///< m/s^2, norm of the commanded acceleration
    bool gravity_feedforward = true;                     ///< the m g e_3 term of f
    /// D, N/(m/s), body axes: the airframe's linear drag (hover_linear_drag),
    /// compensated in F_d as the cascade does (drag_force_compensation).
    Eigen::Vector3d drag = Eigen::Vector3d::Zero();
  };

  /// The trajectory to track: x_d with x_dot_d, x_ddot_d and x_dddot_d
  /// (world), the heading b_1d = (cos psi_d, sin psi_d, 0) turning at
  /// psi_dot_d. R_d's rates Omega_d follow from the jerk and the yaw rate
  /// (flat_body_rates(), stages.hpp); Omega_dot_d, which would need the
  /// snap, is taken as zero. track_position false: a velocity reference, e_x = 0.
  struct Desired {
    Eigen::Vector3d x_d = Eigen::Vector3d::Zero();
    Eigen::Vector3d x_dot_d = Eigen::Vector3d::Zero();
    Eigen::Vector3d x_ddot_d = Eigen::Vector3d::Zero();
    Eigen::Vector3d x_dddot_d = Eigen::Vector3d::Zero();
    double psi_d = 0.0;
    double psi_dot_d = 0.0;
    bool track_position = true;
  };

  /// Beyond this angle between R and R_d the attitude error e_R is held at
  /// its largest size (attitude_error()).
  static constexpr double kMaxErrorAngle = M_PI / 2;

  /// Largest heading error b_1d is given (rad): a larger one is taken in steps.
  static constexpr double kMaxHeadingError = 0.3;

  /// f and M for the measured state; the integral e_i grows only while
  /// `integrate` (and dt > 0).
  Wrench update(const Params& P, const Measurement& m, const Desired& d, double dt, bool integrate);
  void reset();

  /// R_d from the desired force's direction b_3d and the heading b_1d.
  static Eigen::Matrix3d desired_attitude(const Eigen::Vector3d& b_3d, double psi_d);
  /// e_R = 1/2 vee(R_d^T R - R^T R_d) = sin(theta) n for R_d^T R a turn by
  /// theta about n; beyond kMaxErrorAngle, sin(kMaxErrorAngle) n.
  static Eigen::Vector3d attitude_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d);

  // What the last update computed, in the paper's names.
  const Eigen::Vector3d& e_x() const { return e_x_; }          ///< m, world (after the speed bound)
  const Eigen::Vector3d& e_v() const { return e_v_; }          ///< m/s, world
  const Eigen::Vector3d& e_i() const { return e_i_; }          ///< m, world
  const Eigen::Vector3d& e_R() const { return e_R_; }          ///< body
  const Eigen::Vector3d& e_Omega() const { return e_Omega_; }  ///< rad/s, body
  const Eigen::Matrix3d& R_d() const { return R_d_; }
  /// x_dot_d - c_1 e_x, c_1 = k_x / k_v: the velocity the PD part asks for (world, m/s).
  const Eigen::Vector3d& velocity_command() const { return v_c_; }
  /// The commanded acceleration F_d / m - g e_3 (world, without g), after the limits.
  const Eigen::Vector3d& acceleration() const { return a_; }
  double f() const { return f_; }  ///< N

 private:
  Eigen::Vector3d e_x_ = Eigen::Vector3d::Zero(), e_v_ = Eigen::Vector3d::Zero(), e_i_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_R_ = Eigen::Vector3d::Zero(), e_Omega_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ = Eigen::Vector3d::Zero(), v_c_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_d_ = Eigen::Matrix3d::Identity();
  double f_ = 0.0;
};

}  // namespace quadrotor_sim
