// visualizer_node: draws a simulated drone for rviz from its airframe file,
// its odometry, its rotor speeds and its controller's setpoint.
//
// Publishes on /quadrotor_sim/markers (visualization_msgs/MarkerArray,
// shared by every drone, marker namespace = the drone's namespace): arms,
// rotor discs coloured by speed with a blade turning the way the rotor spins,
// one thrust arrow per rotor, the setpoint; and on `trail`
// (nav_msgs/Path) the recent path. Drawing runs on the wall clock, so a
// simulation far faster than real time costs it nothing more.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "quadrotor_sim/RotorSpeeds.h"
#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/core/dynamics/allocation.hpp"
#include "quadrotor_sim/nodes/common/conversions.hpp"
#include "quadrotor_sim/nodes/common/node_util.hpp"
#include "quadrotor_sim/nodes/common/param_reader.hpp"

namespace quadrotor_sim {
namespace {

std_msgs::ColorRGBA rgba(double r, double g, double b, double a) {
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(r);
  c.g = static_cast<float>(g);
  c.b = static_cast<float>(b);
  c.a = static_cast<float>(a);
  return c;
}

/// Blue at rest, green at hover, red at full speed.
std_msgs::ColorRGBA speed_colour(double Omega, double hover, double max) {
  if (Omega <= hover) {
    const double f = hover > 0.0 ? Omega / hover : 0.0;
    return rgba(0.1, 0.3 + 0.6 * f, 1.0 - 0.8 * f, 0.55);
  }
  const double f = std::min(1.0, (Omega - hover) / std::max(1e-9, max - hover));
  return rgba(0.1 + 0.9 * f, 0.9 - 0.7 * f, 0.2, 0.55);
}

class Visualizer {
 public:
  Visualizer(ros::NodeHandle nh, ros::NodeHandle pnh) {
    ParamReader params(pnh);
    airframe_ = load_airframe(params.text("airframe", default_airframe_path()));
    hover_ = Allocation(airframe_).hover_speeds(airframe_);
    const std::string ns = relative_namespace(nh);
    name_ = ns.empty() ? "quadrotor" : ns;
    body_frame_ = params.text("body_frame", body_frame_in(ns));
    world_frame_ = params.text("world_frame", "world");
    trail_length_ = params.integer("trail_length", 600, 0);
    trail_marker_ = params.boolean("trail_marker", false);
    blade_slowdown_ = params.positive("blade_slowdown", 25.0);
    params.reject_unknown();
    // Rotor radius: not an airframe key; 45 % of the closest rotor spacing.
    double spacing = 1e9;
    for (int i = 0; i < airframe_.rotor_count(); ++i) {
      for (int j = 0; j < i; ++j) {
        spacing = std::min(spacing, (airframe_.rotors[i].position - airframe_.rotors[j].position).norm());
      }
    }
    radius_ = airframe_.rotor_count() > 1 ? 0.45 * spacing : 0.1;
    blade_angle_.assign(airframe_.rotor_count(), 0.0);
    speeds_ = RotorVector::Zero(airframe_.rotor_count());

    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("/quadrotor_sim/markers", 10);
    trail_pub_ = nh.advertise<nav_msgs::Path>("trail", 2);
    odom_sub_ = nh.subscribe("odom", 10, &Visualizer::on_odometry, this);
    speeds_sub_ = nh.subscribe("rotor_speeds", 10, &Visualizer::on_speeds, this);
    reference_sub_ = nh.subscribe("reference", 10, &Visualizer::on_reference, this);
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / 30.0), &Visualizer::draw, this);
  }

 private:
  void on_odometry(const nav_msgs::Odometry::ConstPtr& msg) {
    // Keep a point every 0.05 s of sim time.
    if (!trail_.empty() && (msg->header.stamp - trail_.back().header.stamp).toSec() < 0.05 &&
        msg->header.stamp >= trail_.back().header.stamp) {
      return;
    }
    if (!trail_.empty() && msg->header.stamp < trail_.back().header.stamp) trail_.clear();  // restarted
    geometry_msgs::PoseStamped p;
    p.header = msg->header;
    p.pose = msg->pose.pose;
    trail_.push_back(p);
    while (static_cast<int>(trail_.size()) > trail_length_) trail_.pop_front();
  }

  void on_speeds(const RotorSpeeds::ConstPtr& msg) {
    if (static_cast<int>(msg->angular_velocities.size()) != airframe_.rotor_count()) return;
    for (int i = 0; i < airframe_.rotor_count(); ++i) speeds_(i) = msg->angular_velocities[i];
  }

  void on_reference(const geometry_msgs::PoseStamped::ConstPtr& msg) { reference_ = *msg; }

  visualization_msgs::Marker marker(int id, int type, const std::string& frame) const {
    visualization_msgs::Marker m;
    m.header.frame_id = frame;
    m.header.stamp = ros::Time();  // the latest transform
    m.ns = name_;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.frame_locked = true;
    return m;
  }

