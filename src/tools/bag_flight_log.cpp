#include "bag_flight_log.hpp"

#include <nav_msgs/Odometry.h>
#include <quadrotor_sim/RotorSpeeds.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace quadrotor_sim {

namespace {

struct Partial {
  std::optional<RotorVector> command, speeds;
  std::optional<nav_msgs::Odometry> odom;
  std::optional<Eigen::Vector3d> specific_force;
};

RotorVector to_rotors(const RotorSpeeds& msg, int n, const std::string& where) {
  if (static_cast<int>(msg.angular_velocities.size()) != n) {
    throw IdentificationError(where + ": " + std::to_string(msg.angular_velocities.size()) +
                              " rotor speeds in a message; the airframe has " + std::to_string(n) + " rotors");
  }
  RotorVector v(n);
  for (int i = 0; i < n; ++i) v(i) = msg.angular_velocities[i];
  return v;
}

}  // namespace

FlightLog load_flight_log_bag(const std::string& path, const std::string& ns, int rotor_count) {
  // "/NS/" (or "/"): the namespace without its leading and trailing slashes.
  const std::size_t first = ns.find_first_not_of('/'), last = ns.find_last_not_of('/');
  const std::string prefix = first == std::string::npos ? "/" : "/" + ns.substr(first, last - first + 1) + "/";
  const std::string command_topic = prefix + "command/rotor_speeds", speeds_topic = prefix + "rotor_speeds",
                    odom_topic = prefix + "odom", imu_topic = prefix + "imu";
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw IdentificationError(path + ": cannot read the bag (" + e.what() + ")");
  }
  std::map<std::int64_t, Partial> by_stamp;
  std::map<std::string, long> count;
  try {
    rosbag::View view(bag, rosbag::TopicQuery({command_topic, speeds_topic, odom_topic, imu_topic}));
    for (const rosbag::MessageInstance& m : view) {
      const std::string& topic = m.getTopic();
      const std::string where = path + ": " + topic;
      if (topic == odom_topic) {
        const auto odom = m.instantiate<nav_msgs::Odometry>();
        if (!odom) throw IdentificationError(where + ": not a nav_msgs/Odometry");
        by_stamp[odom->header.stamp.toNSec()].odom = *odom;
      } else if (topic == imu_topic) {
        const auto imu = m.instantiate<sensor_msgs::Imu>();
        if (!imu) throw IdentificationError(where + ": not a sensor_msgs/Imu");
        const auto& a = imu->linear_acceleration;
        by_stamp[imu->header.stamp.toNSec()].specific_force = Eigen::Vector3d(a.x, a.y, a.z);
      } else {
        const auto speeds = m.instantiate<RotorSpeeds>();
        if (!speeds) throw IdentificationError(where + ": not a quadrotor_sim/RotorSpeeds");
        Partial& p = by_stamp[speeds->header.stamp.toNSec()];
        (topic == command_topic ? p.command : p.speeds) = to_rotors(*speeds, rotor_count, where);
      }
      ++count[topic];
    }
  } catch (const rosbag::BagException& e) {
    throw IdentificationError(path + ": cannot read the bag (" + e.what() + ")");
  }
  for (const std::string& topic : {odom_topic, speeds_topic, command_topic}) {
    if (count[topic] == 0) throw IdentificationError(path + ": no messages on " + topic);
  }
  FlightLog log;
  for (const auto& [stamp, p] : by_stamp) {
    if (!p.odom || !p.speeds || !p.command) continue;
    FlightSample s;
    s.t = static_cast<double>(stamp) * 1e-9;
    const nav_msgs::Odometry& o = *p.odom;
    s.position = Eigen::Vector3d(o.pose.pose.position.x, o.pose.pose.position.y, o.pose.pose.position.z);
    const auto& q = o.pose.pose.orientation;
    s.attitude = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
    // nav_msgs/Odometry: the twist is in the child (body) frame.
    s.velocity = Eigen::Vector3d(o.twist.twist.linear.x, o.twist.twist.linear.y, o.twist.twist.linear.z);
    s.body_rates = Eigen::Vector3d(o.twist.twist.angular.x, o.twist.twist.angular.y, o.twist.twist.angular.z);
    s.rotor_speeds = *p.speeds;
    s.command = *p.command;
    s.has_specific_force = p.specific_force.has_value();
    if (p.specific_force) s.specific_force = *p.specific_force;
    log.samples.push_back(s);
  }
  if (log.samples.empty()) {
    throw IdentificationError(path + ": no stamp has all of " + odom_topic + ", " + speeds_topic + " and " +
                              command_topic);
  }
  return log;
}

}  // namespace quadrotor_sim
