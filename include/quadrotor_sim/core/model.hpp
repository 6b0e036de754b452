// The quadrotor rigid-body model and its fixed-step simulator (no ROS).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "quadrotor_sim/core/aerodynamics.hpp"
#include "quadrotor_sim/core/airframe.hpp"
#include "quadrotor_sim/core/allocation.hpp"
#include "quadrotor_sim/core/attitude.hpp"

namespace quadrotor_sim {

/// The integrated state. The same type holds its time derivative.
struct State {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< world ENU, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();   ///< (u, v, w), body FLU, m/s
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< body -> world
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero(); ///< (p, q, r), body, rad/s
  RotorVector rotor_speeds;                             ///< Omega_i, rad/s
  /// (phi, theta, psi): integrated only by AttitudeModel::kEuler, which then
  /// derives `attitude` from it; the quaternion model leaves it unused.
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();

  /// Velocity in the world frame, p_dot = R v.
  Eigen::Vector3d world_velocity() const { return attitude * velocity; }
  bool all_finite() const;
};

/// y += h k, member by member (the quaternion by its four coefficients).
void add_scaled(State& y, const State& k, double h);

/// What acts on the airframe from outside, held constant over a step.
struct Input {
  RotorVector rotor_speed_commands;                            ///< Omega_cmd, rad/s
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();              ///< world, m/s
  Eigen::Vector3d external_force = Eigen::Vector3d::Zero();    ///< world, N, at the CoM
  Eigen::Vector3d external_torque = Eigen::Vector3d::Zero();   ///< world, N m
};

enum class AttitudeModel {
  kQuaternion,  ///< q_dot = 1/2 q (x) (0, omega), seed 001 eq. 7
  kEuler,       ///< eta_dot = W(eta) omega, seed 001 eq. 1 (singular at pitch +-90 deg)
};

struct ModelOptions {
  AttitudeModel attitude_model = AttitudeModel::kQuaternion;
  bool attitude_only = false;  ///< translation frozen (seed 001 section 5)
};

/// The right-hand side x_dot = f(x, u) of the rigid body with rotors.
class Model {
 public:
  explicit Model(Airframe airframe, ModelOptions options = {});

  State derivative(const State& x, const Input& u) const;

  /// Thrust and body torques of the rotors at speeds Omega (A Omega^2).
  Wrench rotor_wrench(const RotorVector& Omega) const;

  /// Specific force in the body frame, what an ideal accelerometer reads in
  /// free flight: the non-gravitational force over the mass,
  /// f = (F_thrust + F_drag + F_aero + R^T F_ext) / m = v_dot + omega x v - R^T g.
  Eigen::Vector3d specific_force(const State& x, const Input& u) const;

  /// Commands limited to [min_speed, max_speed].
  RotorVector clamp_speeds(const RotorVector& Omega) const;

  /// A damaged or failing rotor: its thrust and drag torque scaled by
  /// `efficiency` in [0, 1] (1: healthy, 0: no thrust). Rotor index from 0.
  void set_rotor_efficiency(int rotor, double efficiency);

  /// Whether the body flies over the airframe's ground plane, so that the
  /// ground effect acts near it (true unless the simulator has no ground).
  void set_ground_plane(bool present) { aero_ = AeroModel(airframe_, present); }

  /// The aerodynamic terms (docs/physics.md "Aerodynamics").
  const AeroModel& aerodynamics() const { return aero_; }

  const Airframe& airframe() const { return airframe_; }
  const Allocation& allocation() const { return allocation_; }
  const ModelOptions& options() const { return options_; }

 private:
  /// F_thrust + F_drag + R^T F_ext in the body frame.
  Eigen::Vector3d body_force(const Eigen::Matrix3d& R, const Eigen::Vector3d& v, double T,
                             const Input& in) const;
  /// The aerodynamic force and torque at state x (rotation R) under `in`.
  BodyWrench aero_wrench(const State& x, const Eigen::Matrix3d& R, const Input& in) const;

  Airframe airframe_;
  ModelOptions options_;
  Allocation allocation_;
  Eigen::Matrix3d J_;
  Eigen::Matrix3d J_inv_;
  RotorVector spin_;  ///< s_i: +1 ccw, -1 cw
  RotorVector efficiency_;  ///< eta_i in [0, 1], scales rotor i's thrust and torque
  bool diagonal_inertia_ = false;  ///< J diagonal: omega_dot without a matrix product
  bool has_drag_ = false;          ///< any drag coefficient: the air speed matters
  AeroModel aero_;
  double tau_down_ = 0.0;          ///< spin-down time constant (asymmetric_motor_)
  bool asymmetric_motor_ = false;  ///< rotors.time_constant_down set
  bool spin_up_torque_ = false;    ///< rotors.spin_up_torque and J_r > 0
};

enum class StepStatus {
  kOk,
  kNonFinite,         ///< the step produced NaN/Inf: state kept at the last good one
  kSingularAttitude,  ///< the Euler model reached pitch +-90 deg: state kept
};

struct SimulatorOptions {
  ModelOptions model;
  bool ground = true;  ///< false disables the ground plane even if the airframe has one
};

/// Fixed-step RK4 integration of the model with rotor limits, quaternion
/// renormalisation, the ground plane and non-finite detection.
class Simulator {
 public:
  explicit Simulator(Airframe airframe, SimulatorOptions options = {});

  /// Puts the body in the given state (rotor speeds clamped; zero rotor
  /// speeds if left empty); time restarts at t.
  void reset(const State& state, double t = 0.0);

  /// Advances by h seconds with the input held constant.
  StepStatus step(const Input& input, double h);

  const State& state() const { return state_; }
  /// t_0 + n h: the time of the last reset plus whole steps since then (never
  /// a running sum, so it stays on the step grid).
  double time() const { return t0_ + static_cast<double>(steps_) * h_; }
  /// True while the body rests on the ground plane.
  bool on_ground() const { return on_ground_; }
  /// Specific force (body frame) at the current state under `input`. On the
  /// ground the body does not accelerate, so it reads -R^T g: +g up when level.
  Eigen::Vector3d specific_force(const Input& input) const;
  /// Why the last step failed, with the last good state.
  const std::string& last_error() const { return last_error_; }
  const Model& model() const { return model_; }
  /// Injects a rotor failure (see Model::set_rotor_efficiency).
  void set_rotor_efficiency(int rotor, double efficiency) { model_.set_rotor_efficiency(rotor, efficiency); }

  /// A state at rest at `position` with yaw `psi` and rotors at zero.
  State rest_state(const Eigen::Vector3d& position, double psi = 0.0) const;

 private:
  bool ground_active() const;
  void apply_ground_contact(State& x);

  Model model_;
  SimulatorOptions options_;
  State state_;
  double t0_ = 0.0;   ///< time at the last reset or change of step size
  long steps_ = 0;    ///< steps of h_ since then
  double h_ = 0.0;
  bool on_ground_ = false;
  std::string last_error_;
};

/// Human-readable one-line summary of a state, for log messages.
std::string describe(const State& x);

}  // namespace quadrotor_sim
