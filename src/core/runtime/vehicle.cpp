#include "quadrotor_sim/core/runtime/vehicle.hpp"

#include <cmath>
#include <sstream>

namespace quadrotor_sim {
namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

Vehicle::Vehicle(const Airframe& airframe, VehicleOptions options)
    : options_(std::move(options)), sim_(airframe, options_.simulator), wind_(options_.wind, options_.wind_stream) {
  if (airframe.battery.enabled) battery_.emplace(airframe.battery);
  reset();
}

State Vehicle::initial_state() const {
  State x = sim_.rest_state(options_.initial_position, options_.initial_yaw);
  if (options_.start_at_hover) x.rotor_speeds = model().allocation().hover_speeds(airframe());
  return x;
}

void Vehicle::reset() {
  const State x = initial_state();
  for (int i = 0; i < airframe().rotor_count(); ++i) sim_.set_rotor_efficiency(i, 1.0);
  sim_.reset(x, t_);
  input_ = Input();
  wind_.set_mean(options_.wind.mean);
  input_.wind = wind_.mean();
  last_command_ = options_.start_at_hover ? x.rotor_speeds : RotorVector::Zero(x.rotor_speeds.size());
  input_.rotor_speed_commands = last_command_;
  // A hover start counts as commanded now, so the timeout runs from here.
  last_command_t_ = options_.start_at_hover ? t_ : -1e300;
  wrench_end_t_ = -1.0;
  timed_out_ = false;
  if (battery_) {
    // A fresh pack, under the load of the initial rotor speeds.
    battery_->reset();
    battery_->load(model().rotor_power(state().rotor_speeds));
  }
}

void Vehicle::place(const State& x) {
  sim_.reset(x, t_);
}

Verdict Vehicle::refuse_input(std::string why) {
  ++counters_.inputs_rejected;
  Verdict v;
  v.accepted = false;
  v.why = std::move(why);
  return v;
}

Verdict Vehicle::command(const std::vector<double>& speeds) {
  const int n = airframe().rotor_count();
  Verdict v;
  if (static_cast<int>(speeds.size()) != n) {
    ++counters_.commands_rejected;
    v.accepted = false;
    v.why = "rejected a rotor command with " + std::to_string(speeds.size()) + " speeds: the airframe has " +
            std::to_string(n) + " rotors";
    return v;
  }
  RotorVector command(n);
  for (int i = 0; i < n; ++i) command(i) = speeds[i];
  return this->command(command);
}

Verdict Vehicle::command(const RotorVector& speeds) {
  const int n = airframe().rotor_count();
  Verdict v;
  if (speeds.size() != n) return command(std::vector<double>(speeds.data(), speeds.data() + speeds.size()));
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(speeds(i))) {
      ++counters_.commands_rejected;
      v.accepted = false;
      v.why = "rejected a rotor command with a non-finite speed for rotor " + std::to_string(i + 1);
      return v;
    }
  }
  const RotorVector clamped = model().clamp_speeds(speeds);
  if (clamped != speeds) {
    ++counters_.commands_clamped;
    v.clamped = true;
    v.why = "rotor speeds limited to [" + number(airframe().min_speed) + ", " + number(airframe().max_speed) +
            "] rad/s";
  }
  v.resumed = timed_out_;
  timed_out_ = false;
  ++counters_.commands_received;
  last_command_ = clamped;
  last_command_t_ = t_;
  return v;
}

Verdict Vehicle::set_wind(const Eigen::Vector3d& wind) {
  if (!wind.allFinite()) return refuse_input("rejected a non-finite wind; the last good wind stays");
  wind_.set_mean(wind);
  input_.wind = wind;
  Verdict v;
  if (!wind.isZero(0.0) && !feels_wind(airframe())) {
    v.unfelt = true;
    v.why = wind_not_felt(airframe());
  }
  return v;
}

Verdict Vehicle::apply_wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double duration) {
  if (!force.allFinite() || !torque.allFinite() || !std::isfinite(duration) || duration <= 0.0) {
    return refuse_input("the wrench must be finite and the duration > 0");
  }
  wrench_force_ = force;
  wrench_torque_ = torque;
  wrench_end_t_ = t_ + duration;
  Verdict v;
  v.why = "applying the wrench until t = " + std::to_string(wrench_end_t_) + " s";
  return v;
}

