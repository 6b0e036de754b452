// A flight log from a rosbag of the simulator's and controller's topics
// (quadrotor_sim_identify --bag). ROS: built in the catkin build only.
#pragma once

#include <string>

#include "quadrotor_sim/identification/identification.hpp"

namespace quadrotor_sim {

/// Reads NS/command/rotor_speeds, NS/rotor_speeds, NS/odom and (optional)
/// NS/imu from `path` and pairs them by header stamp: one sample per
/// odometry stamp that has rotor speeds and a command of the same stamp (the
/// lockstep rule: the command answering odometry t acts from t on), with the
/// IMU's specific force where an IMU message has that stamp too. Throws
/// IdentificationError naming the file and the topic for a bag that cannot
/// be read, a topic absent, or messages of the wrong size.
FlightLog load_flight_log_bag(const std::string& path, const std::string& ns, int rotor_count);

}  // namespace quadrotor_sim
