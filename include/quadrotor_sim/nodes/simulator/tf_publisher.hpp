// /tf for many vehicles: one tf2_msgs/TFMessage that each vehicle's
// transform is written into in place (by the thread that publishes its
// odometry), sent only when someone listens. tf2_ros::TransformBroadcaster
// copies every transform, two strings each, into a message of its own and
// publishes it whether or not anyone listens, and roscpp looks the topic up
// among every publication of the process: with thousands of vehicles that
// was serial work on the simulator's thread at every odometry step.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>

#include "quadrotor_sim/nodes/common/listened_publisher.hpp"

namespace quadrotor_sim {

class TfPublisher {
 public:
  /// Advertises /tf (as tf2_ros does: a global name, 100 queued) for
  /// `transforms` vehicles; `nh`'s queue serves the subscriber count.
  void advertise(ros::NodeHandle& nh, int transforms) {
    pub_ = ListenedPublisher::advertise<tf2_msgs::TFMessage>(nh, "/tf", 100);
    all_.transforms.resize(transforms);
    one_.transforms.resize(1);
  }
  bool listened() const { return pub_.listened(); }
  /// Vehicle i's transform, filled in by its caller (one thread each).
  geometry_msgs::TransformStamped& transform(int i) { return all_.transforms[i]; }
  /// Every vehicle's transform in one message.
  void publish_all() const { pub_.publish(all_); }
  /// Vehicle i's transform alone, as transform(i) holds it.
  void publish_one(int i) {
    one_.transforms[0] = all_.transforms[i];
    pub_.publish(one_);
  }

 private:
  ListenedPublisher pub_;
  tf2_msgs::TFMessage all_, one_;
};

}  // namespace quadrotor_sim
