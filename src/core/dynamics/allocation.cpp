#include "quadrotor_sim/core/dynamics/allocation.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadrotor_sim {

namespace {

/// D of D M with every row of norm 1 (1 for a zero row): A's rows are of
/// very different sizes (k_f ~ 1e-6, k_m ~ 1e-7).
Eigen::VectorXd row_normalisers(const Eigen::MatrixXd& M) {
  Eigen::VectorXd D = Eigen::VectorXd::Ones(M.rows());
  for (int row = 0; row < M.rows(); ++row) {
    const double norm = M.row(row).norm();
    if (norm > 0.0) D(row) = 1.0 / norm;
  }
  return D;
}

/// The minimum-norm right inverse A^T (A A^T)^-1 of a rank-4 A.
AllocationInverse min_norm_inverse(const AllocationMatrix& A) {
  const Eigen::Matrix4d AAt = A * A.transpose();
  return A.transpose() * AAt.inverse();
}

/// Rank of the given rows of A, each scaled to norm 1 first.
int row_rank(const AllocationMatrix& A, const std::vector<int>& rows) {
  Eigen::MatrixXd chosen(static_cast<int>(rows.size()), A.cols());
  for (int k = 0; k < static_cast<int>(rows.size()); ++k) chosen.row(k) = A.row(rows[k]);
  const Eigen::MatrixXd scaled = row_normalisers(chosen).asDiagonal() * chosen;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
  qr.setThreshold(1e-9);
  return static_cast<int>(qr.rank());
}

}  // namespace

const char* axis_name(Axis axis) {
  switch (axis) {
    case Axis::kThrust: return "thrust";
    case Axis::kRoll: return "roll";
    case Axis::kPitch: return "pitch";
    case Axis::kYaw: return "yaw";
  }
  return "?";
}

Allocation::Allocation(const Airframe& airframe) {
  const int n = airframe.rotor_count();
  assert(n > 0 && n <= kMaxRotors);
  const double k_f = airframe.thrust_coefficient;
  const double k_m = airframe.torque_coefficient;
  A_.resize(4, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& r_i = airframe.rotors[i].position;
    const double s_i = spin_sign(airframe.rotors[i].spin);
    // Thrust k_f Omega^2 along body +z (seed 001 eq. 13 "b", seed 003 F_i = b_p Omega_i^2).
    const Eigen::Vector3d F_i(0.0, 0.0, k_f);
    // Torque of that force about the centre of mass: r_i x F_i. The seeds'
    // +-l sin(alpha), +-L/sqrt(2) entries are this product for their layouts.
    const Eigen::Vector3d tau_i = r_i.cross(F_i);
    A_(0, i) = F_i.z();
    A_(1, i) = tau_i.x();
    A_(2, i) = tau_i.y();
    // Reaction torque k_m Omega^2 opposite to the spin (seed 001 eq. 13 "k",
    // seed 003 tau_i = d_p Omega_i^2, signs from s_i, not from either table).
    A_(3, i) = tau_i.z() - s_i * k_m;
  }
  A_inv_ = min_norm_inverse(A_);
}

Allocation::Allocation(const Airframe& airframe, const RotorVector& efficiency) : Allocation(airframe) {
  if (efficiency.size() != A_.cols()) {
    throw std::invalid_argument("Allocation: " + std::to_string(efficiency.size()) + " efficiencies for " +
                                std::to_string(A_.cols()) + " rotors");
  }
  for (int i = 0; i < efficiency.size(); ++i) {
    if (!(efficiency(i) >= 0.0 && efficiency(i) <= 1.0)) {
      throw std::invalid_argument("Allocation: rotor " + std::to_string(i + 1) +
                                  "'s efficiency must be in [0, 1], got " + std::to_string(efficiency(i)));
    }
  }
  // Rotor i gives eta_i of its thrust and torque: column i times eta_i.
  A_ = A_ * efficiency.asDiagonal();
  const double lo = airframe.min_speed * airframe.min_speed;
  const double hi = airframe.max_speed * airframe.max_speed;
  // A hover at a limit (within rounding) is a saturated one: no torque can
  // be added there in one direction.
  const double margin = 1e-9 * hi;
  const bool full_rank = rank() == 4;
  if (full_rank) {
    A_inv_ = min_norm_inverse(A_);
    const RotorVector hover = hover_squared_speeds(airframe);
    bool within = true;
    for (int i = 0; i < hover.size(); ++i) {
      if (efficiency(i) > 0.0) within = within && hover(i) > lo + margin && hover(i) < hi - margin;
    }
    if (within) return;
  }
  // Yaw given up, as a quadrocopter that has lost a propeller gives it up
  // to keep its thrust and attitude (Mueller and D'Andrea, "Stability and
  // control of a quadrocopter despite the complete loss of one, two, or
  // three propellers", ICRA 2014), and as PX4's control allocator
  // (ControlAllocationSequentialDesaturation) gives up yaw first when the
  // rotors saturate: thrust, roll and pitch from the minimum-norm
  // (least-squares) inverse of A's first three rows, pinv(A_3) = pinv(D A_3) D
  // with D scaling each row to norm 1; yaw through the rank-4 inverse's
  // yaw column (a pure yaw torque), which the mixer's desaturation keeps only
  // as far as the rotors allow; none below rank 4.
  yaw_given_up_ = true;
  Eigen::MatrixXd A_3 = A_.topRows<3>();
  const Eigen::VectorXd D = row_normalisers(A_3);
  A_3 = D.asDiagonal() * A_3;
  const Eigen::MatrixXd A_3_inv = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(A_3).pseudoInverse();
  const RotorVector yaw = full_rank ? RotorVector(A_inv_.col(3)) : RotorVector::Zero(A_.cols());
  A_inv_.resize(A_.cols(), 4);
  A_inv_.leftCols<3>() = A_3_inv * D.asDiagonal();
  A_inv_.col(3) = yaw;
}

int Allocation::rank() const { return row_rank(A_, {0, 1, 2, 3}); }

std::vector<Axis> Allocation::lost_axes() const {
  std::vector<int> rows = {0, 1, 2, 3};
  const int r = rank();
  std::vector<Axis> lost;
  for (const Axis axis : {Axis::kYaw, Axis::kPitch, Axis::kRoll, Axis::kThrust}) {
    if (static_cast<int>(rows.size()) == r) break;
    std::vector<int> without;
    for (int row : rows) {
      if (row != static_cast<int>(axis)) without.push_back(row);
    }
    // The others still span what all spanned: this axis depends on them.
    if (row_rank(A_, without) == r) {
      rows = without;
      lost.push_back(axis);
    }
  }
  return lost;
}

Wrench Allocation::wrench(const RotorVector& omega_squared) const {
  const Eigen::Vector4d w = A_ * omega_squared;
  return {w(0), w.tail<3>()};
}

RotorVector Allocation::squared_speeds(const Wrench& wrench) const {
  Eigen::Vector4d w;
  w << wrench.thrust, wrench.torque;
  return A_inv_ * w;
}

RotorVector Allocation::hover_squared_speeds(const Airframe& airframe) const {
  Wrench hover;
  hover.thrust = airframe.mass * airframe.gravity;
  return squared_speeds(hover);
}

RotorVector Allocation::hover_speeds(const Airframe& airframe) const {
  return hover_squared_speeds(airframe).cwiseMax(0.0).cwiseSqrt();
}

}  // namespace quadrotor_sim
