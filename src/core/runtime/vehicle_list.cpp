#include "quadrotor_sim/core/runtime/vehicle_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "quadrotor_sim/core/runtime/world.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"

namespace quadrotor_sim {
namespace {

bool read_number(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return std::isfinite(out);
}

}  // namespace

std::vector<VehicleEntry> parse_vehicle_list(const YAML::Node& list, const std::string& source) {
  if (!list.IsSequence() || list.size() == 0) {
    throw ConfigError(source + " must be a non-empty list of {ns: ..., ...}");
  }
  const std::vector<std::string> known = {"ns", "airframe", "initial_position", "initial_yaw"};
  std::vector<VehicleEntry> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = source + "[" + std::to_string(i) + "]";
    const YAML::Node v = list[i];
    if (!v.IsMap() || !v["ns"] || !v["ns"].IsScalar()) throw ConfigError(where + " must be a mapping with a string 'ns'");
    for (const auto& kv : v) {
      const std::string key = kv.first.Scalar();
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const std::string near = nearest_key(key, known);
      throw ConfigError(where + "." + key + ": unknown key" +
                        (near.empty() ? std::string(" (known: ns, airframe, initial_position, initial_yaw)")
                                      : "; did you mean '" + near + "'?"));
    }
    VehicleEntry e;
    e.ns = v["ns"].Scalar();
    if (const YAML::Node a = v["airframe"]) {
      if (!a.IsScalar()) throw ConfigError(where + ".airframe must be a path");
      e.airframe = a.Scalar();
    }
    if (const YAML::Node p = v["initial_position"]) {
      Eigen::Vector3d position;
      if (!p.IsSequence() || p.size() != 3) throw ConfigError(where + ".initial_position must be [x, y, z]");
      for (int k = 0; k < 3; ++k) {
        if (!read_number(p[k], position(k))) {
          throw ConfigError(where + ".initial_position[" + std::to_string(k) + "] must be a number");
        }
      }
      e.initial_position = position;
    }
    if (const YAML::Node y = v["initial_yaw"]) {
      if (!read_number(y, e.initial_yaw)) throw ConfigError(where + ".initial_yaw must be a number");
    }
    out.push_back(e);
  }
  return out;
}

std::vector<VehicleEntry> swarm_grid(int count, double spacing) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  std::vector<VehicleEntry> out(count);
  for (int i = 0; i < count; ++i) {
    out[i].ns = "uav" + std::to_string(i + 1);
    out[i].initial_position = Eigen::Vector3d(spacing * (i % side), spacing * (i / side), 0.0);
  }
  return out;
}

std::vector<Vehicle*> add_vehicles(World& world, const std::vector<VehicleEntry>& entries,
                                   const std::string& default_airframe, const VehicleOptions& common,
                                   bool seed_per_vehicle) {
  std::map<std::string, Airframe> airframes;
  std::vector<Vehicle*> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const VehicleEntry& e = entries[i];
    const std::string path = e.airframe.empty() ? default_airframe : e.airframe;
    if (!airframes.count(path)) airframes.emplace(path, load_airframe(path));
    const Airframe& airframe = airframes.at(path);
    VehicleOptions o = common;
    o.name = e.ns;
    o.initial_position = e.initial_position.value_or(Eigen::Vector3d(0.0, 0.0, airframe.ground_height));
    o.initial_yaw = e.initial_yaw;
    // The swarm-wide index (a shard's World starts at its block's first).
    const int index = world.options().first_index + world.size();
    if (seed_per_vehicle) o.sensors.seed_offset = common.sensors.seed_offset + static_cast<std::uint32_t>(index);
    out.push_back(&world.add_vehicle(airframe, o));
  }
  return out;
}

std::vector<std::string> unfelt_wind(const std::vector<Vehicle*>& vehicles, const WindConfig& wind) {
  std::vector<std::string> out;
  if (wind.calm()) return out;
  for (const Vehicle* v : vehicles) {
    const std::string why = wind_not_felt(v->airframe());
    if (!why.empty() && std::find(out.begin(), out.end(), why) == out.end()) out.push_back(why);
  }
  return out;
}

}  // namespace quadrotor_sim
