// Sim time against the wall clock (no ROS): how long to wait before a step
// is due at a real-time factor, and the factor actually achieved. Wall
// times are seconds on any monotonic clock the caller reads.
#pragma once

#include <cstdint>
#include <limits>

namespace quadrotor_sim {

class Pacer {
 public:
  /// `factor` simulated seconds per wall second; 0: as fast as possible.
  explicit Pacer(double factor = 1.0) : factor_(factor) {}
  /// Paces from step k at wall time `now` on (the start, after a pause).
  void restart(long k, double now) {
    k0_ = k;
    wall0_ = now;
  }
  /// Wall seconds to wait until the end of step k, t = k dt, is due (<= 0:
  /// none). More than 1 s behind (a busy machine, a debugger), it does not
  /// try to catch up: pacing restarts from here.
  double wait(long k, double dt, double now) {
    if (factor_ <= 0.0) return 0.0;
    const double ahead = wall0_ + static_cast<double>(k - k0_) * dt / factor_ - now;
    if (ahead < -1.0) restart(k, now);
    return ahead;
  }

 private:
  double factor_;
  long k0_ = 0;
  double wall0_ = 0.0;
};

/// The real-time factor achieved, over windows of at least 1 s of wall time.
class RealTimeMeter {
 public:
  void start(long k, double now) {
    k0_ = k;
    wall0_ = now;
  }
  /// At step k: the factor of the last complete window (0 before the first).
  double update(long k, double dt, double now) {
    if (now - wall0_ >= 1.0) {
      factor_ = static_cast<double>(k - k0_) * dt / (now - wall0_);
      start(k, now);
    }
    return factor_;
  }

 private:
  long k0_ = 0;
  double wall0_ = 0.0;
  double factor_ = 0.0;
};

/// Ticks of a clock that runs on sim time, at most `wall_rate` a wall second
/// (0: no limit). Unpaced, a simulator runs hundreds of times faster than
/// real time, and 50 Hz of sim time would then send every node tens of
/// thousands of /clock messages a wall second: more than they can read, and
/// work that takes the cores the simulation runs on. A tick due too soon
/// after the last one sent is held; a later tick replaces it, and flush()
/// sends it once the interval has passed, so that where sim time holds
/// (paused, waiting in lockstep) the clock shows it.
class ClockThrottle {
 public:
  explicit ClockThrottle(double wall_rate = 0.0) : interval_(wall_rate > 0.0 ? 1.0 / wall_rate : 0.0) {}

  /// A tick of sim time `stamp_ns` fell due at wall time `now`: true if it
  /// is to be sent now.
  bool tick(std::int64_t stamp_ns, double now) {
    if (now - sent_ >= interval_) {
      sent_ = now;
      held_ = false;
      return true;
    }
    held_ = true;
    held_stamp_ = stamp_ns;
    return false;
  }
  /// True if the held tick (held_stamp()) is to be sent now.
  bool flush(double now) {
    if (!held_ || now - sent_ < interval_) return false;
    sent_ = now;
    held_ = false;
    return true;
  }
  std::int64_t held_stamp() const { return held_stamp_; }

 private:
  double interval_;
  double sent_ = -std::numeric_limits<double>::infinity();
  bool held_ = false;
  std::int64_t held_stamp_ = 0;
};

}  // namespace quadrotor_sim
