#include "quadrotor_sim/core/collisions.hpp"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace quadrotor_sim {

std::vector<std::pair<int, int>> resolve_collisions(std::vector<Simulator*>& vehicles,
                                                    const SphereCollisions& spheres) {
  assert(spheres.radius > 0.0 && spheres.restitution >= 0.0 && spheres.restitution <= 1.0);
  const double d_min = 2.0 * spheres.radius;
  const int n = static_cast<int>(vehicles.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return vehicles[a]->state().position.x() < vehicles[b]->state().position.x();
  });
  std::vector<std::pair<int, int>> touched;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      Simulator& A = *vehicles[order[a]];
      Simulator& B = *vehicles[order[b]];
      if (B.state().position.x() - A.state().position.x() >= d_min) break;  // sorted by x
      const Eigen::Vector3d delta = B.state().position - A.state().position;
      const double d = delta.norm();
      if (d >= d_min) continue;
      touched.emplace_back(std::min(order[a], order[b]), std::max(order[a], order[b]));
      // Line of centres (any direction if they coincide).
      const Eigen::Vector3d nrm = d > 1e-12 ? Eigen::Vector3d(delta / d) : Eigen::Vector3d::UnitX();
      const double m_A = A.model().airframe().mass, m_B = B.model().airframe().mass;
      State x_A = A.state(), x_B = B.state();
      // Push apart to touching, the lighter one further.
      const double overlap = d_min - d;
      x_A.position -= nrm * overlap * m_B / (m_A + m_B);
      x_B.position += nrm * overlap * m_A / (m_A + m_B);
      // Impact along the normal, in the world frame.
      Eigen::Vector3d v_A = x_A.world_velocity(), v_B = x_B.world_velocity();
      const double u_A = v_A.dot(nrm), u_B = v_B.dot(nrm);
      if (u_A > u_B) {  // approaching
        const double u_cm = (m_A * u_A + m_B * u_B) / (m_A + m_B);
        const double e = spheres.restitution;
        v_A += nrm * ((u_cm - e * (u_A - u_cm)) - u_A);
        v_B += nrm * ((u_cm - e * (u_B - u_cm)) - u_B);
        x_A.velocity = x_A.attitude.conjugate() * v_A;
        x_B.velocity = x_B.attitude.conjugate() * v_B;
      }
      A.reset(x_A, A.time());
      B.reset(x_B, B.time());
    }
  }
  return touched;
}

}  // namespace quadrotor_sim
