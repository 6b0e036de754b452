// One simulated vehicle: the physics (Simulator) with everything that acts
// on it from outside and is not ROS: the rotor command it holds, the command
// timeout that spins the rotors down, the timed external wrench, wind, rotor
// efficiency, the flight battery, reset and the restart after a refused step. The World steps it
// on its clock; a front end (ROS node, offline runner, test, benchmark) only
// hands it inputs and reads its state.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/runtime/battery.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"
#include "quadrotor_sim/core/sensors/sensor_suite.hpp"
#include "quadrotor_sim/core/aero/wind.hpp"
#include "quadrotor_sim/core/dynamics/collisions.hpp"

namespace quadrotor_sim {

struct VehicleOptions {
  std::string name;  ///< for messages ("" for a lone vehicle)
  Eigen::Vector3d initial_position = Eigen::Vector3d::Zero();  ///< world, m
  double initial_yaw = 0.0;                                    ///< rad
  double command_timeout = 0.5;  ///< s of sim time without a command before the rotors stop
  /// Start in the air with the rotors at the hover speeds (and that command
  /// held until the timeout), instead of at rest with the rotors stopped.
  bool start_at_hover = false;
  /// After a refused step (NaN, Euler singularity): back to the initial state
  /// (true), or stay at the last good state and report it (false).
  bool restart_on_failure = true;
  SensorOverrides sensors;  ///< over the airframe's `sensors:`
  SimulatorOptions simulator;
  /// The wind: its mean (which set_wind replaces), turbulence and gusts.
  WindConfig wind;
  /// Which of the turbulence seed's streams this vehicle draws from (the
  /// World sets it to the vehicle's index).
  std::uint32_t wind_stream = 0;
};

/// What a vehicle counted since it was built.
struct VehicleCounters {
  unsigned long steps = 0;
  unsigned long commands_received = 0;
  unsigned long commands_rejected = 0;
  unsigned long commands_clamped = 0;
  unsigned long command_timeouts = 0;
  unsigned long non_finite_resets = 0;
  unsigned long collisions = 0;
  unsigned long inputs_rejected = 0;  ///< wind, pose, wrench and efficiency requests refused
  unsigned long battery_limited = 0;    ///< steps whose command the pack's voltage lowered
  unsigned long battery_overloads = 0;  ///< steps asking more power than the pack can give
  unsigned long battery_cutoffs = 0;    ///< times the pack fell below its cut-off (rotors stopped)
};

/// The answer to an input: accepted, or why not (a sentence for a log line).
struct Verdict {
  bool accepted = true;
  bool clamped = false;  ///< rotor commands: accepted, but limited to the rotors' range
  bool resumed = false;  ///< rotor commands: the first after a timeout, rotors spinning up
  bool unfelt = false;   ///< wind: accepted, but the airframe does not feel it (why says so)
  std::string why;       ///< the reason, when refused or clamped
  explicit operator bool() const { return accepted; }
};

/// What the last step did that a front end may want to tell its user.
struct StepReport {
  bool timed_out = false;  ///< the command timeout began in this step: rotors spinning down
  bool failed = false;     ///< the step was refused (see error)
  bool battery_cut_off = false;  ///< the pack fell below its cut-off in this step: rotors stopped
  std::string error;       ///< why, with the last good state
};

class Vehicle {
 public:
  Vehicle(const Airframe& airframe, VehicleOptions options);

