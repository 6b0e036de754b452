// controller_node's command topics: each message converted, checked for
// what only ROS knows (frames), handed to the flight manager, and a refusal
// counted per topic and logged, rate-limited, with the topic and the reason.
#include <cmath>
#include <stdexcept>

#include "quadrotor_sim/core/dynamics/attitude.hpp"
#include "quadrotor_sim/nodes/controller/controller_node.hpp"
#include "quadrotor_sim/nodes/common/conversions.hpp"

namespace quadrotor_sim {

void ControllerNode::subscribe_commands(ros::NodeHandle& nh) {
  topics_.assign(kInputs, "");
  rejected_.assign(kInputs, 0);
  reject_log_.assign(kInputs, WallThrottle());
  topics_[kOdometry] = odom_sub_.getTopic();
  auto add = [&](Input input, ros::Subscriber sub) {
    topics_[input] = sub.getTopic();
    command_subs_.push_back(sub);
  };
  add(kPose, nh.subscribe<geometry_msgs::PoseStamped>("command/pose", 10,
                                                      [this](const auto& m) { on_pose(m, kPose); }));
  // rviz's 2D Nav Goal (sim.launch remaps it to /move_base_simple/goal).
  add(kGoal, nh.subscribe<geometry_msgs::PoseStamped>("goal", 10, [this](const auto& m) { on_pose(m, kGoal); }));
  add(kVelocity, nh.subscribe("command/velocity", 10, &ControllerNode::on_velocity, this));
  add(kAcceleration, nh.subscribe("command/acceleration", 10, &ControllerNode::on_acceleration, this));
  // The levels below: RotorS's messages (collective thrust in N along body z).
  add(kAttitudeThrust, nh.subscribe("command/attitude_thrust", 10, &ControllerNode::on_attitude_thrust, this));
  add(kRollPitchYawrateThrust, nh.subscribe("command/roll_pitch_yawrate_thrust", 10,
                                            &ControllerNode::on_roll_pitch_yawrate_thrust, this));
  add(kRateThrust, nh.subscribe("command/rate_thrust", 10, &ControllerNode::on_rate_thrust, this));
  add(kTrajectory, nh.subscribe("command/trajectory", 10, &ControllerNode::on_trajectory, this));
  add(kWaypoints, nh.subscribe("command/waypoints", 10, &ControllerNode::on_waypoints, this));
  path_pub_ = nh.advertise<nav_msgs::Path>("planned_path", 1, true);
}

double ControllerNode::now() const { return (lockstep_ ? odom_stamp_ : ros::Time::now()).toSec(); }

bool ControllerNode::answer(Input input, const Verdict& o) {
  if (!o.accepted) {
    ++rejected_[input];
    if (reject_log_[input].ready()) {
      ROS_WARN("%s: rejected %s (%lu so far); the last good command stays", topics_[input].c_str(),
               o.why.c_str(), static_cast<unsigned long>(rejected_[input]));
    }
    return false;
  }
  if (manager_->thrust_limited() != thrust_limited_logged_) {
    thrust_limited_logged_ = manager_->thrust_limited();
    if (thrust_log_.ready()) {
      ROS_WARN("%s: %s (%lu commands so far)", topics_[input].c_str(), o.why.c_str(), thrust_limited_logged_);
    }
  }
  return true;
}

bool ControllerNode::in_world_frame(const std::string& frame, Input input) {
  if (frame.empty() || frame == world_frame_) return true;
  return answer(input, Verdict::refused(frame_refusal("a command", frame, {world_frame_})));
}

void ControllerNode::on_pose(const geometry_msgs::PoseStamped::ConstPtr& msg, Input input) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  const Eigen::Vector3d p = from_msg(msg->pose.position);
  const Eigen::Quaterniond q = from_msg(msg->pose.orientation);
  if (!in_world_frame(msg->header.frame_id, input)) return;
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) {
    answer(input, Verdict::refused("a pose whose orientation is not a unit quaternion (norm " + std::to_string(q.norm()) + ")"));
    return;
  }
  const double yaw = heading_from_quaternion(q.normalized());
  // A goal gives x, y and heading; the altitude stays.
  const Verdict o = input == kGoal ? manager_->goal(p.x(), p.y(), yaw) : manager_->pose(p, yaw);
  if (answer(input, o) && input == kGoal) ROS_INFO("%s", o.why.c_str());
}

void ControllerNode::on_velocity(const geometry_msgs::TwistStamped::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  Eigen::Vector3d v = from_msg(msg->twist.linear);
  double yaw_rate = msg->twist.angular.z;
  const std::string& frame = msg->header.frame_id;
  if (frame == heading_frame_) {
    // The vehicle's heading frame: turned by the yaw only.
    v = Eigen::AngleAxisd(manager_->heading(), Eigen::Vector3d::UnitZ()) * v;
  } else if (frame == body_frame_) {
    const Eigen::Quaterniond& q = manager_->measurement().attitude;
    v = q * v;
    yaw_rate = (q * from_msg(msg->twist.angular)).z();
  } else if (!frame.empty() && frame != world_frame_) {
    answer(kVelocity, Verdict::refused(frame_refusal("a velocity", frame, {world_frame_, heading_frame_, body_frame_})));
    return;
  }
  answer(kVelocity, manager_->velocity(v, yaw_rate, now()));
}

