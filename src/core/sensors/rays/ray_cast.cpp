#include "quadrotor_sim/core/sensors/rays/ray_cast.hpp"

#include <algorithm>
#include <limits>

namespace quadrotor_sim {

double ground_distance(const SensorWorld& w, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  if (!w.ground || d.z() >= 0.0) return std::numeric_limits<double>::infinity();
  // The ray p + s d meets the plane z = h at s = (p_z - h) / (-d_z): at
  // height h above the ground and tilt phi, s = h / cos(phi).
  return (p.z() - w.ground_height) / -d.z();
}

void RayBatch::cast(const SensorWorld& w, const Eigen::Vector3d& origin, const Rows3& directions,
                    const Eigen::VectorXd& max_range, Eigen::VectorXd& distance, Eigen::VectorXd* incidence) {
  const Eigen::Index n = directions.rows();
  distance.resize(n);
  if (incidence != nullptr) incidence->setZero(n);
  if (w.scene != nullptr) {
    if (origins_.rows() != n) origins_.resize(n, 3);
    origins_.rowwise() = origin.transpose();
    w.scene->cast_rays(origins_, directions, max_range, hits_);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ground = ground_distance(w, origin, directions.row(i).transpose());
    const bool shape = w.scene != nullptr && hits_.distance(i) < ground;
    distance(i) = shape ? hits_.distance(i) : ground;
    if (incidence == nullptr || distance(i) == std::numeric_limits<double>::infinity()) continue;
    // The ground's normal is +z: -d . n = -d_z.
    (*incidence)(i) = shape ? -directions.row(i).dot(hits_.normal.row(i)) : -directions(i, 2);
  }
}

}  // namespace quadrotor_sim
