// What every sensor's own file builds on (each sensor is one file pair and
// one line of sensor_list.hpp): its mounting and the keys every sensor has,
// what it may need of the world, the truth of a step it samples, the strict
// reading and the checks of its keys under `sensors:`, and the row its
// reading is written as. No ROS.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace quadrotor_sim {

class Scene;

/// A sensor frame's pose in the body frame (FLU): position, m, and roll,
/// pitch, yaw, rad (R_bs = Rz(yaw) Ry(pitch) Rx(roll), sensor -> body).
struct Mounting {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation() const;  ///< R_bs
};

/// What every sensor has (the keys enabled, rate, noise, mounting).
struct SensorCommon {
  bool enabled = true;
  double rate = 0.0;  ///< Hz of sim time, at most the physics rate (sampled on the step grid)
  bool noise = true;  ///< false: exact (no noise, no bias)
  Mounting mounting;
};

/// What a sensor's model may need of the world besides its own section.
struct SensorWorld {
  double origin_altitude = 0.0;  ///< m above the WGS84 ellipsoid of the world origin (sensors.gps.reference)
  double ground_height = 0.0;    ///< world z of the ground plane, m
  bool ground = true;            ///< false: no ground plane
  /// The world file's obstacles the ray sensors see besides the ground
  /// plane (the World's scene(), which outlives its vehicles); nullptr: none.
  const Scene* scene = nullptr;
};

/// A step's truth as a sensor samples it (SensorSuite::sample makes it of
/// the vehicle's state).
struct BodyTruth {
  const Eigen::Vector3d& p;      ///< position, world
  const Eigen::Quaterniond& q;   ///< attitude, body -> world
  const Eigen::Matrix3d& R;      ///< the normalised q as a matrix
  const Eigen::Vector3d& v;      ///< velocity, body
  const Eigen::Vector3d& omega;  ///< rates, body
  const Eigen::Vector3d& f;      ///< specific force, body, at the centre of mass
  const Eigen::Vector3d& alpha;  ///< angular acceleration, body
  /// A sensor's position in the world: p + R r.
  Eigen::Vector3d at(const Mounting& m) const { return p + R * m.position; }
};

/// One mapping of an airframe file's `sensors:` section at its dotted path
/// (sensors.gps, sensors.gps.horizontal, ...) as a sensor's file reads it.
/// Every key is optional; a value of the wrong type is an AirframeError
/// naming the file and the dotted key.
class SensorYaml {
 public:
  /// A number key and the field it fills.
  struct Number {
    const char* name;
    double* field;
  };

  /// `map` may be undefined (the key is not given).
  SensorYaml(YAML::Node map, std::string path, std::string source);

  /// Reads this sensor's mapping, if given. Strict: its keys are the four
  /// every sensor has (enabled, rate, noise, mounting), read into `common`,
  /// the `others`, which `read_others` reads from this mapping, and the
  /// `numbers`, read into their fields; any other key is an error naming
  /// the nearest known one.
  void read_sensor(SensorCommon& common, const std::vector<Number>& numbers, std::vector<std::string> others = {},
                   const std::function<void(const SensorYaml&)>& read_others = {}) const;

  /// The value of key `name` into `out`, if given.
  void number(const char* name, double& out) const;
  void vector3(const char* name, Eigen::Vector3d& out) const;
  void boolean(const char* name, bool& out) const;
  /// A whole number (an image's width, a lidar's channels).
  void integer(const char* name, int& out) const;
  /// A list of numbers.
  void numbers(const char* name, std::vector<double>& out) const;
  /// The mapping under key `name`, its keys checked against `known`, if given.
  std::optional<SensorYaml> mapping(const char* name, const std::vector<std::string>& known) const;
  /// The mapping under key `name`, unchecked (defined or not).
  SensorYaml child(const char* name) const;
  /// The dotted key of `name` in this mapping.
  std::string key(const std::string& name) const;
  const YAML::Node& node() const { return map_; }
  const std::string& source() const { return source_; }

 private:
  YAML::Node map_;
  std::string path_, source_;
};

/// The checks of one sensor's configuration (one read or one built in
/// code), each failure an AirframeError naming the source and the dotted key.
class SensorCheck {
 public:
  /// `path`: the sensor's dotted key (sensors.gps).
  SensorCheck(std::string path, std::string source);
  /// What every sensor checks first: rate > 0, the mounting finite.
  void common(const SensorCommon& c) const;
  void positive(double x, const std::string& name) const;
  void non_negative(double x, const std::string& name) const;
  void finite(double x, const std::string& name) const;
  void finite(const Eigen::Vector3d& v, const std::string& name) const;
  /// A range sensor's min_range >= 0 and max_range > min_range.
  void range_limits(double min_range, double max_range) const;
  [[noreturn]] void fail(const std::string& name, const std::string& what) const;
  /// The checks of the mapping `name` inside this one.
  SensorCheck inner(const std::string& name) const;
  /// The dotted key of `name`.
  std::string key(const std::string& name) const;

 private:
  std::string path_, source_;
};

/// Writes a pose and a twist as 13 numbers of a row: position, attitude
/// (qw, qx, qy, qz), velocity, angular velocity (quadrotor_sim.core's
/// STATE_COLUMNS and the noisy odometry's row).
void write_pose_twist(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const Eigen::Vector3d& v,
                      const Eigen::Vector3d& omega, double* row);

/// Writes a vector as 3 numbers of a row.
inline void write_vector3(const Eigen::Vector3d& v, double* row) {
  for (int k = 0; k < 3; ++k) row[k] = v(k);
}

}  // namespace quadrotor_sim
