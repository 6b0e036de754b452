#include "quadrotor_sim/nodes/simulated_vehicle.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Header.h>

#include <cmath>

#include "quadrotor_sim/nodes/conversions.hpp"

namespace quadrotor_sim {

SimulatedVehicle::SimulatedVehicle(ros::NodeHandle nh, VehicleConfig config, const Airframe& airframe)
    : config_(std::move(config)), sim_(airframe), imu_(config_.imu_noise) {
  restart(0.0);
  status_.vehicle = config_.name;

  // Relative names: a namespace gives a second vehicle.
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
  imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu", 10);
  rotor_pub_ = nh.advertise<RotorSpeeds>("rotor_speeds", 10);
  status_pub_ = nh.advertise<SimulatorStatus>("status", 10);
  // Tells controllers that the vehicle went back to its initial state.
  reset_pub_ = nh.advertise<std_msgs::Header>("reset_events", 10);
  command_sub_ = nh.subscribe("command/rotor_speeds", config_.command_queue_size, &SimulatedVehicle::on_command,
                              this, ros::TransportHints().tcpNoDelay());
  wind_sub_ = nh.subscribe("wind", 10, &SimulatedVehicle::on_wind, this);
  reset_srv_ = nh.advertiseService("reset", &SimulatedVehicle::on_reset, this);
  set_pose_srv_ = nh.advertiseService("set_pose", &SimulatedVehicle::on_set_pose, this);
  wrench_srv_ = nh.advertiseService("apply_wrench", &SimulatedVehicle::on_apply_wrench, this);
  efficiency_srv_ = nh.advertiseService("set_rotor_efficiency", &SimulatedVehicle::on_set_rotor_efficiency, this);
}

State SimulatedVehicle::initial_state() const {
  State x = sim_.rest_state(config_.initial_position, config_.initial_yaw);
  if (config_.start_at_hover) x.rotor_speeds = sim_.model().allocation().hover_speeds(sim_.model().airframe());
  return x;
}

void SimulatedVehicle::restart(double t) {
  const State x = initial_state();
  // The initial state has every rotor healthy.
  for (int i = 0; i < sim_.model().airframe().rotor_count(); ++i) sim_.set_rotor_efficiency(i, 1.0);
  sim_.reset(x, t);
  input_ = Input();
  last_command_ = config_.start_at_hover ? x.rotor_speeds : RotorVector::Zero(x.rotor_speeds.size());
  input_.rotor_speed_commands = last_command_;
  // A hover start counts as commanded at t, so the timeout runs from there.
  last_command_t_ = config_.start_at_hover ? t : -1e300;
  last_command_stamp_ = ros::Time();
  wrench_end_t_ = -1.0;
  timed_out_ = false;
}

void SimulatedVehicle::on_command(const RotorSpeeds::ConstPtr& msg) {
  const int n = sim_.model().airframe().rotor_count();
  if (static_cast<int>(msg->angular_velocities.size()) != n) {
    ++status_.commands_rejected;
    if (reject_log_.ready()) {
      ROS_WARN("%s: rejected a rotor command with %zu speeds: the airframe has %d rotors "
               "(%lu rejected so far; the last good command stays)",
               command_sub_.getTopic().c_str(), msg->angular_velocities.size(), n,
               static_cast<unsigned long>(status_.commands_rejected));
    }
    return;
  }
  RotorVector command(n);
  for (int i = 0; i < n; ++i) {
    const double w = msg->angular_velocities[i];
    if (!std::isfinite(w)) {
      ++status_.commands_rejected;
      if (reject_log_.ready()) {
        ROS_WARN("%s: rejected a rotor command with a non-finite speed for rotor %d "
                 "(%lu rejected so far; the last good command stays)",
                 command_sub_.getTopic().c_str(), i + 1,
                 static_cast<unsigned long>(status_.commands_rejected));
      }
      return;
    }
    command(i) = w;
  }
  const RotorVector clamped = sim_.model().clamp_speeds(command);
  if (clamped != command) {
    ++status_.commands_clamped;
    if (clamp_log_.ready()) {
      const Airframe& a = sim_.model().airframe();
      ROS_WARN("%s: rotor speeds limited to [%g, %g] rad/s (%lu commands so far)",
               command_sub_.getTopic().c_str(), a.min_speed, a.max_speed,
               static_cast<unsigned long>(status_.commands_clamped));
    }
  }
  if (timed_out_) {
    ROS_INFO("%s: commands again: rotors spinning up", command_sub_.getTopic().c_str());
    timed_out_ = false;
  }
  ++status_.commands_received;
  last_command_ = clamped;
  last_command_t_ = t_;
  last_command_stamp_ = msg->header.stamp.isZero() ? ros::Time(0, 1) : msg->header.stamp;
}

void SimulatedVehicle::reject_input(const std::string& why) {
  ++status_.inputs_rejected;
  if (input_log_.ready()) ROS_WARN("%s", why.c_str());
}

void SimulatedVehicle::on_wind(const geometry_msgs::Vector3Stamped::ConstPtr& msg) {
  const Eigen::Vector3d wind = from_msg(msg->vector);
  if (!wind.allFinite()) {
    reject_input(wind_sub_.getTopic() + ": rejected a non-finite wind; the last good wind stays");
    return;
  }
  if (!msg->header.frame_id.empty() && msg->header.frame_id != config_.world_frame) {
    reject_input(wind_sub_.getTopic() + ": rejected a wind in frame '" + msg->header.frame_id +
                 "': it must be in the world frame '" + config_.world_frame + "'");
    return;
  }
  input_.wind = wind;
}

bool SimulatedVehicle::on_reset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  restart(sim_.time());
  std_msgs::Header event;
  event.stamp = ros::Time::now();
  event.frame_id = config_.body_frame;
  reset_pub_.publish(event);
  ROS_INFO("%s: reset to the initial state", reset_srv_.getService().c_str());
  return true;
}

