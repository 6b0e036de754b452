// The flight manager (no ROS): what the vehicle is doing (waiting for
// odometry, idle, taking off, tracking, landing, landed), the reference it
// flies, command timeouts and recovery from lost odometry; it runs the
// cascade and says which rotor speeds to send. A front end (controller_node,
// the offline runner, a test) feeds it measurements and commands and sends
// what update() returns.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadrotor_sim/core/runtime/verdict.hpp"
#include "quadrotor_sim/control/cascade.hpp"
#include "quadrotor_sim/control/flight_params.hpp"
#include "quadrotor_sim/control/min_snap.hpp"
#include "quadrotor_sim/control/timed_trajectory.hpp"

namespace quadrotor_sim {

enum class FlightState { kWaitingForOdometry, kIdle, kTakingOff, kTracking, kLanding, kLanded };

const char* flight_state_name(FlightState s);

/// A pose to fly to from time t on: one row of a setpoint file.
struct TimedSetpoint {
  double t = 0.0;  ///< s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world, m
  double yaw = 0.0;                                     ///< rad
};

/// Setpoints that each hold until the next one's time (rows sorted by t).
class SetpointSchedule {
 public:
  SetpointSchedule() = default;
  /// Throws ControllerParamsError when the rows are not finite or not sorted.
  explicit SetpointSchedule(std::vector<TimedSetpoint> rows, const std::string& source = "setpoints");
  /// Index of the row in force at t (-1 before the first). Times within
  /// kTimeTolerance count as reached, so t = k dt lands on a row written as
  /// a decimal whichever way it was rounded.
  int index_at(double t) const;
  const TimedSetpoint& row(int i) const { return rows_[i]; }
  bool empty() const { return rows_.empty(); }
  static constexpr double kTimeTolerance = 1e-6;  ///< s

 private:
  std::vector<TimedSetpoint> rows_;
};

/// Reads a CSV file with the header t,x,y,z,yaw (s, m, m, m, rad); throws
/// ControllerParamsError naming the file and the line.
SetpointSchedule load_setpoint_schedule(const std::string& path);

class FlightManager {
 public:
  enum class Severity { kInfo, kWarn };
  /// Where the manager tells what it does ("taking off to 1.00 m").
  using Log = std::function<void(Severity, const std::string&)>;

  FlightManager(const Airframe& airframe, const ControllerParams& gains, const FlightParams& params,
                Log log = {});

  /// Odometry (REP 103: position and orientation in the world, velocity and
  /// rates in the body frame) at time t. Refused (returns why) when not
  /// finite or the orientation is not a unit quaternion.
  Verdict measured(double t, const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                   const Eigen::Vector3d& body_velocity, const Eigen::Vector3d& body_rates);
  /// The front end saw no odometry for `age` s of its time (sim time in
  /// ROS, so that a simulator holding sim time is no loss) from `source`
  /// (named in the warning): past the odometry timeout it stops commanding
  /// until odometry comes back.
  void check_odometry_age(double age, const std::string& source = "");
  /// The simulator went back to its initial state: so does the manager.
  void simulator_reset();

  // Commands. Each is refused, with the reason, when not finite.
  Verdict pose(const Eigen::Vector3d& position, double yaw);
  /// rviz's 2D Nav Goal: x, y and heading; the altitude stays.
  Verdict goal(double x, double y, double yaw);
  /// Velocity (world, m/s) and yaw rate (rad/s) at time t; held for
  /// velocity_timeout, then the vehicle holds its position.
  Verdict velocity(const Eigen::Vector3d& v_world, double yaw_rate, double t);
  /// Acceleration (world, m/s^2, without g) at time t; the heading stays.
  Verdict acceleration(const Eigen::Vector3d& a_world, double t);
  /// Attitude (body -> world, a unit quaternion) and collective thrust (N
  /// along body z) at time t. Thrust beyond what the rotors give is limited
  /// (the outcome says so, and thrust_limited() counts it).
  Verdict attitude(const Eigen::Quaterniond& attitude, double thrust, double t);
  /// Roll and pitch (rad, z-y-x Euler angles), a yaw rate (rad/s) and
  /// collective thrust (N) at time t; the yaw integrates the rate.
  Verdict roll_pitch_yawrate(double roll, double pitch, double yaw_rate, double thrust, double t);
  /// Body rates (rad/s) and collective thrust (N) at time t.
  Verdict rates(const Eigen::Vector3d& body_rates, double thrust, double t);
  /// A trajectory to follow by time, with its velocity and acceleration as
  /// feed-forward; held trajectory_timeout past its last point.
  Verdict trajectory(TimedTrajectory trajectory);
  /// A minimum-snap path from where the vehicle is through the waypoints
  /// (waypoint_speed, waypoint_acceleration), flown as a trajectory from t.
  Verdict waypoints(const std::vector<Waypoint>& waypoints, double t);
  Verdict takeoff();
  Verdict land();
  /// Setpoints by time, applied in update() as their rows fall due.
  void set_schedule(SetpointSchedule schedule) { schedule_ = std::move(schedule); schedule_index_ = -1; }

