// Control allocation derived from rotor geometry (no ROS). The simulator and
// the controller both use this one matrix.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "quadrotor_sim/core/dynamics/airframe.hpp"

namespace quadrotor_sim {

/// Collective thrust (N, along body +z) and body torques (N m).
struct Wrench {
  double thrust = 0.0;
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// 4 x N: [T, tau_x, tau_y, tau_z]^T = A (Omega_1^2 ... Omega_N^2)^T.
using AllocationMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors>;
/// N x 4: a right inverse of A, A A_inv = I (but for the yaw row once yaw
/// is given up: Allocation::inverse).
using AllocationInverse = Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4>;

/// The rows of A: what the rotors command.
enum class Axis { kThrust = 0, kRoll = 1, kPitch = 2, kYaw = 3 };
const char* axis_name(Axis axis);

class Allocation {
 public:
  explicit Allocation(const Airframe& airframe);
  /// The allocation of the airframe with rotor i giving efficiency(i) in
  /// [0, 1] of its thrust and torque (a failed rotor: 0): A diag(eta). While
  /// the rank-4 inverse of that matrix holds the airframe's hover within the
  /// rotors' range, it is used; when it cannot (rank below 4, or the hover
  /// it asks for has a squared speed outside [min_speed^2, max_speed^2]),
  /// yaw is given up (yaw_given_up()): thrust, roll and pitch are allocated
  /// alone, and yaw only through the rank-4 inverse's yaw column, if any,
  /// for the desaturation to keep as far as the rotors allow. Throws
  /// std::invalid_argument for a count other than the rotors' or an entry
  /// outside [0, 1] (NaN among them).
  Allocation(const Airframe& airframe, const RotorVector& efficiency);

  /// Column i is what rotor i gives per (rad/s)^2:
  ///   thrust    k_f                       along body +z,
  ///   torque    r_i x (0, 0, k_f)         from its position r_i,
  ///   reaction  -s_i k_m                  about body z, s_i = +1 ccw, -1 cw.
  const AllocationMatrix& matrix() const { return A_; }

  /// Minimum-norm right inverse A^T (A A^T)^-1 (A has full row rank 4).
  /// With yaw given up, columns 0 to 2 are the minimum-norm inverse of A's
  /// thrust, roll and pitch rows alone, and A A_inv differs from I in its
  /// yaw row: the yaw those columns leave.
  const AllocationInverse& inverse() const { return A_inv_; }

  /// True when the inverse gave up yaw (see the efficiency constructor).
  bool yaw_given_up() const { return yaw_given_up_; }

  /// Wrench produced by the given squared rotor speeds.
  Wrench wrench(const RotorVector& omega_squared) const;

  /// Squared rotor speeds that produce the wrench (may be negative or out of
  /// range: the caller saturates).
  RotorVector squared_speeds(const Wrench& wrench) const;

  /// The squared speeds for thrust m g and zero torque (may be negative
  /// where a rotor cannot help: the caller saturates).
  RotorVector hover_squared_speeds(const Airframe& airframe) const;

  /// Rotor speeds (rad/s) that hold the airframe still against gravity:
  /// hover_squared_speeds, each at least 0, square-rooted.
  RotorVector hover_speeds(const Airframe& airframe) const;

  /// Rank of A; 4 means thrust and all three torques can be commanded.
  int rank() const;

  /// Below rank 4: the axes that can no longer be commanded independently
  /// of the others, as many as the rank is short, named in the order they
  /// are given up (yaw first, then pitch, roll, thrust: each is named when
  /// the rows left without it keep the rank). Empty at rank 4.
  std::vector<Axis> lost_axes() const;

 private:
  AllocationMatrix A_;
  AllocationInverse A_inv_;
  bool yaw_given_up_ = false;
};

}  // namespace quadrotor_sim