bool SimulatedVehicle::on_set_pose(SetPose::Request& req, SetPose::Response& res) {
  const Eigen::Vector3d p = from_msg(req.pose.position);
  const Eigen::Quaterniond q = from_msg(req.pose.orientation);
  const Eigen::Vector3d v = from_msg(req.twist.linear);
  const Eigen::Vector3d omega = from_msg(req.twist.angular);
  if (!p.allFinite() || !q.coeffs().allFinite() || !v.allFinite() || !omega.allFinite()) {
    res.success = false;
    res.message = "pose and twist must be finite";
  } else if (q.norm() < 1e-6) {
    res.success = false;
    res.message = "the orientation quaternion is zero";
  } else {
    State x = sim_.state();
    x.position = p;
    x.attitude = q.normalized();
    x.velocity = v;
    x.body_rates = omega;
    sim_.reset(x, sim_.time());
    res.success = true;
    res.message = "pose set";
    return true;
  }
  reject_input(set_pose_srv_.getService() + ": " + res.message);
  return true;
}

bool SimulatedVehicle::on_apply_wrench(ApplyWrench::Request& req, ApplyWrench::Response& res) {
  const Eigen::Vector3d F = from_msg(req.wrench.force);
  const Eigen::Vector3d tau = from_msg(req.wrench.torque);
  if (!F.allFinite() || !tau.allFinite() || !std::isfinite(req.duration) || req.duration <= 0.0) {
    res.success = false;
    res.message = "the wrench must be finite and the duration > 0";
    reject_input(wrench_srv_.getService() + ": " + res.message);
    return true;
  }
  wrench_force_ = F;
  wrench_torque_ = tau;
  wrench_end_t_ = t_ + req.duration;
  res.success = true;
  res.message = "applying the wrench until t = " + std::to_string(wrench_end_t_) + " s";
  return true;
}

bool SimulatedVehicle::on_set_rotor_efficiency(SetRotorEfficiency::Request& req,
                                               SetRotorEfficiency::Response& res) {
  const int n = sim_.model().airframe().rotor_count();
  if (req.rotor < 1 || req.rotor > n || !std::isfinite(req.efficiency) || req.efficiency < 0.0 ||
      req.efficiency > 1.0) {
    res.success = false;
    res.message = "rotor must be 1 to " + std::to_string(n) + " and efficiency in [0, 1]";
    reject_input(efficiency_srv_.getService() + ": " + res.message);
    return true;
  }
  sim_.set_rotor_efficiency(req.rotor - 1, req.efficiency);
  res.success = true;
  res.message = "rotor " + std::to_string(req.rotor) + " at " + std::to_string(req.efficiency);
  ROS_WARN("%s: rotor %d now gives %.0f %% of its thrust", efficiency_srv_.getService().c_str(), req.rotor,
           100.0 * req.efficiency);
  return true;
}

