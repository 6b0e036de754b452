// Conversions between the REP 103 frames used by quadrotor_sim (world ENU,
// body FLU) and the aerospace frames used by PX4-style tools (world NED,
// body FRD), as in seed 002 ("Body Frame FRD", "Ground Frame NED").
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace quadrotor_sim {

/// A world vector ENU -> NED, and back (the map is its own inverse):
/// (x_n, y_n, z_n) = (y_e, x_e, -z_e).
Eigen::Vector3d ned_from_enu(const Eigen::Vector3d& v_enu);
Eigen::Vector3d enu_from_ned(const Eigen::Vector3d& v_ned);

/// A body vector FLU -> FRD, and back (also its own inverse):
/// (x_f, y_f, z_f) = (x, -y, -z).
Eigen::Vector3d frd_from_flu(const Eigen::Vector3d& v_flu);
Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v_frd);

/// Attitude FLU body -> ENU world, as attitude FRD body -> NED world, and
/// back: q_ned_frd = q_ned_enu (x) q_enu_flu (x) q_flu_frd.
Eigen::Quaterniond ned_frd_from_enu_flu(const Eigen::Quaterniond& q_enu_flu);
Eigen::Quaterniond enu_flu_from_ned_frd(const Eigen::Quaterniond& q_ned_frd);

}  // namespace quadrotor_sim
