#include "quadrotor_sim/control/flight_manager.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "quadrotor_sim/core/dynamics/attitude.hpp"

namespace quadrotor_sim {
namespace {

/// Orientations in odometry and poses must be unit quaternions to this.
bool is_unit(const Eigen::Quaterniond& q) { return std::abs(q.norm() - 1.0) <= 1e-3; }

std::string fixed(double x, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

Verdict refused(std::string why) { return Verdict::refused(std::move(why)); }

}  // namespace

const char* flight_state_name(FlightState s) {
  switch (s) {
    case FlightState::kWaitingForOdometry: return "waiting for odometry";
    case FlightState::kIdle: return "idle on the ground";
    case FlightState::kTakingOff: return "taking off";
    case FlightState::kTracking: return "tracking";
    case FlightState::kLanding: return "landing";
    case FlightState::kLanded: return "landed";
  }
  return "?";
}

// ---------------------------------------------------------------------------
SetpointSchedule::SetpointSchedule(std::vector<TimedSetpoint> rows, const std::string& source)
    : rows_(std::move(rows)) {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const TimedSetpoint& r = rows_[i];
    if (!std::isfinite(r.t) || !r.position.allFinite() || !std::isfinite(r.yaw)) {
      throw ControllerParamsError(source + ": row " + std::to_string(i + 1) + " is not finite");
    }
    if (i > 0 && !(r.t > rows_[i - 1].t)) {
      throw ControllerParamsError(source + ": row " + std::to_string(i + 1) + ": t " + fixed(r.t, 6) +
                                  " is not after the row before it (" + fixed(rows_[i - 1].t, 6) + ")");
    }
  }
}

int SetpointSchedule::index_at(double t) const {
  // The last row with t_row <= t (within the tolerance).
  const auto after = std::upper_bound(rows_.begin(), rows_.end(), t + kTimeTolerance,
                                      [](double x, const TimedSetpoint& r) { return x < r.t; });
  return static_cast<int>(after - rows_.begin()) - 1;
}

SetpointSchedule load_setpoint_schedule(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ControllerParamsError(path + ": cannot open the setpoint file");
  std::string line;
  if (!std::getline(file, line)) throw ControllerParamsError(path + ": empty; expected the header t,x,y,z,yaw");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t,x,y,z,yaw") {
    throw ControllerParamsError(path + ": line 1: expected the header t,x,y,z,yaw, got '" + line + "'");
  }
  std::vector<TimedSetpoint> rows;
  for (int n = 2; std::getline(file, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream in(line);
    std::string item;
    while (std::getline(in, item, ',')) {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
      if (item.empty() || used != item.size() || !std::isfinite(x)) {
        throw ControllerParamsError(path + ": line " + std::to_string(n) + ": '" + item + "' is not a finite number");
      }
      v.push_back(x);
    }
    if (v.size() != 5) {
      throw ControllerParamsError(path + ": line " + std::to_string(n) + ": expected 5 values t,x,y,z,yaw, got " +
                                  std::to_string(v.size()));
    }
    rows.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3]), v[4]});
  }
  if (rows.empty()) throw ControllerParamsError(path + ": no setpoint rows after the header");
  return SetpointSchedule(std::move(rows), path);
}

// ---------------------------------------------------------------------------
FlightManager::FlightManager(const Airframe& airframe, const ControllerParams& gains, const FlightParams& params,
                             Log log)
    : cascade_(airframe, gains), params_(params), log_(std::move(log)) {
  validate_flight_params(params_, "flight parameters");
  // T_max = sum_i k_f Omega_max^2 (the thrust row of the allocation at top speed).
  max_thrust_ = cascade_.allocation().matrix().row(0).sum() * airframe.max_speed * airframe.max_speed;
}

const char* FlightManager::level_flown() const {
  return command_ == Command::kTrajectory ? "trajectory" : level_name(reference_.level);
}

double FlightManager::heading() const { return heading_from_quaternion(measurement_.attitude); }

