// controller_node: the flight manager of the control library on ROS.
// Reads odometry and commands, publishes rotor-speed commands.
#pragma once

#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/AccelStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/callback_queue_interface.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>
#include <std_srvs/Trigger.h>
#include <trajectory_msgs/MultiDOFJointTrajectory.h>

#include <boost/thread/recursive_mutex.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "quadrotor_sim/AttitudeThrust.h"
#include "quadrotor_sim/ControllerConfig.h"
#include "quadrotor_sim/RateThrust.h"
#include "quadrotor_sim/RollPitchYawrateThrust.h"
#include "quadrotor_sim/control/flight_manager.hpp"
#include "quadrotor_sim/nodes/common/node_util.hpp"

namespace quadrotor_sim {

/// A callback queue that runs each callback at once, in the thread that
/// delivers the message. In lockstep the controller answers odometry this
/// way, without waking a spinner thread: one thread switch less per period.
/// Every handler of ControllerNode takes its mutex, so this is safe.
class ImmediateCallbackQueue : public ros::CallbackQueueInterface {
 public:
  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t = 0) override { callback->call(); }
  void removeByID(uint64_t) override {}
};

class ControllerNode {
 public:
  /// Reads the private parameters and files; throws std::runtime_error
  /// (AirframeError, ControllerParamsError) with a clear message.
  ControllerNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void on_odometry(const nav_msgs::Odometry::ConstPtr& msg);
  void on_simulator_reset(const std_msgs::Header::ConstPtr& msg);
  bool on_takeoff(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool on_land(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void on_reconfigure(ControllerConfig& config, uint32_t level);
  void on_timer(const ros::TimerEvent&);
  void on_watchdog(const ros::WallTimerEvent&);
  void on_status(const ros::WallTimerEvent&);

  // The command topics (controller_commands.cpp).
  enum Input {
    kOdometry, kPose, kGoal, kVelocity, kAcceleration, kAttitudeThrust, kRollPitchYawrateThrust, kRateThrust,
    kTrajectory, kWaypoints, kInputs
  };
  void subscribe_commands(ros::NodeHandle& nh);
  void on_pose(const geometry_msgs::PoseStamped::ConstPtr& msg, Input input);
  void on_velocity(const geometry_msgs::TwistStamped::ConstPtr& msg);
  void on_acceleration(const geometry_msgs::AccelStamped::ConstPtr& msg);
  void on_attitude_thrust(const AttitudeThrust::ConstPtr& msg);
  void on_roll_pitch_yawrate_thrust(const RollPitchYawrateThrust::ConstPtr& msg);
  void on_rate_thrust(const RateThrust::ConstPtr& msg);
  void on_trajectory(const trajectory_msgs::MultiDOFJointTrajectory::ConstPtr& msg);
  void on_waypoints(const nav_msgs::Path::ConstPtr& msg);
  /// The trajectory being flown, for rviz (latched).
  void publish_planned_path();
  /// Whether a command's frame is the world frame (or empty); refuses it otherwise.
  bool in_world_frame(const std::string& frame, Input input);
  /// Counts and logs (rate-limited) a refused input; logs a limited thrust.
  bool answer(Input input, const Verdict& o);
  /// Sim time of a command arriving now: in lockstep the odometry's clock (/clock is coarse).
  double now() const;

  /// One control step at `stamp` with the latest odometry; publishes.
  void control(const ros::Time& stamp);
  void publish_reference(const ros::Time& stamp);

  std::unique_ptr<FlightManager> manager_;
  ros::Time odom_stamp_;
  ros::Time odom_heard_;  ///< when the last odometry came, on the ROS clock (sim time: held while the simulator waits)
  std::string name_;  ///< the node's (or nodelet's) name, in its namespace: how its messages begin
  std::string world_frame_, body_frame_, heading_frame_;
  double rate_ = 250.0;
  bool lockstep_ = false;

  boost::recursive_mutex mutex_;  // shared with the dynamic_reconfigure server
  ImmediateCallbackQueue immediate_;
  ros::Subscriber odom_sub_, reset_sub_;
  std::vector<ros::Subscriber> command_subs_;
  std::vector<std::string> topics_;      ///< per Input
  std::vector<std::uint64_t> rejected_;  ///< per Input
  unsigned long thrust_limited_logged_ = 0;
  ros::Publisher command_pub_, reference_pub_, status_pub_, path_pub_;
  ros::ServiceServer takeoff_srv_, land_srv_;
  ros::Timer timer_;
  ros::WallTimer watchdog_, status_timer_;
  std::unique_ptr<dynamic_reconfigure::Server<ControllerConfig>> reconfigure_;
  std::vector<WallThrottle> reject_log_;  ///< per Input
  WallThrottle thrust_log_;
  long ticks_ = 0;
};

}  // namespace quadrotor_sim
