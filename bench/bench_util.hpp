// What the benchmarks share: a thread's CPU clock and the horizontal extent
// of a world's shapes. Private to bench/.
#pragma once

#include <Eigen/Core>
#include <ctime>

#include "quadrotor_sim/core/geometry/world_geometry.hpp"

namespace quadrotor_sim::bench {

/// CPU seconds this thread has run: unlike the wall clock, not counting the
/// time other processes take the core.
inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/// The horizontal extent of the shapes' centres (a 20 m square without any).
inline void extent(const WorldGeometry& world, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (const Shape& s : world.shapes) {
    lo = lo.cwiseMin(s.position.head<2>());
    hi = hi.cwiseMax(s.position.head<2>());
  }
  if (world.shapes.empty()) lo = Eigen::Vector2d::Constant(-10), hi = -lo;
}

}  // namespace quadrotor_sim::bench
