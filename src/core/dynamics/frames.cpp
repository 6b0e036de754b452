#include "quadrotor_sim/core/dynamics/frames.hpp"

#include <cmath>

namespace quadrotor_sim {
namespace {

// ENU <-> NED: the rotation swapping x and y and flipping z, i.e. pi about
// the axis (1, 1, 0)/sqrt(2). FLU <-> FRD: pi about x.
const Eigen::Quaterniond& q_ned_enu() {
  static const Eigen::Quaterniond q(0.0, M_SQRT1_2, M_SQRT1_2, 0.0);
  return q;
}
const Eigen::Quaterniond& q_flu_frd() {
  static const Eigen::Quaterniond q(0.0, 1.0, 0.0, 0.0);
  return q;
}

}  // namespace

Eigen::Vector3d ned_from_enu(const Eigen::Vector3d& v_enu) {
  return {v_enu.y(), v_enu.x(), -v_enu.z()};
}
Eigen::Vector3d enu_from_ned(const Eigen::Vector3d& v_ned) {
  return ned_from_enu(v_ned);
}
Eigen::Vector3d frd_from_flu(const Eigen::Vector3d& v_flu) {
  return {v_flu.x(), -v_flu.y(), -v_flu.z()};
}
Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v_frd) {
  return frd_from_flu(v_frd);
}

Eigen::Quaterniond ned_frd_from_enu_flu(const Eigen::Quaterniond& q_enu_flu) {
  // Both fixed rotations are half-turns, so each is its own inverse.
  return (q_ned_enu() * q_enu_flu * q_flu_frd()).normalized();
}
Eigen::Quaterniond enu_flu_from_ned_frd(const Eigen::Quaterniond& q_ned_frd) {
  return (q_ned_enu() * q_ned_frd * q_flu_frd()).normalized();
}

}  // namespace quadrotor_sim
