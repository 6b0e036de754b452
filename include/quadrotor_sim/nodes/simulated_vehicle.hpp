// One simulated vehicle on ROS: the core Simulator with its topics, TF and
// services. The node's loop (simulator_node.hpp) owns time and calls it.
#pragma once

#include <geometry_msgs/Vector3Stamped.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <geometry_msgs/TransformStamped.h>

#include <Eigen/Core>
#include <memory>
#include <string>

#include "quadrotor_sim/ApplyWrench.h"
#include "quadrotor_sim/RotorSpeeds.h"
#include "quadrotor_sim/SetPose.h"
#include "quadrotor_sim/SetRotorEfficiency.h"
#include "quadrotor_sim/SimulatorStatus.h"
#include "quadrotor_sim/core/airframe.hpp"
#include "quadrotor_sim/core/imu.hpp"
#include "quadrotor_sim/core/model.hpp"
#include "quadrotor_sim/nodes/node_util.hpp"

namespace quadrotor_sim {

struct VehicleConfig {
  std::string name;         ///< for logs and status ("" for the node's own namespace)
  std::string world_frame = "world";
  std::string body_frame = "base_link";
  Eigen::Vector3d initial_position = Eigen::Vector3d::Zero();
  double initial_yaw = 0.0;
  double command_timeout = 0.5;  ///< s of sim time without a command before the rotors stop
  int command_queue_size = 10;   ///< commands waiting to be read before the oldest is dropped
  /// Start in the air with the rotors at the hover speeds (and that command
  /// held until the timeout), instead of at rest with the rotors stopped.
  bool start_at_hover = false;
  ImuNoise imu_noise;
};

class SimulatedVehicle {
 public:
  /// `nh` is the namespace of the vehicle's topics and services.
  SimulatedVehicle(ros::NodeHandle nh, VehicleConfig config, const Airframe& airframe);

  /// One physics step of dt at sim time t (seconds since the start).
  void step(double t, double dt);

  /// Publishes odometry and rotor speeds; returns the world -> body
  /// transform for the caller to broadcast (with the other vehicles').
  geometry_msgs::TransformStamped publish_odometry(const ros::Time& stamp);
  void publish_imu(const ros::Time& stamp);
  void publish_status(const ros::Time& stamp, double sim_time, double real_time_factor);

  /// Lockstep: a command stamped at or after `stamp` has arrived.
  bool has_command_for(const ros::Time& stamp) const;
  /// Any valid command arrived since start or reset.
  bool ever_commanded() const { return !last_command_stamp_.isZero(); }
  const VehicleConfig& config() const { return config_; }
  /// For what acts between vehicles (collisions).
  Simulator& simulator() { return sim_; }
  void count_collision() { ++status_.collisions; }

 private:
  void on_command(const RotorSpeeds::ConstPtr& msg);
  void on_wind(const geometry_msgs::Vector3Stamped::ConstPtr& msg);
  bool on_reset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool on_set_pose(SetPose::Request& req, SetPose::Response& res);
  bool on_apply_wrench(ApplyWrench::Request& req, ApplyWrench::Response& res);
  bool on_set_rotor_efficiency(SetRotorEfficiency::Request& req, SetRotorEfficiency::Response& res);
  void reject_input(const std::string& why);
  State initial_state() const;
  /// Back to the initial state and command.
  void restart(double t);

  VehicleConfig config_;
  Simulator sim_;
  ImuModel imu_;
  Input input_;                    ///< what acts now (commands after timeout handling)
  RotorVector last_command_;       ///< last accepted command, clamped
  double t_ = 0.0;                 ///< sim time now (the end of the last step), s
  double last_command_t_ = -1e300; ///< sim time the last command was accepted
  ros::Time last_command_stamp_;   ///< header stamp of the last accepted command
  bool timed_out_ = false;
  Eigen::Vector3d wrench_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrench_torque_ = Eigen::Vector3d::Zero();
  double wrench_end_t_ = -1.0;
  SimulatorStatus status_;

  WallThrottle reject_log_, clamp_log_, input_log_;

  ros::Subscriber command_sub_, wind_sub_;
  ros::Publisher odom_pub_, imu_pub_, rotor_pub_, status_pub_, reset_pub_;
  ros::ServiceServer reset_srv_, set_pose_srv_, wrench_srv_, efficiency_srv_;
};

}  // namespace quadrotor_sim
