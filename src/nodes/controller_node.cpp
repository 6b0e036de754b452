#include "quadrotor_sim/nodes/controller_node.hpp"


#include <cmath>

#include "quadrotor_sim/RotorSpeeds.h"
#include "quadrotor_sim/core/attitude.hpp"
#include "quadrotor_sim/nodes/conversions.hpp"
#include "quadrotor_sim/nodes/gain_config.hpp"

namespace quadrotor_sim {
namespace {

/// Orientations in odometry and poses must be unit quaternions to this.
bool is_unit(const Eigen::Quaterniond& q) { return std::abs(q.norm() - 1.0) <= 1e-3; }

const char* mode_name(ControllerNode::Mode m) {
  switch (m) {
    case ControllerNode::Mode::kWaitingForOdometry: return "waiting for odometry";
    case ControllerNode::Mode::kIdle: return "idle on the ground";
    case ControllerNode::Mode::kFlying: return "flying";
    case ControllerNode::Mode::kLanding: return "landing";
  }
  return "?";
}

}  // namespace

ControllerNode::ControllerNode(ros::NodeHandle nh, ros::NodeHandle pnh) {
  std::string airframe_path, config_path;
  pnh.param("airframe", airframe_path, default_airframe_path());
  pnh.param("config", config_path, package_file("config/controller.yaml"));
  pnh.param("world_frame", world_frame_, std::string("world"));
  rate_ = positive_param(pnh, "rate", 250.0);
  pnh.param("auto_takeoff", auto_takeoff_, true);
  takeoff_height_ = positive_param(pnh, "takeoff_height", 1.0);
  odom_timeout_ = positive_param(pnh, "odom_timeout", 0.5);
  velocity_timeout_ = positive_param(pnh, "velocity_timeout", 0.5);
  land_speed_ = positive_param(pnh, "land_speed", 0.5);
  pnh.param("lockstep", lockstep_, false);
  const Airframe airframe = load_airframe(airframe_path);             // throws AirframeError
  const ControllerParams file_params = load_controller_params(config_path);  // throws ControllerParamsError
  controller_ = std::make_unique<PositionController>(airframe, file_params);

  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ControllerConfig>>(mutex_, pnh);
  reconfigure_->updateConfig(config_from_params(file_params));
  reconfigure_->setCallback([this](ControllerConfig& c, uint32_t level) { on_reconfigure(c, level); });

  command_pub_ = nh.advertise<RotorSpeeds>("command/rotor_speeds", 10);
  reference_pub_ = nh.advertise<geometry_msgs::PoseStamped>("reference", 10);
  ros::SubscribeOptions odom_options;
  odom_options.init<nav_msgs::Odometry>("odom", 10,
                                        [this](const nav_msgs::Odometry::ConstPtr& m) { on_odometry(m); });
  odom_options.transport_hints = ros::TransportHints().tcpNoDelay();
  if (lockstep_) odom_options.callback_queue = &immediate_;
  odom_sub_ = nh.subscribe(odom_options);
  pose_sub_ = nh.subscribe("command/pose", 10, &ControllerNode::on_pose, this);
  reset_sub_ = nh.subscribe("reset_events", 10, &ControllerNode::on_simulator_reset, this);
  velocity_sub_ = nh.subscribe("command/velocity", 10, &ControllerNode::on_velocity, this);
  goal_sub_ = nh.subscribe("goal", 10, &ControllerNode::on_goal, this);
  takeoff_srv_ = nh.advertiseService("takeoff", &ControllerNode::on_takeoff, this);
  land_srv_ = nh.advertiseService("land", &ControllerNode::on_land, this);
  if (!lockstep_) timer_ = nh.createTimer(ros::Duration(1.0 / rate_), &ControllerNode::on_timer, this);
  watchdog_ = nh.createWallTimer(ros::WallDuration(0.05), &ControllerNode::on_watchdog, this);
  ROS_INFO("controller for %s (%s) with %s: %s, waiting for odometry on %s", airframe_path.c_str(),
           auto_takeoff_ ? "auto take-off" : "take-off on request", config_path.c_str(),
           lockstep_ ? "one command per odometry (lockstep)" : (std::to_string(rate_) + " Hz").c_str(),
           odom_sub_.getTopic().c_str());
}

void ControllerNode::on_reconfigure(ControllerConfig& config, uint32_t) {
  const ControllerParams p = params_from_config(config, controller_->params());
  try {
    validate_controller_params(p, "dynamic_reconfigure");
  } catch (const ControllerParamsError& e) {
    ROS_WARN("rejected new gains: %s", e.what());
    config = config_from_params(controller_->params());
    return;
  }
  controller_->set_params(p);
}

bool ControllerNode::on_ground() const {
  const Airframe& a = controller_->airframe();
  return a.ground_enabled && state_.position.z() < a.ground_height + 0.02 &&
         std::abs(state_.world_velocity().z()) < 0.05;
}

void ControllerNode::on_odometry(const nav_msgs::Odometry::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  State x;
  x.position = from_msg(msg->pose.pose.position);
  const Eigen::Quaterniond q = from_msg(msg->pose.pose.orientation);
  x.velocity = from_msg(msg->twist.twist.linear);
  x.body_rates = from_msg(msg->twist.twist.angular);
  if (!x.position.allFinite() || !q.coeffs().allFinite() || !is_unit(q) ||
      !x.velocity.allFinite() || !x.body_rates.allFinite()) {
    if (reject_log_.ready()) ROS_WARN("%s: ignored odometry that is not finite or not unit", odom_sub_.getTopic().c_str());
    return;
  }
  if (have_odometry_ && msg->header.stamp < odom_stamp_) {
    // Time went backwards: the simulator was restarted.
    ROS_WARN("%s: odometry time went back (%.3f s -> %.3f s): starting over", odom_sub_.getTopic().c_str(),
             odom_stamp_.toSec(), msg->header.stamp.toSec());
    last_control_stamp_ = ros::Time();
    controller_->reset();
  }
  x.attitude = q.normalized();
  state_ = x;
  odom_stamp_ = msg->header.stamp;
  odom_wall_ = ros::WallTime::now();
  have_odometry_ = true;

  if (mode_ == Mode::kWaitingForOdometry) {
    controller_->reset();  // nothing wound up while waiting
    Mode next = mode_before_loss_;
    if (next == Mode::kIdle && auto_takeoff_ && !ever_took_off_) next = Mode::kFlying;
    if (next == Mode::kFlying && !ever_took_off_) {
      take_off();
    } else {
      mode_ = next;
      ROS_INFO("odometry on %s: %s", odom_sub_.getTopic().c_str(), mode_name(mode_));
    }
  }
  if (lockstep_) control(msg->header.stamp);
}

void ControllerNode::on_simulator_reset(const std_msgs::Header::ConstPtr&) {
  // The simulator went back to its initial state: so does the controller,
  // with nothing carried over (integrators, setpoint, take-off).
  boost::recursive_mutex::scoped_lock lock(mutex_);
  controller_->reset();
  setpoint_ = Setpoint();
  mode_ = Mode::kWaitingForOdometry;
  mode_before_loss_ = Mode::kIdle;
  ever_took_off_ = false;
  have_odometry_ = false;
  last_control_stamp_ = ros::Time();
  ROS_INFO("the simulator was reset: controller back to its start, waiting for odometry");
}

void ControllerNode::take_off() {
  setpoint_.mode = Setpoint::Mode::kPosition;
  setpoint_.position = state_.position + Eigen::Vector3d(0.0, 0.0, takeoff_height_);
  setpoint_.yaw = euler_from_quaternion(state_.attitude).psi;
  controller_->reset();
  mode_ = Mode::kFlying;
  ever_took_off_ = true;
  ROS_INFO("taking off to %.2f m", setpoint_.position.z());
}

void ControllerNode::on_watchdog(const ros::WallTimerEvent&) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  if (mode_ == Mode::kWaitingForOdometry || !have_odometry_) return;
  if ((ros::WallTime::now() - odom_wall_).toSec() > odom_timeout_) {
    ROS_WARN("no odometry on %s for %.2f s: stopped commanding until it comes back",
             odom_sub_.getTopic().c_str(), odom_timeout_);
    mode_before_loss_ = mode_;
    mode_ = Mode::kWaitingForOdometry;
    have_odometry_ = false;
    controller_->reset();
  }
}

