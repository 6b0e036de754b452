#include "quadrotor_sim/core/runtime/cadence.hpp"

#include <cmath>
#include <sstream>

#include "quadrotor_sim/core/config/config_error.hpp"

namespace quadrotor_sim {

namespace {

/// Times within this many outputs (or steps) of a whole number count as on it,
/// so that 1 / (rate dt) = 9.999999999 is 10 steps, as the user meant.
constexpr double kOnTheGrid = 1e-9;

}  // namespace

Cadence::Cadence(double rate, double dt, const std::string& key, const std::string& where) : rate_(rate) {
  std::ostringstream why;
  why << where;
  if (!(std::isfinite(dt) && dt > 0.0)) {
    why << key << ": the physics step dt must be > 0 s, got " << dt;
    throw ConfigError(why.str());
  }
  if (!std::isfinite(rate) || rate < 0.0) {
    why << key << ": must be >= 0 Hz (0: off), got " << rate;
    throw ConfigError(why.str());
  }
  if (rate == 0.0) return;
  per_step_ = rate * dt;
  if (per_step_ > 1.0 + kOnTheGrid) {
    // Outputs are given on steps: at most one a step.
    why << key << ": " << rate << " Hz is above the physics rate " << 1.0 / dt << " Hz (dt " << dt
        << " s): lower " << key << " to at most " << 1.0 / dt << " Hz, or make dt at most " << 1.0 / rate
        << " s";
    throw ConfigError(why.str());
  }
  const double steps = 1.0 / per_step_;
  const long whole = std::lround(steps);
  if (whole >= 1 && std::abs(steps - static_cast<double>(whole)) <= kOnTheGrid * steps) period_ = whole;
}

long Cadence::count_through(long k) const {
  return static_cast<long>(std::floor(static_cast<double>(k) * per_step_ + kOnTheGrid));
}

long delay_in_steps(double delay, double dt, const std::string& name) {
  if (!std::isfinite(delay) || delay < 0.0) {
    std::ostringstream why;
    why << name << ": must be >= 0 s, got " << delay;
    throw ConfigError(why.str());
  }
  return static_cast<long>(std::ceil(delay / dt - kOnTheGrid));
}

}  // namespace quadrotor_sim
