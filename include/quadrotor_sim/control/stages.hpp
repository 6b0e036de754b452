// The stages of the cascade controller, each a small class with its
// parameters and one update(measurement, reference, dt) (no ROS):
//   position -> velocity -> acceleration -> attitude and collective thrust
//   -> body rates and collective thrust -> wrench -> rotor speeds.
// The Cascade (cascade.hpp) chains them and can be entered at any stage.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "quadrotor_sim/control/pid.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/dynamics/allocation.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"

namespace quadrotor_sim {

/// What the controller measures: a control-side view, not the simulator's State.
struct Measurement {
  double t = 0.0;                                                ///< s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();            ///< world, m
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< body -> world, unit
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();               ///< the same as a rotation matrix
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();            ///< world, m/s
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();          ///< (p, q, r), body, rad/s

  bool all_finite() const {
    return position.allFinite() && attitude.coeffs().allFinite() && velocity.allFinite() &&
           body_rates.allFinite();
  }
};

/// From odometry's content (nav_msgs/Odometry: pose in the world, twist in
/// the body frame): p_dot = R v.
Measurement measure(double t, const Eigen::Vector3d& position, const Eigen::Quaterniond& attitude,
                    const Eigen::Vector3d& body_velocity, const Eigen::Vector3d& body_rates);
/// The same from a simulated state (perfect odometry).
Measurement measure(double t, const State& x);

/// Position P: v_cmd = K_p (p_d - p) + v_ff, limited in speed.
class PositionStage {
 public:
  struct Params {
    Eigen::Vector3d kp = Eigen::Vector3d::Zero();  ///< 1/s
    double max_speed_xy = 0.0;                     ///< m/s, horizontal norm
    double max_speed_z = 0.0;                      ///< m/s
  };
  Eigen::Vector3d update(const Params& P, const Measurement& m, const Eigen::Vector3d& p_d,
                         const Eigen::Vector3d& v_ff) const;
  /// The speed limit alone (a velocity given from outside).
  static Eigen::Vector3d limit(const Params& P, const Eigen::Vector3d& v);
};

/// Velocity PID: a_cmd = PID(v_d - v) with the derivative on the measured
/// acceleration, + a_ff, limited in norm. The integral stops while told to.
class VelocityStage {
 public:
  struct Params {
    PidGains pid;                   ///< velocity error (m/s) -> acceleration (m/s^2)
    double max_acceleration = 0.0;  ///< m/s^2, norm
  };
  Eigen::Vector3d update(const Params& P, const Measurement& m, const Eigen::Vector3d& v_d,
                         const Eigen::Vector3d& a_ff, double dt, bool integrate);
  void reset();

