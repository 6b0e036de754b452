// Control allocation derived from rotor geometry (no ROS). The simulator and
// the controller both use this one matrix.
#pragma once

#include <Eigen/Core>

#include "quadrotor_sim/core/dynamics/airframe.hpp"

namespace quadrotor_sim {

/// Collective thrust (N, along body +z) and body torques (N m).
struct Wrench {
  double thrust = 0.0;
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// 4 x N: [T, tau_x, tau_y, tau_z]^T = A (Omega_1^2 ... Omega_N^2)^T.
using AllocationMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors>;
/// N x 4: a right inverse of A, A A_inv = I.
using AllocationInverse = Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4>;

class Allocation {
 public:
  explicit Allocation(const Airframe& airframe);

  /// Column i is what rotor i gives per (rad/s)^2:
  ///   thrust    k_f                       along body +z,
  ///   torque    r_i x (0, 0, k_f)         from its position r_i,
  ///   reaction  -s_i k_m                  about body z, s_i = +1 ccw, -1 cw.
  const AllocationMatrix& matrix() const { return A_; }

  /// Minimum-norm right inverse A^T (A A^T)^-1 (A has full row rank 4).
  const AllocationInverse& inverse() const { return A_inv_; }

  /// Wrench produced by the given squared rotor speeds.
  Wrench wrench(const RotorVector& omega_squared) const;

  /// Squared rotor speeds that produce the wrench (may be negative or out of
  /// range: the caller saturates).
  RotorVector squared_speeds(const Wrench& wrench) const;

  /// Rotor speeds (rad/s) that hold the airframe still against gravity:
  /// the squared speeds for thrust m g and zero torque.
  RotorVector hover_speeds(const Airframe& airframe) const;

  /// Rank of A; 4 means thrust and all three torques can be commanded.
  int rank() const;

 private:
  AllocationMatrix A_;
  AllocationInverse A_inv_;
};

}  // namespace quadrotor_sim
