// The simulator node: reads its parameters, builds the vehicles and runs
// the fixed-step loop that owns (or follows) time.
#pragma once

#include <ros/ros.h>
#include <std_srvs/Empty.h>

#include <memory>
#include <vector>

#include "quadrotor_sim/nodes/simulated_vehicle.hpp"

namespace quadrotor_sim {

/// Where simulated time comes from.
enum class TimeSource {
  kOwnClock,     ///< publishes /clock; paced by real_time_factor (0: unpaced) or lockstep
  kWallClock,    ///< no sim time: stamps are wall time, paced at real time
  kFollowClock,  ///< use_sim_time with another /clock: steps up to ros::Time::now()
};

struct LoopConfig {
  double dt = 0.001;
  double odom_rate = 100.0;
  double imu_rate = 200.0;
  double status_rate = 10.0;
  double clock_rate = 1000.0;
  double real_time_factor = 1.0;
  bool lockstep = false;
  double command_timeout = 0.5;  ///< also the wall-clock wait of a lockstep period
  TimeSource time_source = TimeSource::kWallClock;
};

class SimulatorNode {
 public:
  /// Reads the private parameters; throws std::runtime_error with a clear
  /// message when one is invalid or the airframe cannot be loaded.
  SimulatorNode(ros::NodeHandle nh, ros::NodeHandle pnh);

  /// Runs until shutdown (Ctrl-C).
  void run();

 private:
  /// Physics steps between two events of the given rate (>= 1).
  long steps_per(double rate, const char* name) const;
  void wait_for_commands(const ros::Time& stamp);
  void pace(long steps);
  ros::Time stamp_at(long steps) const;
  bool on_pause(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool on_unpause(std_srvs::Empty::Request&, std_srvs::Empty::Response&);

  LoopConfig loop_;
  std::vector<std::unique_ptr<SimulatedVehicle>> vehicles_;
  ros::Publisher clock_pub_;
  ros::ServiceServer pause_srv_, unpause_srv_;
  bool paused_ = false;
  ros::Time origin_;
  ros::WallTime wall_origin_;
  long paced_from_steps_ = 0;
  WallThrottle lockstep_log_{5.0};
};

}  // namespace quadrotor_sim
