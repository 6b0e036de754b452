// What acts on a vehicle from outside its physics, one part each: the rotor
// command it holds and the timeout that spins the rotors down, the flight
// battery, a timed external wrench, the wind, and rotor faults. Each part
// checks its own options and inputs, counts what it did, and writes its share
// of the step's Input; Vehicle::step runs them in that order. No ROS.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "quadrotor_sim/core/aero/wind.hpp"
#include "quadrotor_sim/core/dynamics/model.hpp"
#include "quadrotor_sim/core/runtime/battery.hpp"
#include "quadrotor_sim/core/runtime/verdict.hpp"

namespace quadrotor_sim {

/// The last accepted rotor command, held until the next one or until
/// `timeout` s of sim time pass without one; then the rotors spin down (and
/// up again on the next command). There is no arming step.
class CommandHold {
 public:
  struct Counters {
    unsigned long received = 0;  ///< accepted
    unsigned long rejected = 0;  ///< refused whole: wrong length, NaN or Inf
    unsigned long clamped = 0;   ///< accepted, limited to the rotors' range
    unsigned long timeouts = 0;  ///< times the rotors were spun down for want of commands
  };

  /// timeout > 0 s (1e300 for never), as the vehicle's option table checks.
  explicit CommandHold(double timeout);

  /// Checks speeds (one finite value per rotor of `model`), limits them to
  /// the rotors' range and holds them from sim time t.
  Verdict accept(const RotorVector& speeds, const Model& model, double t);
  /// Counts a command refused before it reached accept (a wrong length).
  Verdict refuse(std::string why);
  /// Holds `command` from sim time t (a reset; `commanded`: the timeout runs
  /// from t, otherwise the rotors stay stopped until a command).
  void restart(const RotorVector& command, double t, bool commanded);

  /// The command of the step that starts at t: the held one, or zero once
  /// the timeout has passed. Returns true when the timeout begins in it.
  bool apply(double t, RotorVector& command);

  double timeout() const { return timeout_; }
  bool timed_out() const { return timed_out_; }
  const RotorVector& held() const { return held_; }
  const Counters& counters() const { return counters_; }

 private:
  double timeout_;
  RotorVector held_;
  double held_since_ = -1e300;  ///< sim time the held command was accepted
  bool timed_out_ = false;
  Counters counters_;
};

/// The flight battery as it acts on the rotors: the pack feeds their shaft
/// power, and its voltage under that load limits their speed. Off when the
/// airframe has no battery enabled.
class BatteryDrain {
 public:
  struct Counters {
    unsigned long limited = 0;    ///< steps whose command the pack's voltage lowered
    unsigned long overloads = 0;  ///< steps asking more power than the pack can give
    unsigned long cutoffs = 0;    ///< times the pack fell below its cut-off (rotors stopped)
  };

  /// The airframe's `battery:` (checked when it was loaded).
  explicit BatteryDrain(const BatteryConfig& config);

  /// A fresh pack under the load of `rotor_speeds`.
  void restart(const Model& model, const RotorVector& rotor_speeds);
  /// Drains the pack over a step at the shaft power of the rotor speeds the
  /// step starts from (held over the step, as the inputs are) and limits the
  /// step's command to the pack's voltage; below the cut-off the ESCs stop
  /// the motors until a reset. Returns true when the cut-off begins in it.
  bool apply(const Model& model, const RotorVector& rotor_speeds, double dt, RotorVector& command);

  /// The pack, or nullptr when the airframe has none enabled.
  const Battery* battery() const { return battery_ ? &*battery_ : nullptr; }
  const Counters& counters() const { return counters_; }

 private:
  std::optional<Battery> battery_;
  Counters counters_;
};

/// A force and torque (world frame) for a stated time.
class TimedWrench {
 public:
  struct Counters {
    unsigned long rejected = 0;  ///< not finite, or a duration not > 0
  };

  /// force (N) and torque (N m) from sim time t for `duration` s.
  Verdict set(const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double duration, double t);
  /// Ends it.
  void clear() { end_t_ = -1.0; }
  /// The wrench over the step that starts at t.
  void apply(double t, Eigen::Vector3d& force, Eigen::Vector3d& torque) const;
  const Counters& counters() const { return counters_; }

 private:
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_ = Eigen::Vector3d::Zero();
  double end_t_ = -1.0;
  Counters counters_;
};

/// The wind at the vehicle: the mean (which `set_mean` replaces) with the
/// turbulence and gusts of its WindConfig, from its own turbulence stream.
class VehicleWind {
 public:
  struct Counters {
    unsigned long rejected = 0;  ///< non-finite means
  };

  VehicleWind(const WindConfig& config, std::uint32_t stream);

  /// A mean wind (world, m/s). A non-zero one on an airframe that does not
  /// feel wind (feels_wind) is accepted and `unfelt`.
  Verdict set_mean(const Eigen::Vector3d& mean, const Airframe& airframe);
  /// The configured mean again (a reset).
  void restart() { field_.set_mean(initial_mean_); }
  /// The wind over the step from t to t + dt for the body in state x.
  Eigen::Vector3d apply(double t, double dt, const State& x, double ground_height);

  const Eigen::Vector3d& mean() const { return field_.mean(); }
  const Counters& counters() const { return counters_; }

 private:
  WindField field_;
  Eigen::Vector3d initial_mean_;
  Counters counters_;
};

/// Rotor failures: rotor i gives a fraction eta_i in [0, 1] of its thrust
/// and torque (1: healthy), which the model applies.
class RotorFaults {
 public:
  struct Counters {
    unsigned long rejected = 0;  ///< a rotor out of range or an efficiency outside [0, 1]
  };

  /// Rotor `rotor` (from 1) of sim's airframe at `efficiency`.
  Verdict set(Simulator& sim, int rotor, double efficiency);
  /// Every rotor healthy again.
  void restart(Simulator& sim);
  const Counters& counters() const { return counters_; }

 private:
  Counters counters_;
};

}  // namespace quadrotor_sim
