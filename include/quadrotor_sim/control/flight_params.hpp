// The flight manager's thresholds: the `flight:` section of
// config/controller.yaml (no ROS). controller_node's private parameters of
// the same names override them.
#pragma once

#include <array>
#include <string>

namespace quadrotor_sim {

struct FlightParams {
  bool auto_takeoff = true;            ///< take off on the first odometry
  double takeoff_height = 1.0;         ///< m above where the take-off starts
  double takeoff_tolerance = 0.1;      ///< m: this close to the take-off height, tracking begins
  double takeoff_timeout = 10.0;       ///< s: tracking begins then anyway, with a warning
  double land_speed = 0.5;             ///< m/s of the landing descent
  double landing_depth = 0.5;          ///< m below the ground the descending setpoint may go
  double touchdown_time = 0.5;         ///< s on the ground before the rotors stop
  double ground_height_margin = 0.02;  ///< m above the ground that count as on it
  double ground_speed_margin = 0.05;   ///< m/s of vertical speed that count as still
  double odom_timeout = 0.5;           ///< s (sim time in ROS) without odometry before commanding stops
  double velocity_timeout = 0.5;       ///< s without a velocity command before holding position
  double acceleration_timeout = 0.5;   ///< s without an acceleration command before holding position
  double attitude_timeout = 0.5;       ///< s without an attitude command before holding position
  double rates_timeout = 0.5;          ///< s without a rate command before holding position
  double trajectory_timeout = 0.5;     ///< s after a trajectory's last point before holding position
  double waypoint_speed = 1.0;         ///< m/s, the most a planned path through waypoints flies
  double waypoint_acceleration = 1.0;  ///< m/s^2, the most a planned path through waypoints accelerates
};

/// One numeric threshold: its key (also the ROS parameter's name), unit and field.
struct FlightNumber {
  const char* name;
  const char* unit;
  double FlightParams::*field;
};

/// Every numeric threshold, each > 0. The boolean `auto_takeoff` is the only other key.
extern const std::array<FlightNumber, 16> kFlightNumbers;

/// Reads the `flight:` mapping of a controller file (every key optional,
/// with the defaults above; an unknown key or a value out of range is an
/// error naming the file and the key). A file without `flight:` gives the defaults.
FlightParams load_flight_params(const std::string& path);
FlightParams parse_flight_params(const std::string& yaml_text, const std::string& source);
/// Throws ControllerParamsError naming the first bad value.
void validate_flight_params(const FlightParams& p, const std::string& source);

}  // namespace quadrotor_sim
