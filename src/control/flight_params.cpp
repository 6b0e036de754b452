#include "quadrotor_sim/control/flight_params.hpp"

#include <vector>

#include "quadrotor_sim/control/controller_params.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"

namespace quadrotor_sim {

const std::array<FlightNumber, 16> kFlightNumbers = {{
    {"takeoff_height", "m", &FlightParams::takeoff_height},
    {"takeoff_tolerance", "m", &FlightParams::takeoff_tolerance},
    {"takeoff_timeout", "s", &FlightParams::takeoff_timeout},
    {"land_speed", "m/s", &FlightParams::land_speed},
    {"landing_depth", "m", &FlightParams::landing_depth},
    {"touchdown_time", "s", &FlightParams::touchdown_time},
    {"ground_height_margin", "m", &FlightParams::ground_height_margin},
    {"ground_speed_margin", "m/s", &FlightParams::ground_speed_margin},
    {"odom_timeout", "s", &FlightParams::odom_timeout},
    {"velocity_timeout", "s", &FlightParams::velocity_timeout},
    {"acceleration_timeout", "s", &FlightParams::acceleration_timeout},
    {"attitude_timeout", "s", &FlightParams::attitude_timeout},
    {"rates_timeout", "s", &FlightParams::rates_timeout},
    {"trajectory_timeout", "s", &FlightParams::trajectory_timeout},
    {"waypoint_speed", "m/s", &FlightParams::waypoint_speed},
    {"waypoint_acceleration", "m/s^2", &FlightParams::waypoint_acceleration},
}};

FlightParams parse_flight_params(const std::string& yaml_text, const std::string& source) {
  using Reader = YamlReader<ControllerParamsError>;
  const Reader in(source);
  const YAML::Node root = load_yaml_mapping<ControllerParamsError>(yaml_text, source, "controller keys");
  FlightParams p;
  const YAML::Node flight = in.child(root, "flight", "flight", false);
  if (!flight) return p;
  if (!flight.IsMap()) in.fail("flight", "expected a mapping of the flight manager's thresholds");
  std::vector<std::string> known = {"auto_takeoff"};
  for (const FlightNumber& f : kFlightNumbers) known.emplace_back(f.name);
  in.check_keys(flight, "flight", known);
  if (const YAML::Node b = flight["auto_takeoff"]) p.auto_takeoff = in.boolean(b, "flight.auto_takeoff");
  for (const FlightNumber& f : kFlightNumbers) {
    if (const YAML::Node n = flight[f.name]) p.*f.field = in.number(n, std::string("flight.") + f.name);
  }
  validate_flight_params(p, source);
  return p;
}

void validate_flight_params(const FlightParams& p, const std::string& source) {
  const YamlReader<ControllerParamsError> in(source);
  for (const FlightNumber& f : kFlightNumbers) in.positive(p.*f.field, std::string("flight.") + f.name);
}

FlightParams load_flight_params(const std::string& path) {
  return parse_flight_params(read_text_file<ControllerParamsError>(path, "controller file"), path);
}

}  // namespace quadrotor_sim
