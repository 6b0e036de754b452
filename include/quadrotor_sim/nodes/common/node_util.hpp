// Small pieces the nodes share: the package's default files, names in a
// namespace, the refusal of a frame, and a log throttle on the wall clock.
#pragma once

#include <ros/package.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "quadrotor_sim/core/config/yaml_reader.hpp"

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

/// Why `what` ("a velocity") in `frame` is refused when only the frames
/// `accepted` are taken (an empty frame_id counts as the first): every one
/// of them, and the nearest when one is near (one edit, or a third of the
/// letters).
inline std::string frame_refusal(const std::string& what, const std::string& frame,
                                 const std::vector<std::string>& accepted) {
  std::string list;
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == accepted.size() ? " and " : ", ") + ("'" + accepted[i] + "'");
    if (i == 0) list += " (also an empty frame_id)";
  }
  const std::string near = nearest_key(frame, accepted);
  return what + " in frame '" + frame + "': the frame" + (accepted.size() == 1 ? " accepted is " : "s accepted are ") +
         list + (near.empty() ? "" : "; did you mean '" + near + "'?");
}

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
