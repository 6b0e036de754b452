// The world file's shapes as rviz markers: a latched
// visualization_msgs/MarkerArray on `world/markers`, published once at
// start-up, in the world frame. A marker per shape (an octomap's voxels: a
// CUBE_LIST per leaf size, one for a map of one depth), namespaced by the
// shape's type ("box", "cylinder", ...), ids unique in the array.
#pragma once

#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "quadrotor_sim/core/geometry/world_geometry.hpp"

namespace quadrotor_sim {

/// The markers of every shape of `world`, in `frame`.
visualization_msgs::MarkerArray to_world_markers(const WorldGeometry& world, const std::string& frame);

/// Advertises `world/markers` in `nh`, latched, and publishes the world's
/// markers on it. Keep the publisher: a late subscriber gets the message
/// while it lives.
ros::Publisher publish_world_markers(ros::NodeHandle nh, const WorldGeometry& world, const std::string& frame);

}  // namespace quadrotor_sim