bool FlightManager::on_ground() const {
  const Airframe& a = cascade_.airframe();
  return a.ground_enabled && measurement_.position.z() < a.ground_height + params_.ground_height_margin &&
         std::abs(measurement_.velocity.z()) < params_.ground_speed_margin;
}

Verdict FlightManager::measured(double t, const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                                const Eigen::Vector3d& body_velocity, const Eigen::Vector3d& body_rates) {
  if (!position.allFinite() || !orientation.coeffs().allFinite() || !is_unit(orientation) ||
      !body_velocity.allFinite() || !body_rates.allFinite() || !std::isfinite(t)) {
    return refused("odometry that is not finite or not unit");
  }
  Verdict out;
  if (have_measurement_ && t < measurement_.t) {
    // Time went backwards: the simulator was restarted.
    out.why = "odometry time went back (" + fixed(measurement_.t, 3) + " s -> " + fixed(t, 3) +
                  " s): starting over";
    say(Severity::kWarn, out.why);
    have_control_time_ = false;
    cascade_.reset();
  }
  measurement_ = measure(t, position, orientation, body_velocity, body_rates);
  have_measurement_ = true;
  if (state_ == FlightState::kWaitingForOdometry) {
    cascade_.reset();  // nothing wound up while waiting
    FlightState next = state_before_loss_;
    if (next == FlightState::kIdle && params_.auto_takeoff && !ever_took_off_) next = FlightState::kTakingOff;
    if (next == FlightState::kTakingOff && !ever_took_off_) {
      take_off();
    } else {
      state_ = next;
      say(Severity::kInfo, std::string("odometry: ") + flight_state_name(state_));
    }
  }
  return out;
}

void FlightManager::check_odometry_age(double age, const std::string& source) {
  if (state_ == FlightState::kWaitingForOdometry || !have_measurement_) return;
  if (age > params_.odom_timeout) {
    say(Severity::kWarn, "no odometry" + (source.empty() ? std::string() : " on " + source) + " for " +
                             fixed(params_.odom_timeout) + " s: stopped commanding until it comes back");
    state_before_loss_ = state_;
    state_ = FlightState::kWaitingForOdometry;
    have_measurement_ = false;
    cascade_.reset();
  }
}

void FlightManager::simulator_reset() {
  // Back to the start, with nothing carried over (integrators, reference, take-off).
  cascade_.reset();
  reference_ = Reference();
  command_ = Command::kPose;
  state_ = FlightState::kWaitingForOdometry;
  state_before_loss_ = FlightState::kIdle;
  ever_took_off_ = false;
  have_measurement_ = false;
  have_control_time_ = false;
  schedule_index_ = -1;
  say(Severity::kInfo, "the simulator was reset: controller back to its start, waiting for odometry");
}

void FlightManager::take_off() {
  reference_ = Reference();
  reference_.position = measurement_.position + Eigen::Vector3d(0.0, 0.0, params_.takeoff_height);
  reference_.yaw = heading();
  cascade_.reset();
  command_ = Command::kPose;
  state_ = FlightState::kTakingOff;
  takeoff_clock_started_ = false;
  ever_took_off_ = true;
  say(Severity::kInfo, "taking off to " + fixed(reference_.position.z()) + " m");
}

void FlightManager::fly_to(const Eigen::Vector3d& position, double yaw) {
  reference_ = Reference();
  reference_.position = position;
  reference_.yaw = yaw;
  command_ = Command::kPose;
  if (state_ != FlightState::kWaitingForOdometry) state_ = FlightState::kTracking;
  ever_took_off_ = true;
}

void FlightManager::commanded(Command kind, Level level, double t) {
  if (command_ != kind || reference_.level != level) {
    // A new kind of command starts from the current heading.
    reference_ = Reference();
    reference_.level = level;
    reference_.yaw = heading();
  }
  command_ = kind;
  command_t_ = t;
  if (state_ != FlightState::kWaitingForOdometry) state_ = FlightState::kTracking;
  ever_took_off_ = true;
}