 private:
  Pid3 pid_;
  bool have_previous_ = false;
  Eigen::Vector3d v_previous_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_measured_ = Eigen::Vector3d::Zero();
};

/// The attitude and collective thrust that give an acceleration.
struct AttitudeCommand {
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< desired body -> world
  double thrust = 0.0;                                           ///< N along body z
  /// The desired attitude's own body rates (its frame, rad/s): the rates'
  /// feed-forward from the jerk and the yaw rate (flat_body_rates()).
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();
};

/// The body rates (in the frame of R_d, rad/s) of the attitude R_d whose z
/// axis follows the thrust vector F (world, N) and whose heading is psi,
/// while F changes at F_dot (N/s: the mass times the jerk) and psi at
/// psi_dot: the differential flatness of D. Mellinger and V. Kumar,
/// "Minimum snap trajectory generation and control for quadrotors", ICRA
/// 2011, Sec. III, for R_d = [x_B y_B z_B] as both attitude laws build it
/// (z_B = F / |F|, y_B = z_B x x_C / |z_B x x_C|, x_C = (cos psi, sin psi, 0)).
Eigen::Vector3d flat_body_rates(const Eigen::Matrix3d& R_d, const Eigen::Vector3d& F, const Eigen::Vector3d& F_dot,
                                double psi, double psi_dot);

/// R diag(D) R^T v: the force (world, N) that cancels the drag -R diag(D)
/// R^T v of a body at the measured attitude R and velocity v (world).
Eigen::Vector3d drag_force_compensation(const Eigen::Vector3d& D, const Measurement& m);

/// Acceleration -> thrust vector F = m (a_cmd + g e_up) + R diag(D) R^T v
/// (the drag the body feels at velocity v, compensated) limited in tilt ->
/// desired attitude (body z along F, heading psi_d) and collective thrust
/// T = F . e_z, never below a floor.
class AccelerationStage {
 public:
  struct Params {
    double mass = 0.0;                ///< kg, the controller's model of the airframe
    double gravity = 0.0;             ///< m/s^2
    double max_tilt = 0.0;            ///< rad, angle of the thrust from vertical
    bool gravity_feedforward = true;  ///< add g to the commanded acceleration
    /// D, N/(m/s), body axes: the airframe's linear drag (hover_linear_drag).
    Eigen::Vector3d drag = Eigen::Vector3d::Zero();
  };
  /// The collective thrust floor, as a share of the weight.
  static constexpr double kMinThrustShare = 0.3;
  /// j_ff (world, m/s^3) and psi_dot (rad/s): the reference's jerk and yaw
  /// rate, for the rates' feed-forward (none while the tilt is limited).
  AttitudeCommand update(const Params& P, const Measurement& m, const Eigen::Vector3d& a_cmd, double psi_d,
                         const Eigen::Vector3d& j_ff = Eigen::Vector3d::Zero(), double psi_dot = 0.0) const;
};

/// Tilt-first attitude P: omega_cmd = K 2 vec(q_e) + R^T R_d omega_d, limited per axis.
class AttitudeStage {
 public:
  struct Params {
    Eigen::Vector3d kp = Eigen::Vector3d::Zero();        ///< 1/s (roll, pitch, yaw)
    Eigen::Vector3d max_rate = Eigen::Vector3d::Zero();  ///< rad/s per body axis
  };
  /// omega_d: q_d's own body rates (in its frame), the feed-forward.
  Eigen::Vector3d update(const Params& P, const Measurement& m, const Eigen::Quaterniond& q_d,
                         const Eigen::Vector3d& omega_d = Eigen::Vector3d::Zero()) const;
};

/// Body-rate PID -> angular acceleration -> torque tau = J alpha + omega x J omega.
class RateStage {
 public:
  struct Params {
    PidGains pid;  ///< rate error (rad/s) -> angular acceleration (rad/s^2)
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< J, kg m^2
  };
  Eigen::Vector3d update(const Params& P, const Measurement& m, const Eigen::Vector3d& omega_d, double dt,
                         bool integrate);
  void reset();

 private:
  Pid3 pid_;
  bool have_previous_ = false;
  Eigen::Vector3d omega_previous_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_dot_measured_ = Eigen::Vector3d::Zero();
};

/// Squared rotor speeds for a wrench within [lo, hi] per rotor, keeping the
/// thrust first, then roll and pitch, and giving up yaw first.
/// `kept` (optional) receives the shares of roll/pitch and yaw torque kept.
RotorVector desaturate(const Allocation& allocation, const Wrench& wrench, double lo, double hi,
                       double* roll_pitch_kept = nullptr, double* yaw_kept = nullptr);

/// Wrench -> rotor speeds through the airframe's allocation (the one the
/// simulator derives from the same geometry), desaturated.
class MixerStage {
 public:
  explicit MixerStage(const Airframe& airframe);
  RotorVector update(const Wrench& w);
  /// Allocate for rotor i giving efficiency(i) of its thrust (a fault
  /// detector's finding; 1 each: healthy): Allocation's efficiency
  /// constructor, which gives up yaw when it must (and throws
  /// std::invalid_argument for a bad vector, the allocation then unchanged).
  void set_rotor_efficiency(const RotorVector& efficiency) { allocation_ = Allocation(airframe_, efficiency); }
  double roll_pitch_kept() const { return roll_pitch_kept_; }
  double yaw_kept() const { return yaw_kept_; }
  const Allocation& allocation() const { return allocation_; }
  void reset() { roll_pitch_kept_ = yaw_kept_ = 1.0; }

 private:
  Airframe airframe_;
  Allocation allocation_;
  double lo_, hi_;  ///< rotor speed limits squared
  double roll_pitch_kept_ = 1.0, yaw_kept_ = 1.0;
};

}  // namespace quadrotor_sim