bool SimulatedVehicle::has_command_for(const ros::Time& stamp) const {
  return ever_commanded() && last_command_stamp_ >= stamp;
}

void SimulatedVehicle::step(double t, double dt) {
  // No command for command_timeout: the rotors spin down (and up again on
  // the next command). There is no arming step.
  if (t - last_command_t_ > config_.command_timeout) {
    if (!timed_out_ && !last_command_.isZero(0.0)) {
      ++status_.command_timeouts;
      timed_out_ = true;
      ROS_WARN("%s: no command for %.2f s: spinning the rotors down",
               command_sub_.getTopic().c_str(), config_.command_timeout);
    }
    input_.rotor_speed_commands.setZero();
  } else {
    input_.rotor_speed_commands = last_command_;
  }
  const bool wrench_on = t < wrench_end_t_;
  input_.external_force = wrench_on ? wrench_force_ : Eigen::Vector3d::Zero();
  input_.external_torque = wrench_on ? wrench_torque_ : Eigen::Vector3d::Zero();

  const StepStatus result = sim_.step(input_, dt);
  ++status_.steps;
  // Now is the end of this step: callbacks until the next one act from here.
  t_ = t + dt;
  if (result != StepStatus::kOk) {
    ++status_.non_finite_resets;
    ROS_ERROR("%s: the simulation failed (%s); resetting to the initial state",
              config_.name.empty() ? "vehicle" : config_.name.c_str(), sim_.last_error().c_str());
    restart(sim_.time() + dt);
  }
}

geometry_msgs::TransformStamped SimulatedVehicle::publish_odometry(const ros::Time& stamp) {
  const State& x = sim_.state();
  // Published by pointer: a nodelet in the same process gets it without a copy.
  const nav_msgs::Odometry::Ptr odom = boost::make_shared<nav_msgs::Odometry>();
  odom->header.stamp = stamp;
  odom->header.frame_id = config_.world_frame;
  odom->child_frame_id = config_.body_frame;
  odom->pose.pose.position = to_point_msg(x.position);
  odom->pose.pose.orientation = to_quaternion_msg(x.attitude);
  // nav_msgs/Odometry: the twist is in the child (body) frame.
  odom->twist.twist.linear = to_vector3_msg(x.velocity);
  odom->twist.twist.angular = to_vector3_msg(x.body_rates);
  odom_pub_.publish(odom);

  const RotorSpeeds::Ptr speeds = boost::make_shared<RotorSpeeds>();
  speeds->header.stamp = stamp;
  speeds->header.frame_id = config_.body_frame;
  speeds->angular_velocities = to_std_vector(x.rotor_speeds);
  rotor_pub_.publish(speeds);

  geometry_msgs::TransformStamped tf;
  tf.header = odom->header;
  tf.child_frame_id = config_.body_frame;
  tf.transform.translation = to_vector3_msg(x.position);
  tf.transform.rotation = odom->pose.pose.orientation;
  return tf;
}

void SimulatedVehicle::publish_imu(const ros::Time& stamp) {
  const State& x = sim_.state();
  const ImuReading r = imu_.measure(sim_.specific_force(input_), x.body_rates);
  sensor_msgs::Imu imu;
  imu.header.stamp = stamp;
  imu.header.frame_id = config_.body_frame;
  imu.orientation = to_quaternion_msg(x.attitude);
  imu.angular_velocity = to_vector3_msg(r.angular_velocity);
  imu.linear_acceleration = to_vector3_msg(r.linear_acceleration);
  const double ga = std::pow(imu_.noise().gyro_noise, 2), aa = std::pow(imu_.noise().accel_noise, 2);
  for (int k = 0; k < 3; ++k) {
    imu.angular_velocity_covariance[4 * k] = ga;
    imu.linear_acceleration_covariance[4 * k] = aa;
  }
  imu_pub_.publish(imu);
}

void SimulatedVehicle::publish_status(const ros::Time& stamp, double sim_time,
                                      double real_time_factor) {
  status_.header.stamp = stamp;
  status_.sim_time = sim_time;
  status_.real_time_factor = real_time_factor;
  status_.rotors_timed_out = timed_out_;
  status_.on_ground = sim_.on_ground();
  status_pub_.publish(status_);
}

}  // namespace quadrotor_sim