double FlightManager::limit_thrust(double thrust, Verdict& out) {
  const double T = std::clamp(thrust, 0.0, max_thrust_);
  if (T != thrust) {
    ++thrust_limited_;
    out.clamped = true;
    out.why = "thrust " + fixed(thrust) + " N limited to [0, " + fixed(max_thrust_) + "] N, what the rotors give";
  }
  return T;
}

void FlightManager::hold_position(double yaw, const std::string& why) {
  reference_ = Reference();
  reference_.position = measurement_.position;
  reference_.yaw = yaw;
  command_ = Command::kPose;
  say(Severity::kInfo, why + ": holding position");
}

double FlightManager::timeout() const {
  switch (command_) {
    case Command::kPose: return 0.0;
    case Command::kVelocity: return params_.velocity_timeout;
    case Command::kAcceleration: return params_.acceleration_timeout;
    case Command::kAttitude:
    case Command::kRollPitchYawrate: return params_.attitude_timeout;
    case Command::kRates: return params_.rates_timeout;
    case Command::kTrajectory: return params_.trajectory_timeout;
  }
  return 0.0;
}

Verdict FlightManager::acceleration(const Eigen::Vector3d& a_world, double t) {
  if (!a_world.allFinite() || !std::isfinite(t)) return refused("an acceleration that is not finite");
  commanded(Command::kAcceleration, Level::kAcceleration, t);
  reference_.acceleration = a_world;
  return {};
}

Verdict FlightManager::attitude(const Eigen::Quaterniond& q, double thrust, double t) {
  if (!q.coeffs().allFinite() || !std::isfinite(thrust) || !std::isfinite(t)) {
    return refused("an attitude or thrust that is not finite");
  }
  if (!is_unit(q)) return refused("an attitude that is not a unit quaternion (norm " + fixed(q.norm(), 3) + ")");
  Verdict out;
  const double T = limit_thrust(thrust, out);
  commanded(Command::kAttitude, Level::kAttitude, t);
  reference_.attitude = q.normalized();
  reference_.thrust = T;
  return out;
}

Verdict FlightManager::roll_pitch_yawrate(double roll, double pitch, double yaw_rate, double thrust, double t) {
  if (!std::isfinite(roll) || !std::isfinite(pitch) || !std::isfinite(yaw_rate) || !std::isfinite(thrust) ||
      !std::isfinite(t)) {
    return refused("a roll, pitch, yaw rate or thrust that is not finite");
  }
  Verdict out;
  const double T = limit_thrust(thrust, out);
  commanded(Command::kRollPitchYawrate, Level::kAttitude, t);
  roll_ = roll;
  pitch_ = pitch;
  yaw_rate_ = yaw_rate;
  reference_.attitude = quaternion_from_euler({roll_, pitch_, reference_.yaw});
  reference_.thrust = T;
  return out;
}

Verdict FlightManager::rates(const Eigen::Vector3d& body_rates, double thrust, double t) {
  if (!body_rates.allFinite() || !std::isfinite(thrust) || !std::isfinite(t)) {
    return refused("body rates or a thrust that are not finite");
  }
  Verdict out;
  const double T = limit_thrust(thrust, out);
  commanded(Command::kRates, Level::kRates, t);
  reference_.body_rates = body_rates;
  reference_.thrust = T;
  return out;
}