  void draw(const ros::WallTimerEvent& e) {
    const double dt = e.last_real.isZero() ? 0.0 : (e.current_real - e.last_real).toSec();
    const int n = airframe_.rotor_count();
    visualization_msgs::MarkerArray array;
    int id = 0;

    visualization_msgs::Marker arms = marker(id++, visualization_msgs::Marker::LINE_LIST, body_frame_);
    arms.scale.x = 0.012;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d& r = airframe_.rotors[i].position;
      // Front arms red, the others grey: the heading at a glance.
      const std_msgs::ColorRGBA c = r.x() > 1e-6 ? rgba(0.9, 0.1, 0.1, 1.0) : rgba(0.3, 0.3, 0.3, 1.0);
      arms.points.push_back(to_point_msg(Eigen::Vector3d::Zero()));
      arms.points.push_back(to_point_msg(r));
      arms.colors.push_back(c);
      arms.colors.push_back(c);
    }
    array.markers.push_back(arms);

    visualization_msgs::Marker body = marker(id++, visualization_msgs::Marker::CUBE, body_frame_);
    body.scale.x = body.scale.y = 0.6 * radius_;
    body.scale.z = 0.25 * radius_;
    body.color = rgba(0.2, 0.2, 0.25, 1.0);
    array.markers.push_back(body);

    visualization_msgs::Marker blades = marker(id++, visualization_msgs::Marker::LINE_LIST, body_frame_);
    blades.scale.x = 0.01;
    blades.color = rgba(0.05, 0.05, 0.05, 1.0);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d& r = airframe_.rotors[i].position;
      // Disc coloured by speed.
      visualization_msgs::Marker disc = marker(id++, visualization_msgs::Marker::CYLINDER, body_frame_);
      disc.pose.position = to_point_msg(r);
      disc.scale.x = disc.scale.y = 2.0 * radius_;
      disc.scale.z = 0.005;
      disc.color = speed_colour(speeds_(i), hover_(i), airframe_.max_speed);
      array.markers.push_back(disc);
      // A blade turning the rotor's way, slowed down to be seen.
      blade_angle_[i] = std::fmod(blade_angle_[i] + spin_sign(airframe_.rotors[i].spin) * speeds_(i) * dt / blade_slowdown_,
                                  2.0 * M_PI);
      const Eigen::Vector3d half(radius_ * std::cos(blade_angle_[i]), radius_ * std::sin(blade_angle_[i]), 0.0);
      const Eigen::Vector3d lift(0.0, 0.0, 0.004);  // just above the disc
      blades.points.push_back(to_point_msg(r + lift - half));
      blades.points.push_back(to_point_msg(r + lift + half));
      // Thrust arrow: 0.3 m at hover thrust.
      visualization_msgs::Marker arrow = marker(id++, visualization_msgs::Marker::ARROW, body_frame_);
      const double share = hover_(i) > 0.0 ? (speeds_(i) * speeds_(i)) / (hover_(i) * hover_(i)) : 0.0;
      arrow.points.push_back(to_point_msg(r));
      arrow.points.push_back(to_point_msg(r + Eigen::Vector3d(0.0, 0.0, 0.3 * share)));
      arrow.scale.x = 0.012;
      arrow.scale.y = 0.025;
      arrow.scale.z = 0.03;
      arrow.color = rgba(1.0, 0.6, 0.0, share > 1e-3 ? 0.9 : 0.0);
      array.markers.push_back(arrow);
    }
    array.markers.push_back(blades);

    if (!reference_.header.frame_id.empty()) {
      visualization_msgs::Marker ref = marker(id++, visualization_msgs::Marker::ARROW, reference_.header.frame_id);
      ref.pose = reference_.pose;
      ref.scale.x = 0.35;
      ref.scale.y = ref.scale.z = 0.05;
      ref.color = rgba(0.1, 0.8, 0.2, 0.8);
      array.markers.push_back(ref);
    }
    if (trail_marker_ && trail_.size() > 1) {
      visualization_msgs::Marker line = marker(id++, visualization_msgs::Marker::LINE_STRIP, world_frame_);
      line.scale.x = 0.02;
      line.color = rgba(0.2, 0.5, 1.0, 0.8);
      for (const auto& p : trail_) line.points.push_back(p.pose.position);
      array.markers.push_back(line);
    }
    markers_pub_.publish(array);

    if (++frames_ % 3 == 0 && !trail_.empty()) {
      nav_msgs::Path path;
      path.header.frame_id = world_frame_;
      path.header.stamp = trail_.back().header.stamp;
      path.poses.assign(trail_.begin(), trail_.end());
      trail_pub_.publish(path);
    }
  }

  Airframe airframe_;
  RotorVector hover_, speeds_;
  std::string name_, body_frame_, world_frame_;
  int trail_length_ = 600;
  bool trail_marker_ = false;
  double blade_slowdown_ = 25.0;
  double radius_ = 0.1;
  std::vector<double> blade_angle_;
  std::deque<geometry_msgs::PoseStamped> trail_;
  geometry_msgs::PoseStamped reference_;
  long frames_ = 0;
  ros::Publisher markers_pub_, trail_pub_;
  ros::Subscriber odom_sub_, speeds_sub_, reference_sub_;
  ros::WallTimer timer_;
};

}  // namespace
}  // namespace quadrotor_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "visualizer");
  ros::NodeHandle nh, pnh("~");
  try {
    quadrotor_sim::Visualizer visualizer(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
