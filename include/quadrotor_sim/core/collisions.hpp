// Collisions between vehicles modelled as spheres (no ROS).
#pragma once

#include <utility>
#include <vector>

#include "quadrotor_sim/core/model.hpp"

namespace quadrotor_sim {

struct SphereCollisions {
  double radius = 0.25;      ///< m, each vehicle's sphere about its centre of mass
  double restitution = 0.5;  ///< e in [0, 1]: the normal relative speed kept, reversed
};

/// After a step: every pair of vehicles closer than two radii is pushed
/// apart along the line of centres (in inverse proportion to mass) and
/// exchanges normal momentum as an impact with restitution e:
///   v_n' = v_cm,n - e (v_n - v_cm,n), momentum and tangential velocity kept.
/// Returns the pairs (indices into `vehicles`) that touched. Sweep and prune
/// along x: about N log N for spread-out swarms.
std::vector<std::pair<int, int>> resolve_collisions(std::vector<Simulator*>& vehicles,
                                                    const SphereCollisions& spheres);

}  // namespace quadrotor_sim