Verdict FlightManager::waypoints(const std::vector<Waypoint>& waypoints, double t) {
  if (!have_measurement_) return refused("waypoints before any odometry");
  if (waypoints.empty()) return refused("an empty path");
  MinSnapProblem problem;
  problem.waypoints.push_back({measurement_.position, heading()});
  problem.waypoints.insert(problem.waypoints.end(), waypoints.begin(), waypoints.end());
  problem.limits = KinematicLimits{params_.waypoint_speed, params_.waypoint_acceleration};
  Trajectory planned;
  try {
    planned = plan_min_snap(problem);
  } catch (const std::invalid_argument& e) {
    return refused(std::string("a path: ") + e.what());
  }
  // Sampled every 10 ms: the trajectory the manager flies (linear between samples).
  constexpr double kSample = 0.01;
  std::vector<TrajectoryPoint> points;
  const long n = static_cast<long>(std::ceil(planned.duration() / kSample));
  for (long k = 0; k <= n; ++k) {
    const TrajectorySample s = planned.sample(std::min(planned.duration(), k * kSample));
    if (!points.empty() && !(t + s.t > points.back().t)) continue;
    points.push_back({t + s.t, s.position, s.velocity, s.acceleration, s.yaw});
  }
  Verdict out = trajectory(TimedTrajectory(std::move(points)));
  if (out.accepted) out.why = "a path through " + std::to_string(waypoints.size()) + " waypoints in " +
                            fixed(planned.duration(), 1) + " s";
  return out;
}

Verdict FlightManager::trajectory(TimedTrajectory trajectory) {
  if (trajectory.empty()) return refused("an empty trajectory");
  trajectory_ = std::move(trajectory);
  commanded(Command::kTrajectory, Level::kPosition, trajectory_.end_time());
  return {};
}

Verdict FlightManager::pose(const Eigen::Vector3d& position, double yaw) {
  if (!position.allFinite() || !std::isfinite(yaw)) return refused("a pose that is not finite");
  fly_to(position, yaw);
  return {};
}

Verdict FlightManager::goal(double x, double y, double yaw) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw)) return refused("a goal that is not finite");
  double z = reference_.position.z();
  if (!flying() || reference_.level != Level::kPosition) {
    z = std::max(measurement_.position.z(), cascade_.airframe().ground_height + params_.takeoff_height);
  }
  fly_to(Eigen::Vector3d(x, y, z), yaw);
  return Verdict::noted("goal: (" + fixed(x) + ", " + fixed(y) + ") at " + fixed(z) + " m, heading " +
                    fixed(yaw / kRadPerDeg, 0) + " deg");
}

Verdict FlightManager::velocity(const Eigen::Vector3d& v_world, double yaw_rate, double t) {
  if (!v_world.allFinite() || !std::isfinite(yaw_rate) || !std::isfinite(t)) {
    return refused("a velocity command that is not finite");
  }
  commanded(Command::kVelocity, Level::kVelocity, t);
  reference_.velocity = v_world;
  yaw_rate_ = yaw_rate;
  return {};
}

Verdict FlightManager::takeoff() {
  if (!have_measurement_) return refused("no odometry yet");
  if (flying() && !on_ground()) return refused("already flying");
  take_off();
  return Verdict::noted("taking off to " + std::to_string(reference_.position.z()) + " m");
}

Verdict FlightManager::land() {
  if (!flying()) return refused(std::string("not flying (") + flight_state_name(state_) + ")");
  const double yaw = reference_.yaw;
  reference_ = Reference();
  reference_.position = measurement_.position;
  reference_.yaw = yaw;
  command_ = Command::kPose;
  state_ = FlightState::kLanding;
  landed_clock_started_ = false;
  say(Severity::kInfo, "landing at (" + fixed(measurement_.position.x()) + ", " +
                           fixed(measurement_.position.y()) + ")");
  return Verdict::noted("landing");
}