  /// One control step at time t with the latest measurement: the rotor
  /// speeds to send, or nothing while waiting for odometry (the simulator's
  /// own command timeout then spins the rotors down).
  std::optional<RotorVector> update(double t);

  FlightState state() const { return state_; }
  /// The level of the last command given (what the cascade is entered at).
  Level level() const { return reference_.level; }
  /// The level being flown, as controller_status names it: "trajectory"
  /// while a trajectory or a path through waypoints is flown (it enters the
  /// cascade at the position level, with its feed-forward), else the name of
  /// level(): position (also a take-off, a landing and every hold),
  /// velocity, acceleration, attitude (also roll, pitch and yaw rate) or
  /// rates.
  const char* level_flown() const;
  /// Commands whose thrust was beyond the rotors' and was limited.
  unsigned long thrust_limited() const { return thrust_limited_; }
  /// The trajectory being flown, if any.
  const TimedTrajectory* active_trajectory() const {
    return command_ == Command::kTrajectory ? &trajectory_ : nullptr;
  }
  /// What the vehicle is asked to fly now.
  const Reference& reference() const { return reference_; }
  /// The measurement last accepted.
  const Measurement& measurement() const { return measurement_; }
  /// The current heading psi of the body, rad.
  double heading() const;
  bool on_ground() const;
  Cascade& cascade() { return cascade_; }
  const FlightParams& params() const { return params_; }
  void set_params(const FlightParams& p) { params_ = p; }

 private:
  void say(Severity s, const std::string& what) const {
    if (log_) log_(s, what);
  }
  /// Which kind of command the reference came from, for its timeout.
  enum class Command { kPose, kVelocity, kAcceleration, kAttitude, kRollPitchYawrate, kRates, kTrajectory };
  void take_off();
  void fly_to(const Eigen::Vector3d& position, double yaw);
  /// A command of `kind` at time t: the reference is reset to `level` (when
  /// another kind came before) and the vehicle is flying.
  void commanded(Command kind, Level level, double t);
  /// The collective thrust within [0, T_max]; counts and says when limited.
  double limit_thrust(double thrust, Verdict& out);
  void hold_position(double yaw, const std::string& why);
  /// The timeout of the current command's kind (0: none).
  double timeout() const;
  bool flying() const { return state_ == FlightState::kTakingOff || state_ == FlightState::kTracking; }

  Cascade cascade_;
  FlightParams params_;
  Log log_;
  FlightState state_ = FlightState::kWaitingForOdometry;
  FlightState state_before_loss_ = FlightState::kIdle;
  Reference reference_;
  Measurement measurement_;
  bool have_measurement_ = false;
  bool ever_took_off_ = false;  ///< a take-off or a setpoint was ever given
  bool have_control_time_ = false;
  double last_control_t_ = 0.0;
  Command command_ = Command::kPose;
  double command_t_ = 0.0;      ///< when the last command came (a trajectory: its last point)
  double yaw_rate_ = 0.0;       ///< velocity and roll-pitch-yawrate commands
  double roll_ = 0.0, pitch_ = 0.0;
  double max_thrust_ = 0.0;     ///< N, every rotor at its top speed
  unsigned long thrust_limited_ = 0;
  TimedTrajectory trajectory_;
  double takeoff_t_ = 0.0;      ///< when the take-off began (its first control step)
  bool takeoff_clock_started_ = false;
  bool landed_clock_started_ = false;
  double landed_since_ = 0.0;
  SetpointSchedule schedule_;
  int schedule_index_ = -1;
};

}  // namespace quadrotor_sim
