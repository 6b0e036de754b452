// Sim time against the wall clock (no ROS): how long to wait before a step
// is due at a real-time factor, and the factor actually achieved. Wall
// times are seconds on any monotonic clock the caller reads.
#pragma once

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

}  // namespace quadrotor_sim
