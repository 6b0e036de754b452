#include "quadrotor_sim/core/dynamics/allocation.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cassert>
#include <cmath>

namespace quadrotor_sim {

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
  const Eigen::Matrix4d AAt = A_ * A_.transpose();
  A_inv_ = A_.transpose() * AAt.inverse();
}

int Allocation::rank() const {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A_);
  // Entries are of very different sizes (k_f ~ 1e-6, k_m ~ 1e-7): scale rows.
  Eigen::MatrixXd scaled = A_;
  for (int row = 0; row < 4; ++row) {
    const double norm = scaled.row(row).norm();
    if (norm > 0.0) scaled.row(row) /= norm;
  }
  qr.compute(scaled);
  qr.setThreshold(1e-9);
  return static_cast<int>(qr.rank());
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

RotorVector Allocation::hover_speeds(const Airframe& airframe) const {
  Wrench hover;
  hover.thrust = airframe.mass * airframe.gravity;
  return squared_speeds(hover).cwiseMax(0.0).cwiseSqrt();
}

}  // namespace quadrotor_sim