std::optional<RotorVector> FlightManager::update(double t) {
  if (state_ == FlightState::kWaitingForOdometry) return std::nullopt;  // the simulator spins down
  double dt = have_control_time_ ? t - last_control_t_ : 0.0;
  if (dt < 0.0) dt = 0.0;
  last_control_t_ = t;
  have_control_time_ = true;

  if (!schedule_.empty()) {
    const int i = schedule_.index_at(t);
    if (i != schedule_index_ && i >= 0) {
      const TimedSetpoint& row = schedule_.row(i);
      fly_to(row.position, row.yaw);
      say(Severity::kInfo, "setpoint " + std::to_string(i + 1) + ": (" + fixed(row.position.x()) + ", " +
                               fixed(row.position.y()) + ", " + fixed(row.position.z()) + "), yaw " +
                               fixed(row.yaw / kRadPerDeg, 0) + " deg");
    }
    schedule_index_ = i;
  }

  const Measurement& m = measurement_;
  if (command_ == Command::kTrajectory && t - command_t_ > timeout()) {
    // The trajectory ended: hold its last point.
    const TrajectoryPoint end = trajectory_.sample(trajectory_.end_time());
    say(Severity::kInfo, "the trajectory ended " + fixed(timeout()) + " s ago: holding its last point");
    fly_to(end.position, end.yaw);
  } else if (command_ != Command::kPose && t - command_t_ > timeout()) {
    // The commands stopped: hold where we are.
    const double yaw = reference_.level <= Level::kAcceleration ? reference_.yaw : heading();
    hold_position(yaw, std::string("no ") + (command_ == Command::kVelocity ? "velocity" : level_name(reference_.level)) +
                           " command for " + fixed(timeout()) + " s");
  }
  // Only a trajectory gives jerk and yaw-rate feed-forward.
  reference_.jerk.setZero();
  reference_.yaw_rate = 0.0;
  switch (command_) {
    case Command::kVelocity:
      reference_.yaw = wrap_angle(reference_.yaw + yaw_rate_ * dt);
      break;
    case Command::kRollPitchYawrate:
      reference_.yaw = wrap_angle(reference_.yaw + yaw_rate_ * dt);
      reference_.attitude = quaternion_from_euler({roll_, pitch_, reference_.yaw});
      break;
    case Command::kTrajectory: {
      const TrajectoryPoint p = trajectory_.sample(t);
      reference_.position = p.position;
      reference_.velocity = p.velocity;
      reference_.acceleration = p.acceleration;
      reference_.jerk = p.jerk;
      reference_.yaw = p.yaw;
      reference_.yaw_rate = p.yaw_rate;
      break;
    }
    default: break;
  }
  if (state_ == FlightState::kTakingOff && reference_.level == Level::kPosition) {
    if (!takeoff_clock_started_) {
      takeoff_t_ = t;
      takeoff_clock_started_ = true;
    }
    if (std::abs(m.position.z() - reference_.position.z()) < params_.takeoff_tolerance) {
      state_ = FlightState::kTracking;
      say(Severity::kInfo, "at the take-off height " + fixed(reference_.position.z()) + " m");
    } else if (t - takeoff_t_ > params_.takeoff_timeout) {
      state_ = FlightState::kTracking;
      say(Severity::kWarn, "the take-off did not reach " + fixed(reference_.position.z()) + " m within " +
                               fixed(params_.takeoff_timeout, 1) + " s (at " + fixed(m.position.z()) +
                               " m): holding the take-off setpoint");
    }
  }
  if (state_ == FlightState::kLanding) {
    // Descend at land_speed; once down and still for touchdown_time, stop the rotors.
    const double floor = cascade_.airframe().ground_height - params_.landing_depth;
    reference_.position.z() =
        std::max(floor, std::min(reference_.position.z(), m.position.z()) - params_.land_speed * dt);
    if (on_ground()) {
      if (!landed_clock_started_) {
        landed_since_ = t;
        landed_clock_started_ = true;
      }
      if (t - landed_since_ > params_.touchdown_time) {
        state_ = FlightState::kLanded;
        cascade_.reset();
        say(Severity::kInfo, "landed: rotors stopped");
      }
    } else {
      landed_clock_started_ = false;
    }
  }
  if (state_ == FlightState::kIdle || state_ == FlightState::kLanded) return cascade_.idle_speeds();
  // On the ground the integrators would only wind up against it.
  return cascade_.update(m, reference_, dt, !on_ground()).rotor_speeds;
}

}  // namespace quadrotor_sim
