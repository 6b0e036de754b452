// The obstacles of a world file, built once for the two queries the
// sensors and the collisions ask: batches of rays, and the deepest contact
// of a sphere. Exact for the analytic shapes (box, sphere, cylinder, plane,
// octomap voxels: their closed forms in double precision), to the
// triangles for meshes. Embree 3 finds the candidates; its types stay out
// of this header. No ROS.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "quadrotor_sim/core/geometry/world_geometry.hpp"

namespace quadrotor_sim {

/// N points or directions, one per row (x, y, z), world frame.
using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// What each ray of a batch met first.
struct RayHits {
  Eigen::VectorXd distance;  ///< m along the ray; +inf: nothing within its range
  Rows3 normal;              ///< world, unit, facing the ray (d . n <= 0); zero where nothing was hit
  Eigen::VectorXi shape;     ///< index of the shape hit (Scene::shape_name), -1: none
};

/// The deepest overlap of a sphere with any shape.
struct SphereContact {
  int shape = -1;      ///< the shape, -1: the sphere touches nothing
  double depth = 0.0;  ///< m the sphere reaches into it (radius - signed distance of its centre), > 0
  Eigen::Vector3d normal =
      Eigen::Vector3d::Zero();  ///< world, unit, from the shape towards the centre: push out along it
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< world: the shape's surface point nearest the centre
};

struct SceneOptions {
  /// World z of a ground plane to include (normal +z, solid below, named
  /// "ground", the last shape), so that the rays see the airframe's ground
  /// too; none by default (the ground is the airframe's `ground` key, not
  /// the world file's).
  std::optional<double> ground_height;
  /// The widest instruction set Embree's kernels may use (Embree's
  /// `max_isa`): "sse2", "sse4.2", "avx", "avx2" or "avx512"; a CPU without
  /// it uses its own widest. "" leaves the choice to Embree (the CPU's
  /// widest). AVX2 by default: on the AVX-512 processor of the benchmarks,
  /// Embree's AVX2 kernels cast more random rays a second than its AVX-512
  /// ones (docs/benchmarks.md, "The world"; quadrotor_sim_bench --raycast
  /// measures the two side by side).
  std::string max_isa = "avx2";
};

class Scene {
 public:
  /// Builds the scene of `world` (throws ConfigError if a shape is not
  /// valid, std::runtime_error if Embree fails).
  explicit Scene(const WorldGeometry& world, SceneOptions options = {});
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Casts rays origins.row(i) + t directions.row(i), 0 <= t <= max_range(i)
  /// (+inf allowed): the first surface each crosses (where a ray starts inside
  /// a solid, the surface it leaves by). Directions must be unit (within 1e-6);
  /// throws std::invalid_argument naming the first ray with a non-finite
  /// origin or direction, a direction not unit or a range not >= 0, or on
  /// sizes that differ (max_range: N values). `out` is resized to N.
  /// Safe to call from several threads at once.
  void cast_rays(const Eigen::Ref<const Rows3>& origins, const Eigen::Ref<const Rows3>& directions,
                 const Eigen::Ref<const Eigen::VectorXd>& max_range, RayHits& out) const;
  /// The same with one range for every ray.
  void cast_rays(const Eigen::Ref<const Rows3>& origins, const Eigen::Ref<const Rows3>& directions, double max_range,
                 RayHits& out) const;

  /// The shape a sphere of `radius` (>= 0) at `centre` reaches deepest into
  /// (ties: the lower shape index): exact for the analytic shapes and
  /// voxels (solids), the nearest point of the triangles for a mesh (a
  /// surface: a centre inside a closed mesh farther than `radius` from every
  /// triangle touches nothing). Throws std::invalid_argument on a
  /// non-finite centre or a bad radius. Safe to call from several threads.
  SphereContact deepest_contact(const Eigen::Vector3d& centre, double radius) const;

  /// The world's shapes, then "ground" if options.ground_height was given.
  int shape_count() const;
  const std::string& shape_name(int index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quadrotor_sim
