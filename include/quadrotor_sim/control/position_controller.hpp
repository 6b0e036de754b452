// The cascade flight controller (no ROS):
//   position P -> velocity PID -> desired acceleration (+ gravity)
//   -> desired attitude (quaternion, yaw from the setpoint) and collective thrust
//   -> attitude P on the quaternion error -> body-rate PID -> torques
//   -> the inverse of the airframe's allocation matrix -> rotor speeds.
// It uses the same Allocation as the simulator, built from the same airframe.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "quadrotor_sim/control/controller_params.hpp"
#include "quadrotor_sim/control/pid.hpp"
#include "quadrotor_sim/core/airframe.hpp"
#include "quadrotor_sim/core/allocation.hpp"
#include "quadrotor_sim/core/model.hpp"

namespace quadrotor_sim {

struct Setpoint {
  enum class Mode { kPosition, kVelocity };
  Mode mode = Mode::kPosition;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world, m (position mode)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< world, m/s (velocity mode)
  double yaw = 0.0;                                     ///< rad
};

/// What the last update computed, for logs, plots and tests.
struct ControlOutput {
  RotorVector rotor_speeds;                 ///< rad/s, within [min_speed, max_speed]
  Eigen::Vector3d velocity_command = Eigen::Vector3d::Zero();      ///< world, m/s
  Eigen::Vector3d acceleration_command = Eigen::Vector3d::Zero();  ///< world, m/s^2, without g
  Eigen::Quaterniond attitude_command = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rate_command = Eigen::Vector3d::Zero();          ///< body, rad/s
  Wrench wrench;                            ///< asked of the rotors
  double yaw_kept = 1.0;                    ///< share of the yaw torque kept by desaturation
  double roll_pitch_kept = 1.0;             ///< share of the roll/pitch torque kept
};

/// Squared rotor speeds for a wrench within [lo, hi] per rotor, keeping the
/// thrust first, then roll and pitch, and giving up yaw first.
/// `kept` (optional) receives the shares of roll/pitch and yaw torque kept.
RotorVector desaturate(const Allocation& allocation, const Wrench& wrench, double lo, double hi,
                       double* roll_pitch_kept = nullptr, double* yaw_kept = nullptr);

class PositionController {
 public:
  PositionController(const Airframe& airframe, const ControllerParams& params);

  /// One control step. `x` is the measured state (position and attitude in
  /// the world, velocity and rates in the body frame, as in odometry).
  /// `integrate` false freezes the integrators (on the ground, waiting).
  /// dt <= 0 (a repeated measurement) computes without integrating.
  const ControlOutput& update(const State& x, const Setpoint& sp, double dt, bool integrate = true);

  void reset();  ///< integrators to zero
  void set_params(const ControllerParams& params) { params_ = params; }
  const ControllerParams& params() const { return params_; }
  const ControlOutput& output() const { return out_; }
  const Allocation& allocation() const { return allocation_; }
  const Airframe& airframe() const { return airframe_; }

 private:
  Airframe airframe_;
  ControllerParams params_;
  Allocation allocation_;
  Pid3 velocity_pid_, rate_pid_;
  ControlOutput out_;
  bool have_previous_ = false;
  Eigen::Vector3d v_previous_ = Eigen::Vector3d::Zero(), omega_previous_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_measured_ = Eigen::Vector3d::Zero(), omega_dot_measured_ = Eigen::Vector3d::Zero();
};

}  // namespace quadrotor_sim