void ControllerNode::on_acceleration(const geometry_msgs::AccelStamped::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  if (!in_world_frame(msg->header.frame_id, kAcceleration)) return;
  answer(kAcceleration, manager_->acceleration(from_msg(msg->accel.linear), now()));
}

void ControllerNode::on_attitude_thrust(const AttitudeThrust::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  if (!in_world_frame(msg->header.frame_id, kAttitudeThrust)) return;
  answer(kAttitudeThrust, manager_->attitude(from_msg(msg->attitude), msg->thrust.z, now()));
}

void ControllerNode::on_roll_pitch_yawrate_thrust(const RollPitchYawrateThrust::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  if (!in_world_frame(msg->header.frame_id, kRollPitchYawrateThrust)) return;
  answer(kRollPitchYawrateThrust,
         manager_->roll_pitch_yawrate(msg->roll, msg->pitch, msg->yaw_rate, msg->thrust.z, now()));
}

void ControllerNode::on_rate_thrust(const RateThrust::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  answer(kRateThrust, manager_->rates(from_msg(msg->angular_rates), msg->thrust.z, now()));
}

void ControllerNode::on_trajectory(const trajectory_msgs::MultiDOFJointTrajectory::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  if (!in_world_frame(msg->header.frame_id, kTrajectory)) return;
  // time_from_start counts from the header stamp (zero: from now).
  const double t0 = msg->header.stamp.isZero() ? now() : msg->header.stamp.toSec();
  std::vector<TrajectoryPoint> points;
  for (std::size_t i = 0; i < msg->points.size(); ++i) {
    const auto& m = msg->points[i];
    const std::string where = "a trajectory whose point " + std::to_string(i);
    if (m.transforms.empty()) return (void)answer(kTrajectory, Verdict::refused(where + " has no transform"));
    const Eigen::Quaterniond q = from_msg(m.transforms[0].rotation);
    if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) {
      return (void)answer(kTrajectory, Verdict::refused(where + " has a rotation that is not a unit quaternion"));
    }
    TrajectoryPoint p;
    p.t = t0 + m.time_from_start.toSec();
    p.position = from_msg(m.transforms[0].translation);
    if (!m.velocities.empty()) p.velocity = from_msg(m.velocities[0].linear);
    if (!m.accelerations.empty()) p.acceleration = from_msg(m.accelerations[0].linear);
    p.yaw = heading_from_quaternion(q.normalized());
    points.push_back(p);
  }
  try {
    if (answer(kTrajectory, manager_->trajectory(TimedTrajectory(std::move(points))))) publish_planned_path();
  } catch (const std::invalid_argument& e) {
    answer(kTrajectory, Verdict::refused(std::string("a trajectory: ") + e.what()));
  }
}

void ControllerNode::on_waypoints(const nav_msgs::Path::ConstPtr& msg) {
  boost::recursive_mutex::scoped_lock lock(mutex_);
  if (!in_world_frame(msg->header.frame_id, kWaypoints)) return;
  std::vector<Waypoint> waypoints;
  for (std::size_t i = 0; i < msg->poses.size(); ++i) {
    const Eigen::Quaterniond q = from_msg(msg->poses[i].pose.orientation);
    if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) {
      return (void)answer(kWaypoints, Verdict::refused("a path whose pose " + std::to_string(i) +
                                                  " has an orientation that is not a unit quaternion"));
    }
    waypoints.push_back({from_msg(msg->poses[i].pose.position), heading_from_quaternion(q.normalized())});
  }
  const Verdict o = manager_->waypoints(waypoints, now());
  if (!answer(kWaypoints, o)) return;
  ROS_INFO("%s: %s", topics_[kWaypoints].c_str(), o.why.c_str());
  publish_planned_path();
}

void ControllerNode::publish_planned_path() {
  const TimedTrajectory* planned = manager_->active_trajectory();
  if (!planned) return;
  nav_msgs::Path path;
  path.header.stamp = ros::Time(planned->start_time());
  path.header.frame_id = world_frame_;
  // Every 0.1 s of it is enough for a line in rviz.
  double next = planned->start_time();
  for (const TrajectoryPoint& p : planned->points()) {
    if (p.t < next && &p != &planned->points().back()) continue;
    next = p.t + 0.1;
    geometry_msgs::PoseStamped pose;
    pose.header.stamp = ros::Time(p.t);
    pose.header.frame_id = world_frame_;
    pose.pose.position = to_point_msg(p.position);
    pose.pose.orientation = to_quaternion_msg(quaternion_from_heading(p.yaw));
    path.poses.push_back(pose);
  }
  path_pub_.publish(path);
}

}  // namespace quadrotor_sim
