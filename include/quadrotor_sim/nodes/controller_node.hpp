// controller_node: flies the drone to poses with the cascade controller of
// the control library. Reads odometry, publishes rotor-speed commands.
#pragma once

#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>
#include <std_srvs/Trigger.h>

#include <memory>
#include <ros/callback_queue_interface.h>

#include <boost/thread/recursive_mutex.hpp>
#include <string>

#include "quadrotor_sim/ControllerConfig.h"
#include "quadrotor_sim/control/position_controller.hpp"
#include "quadrotor_sim/nodes/node_util.hpp"

namespace quadrotor_sim {

/// A callback queue that runs each callback at once, in the thread that
/// delivers the message. In lockstep the controller answers odometry this
/// way, without waking a spinner thread: one thread switch less per period.
/// Every handler of ControllerNode takes its mutex, so this is safe.
class ImmediateCallbackQueue : public ros::CallbackQueueInterface {
 public:
  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t = 0) override {
    callback->call();
  }
  void removeByID(uint64_t) override {}
};

class ControllerNode {
 public:
  enum class Mode { kWaitingForOdometry, kIdle, kFlying, kLanding };

  /// Reads the private parameters and files; throws std::runtime_error
  /// (AirframeError, ControllerParamsError) with a clear message.
  ControllerNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void on_odometry(const nav_msgs::Odometry::ConstPtr& msg);
  void on_simulator_reset(const std_msgs::Header::ConstPtr& msg);
  void on_pose(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void on_goal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void on_velocity(const geometry_msgs::TwistStamped::ConstPtr& msg);
  bool on_takeoff(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool on_land(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void on_reconfigure(ControllerConfig& config, uint32_t level);
  void on_timer(const ros::TimerEvent&);
  void on_watchdog(const ros::WallTimerEvent&);

  /// One control step at `stamp` with the latest odometry; publishes.
  void control(const ros::Time& stamp);
  void publish_speeds(const ros::Time& stamp, const RotorVector& speeds);
  void publish_reference(const ros::Time& stamp);
  bool valid_pose(const geometry_msgs::PoseStamped& msg, Eigen::Vector3d& p, double& yaw);
  bool on_ground() const;
  void take_off();

  std::unique_ptr<PositionController> controller_;
  Setpoint setpoint_;
  Mode mode_ = Mode::kWaitingForOdometry;
  Mode mode_before_loss_ = Mode::kIdle;
  State state_;
  ros::Time odom_stamp_, last_control_stamp_;
  ros::WallTime odom_wall_;
  bool have_odometry_ = false;
  bool ever_took_off_ = false;  ///< a take-off or a setpoint was ever given
  ros::Time velocity_stamp_;
  double yaw_rate_ = 0.0;
  ros::Time landed_since_;

  // Parameters.
  std::string world_frame_;
  double rate_ = 250.0;
  bool auto_takeoff_ = true;
  double takeoff_height_ = 1.0;
  double odom_timeout_ = 0.5;
  double velocity_timeout_ = 0.5;
  double land_speed_ = 0.5;
  bool lockstep_ = false;

  boost::recursive_mutex mutex_;  // shared with the dynamic_reconfigure server
  ImmediateCallbackQueue immediate_;
  ros::Subscriber odom_sub_, pose_sub_, goal_sub_, velocity_sub_, reset_sub_;
  ros::Publisher command_pub_, reference_pub_;
  ros::ServiceServer takeoff_srv_, land_srv_;
  ros::Timer timer_;
  ros::WallTimer watchdog_;
  std::unique_ptr<dynamic_reconfigure::Server<ControllerConfig>> reconfigure_;
  WallThrottle reject_log_;
  long ticks_ = 0;
};

}  // namespace quadrotor_sim