bool ControllerNode::valid_pose(const geometry_msgs::PoseStamped& msg, Eigen::Vector3d& p, double& yaw) {
  p = from_msg(msg.pose.position);
  const Eigen::Quaterniond q = from_msg(msg.pose.orientation);
  std::string why;
  if (!p.allFinite() || !q.coeffs().allFinite()) {
    why = "it is not finite";
  } else if (!is_unit(q)) {
    why = "its orientation is not a unit quaternion (norm " + std::to_string(q.norm()) + ")";
  } else if (!msg.header.frame_id.empty() && msg.header.frame_id != world_frame_) {
    why = "it is in frame '" + msg.header.frame_id + "', not '" + world_frame_ + "'";
  }
  if (!why.empty()) {
    if (reject_log_.ready()) ROS_WARN("rejected a pose command: %s; the last good setpoint stays", why.c_str());
    return false;
  }
  yaw = euler_from_quaternion(q.normalized()).psi;
  return true;
}

void ControllerNode::on_pose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  Eigen::Vector3d p;
  double yaw = 0.0;
  if (!valid_pose(*msg, p, yaw)) return;
  setpoint_.mode = Setpoint::Mode::kPosition;
  setpoint_.position = p;
  setpoint_.yaw = yaw;
  if (mode_ != Mode::kWaitingForOdometry) mode_ = Mode::kFlying;
  ever_took_off_ = true;
}

