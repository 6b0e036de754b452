// Identification of an airframe's rotor and aerodynamic coefficients from a
// flight log, by linear least squares on the model's own equations
// (model.cpp, aerodynamics.cpp), and the replay of a log open-loop on a
// model. No ROS (docs: README "Identification from a flight log").
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadrotor_sim/core/dynamics/airframe.hpp"

namespace quadrotor_sim {

/// One sample of a flight log. The command is the one that acts from t until
/// the next sample (the simulator's lockstep stamps and the offline runner's
/// cmd columns both mean this).
struct FlightSample {
  double t = 0.0;                                              ///< s
  RotorVector command;                                         ///< Omega_cmd, rad/s
  RotorVector rotor_speeds;                                    ///< Omega, rad/s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          ///< world ENU, m
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< body -> world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< body FLU, m/s
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();        ///< body, rad/s
  bool has_specific_force = false;                             ///< an IMU reading at t
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();    ///< accelerometer, body, m/s^2
};

/// Samples in increasing time.
struct FlightLog {
  std::vector<FlightSample> samples;
};

/// A log or an option that cannot be used; what() says which and why.
class IdentificationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the offline runner's CSV (t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,u,v,w,
/// p,q,r,rotor1..N,cmd1..N) for an airframe of `rotor_count` rotors.
FlightLog load_flight_log_csv(const std::string& path, int rotor_count);

struct IdentifyOptions {
  /// A coefficient is excited when its standard error is at most this
  /// fraction of its estimate (and the estimate is positive); otherwise it
  /// keeps the prior's value.
  double max_relative_error = 0.01;
  /// Half width (samples) and degree of the local polynomial fit that
  /// differentiates the body velocity when the log has no IMU.
  int derivative_half_window = 3;
  int derivative_degree = 2;
  /// Samples this close to the ground plane or below it are left out of the
  /// force and torque fits (ground contact), m.
  double min_height = 0.2;
  /// Sample intervals per row of the torque fit (the rates' change over
  /// them against the torque's integral).
  int torque_window = 5;
};

/// One fitted coefficient.
struct Estimate {
  std::string name;  ///< as the README's table names it, e.g. "k_f"
  std::string key;   ///< the airframe key, e.g. "rotors.thrust_coefficient"
  std::string unit;
  double prior = 0.0;
  double value = 0.0;           ///< least-squares estimate
  double standard_error = 0.0;  ///< sqrt of the diagonal of sigma^2 (A^T A)^-1
  bool excited = false;         ///< used in the fitted airframe
  double relative_error() const;
};

struct Identification {
  Airframe airframe;               ///< the prior with every excited coefficient replaced
  std::vector<Estimate> estimates;
  int motor_rows = 0, force_rows = 0, torque_rows = 0;
  bool force_from_imu = false;     ///< specific force from the IMU (else from d/dt of the velocity)
  const Estimate& estimate(const std::string& name) const;
};

/// Fits k_f, k_m, the spin-up and spin-down time constants, rotor drag
/// (k_dx, k_dy, k_z), translational lift k_h, parasitic drag (c_Dx, c_Dy,
/// c_Dz) and flapping k_flap to the log; mass, inertia, geometry, J_r, the
/// per-axis drag and the ground-effect radius come from `prior`. Assumes no
/// wind and healthy rotors. Throws IdentificationError for a log too short
/// or not matching the airframe.
Identification identify(const FlightLog& log, const Airframe& prior, const IdentifyOptions& options = {});

struct ReplayError {
  int windows = 0;
  int samples = 0;
  double rms_position = 0.0;  ///< m
  double rms_attitude = 0.0;  ///< rad, the angle between logged and replayed attitude
  double max_position = 0.0;  ///< m
};

/// Flies `airframe` open-loop on the log's commands over consecutive windows
/// of `window` s, each started from the log's state at its first sample, and
/// compares position and attitude with the log at every sample.
ReplayError replay(const FlightLog& log, const Airframe& airframe, double window);

/// The fitted airframe as YAML with the airframe files' keys (load_airframe
/// reads it back), each fitted value's standard error in a comment.
std::string airframe_yaml(const Identification& fit);

}  // namespace quadrotor_sim
