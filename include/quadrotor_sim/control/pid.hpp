// A three-axis PID with the derivative on the measurement and a clamped,
// freezable integral (anti-windup). No ROS.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace quadrotor_sim {

struct PidGains {
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();
  Eigen::Vector3d ki = Eigen::Vector3d::Zero();
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();
  /// |ki * integral| never exceeds this, per axis (output units).
  Eigen::Vector3d integral_limit = Eigen::Vector3d::Zero();
};

class Pid3 {
 public:
  /// u = kp e + ki integral(e) - kd d(measurement)/dt.
  /// The derivative acts on the measured rate, not on the error, so a step
  /// of the setpoint gives no kick. `integrate` false freezes the integral
  /// (on the ground, or while the output saturates).
  Eigen::Vector3d update(const PidGains& g, const Eigen::Vector3d& error,
                         const Eigen::Vector3d& measurement_rate, double dt, bool integrate) {
    if (integrate && dt > 0.0) {
      integral_ += error * dt;
      for (int k = 0; k < 3; ++k) {
        if (g.ki(k) > 0.0) {
          const double max_integral = g.integral_limit(k) / g.ki(k);
          integral_(k) = std::clamp(integral_(k), -max_integral, max_integral);
        } else {
          integral_(k) = 0.0;
        }
      }
    }
    return g.kp.cwiseProduct(error) + g.ki.cwiseProduct(integral_) -
           g.kd.cwiseProduct(measurement_rate);
  }

  void reset() { integral_.setZero(); }

 private:
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
};

}  // namespace quadrotor_sim