void ControllerNode::on_goal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  // rviz's 2D Nav Goal: x, y and heading; the altitude stays.
  boost::recursive_mutex::scoped_lock lock(mutex_);
  Eigen::Vector3d p;
  double yaw = 0.0;
  if (!valid_pose(*msg, p, yaw)) return;
  double z = setpoint_.position.z();
  if (mode_ != Mode::kFlying || setpoint_.mode != Setpoint::Mode::kPosition) {
    z = std::max(state_.position.z(), controller_->airframe().ground_height + takeoff_height_);
  }
  setpoint_.mode = Setpoint::Mode::kPosition;
  setpoint_.position = Eigen::Vector3d(p.x(), p.y(), z);
  setpoint_.yaw = yaw;
  if (mode_ != Mode::kWaitingForOdometry) mode_ = Mode::kFlying;
  ever_took_off_ = true;
  ROS_INFO("goal: (%.2f, %.2f) at %.2f m, heading %.0f deg", p.x(), p.y(), z, yaw / kRadPerDeg);
}

void ControllerNode::on_velocity(const geometry_msgs::TwistStamped::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  Eigen::Vector3d v = from_msg(msg->twist.linear);
  const double yaw_rate = msg->twist.angular.z;
  if (!v.allFinite() || !std::isfinite(yaw_rate)) {
    if (reject_log_.ready()) ROS_WARN("rejected a velocity command that is not finite");
    return;
  }
  const double psi = euler_from_quaternion(state_.attitude).psi;
  const std::string& frame = msg->header.frame_id;
  if (!frame.empty() && frame != world_frame_) {
    // Any other frame is taken as the body's heading frame: rotate by yaw.
    v = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) * v;
  }
  if (setpoint_.mode != Setpoint::Mode::kVelocity) setpoint_.yaw = psi;
  setpoint_.mode = Setpoint::Mode::kVelocity;
  setpoint_.velocity = v;
  yaw_rate_ = yaw_rate;
  // On the odometry's clock: in lockstep /clock is coarse.
  velocity_stamp_ = lockstep_ ? odom_stamp_ : ros::Time::now();
  if (mode_ != Mode::kWaitingForOdometry) mode_ = Mode::kFlying;
  ever_took_off_ = true;
}

