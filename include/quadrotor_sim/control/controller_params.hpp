// Gains and limits of the cascade controller, and their YAML file (no ROS).
#pragma once

#include <stdexcept>
#include <string>

#include "quadrotor_sim/control/pid.hpp"

namespace quadrotor_sim {

struct ControllerParams {
  Eigen::Vector3d position_p = Eigen::Vector3d::Zero();  ///< 1/s: position error -> velocity
  PidGains velocity;   ///< velocity error (m/s) -> acceleration (m/s^2)
  Eigen::Vector3d attitude_p = Eigen::Vector3d::Zero();  ///< 1/s: rotation error -> body rate
  PidGains rate;       ///< body-rate error (rad/s) -> angular acceleration (rad/s^2)
  double max_tilt = 0.0;          ///< rad, angle of the thrust from vertical
  double max_speed_xy = 0.0;      ///< m/s
  double max_speed_z = 0.0;       ///< m/s
  double max_acceleration = 0.0;  ///< m/s^2, norm of the commanded acceleration
  Eigen::Vector3d max_rate = Eigen::Vector3d::Zero();  ///< rad/s per body axis
  bool gravity_feedforward = true;  ///< add g to the commanded acceleration
};

class ControllerParamsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads config/controller.yaml-style files; every key is required and
/// checked, and an error names the file and the key.
ControllerParams load_controller_params(const std::string& path);
ControllerParams parse_controller_params(const std::string& yaml_text, const std::string& source);
void validate_controller_params(const ControllerParams& p, const std::string& source);

}  // namespace quadrotor_sim
