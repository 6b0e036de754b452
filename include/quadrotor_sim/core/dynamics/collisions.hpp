// Collisions between vehicles modelled as spheres (no ROS).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "quadrotor_sim/core/dynamics/model.hpp"

namespace quadrotor_sim {

struct SphereCollisions {
  double radius = 0.25;      ///< m, each vehicle's sphere about its centre of mass
  double restitution = 0.5;  ///< e in [0, 1]: the normal relative speed kept, reversed
};

/// What a collision needs of a vehicle (and what a shard sends of each of
/// its vehicles per window): where it is, how it moves, its mass.
struct CollisionBody {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< world, m/s
  double mass = 1.0;                                   ///< kg
  bool moved = false;       ///< set when a collision changed its position
  bool impacted = false;    ///< set when a collision changed its velocity
};

/// Every pair of bodies closer than two radii is pushed apart along the
/// line of centres (in inverse proportion to mass) and exchanges normal
/// momentum as an impact with restitution e:
///   v_n' = v_cm,n - e (v_n - v_cm,n), momentum and tangential velocity kept.
/// Pairs are taken in one fixed order (sweep and prune along x, the input
/// order breaking ties), each seeing what the pairs before it did: the same
/// input gives the same bits. Returns the pairs (indices, smaller first)
/// that touched. About N log N for spread-out swarms.
std::vector<std::pair<int, int>> resolve_collisions(std::vector<CollisionBody>& bodies,
                                                    const SphereCollisions& spheres);

/// A vehicle as a body, and a resolved body written back into its state
/// (Simulator::set_state: its clock goes on).
CollisionBody collision_body(const Simulator& vehicle);
void apply_collision(const CollisionBody& body, Simulator& vehicle);

}  // namespace quadrotor_sim
