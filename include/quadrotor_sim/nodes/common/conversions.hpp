// Conversions between Eigen types of the core and ROS messages.
#pragma once

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Vector3.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "quadrotor_sim/core/dynamics/airframe.hpp"

namespace quadrotor_sim {

/// Any message with x, y, z fields (Vector3, Point) from an Eigen vector.
template <typename Msg>
Msg to_xyz_msg(const Eigen::Vector3d& v) {
  Msg m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

inline geometry_msgs::Vector3 to_vector3_msg(const Eigen::Vector3d& v) {
  return to_xyz_msg<geometry_msgs::Vector3>(v);
}

inline geometry_msgs::Point to_point_msg(const Eigen::Vector3d& v) {
  return to_xyz_msg<geometry_msgs::Point>(v);
}

inline geometry_msgs::Quaternion to_quaternion_msg(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

inline Eigen::Vector3d from_msg(const geometry_msgs::Vector3& m) { return {m.x, m.y, m.z}; }
inline Eigen::Vector3d from_msg(const geometry_msgs::Point& m) { return {m.x, m.y, m.z}; }
/// Not normalised: callers check the norm.
inline Eigen::Quaterniond from_msg(const geometry_msgs::Quaternion& m) {
  return Eigen::Quaterniond(m.w, m.x, m.y, m.z);
}

inline std::vector<double> to_std_vector(const RotorVector& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace quadrotor_sim
