// When a periodic output falls due on the physics step grid t_k = k dt.
//
// An output of `rate` Hz has nominal times n / rate, n = 0, 1, 2, ... Each
// is given at the first step at or after it: step k carries an output when
// some n / rate lies in ((k - 1) dt, k dt] (and step 0 carries n = 0). Over
// a long run the count of outputs is exactly rate times the time, and each
// is at most one step late (its stamp is its step's time, k dt). Where the
// rate divides the physics rate 1/dt this is every `period()` steps, the
// steps k with k % period() == 0. No ROS.
#pragma once

#include <string>

namespace quadrotor_sim {

class Cadence {
 public:
  /// Never due.
  Cadence() = default;
  /// `rate` Hz on steps of `dt` s; 0: never. Throws ConfigError naming
  /// `key` (after `where`, such as a file's name and ": ") for a rate < 0,
  /// not finite, or above the physics rate 1/dt (the message says to lower
  /// the rate or the step), and for a dt <= 0.
  Cadence(double rate, double dt, const std::string& key, const std::string& where = "");

  /// Whether step k (t = k dt) carries an output.
  bool due(long k) const {
    if (period_ > 0) return k % period_ == 0;
    if (per_step_ == 0.0) return false;
    return k == 0 || count_through(k) > count_through(k - 1);
  }
  bool on() const { return per_step_ > 0.0; }
  double rate() const { return rate_; }
  /// Steps between outputs when the rate divides the physics rate; 0 when
  /// it does not (the gaps are then floor or ceil of 1/(rate dt)) or off.
  long period() const { return period_; }

 private:
  /// The nominal times n / rate at or before k dt, less one: floor(k rate dt),
  /// with times within 1e-9 of an output counted as reached.
  long count_through(long k) const;

  double rate_ = 0.0;
  double per_step_ = 0.0;  ///< rate dt: outputs per step, in (0, 1]
  long period_ = 0;
};

/// A delay of `delay` s as whole steps: the first step at or after it
/// (ceil(delay / dt), delays within 1e-9 s of a step counting as on it).
/// Throws ConfigError naming `name` for a delay < 0 or not finite.
long delay_in_steps(double delay, double dt, const std::string& name);

}  // namespace quadrotor_sim