bool ControllerNode::on_takeoff(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  if (!have_odometry_) {
    res.success = false;
    res.message = "no odometry yet";
  } else if (mode_ == Mode::kFlying && !on_ground()) {
    res.success = false;
    res.message = "already flying";
  } else {
    take_off();
    res.success = true;
    res.message = "taking off to " + std::to_string(setpoint_.position.z()) + " m";
  }
  return true;
}

bool ControllerNode::on_land(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  if (mode_ != Mode::kFlying) {
    res.success = false;
    res.message = std::string("not flying (") + mode_name(mode_) + ")";
    return true;
  }
  setpoint_.mode = Setpoint::Mode::kPosition;
  setpoint_.position = state_.position;
  mode_ = Mode::kLanding;
  landed_since_ = ros::Time();
  res.success = true;
  res.message = "landing";
  ROS_INFO("landing at (%.2f, %.2f)", state_.position.x(), state_.position.y());
  return true;
}

void ControllerNode::on_timer(const ros::TimerEvent& e) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  control(e.current_real);
}

void ControllerNode::control(const ros::Time& stamp) {
  if (mode_ == Mode::kWaitingForOdometry) return;  // stop commanding: the simulator spins down
  double dt = last_control_stamp_.isZero() ? 0.0 : (stamp - last_control_stamp_).toSec();
  if (dt < 0.0) dt = 0.0;
  last_control_stamp_ = stamp;

  if (setpoint_.mode == Setpoint::Mode::kVelocity) {
    if ((stamp - velocity_stamp_).toSec() > velocity_timeout_) {
      // Velocity commands stopped: hold where we are.
      setpoint_.mode = Setpoint::Mode::kPosition;
      setpoint_.position = state_.position;
      ROS_INFO("no velocity command for %.2f s: holding position", velocity_timeout_);
    } else {
      setpoint_.yaw = wrap_angle(setpoint_.yaw + yaw_rate_ * dt);
    }
  }
  if (mode_ == Mode::kLanding) {
    // Descend at land_speed; once down and still for 0.5 s, stop the rotors.
    const double floor = controller_->airframe().ground_height - 0.5;
    setpoint_.position.z() = std::max(floor, std::min(setpoint_.position.z(), state_.position.z()) - land_speed_ * dt);
    if (on_ground()) {
      if (landed_since_.isZero()) landed_since_ = stamp;
      if ((stamp - landed_since_).toSec() > 0.5) {
        mode_ = Mode::kIdle;
        controller_->reset();
        ROS_INFO("landed: rotors stopped");
      }
    } else {
      landed_since_ = ros::Time();
    }
  }
  if (mode_ == Mode::kIdle) {
    publish_speeds(stamp, RotorVector::Constant(controller_->airframe().rotor_count(),
                                                controller_->airframe().min_speed));
    return;
  }
  // On the ground the integrators would only wind up against it.
  const ControlOutput& out = controller_->update(state_, setpoint_, dt, !on_ground());
  publish_speeds(stamp, out.rotor_speeds);
  if (++ticks_ % std::max(1L, std::lround(rate_ / 50.0)) == 0) publish_reference(stamp);
}

void ControllerNode::publish_speeds(const ros::Time& stamp, const RotorVector& speeds) {
  // By pointer: a simulator nodelet in the same manager takes it without a copy.
  const RotorSpeeds::Ptr msg = boost::make_shared<RotorSpeeds>();
  msg->header.stamp = lockstep_ ? odom_stamp_ : stamp;
  msg->angular_velocities = to_std_vector(speeds);
  command_pub_.publish(msg);
}

void ControllerNode::publish_reference(const ros::Time& stamp) {
  geometry_msgs::PoseStamped ref;
  ref.header.stamp = stamp;
  ref.header.frame_id = world_frame_;
  const Eigen::Vector3d p = setpoint_.mode == Setpoint::Mode::kPosition ? setpoint_.position : state_.position;
  ref.pose.position = to_point_msg(p);
  ref.pose.orientation = to_quaternion_msg(quaternion_from_euler({0.0, 0.0, setpoint_.yaw}));
  reference_pub_.publish(ref);
}

}  // namespace quadrotor_sim
