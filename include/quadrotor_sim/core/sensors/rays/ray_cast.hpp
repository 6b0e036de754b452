// What the ray sensors (rangefinder, depth camera, lidar, laser scan) see:
// the first of the world file's shapes (SensorWorld::scene) and the
// airframe's ground plane z = ground_height along each ray, the nearer
// winning. The ground is intersected here rather than put in the scene, as
// the vehicles of one World may have airframes of different grounds. No ROS.
#pragma once

#include <Eigen/Core>
#include <array>

#include "quadrotor_sim/core/geometry/scene.hpp"
#include "quadrotor_sim/core/sensors/noise.hpp"
#include "quadrotor_sim/core/sensors/sensor.hpp"

namespace quadrotor_sim {

/// The distance along the ray p + s d (d unit, world) to the ground plane
/// of `w`; +inf when there is none or the ray does not go down to it.
double ground_distance(const SensorWorld& w, const Eigen::Vector3d& p, const Eigen::Vector3d& d);

/// A batch of rays from one point: reusable buffers and its cast.
class RayBatch {
 public:
  /// The distances along the rays from `origin` (world) in the unit
  /// `directions` (world, one per row) to the nearer of the scene's first
  /// shape within max_range(i) and the ground plane; +inf: neither.
  /// `distance` is resized to the rays' count; `incidence`, if given, to
  /// the cosine of each hit's angle of incidence, -d . n (0 where none).
  void cast(const SensorWorld& w, const Eigen::Vector3d& origin, const Rows3& directions,
            const Eigen::VectorXd& max_range, Eigen::VectorXd& distance, Eigen::VectorXd* incidence = nullptr);

 private:
  Rows3 origins_;
  RayHits hits_;
};

/// What the traits of a ray sensor whose reading has no fixed size (an
/// image, a scan, a cloud) share: its model made of its section and the
/// world, sampled at its mounting (measure(p, R_ws)), no delay, and no row
/// (Python's world.sensor() and the CSVs have none for it; the node
/// publishes it).
template <typename C, typename M, typename R>
struct RaySensorTraits {
  using Config = C;
  using Model = M;
  using Reading = R;
  static constexpr std::array<const char*, 0> kColumns{};
  static constexpr std::array<const char*, 0> kCsvColumns{};
  static double delay(const Config&) { return 0.0; }
  static Model make(const Config& c, const SensorWorld& w, NoiseStream stream) { return Model(c, w, stream); }
  static Reading sample(Model& m, const Config& c, const BodyTruth& b) {
    return m.measure(b.at(c.mounting), b.R * c.mounting.rotation());
  }
  static void write(const Reading&, double*) {}
};

}  // namespace quadrotor_sim
