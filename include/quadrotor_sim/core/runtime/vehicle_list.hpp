// The list of vehicles one simulator process steps (the simulator node's
// ~vehicles or ~swarm_count): a ROS-free parser and the swarm grid.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "quadrotor_sim/core/aero/wind.hpp"

namespace quadrotor_sim {

struct VehicleEntry {
  std::string ns;        ///< namespace of its topics, services and frame
  std::string airframe;  ///< file; "" for the common one
  std::optional<Eigen::Vector3d> initial_position;  ///< world, m; none: at the origin on the ground
  double initial_yaw = 0.0;                         ///< rad
};

/// A list of {ns, airframe, initial_position, initial_yaw}; throws
/// ConfigError naming `source`[i].key for anything else.
std::vector<VehicleEntry> parse_vehicle_list(const YAML::Node& list, const std::string& source);

/// uav1 ... uavN on a square grid `spacing` m apart, in rows along x.
std::vector<VehicleEntry> swarm_grid(int count, double spacing);

class World;
class Vehicle;
struct VehicleOptions;

/// Adds the entries' vehicles to `world`, each with the `common` options but
/// its own name, start pose and airframe (`default_airframe` for those that
/// name none; each file loaded once, AirframeError if it does not load).
/// With `seed_per_vehicle`, vehicle i's sensor seed is the common seed + its
/// swarm-wide index (the world's first_index + i).
std::vector<Vehicle*> add_vehicles(World& world, const std::vector<VehicleEntry>& entries,
                                   const std::string& default_airframe, const VehicleOptions& common,
                                   bool seed_per_vehicle);

/// For a wind that blows (not calm): one sentence per airframe among
/// `vehicles` that does not feel it (wind_not_felt), each airframe once.
std::vector<std::string> unfelt_wind(const std::vector<Vehicle*>& vehicles, const WindConfig& wind);

}  // namespace quadrotor_sim