Verdict Vehicle::set_rotor_efficiency(int rotor, double efficiency) {
  const int n = airframe().rotor_count();
  if (rotor < 1 || rotor > n || !std::isfinite(efficiency) || efficiency < 0.0 || efficiency > 1.0) {
    return refuse_input("rotor must be 1 to " + std::to_string(n) + " and efficiency in [0, 1]");
  }
  sim_.set_rotor_efficiency(rotor - 1, efficiency);
  Verdict v;
  v.why = "rotor " + std::to_string(rotor) + " at " + std::to_string(efficiency);
  return v;
}

Verdict Vehicle::set_pose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                          const Eigen::Vector3d& velocity, const Eigen::Vector3d& body_rates) {
  if (!position.allFinite() || !orientation.coeffs().allFinite() || !velocity.allFinite() ||
      !body_rates.allFinite()) {
    return refuse_input("pose and twist must be finite");
  }
  if (orientation.norm() < 1e-6) return refuse_input("the orientation quaternion is zero");
  State x = sim_.state();
  x.position = position;
  x.attitude = orientation.normalized();
  x.velocity = velocity;
  x.body_rates = body_rates;
  sim_.reset(x, t_);
  Verdict v;
  v.why = "pose set";
  return v;
}

void Vehicle::step(long k, double dt) {
  report_.timed_out = false;
  report_.battery_cut_off = false;
  if (report_.failed) {
    report_.failed = false;
    report_.error.clear();
  }
  const double t = static_cast<double>(k) * dt;
  // No command for command_timeout: the rotors spin down (and up again on
  // the next command). There is no arming step.
  if (t - last_command_t_ > options_.command_timeout) {
    if (!timed_out_ && !last_command_.isZero(0.0)) {
      ++counters_.command_timeouts;
      timed_out_ = true;
      report_.timed_out = true;
    }
    input_.rotor_speed_commands.setZero();
  } else {
    input_.rotor_speed_commands = last_command_;
  }
  if (battery_) draw_battery(dt);
  const bool wrench_on = t < wrench_end_t_;
  input_.external_force = wrench_on ? wrench_force_ : Eigen::Vector3d::Zero();
  input_.external_torque = wrench_on ? wrench_torque_ : Eigen::Vector3d::Zero();

  // The wind over this step: the mean alone, or with turbulence and gusts.
  input_.wind = wind_.config().steady()
                    ? wind_.mean()
                    : wind_.step(t, dt, sim_.state().position, sim_.state().world_velocity(), airframe().ground_height);

  const StepStatus result = sim_.step(input_, dt);
  ++counters_.steps;
  // Now is the end of this step: inputs until the next one act from here.
  t_ = static_cast<double>(k + 1) * dt;
  if (result != StepStatus::kOk) {
    report_.failed = true;
    report_.error = sim_.last_error();
    if (options_.restart_on_failure) {
      ++counters_.non_finite_resets;
      reset();
    }
  }
}

void Vehicle::draw_battery(double dt) {
  // The pack feeds the rotors' shaft power at the state this step starts
  // from, held over the step as the inputs are; its voltage under that load
  // limits this step's commands (the speed an ESC reaches scales with its
  // supply). Below the cut-off the ESCs stop the motors until a reset.
  const bool was_cut_off = battery_->reading().cut_off;
  battery_->draw(model().rotor_power(state().rotor_speeds), dt);
  const BatteryReading& b = battery_->reading();
  if (b.overloaded) ++counters_.battery_overloads;
  if (b.cut_off && !was_cut_off) {
    ++counters_.battery_cutoffs;
    report_.battery_cut_off = true;
  }
  const double limit = battery_->speed_limit(airframe().max_speed);
  if (input_.rotor_speed_commands.maxCoeff() > limit) {
    ++counters_.battery_limited;
    input_.rotor_speed_commands = input_.rotor_speed_commands.cwiseMin(limit);
  }
}

void Vehicle::configure_sensors(const SensorsConfig& config, const SensorSchedule& schedule) {
  sensors_ = SensorSuite(config, schedule, airframe().ground_height, options_.simulator.ground && airframe().ground_enabled);
}

void Vehicle::sample_sensors(long k) {
  if (!sensors_.any_on()) return;  // every sensor off (swarms, benchmarks): nothing to sample
  SensorTruth truth;
  truth.state = &state();
  // Only the IMU reads the specific force (a model evaluation): only on its steps.
  if (sensors_.due(Sensor::kImu, k)) {
    truth.specific_force = sim_.specific_force(input_);
    // The angular acceleration only for an IMU off the centre of mass; at
    // rest on the ground the body does not turn.
    if (sensors_.imu_lever_arm() && !on_ground()) {
      truth.angular_acceleration = model().derivative(state(), input_).body_rates;
    }
  }
  sensors_.sample(k, truth);
}

}  // namespace quadrotor_sim