  // Inputs: each is validated; a refusal is counted and changes nothing.
  /// Rotor speeds (rad/s), one per rotor in airframe order; limited to the
  /// rotors' range and held until the next one or the command timeout.
  Verdict command(const std::vector<double>& speeds);
  Verdict command(const RotorVector& speeds);
  /// The mean wind in the world frame, m/s, held until the next one; the
  /// turbulence and gusts of options().wind add to it. A non-zero wind on an
  /// airframe that does not feel it (feels_wind) is accepted, `unfelt`.
  Verdict set_wind(const Eigen::Vector3d& wind);
  /// A force (world, N) and torque (world, N m) for `duration` s from now.
  Verdict apply_wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double duration);
  /// Rotor `rotor` (from 1) gives `efficiency` in [0, 1] of its thrust and torque.
  Verdict set_rotor_efficiency(int rotor, double efficiency);
  /// Teleports the body: position (world), orientation, velocity (body), rates (body).
  Verdict set_pose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                   const Eigen::Vector3d& velocity, const Eigen::Vector3d& body_rates);
  /// Counts an input a front end refused for a reason of its own (a frame
  /// it does not know) and returns the refusal.
  Verdict refuse_input(std::string why);
  /// Puts the body in any state (offline runs, tests); the time stays.
  void place(const State& x);
  /// Back to the initial state and command, every rotor healthy; the time stays.
  void reset();
  /// Back to the initial state at time t (s): what reset() does, the clock set to t.
  void start_at(double t) {
    t_ = t;
    reset();
  }

  /// Step k: from sim time k dt to (k + 1) dt (the World calls this).
  void step(long k, double dt);
  /// The sensors, sampled on the World's schedule (the World calls these;
  /// configure_sensors only when it adds the vehicle, as it keeps count of
  /// the vehicles with an IMU on).
  void configure_sensors(const SensorsConfig& config, const SensorSchedule& schedule);
  void sample_sensors(long k);
  /// The latest readings and which of them the last step made fresh.
  const SensorSuite& sensors() const { return sensors_; }

  const State& state() const { return sim_.state(); }
  double time() const { return t_; }
  bool on_ground() const { return sim_.on_ground(); }
  bool rotors_timed_out() const { return timed_out_; }
  /// The command acting now (after the timeout), rad/s.
  const RotorVector& rotor_commands() const { return input_.rotor_speed_commands; }
  /// The last accepted command (clamped): what the next step flies unless
  /// the command timeout stops the rotors in it, rad/s. A flight log's
  /// command at time t (the offline runner's cmd columns) is this one.
  const RotorVector& held_command() const { return last_command_; }
  /// The wind that acted over the last step (mean, turbulence and gusts), world, m/s.
  const Eigen::Vector3d& wind() const { return input_.wind; }
  const VehicleCounters& counters() const { return counters_; }
  const StepReport& last_step() const { return report_; }
  const VehicleOptions& options() const { return options_; }
  const Model& model() const { return sim_.model(); }
  const Airframe& airframe() const { return sim_.model().airframe(); }
  /// The flight battery, or nullptr when the airframe has none enabled
  /// (then nothing limits the rotors but their own range).
  const Battery* battery() const { return battery_ ? &*battery_ : nullptr; }

  const Simulator& simulator() const { return sim_; }

  /// What acts between vehicles (the World's and a shard's collisions): the
  /// vehicle as a sphere's body, and the outcome of a contact written back
  /// (moved, and if it impacted given the body's velocity; the clock goes
  /// on), counted.
  CollisionBody collision_body() const { return quadrotor_sim::collision_body(sim_); }
  void apply_collision(const CollisionBody& body) { quadrotor_sim::apply_collision(body, sim_); }
  void count_collision() { ++counters_.collisions; }

 private:
  State initial_state() const;
  /// Drains the battery over the step and limits the commands to its voltage.
  void draw_battery(double dt);

  VehicleOptions options_;
  Simulator sim_;
  SensorSuite sensors_;
  WindField wind_;
  std::optional<Battery> battery_;
  Input input_;                     ///< what acts now (commands after timeout handling)
  RotorVector last_command_;        ///< last accepted command, clamped
  double t_ = 0.0;                  ///< sim time now (the end of the last step), s
  double last_command_t_ = -1e300;  ///< sim time the last command was accepted
  bool timed_out_ = false;
  Eigen::Vector3d wrench_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrench_torque_ = Eigen::Vector3d::Zero();
  double wrench_end_t_ = -1.0;
  VehicleCounters counters_;
  StepReport report_;
};

}  // namespace quadrotor_sim
