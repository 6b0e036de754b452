// Small pieces the nodes share: the package's default files, names in a
// namespace, and a log throttle on the wall clock.
#pragma once

#include <ros/package.h>
#include <ros/ros.h>

#include <string>

namespace quadrotor_sim {

/// A file of this package, by its path inside the package.
inline std::string package_file(const std::string& relative) {
  return ros::package::getPath("quadrotor_sim") + "/" + relative;
}

/// The airframe the nodes load when ~airframe is not set.
inline std::string default_airframe_path() { return package_file("config/airframes/hummingbird_x.yaml"); }

/// The node handle's namespace without the leading '/' ("" at the root).
inline std::string relative_namespace(const ros::NodeHandle& nh) {
  std::string ns = nh.getNamespace();
  while (!ns.empty() && ns.front() == '/') ns.erase(0, 1);
  return ns;
}

/// The body frame of a drone in namespace ns: base_link, or ns/base_link.
inline std::string body_frame_in(const std::string& ns) { return ns.empty() ? "base_link" : ns + "/base_link"; }

/// Rate limit on the wall clock, so that a fast simulation does not flood the log.
class WallThrottle {
 public:
  explicit WallThrottle(double period_s = 2.0) : period_(period_s) {}
  /// True at most once per period.
  bool ready() {
    const ros::WallTime now = ros::WallTime::now();
    if (!last_.isZero() && (now - last_).toSec() < period_) return false;
    last_ = now;
    return true;
  }

 private:
  double period_;
  ros::WallTime last_;
};

}  // namespace quadrotor_sim
