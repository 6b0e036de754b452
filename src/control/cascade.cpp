#include "quadrotor_sim/control/cascade.hpp"

#include "quadrotor_sim/core/aero/aerodynamics.hpp"

#include <cassert>
#include <cmath>

namespace quadrotor_sim {

const char* level_name(Level level) {
  switch (level) {
    case Level::kPosition: return "position";
    case Level::kVelocity: return "velocity";
    case Level::kAcceleration: return "acceleration";
    case Level::kAttitude: return "attitude";
    case Level::kRates: return "rates";
    case Level::kWrench: return "wrench";
  }
  return "?";
}

bool Reference::all_finite() const {
  return position.allFinite() && velocity.allFinite() && acceleration.allFinite() && jerk.allFinite() &&
         std::isfinite(yaw) && std::isfinite(yaw_rate) &&
         attitude.coeffs().allFinite() && std::isfinite(thrust) && body_rates.allFinite() &&
         std::isfinite(wrench.thrust) && wrench.torque.allFinite();
}

Cascade::Cascade(const Airframe& airframe, const ControllerParams& params)
    : airframe_(airframe), mixer_(airframe_) {
  set_params(params);
  out_.rotor_speeds = idle_speeds();
}

void Cascade::set_params(const ControllerParams& p) {
  params_ = p;
  position_params_ = {p.position_p, p.max_speed_xy, p.max_speed_z};
  velocity_params_ = {p.velocity, p.max_acceleration};
  const Eigen::Vector3d drag = hover_linear_drag(airframe_);
  acceleration_params_ = {airframe_.mass, airframe_.gravity, p.max_tilt, p.gravity_feedforward, drag};
  attitude_params_ = {p.attitude_p, p.max_rate};
  rate_params_ = {p.rate, airframe_.inertia};
  geometric_params_ = {airframe_.mass,  airframe_.gravity, airframe_.inertia,    p.geometric,          p.max_tilt,
                       p.max_speed_xy, p.max_speed_z,     p.max_acceleration, p.gravity_feedforward,
                       drag};
}

RotorVector Cascade::idle_speeds() const {
  return RotorVector::Constant(airframe_.rotor_count(), airframe_.min_speed);
}

void Cascade::reset() {
  velocity_.reset();
  rate_.reset();
  geometric_.reset();
  mixer_.reset();
  out_.roll_pitch_kept = out_.yaw_kept = 1.0;
}

const ControlOutput& Cascade::update(const State& x, const Reference& r, double dt, bool integrate) {
  return update(measure(0.0, x), r, dt, integrate);
}

const ControlOutput& Cascade::update(const Measurement& m, const Reference& r, double dt, bool integrate) {
  if (!m.all_finite() || !r.all_finite() || !std::isfinite(dt)) {
    // Never pass NaN on: stop the rotors and forget the integrals.
    reset();
    out_.rotor_speeds = idle_speeds();
    return out_;
  }
  // A stage above the entry level starts afresh when it is used again.
  if (r.level != last_level_) {
    if (r.level > Level::kVelocity) velocity_.reset();
    if (r.level > Level::kRates) rate_.reset();
    last_level_ = r.level;
  }
  const Level L = r.level;
  const bool geometric = params_.geometric_law && L <= Level::kVelocity;
  // The law that did not fly last time starts afresh.
  if (geometric != last_geometric_) {
    velocity_.reset();
    rate_.reset();
    geometric_.reset();
    last_geometric_ = geometric;
  }
  out_.attitude_error.setZero();
  out_.rate_error.setZero();
  Wrench w;
  if (geometric) {
    // x_d, x_dot_d, x_ddot_d and x_dddot_d from the reference (a velocity
    // reference: e_x = 0), b_1d from its yaw and yaw rate.
    GeometricStage::Desired d;
    d.x_d = r.position;
    d.x_dot_d = L == Level::kPosition ? r.velocity : PositionStage::limit(position_params_, r.velocity);
    d.x_ddot_d = r.acceleration;
    d.x_dddot_d = r.jerk;
    d.psi_d = r.yaw;
    d.psi_dot_d = r.yaw_rate;
    d.track_position = L == Level::kPosition;
    // The integral stops while the rotors saturate in roll/pitch (anti-windup).
    const bool integrate_outer = integrate && mixer_.roll_pitch_kept() >= 1.0;
    w = geometric_.update(geometric_params_, m, d, dt, integrate_outer);
    out_.velocity_command = geometric_.velocity_command();
    out_.acceleration_command = geometric_.acceleration();
    out_.attitude_command = Eigen::Quaterniond(geometric_.R_d());
    out_.rate_command = m.body_rates - geometric_.e_Omega();  // R^T R_d Omega_d
    out_.attitude_error = geometric_.e_R();
    out_.rate_error = geometric_.e_Omega();
  } else if (L == Level::kWrench) {
    w = r.wrench;
  } else {
    Eigen::Vector3d omega_cmd = r.body_rates;
    double T = r.thrust;
    if (L <= Level::kAttitude) {
      AttitudeCommand at{r.attitude, r.thrust};
      if (L <= Level::kAcceleration) {
        Eigen::Vector3d a_cmd = r.acceleration;
        if (L <= Level::kVelocity) {
          const Eigen::Vector3d v_cmd = L == Level::kPosition
                                            ? position_.update(position_params_, m, r.position, r.velocity)
                                            : PositionStage::limit(position_params_, r.velocity);
          // The integral stops while the rotors saturate in roll/pitch (anti-windup).
          const bool integrate_outer = integrate && mixer_.roll_pitch_kept() >= 1.0;
          const Eigen::Vector3d a_ff = L == Level::kPosition || L == Level::kVelocity ? r.acceleration
                                                                                       : Eigen::Vector3d::Zero();
          a_cmd = velocity_.update(velocity_params_, m, v_cmd, a_ff, dt, integrate_outer);
          out_.velocity_command = v_cmd;
        }
        // The jerk and yaw rate feed the rates forward under a position or
        // velocity reference, as the acceleration does.
        const bool feed = L <= Level::kVelocity;
        at = acceleration_.update(acceleration_params_, m, a_cmd, r.yaw, feed ? r.jerk : Eigen::Vector3d::Zero(),
                                  feed ? r.yaw_rate : 0.0);
        out_.acceleration_command = a_cmd;
      }
      omega_cmd = attitude_.update(attitude_params_, m, at.attitude, at.body_rates);
      T = at.thrust;
      out_.attitude_command = at.attitude;
    }
    // The rate integral stops while yaw saturates (anti-windup).
    const bool integrate_inner = integrate && mixer_.yaw_kept() >= 1.0;
    w.thrust = T;
    w.torque = rate_.update(rate_params_, m, omega_cmd, dt, integrate_inner);
    out_.rate_command = omega_cmd;
  }
  out_.rotor_speeds = mixer_.update(w);
  out_.wrench = w;
  out_.roll_pitch_kept = mixer_.roll_pitch_kept();
  out_.yaw_kept = mixer_.yaw_kept();
  assert(out_.rotor_speeds.allFinite());
  return out_;
}

}  // namespace quadrotor_sim
