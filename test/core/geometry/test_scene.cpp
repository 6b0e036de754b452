// The scene's two queries against the closed forms: rays at each kind of
// shape (distance to 1e-9 m, the normal), ranges and misses, meshes and
// octomaps loaded from files, the room's window, a forest against every
// tree tried by hand, and the deepest contact of a sphere.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>

#include "../../../src/core/geometry/closed_forms.hpp"
#include "geometry_test_util.hpp"
#include "quadrotor_sim/core/geometry/scene.hpp"

namespace qs = quadrotor_sim;
using Eigen::Vector3d;
using qs::test::TempFolder;
using qs::test::world_of;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

struct OneHit {
  double distance;
  Vector3d normal;
  int shape;
};

OneHit cast(const qs::Scene& scene, const Vector3d& o, const Vector3d& d, double range = 100.0) {
  qs::Rows3 origins(1, 3), directions(1, 3);
  origins.row(0) = o;
  directions.row(0) = d.normalized();
  qs::RayHits hits;
  scene.cast_rays(origins, directions, range, hits);
  return {hits.distance(0), hits.normal.row(0), hits.shape(0)};
}

qs::Shape box(const Vector3d& position, const Vector3d& size, const Vector3d& rpy = Vector3d::Zero()) {
  qs::Shape s;
  s.type = qs::ShapeType::kBox;
  s.name = "box";
  s.position = position;
  s.size = size;
  s.rotation = (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
                   .toRotationMatrix();
  return s;
}

qs::WorldGeometry world_with(std::vector<qs::Shape> shapes) {
  qs::WorldGeometry w;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    if (shapes[k].name.empty() || shapes[k].name == "box") shapes[k].name = "s" + std::to_string(k);
  }
  w.shapes = std::move(shapes);
  return w;
}

void expect_vector_near(const Vector3d& a, const Vector3d& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << "[" << a.transpose() << "] vs [" << b.transpose() << "]";
}

/// Casts one ray and expects it to meet a surface at `distance` (to 1e-9 m)
/// with `normal` (to `normal_tol`); what it met.
OneHit expect_hit(const qs::Scene& scene, const Vector3d& o, const Vector3d& d, double distance, const Vector3d& normal,
                  double normal_tol = 1e-12) {
  const OneHit h = cast(scene, o, d);
  EXPECT_NEAR(h.distance, distance, 1e-9) << "from [" << o.transpose() << "] along [" << d.transpose() << "]";
  expect_vector_near(h.normal, normal, normal_tol);
  return h;
}

}  // namespace

TEST(Scene, RayAtABoxReadsTheClosedForm) {
  // Box x in [0, 2], y in [-2, 2], z in [-3, 3].
  const qs::Scene scene(world_with({box({1, 0, 0}, {2, 4, 6})}));
  EXPECT_EQ(expect_hit(scene, {-5, 0.3, 0.2}, {1, 0, 0}, 5.0, {-1, 0, 0}).shape, 0);
  EXPECT_EQ(scene.shape_name(0), "s0");
  // Oblique, onto the top: from (-4, 0, 10) along (0.6, 0, -0.8): z = 3 at
  // t = 7 / 0.8, x = 1.25 (above the box where it passes x = 0).
  expect_hit(scene, {-4, 0, 10}, {0.06, 0, -0.08}, 7.0 / 0.8, {0, 0, 1});
  // From inside: the face it leaves by, the normal facing the ray.
  expect_hit(scene, {1.5, 0, 0}, {1, 0, 0}, 0.5, {-1, 0, 0});
}

TEST(Scene, RayAtASphereReadsTheClosedForm) {
  qs::Shape s;
  s.type = qs::ShapeType::kSphere;
  s.position = {3, -1, 2};
  s.radius = 2.0;
  const qs::Scene scene(world_with({s}));
  // Offset 0.5 from the centre line: t = 10 - sqrt(r^2 - 0.25).
  expect_hit(scene, {-7, -0.5, 2}, {1, 0, 0}, 10 - std::sqrt(3.75), Vector3d(-std::sqrt(3.75), 0.5, 0) / 2, 1e-9);
  // Far: 1 km away the distance keeps its digits.
  const OneHit far = cast(scene, Vector3d(3, -1, 2) + Vector3d(0, 0, 1000), {0, 0, -1}, 2000);
  EXPECT_NEAR(far.distance, 998.0, 1e-9);
  expect_vector_near(far.normal, {0, 0, 1}, 1e-12);
}

TEST(Scene, RayAtACylinderSideAndCaps) {
  qs::Shape c;
  c.type = qs::ShapeType::kCylinder;
  c.position = {0, 0, 2};
  c.radius = 1.0;
  c.height = 4.0;  // z from 0 to 4
  const qs::Scene scene(world_with({c}));
  // Side: x^2 + 0.6^2 = 1 at x = -0.8.
  expect_hit(scene, {-5, 0.6, 1}, {1, 0, 0}, 4.2, {-0.8, 0.6, 0});
  // Top cap, straight down.
  expect_hit(scene, {0.3, 0.2, 10}, {0, 0, -1}, 6.0, {0, 0, 1});
  // Bottom cap from below, obliquely: (0.5, 0, -1) + t (0, 0.6, 0.8) reaches z = 0 at t = 1.25, inside the disc.
  expect_hit(scene, {0.5, 0, -1}, {0, 0.6, 0.8}, 1.25, {0, 0, -1});
  // Above the top, towards it at a slant that meets the side first: from
  // (-3, 0, 4.5) along (0.8, 0, -0.6) the side x = -1 comes at t = 2.5, z = 3.
  expect_hit(scene, {-3, 0, 4.5}, {0.8, 0, -0.6}, 2.5, {-1, 0, 0});
  // Past the cap's rim: misses.
  EXPECT_EQ(cast(scene, {-5, 0, 4.01}, {1, 0, 0}).shape, -1);
  // From inside: out through the top, the bottom and the side, the normal facing the ray.
  expect_hit(scene, {0.2, 0, 2.5}, {0, 0, 1}, 1.5, {0, 0, -1});
  expect_hit(scene, {0.2, 0, 2.5}, {0, 0, -1}, 2.5, {0, 0, 1});
  expect_hit(scene, {0, 0.6, 1}, {1, 0, 0}, 0.8, {-0.8, -0.6, 0});
  // Lying along x (pitch 90 degrees), seen from above: its side at z = 2 + r.
  qs::Shape lying = c;
  lying.rotation = Eigen::AngleAxisd(kPi / 2, Vector3d::UnitY()).toRotationMatrix();
  const qs::Scene turned(world_with({lying}));
  expect_hit(turned, {1.5, 0, 10}, {0, 0, -1}, 7.0, {0, 0, 1});
  expect_hit(turned, {-10, 0.3, 2.1}, {1, 0, 0}, 8.0, {-1, 0, 0});  // onto its -x cap at x = -2
}

TEST(Scene, RayAtATiltedPlane) {
  qs::Shape p;
  p.type = qs::ShapeType::kPlane;
  p.position = {0, 0, 1};
  p.rotation = Eigen::AngleAxisd(0.4, Vector3d::UnitX()).toRotationMatrix();
  const qs::Scene scene(world_with({p}));
  const Vector3d n = p.rotation.col(2), o(2, 3, 7), d = Vector3d(0.1, -0.3, -1).normalized();
  expect_hit(scene, o, d, n.dot(p.position - o) / n.dot(d), n);  // t = n.(p0 - o) / n.d
  // From below, the normal faces the ray.
  expect_hit(scene, {0, 0, -4}, {0, 0, 1}, 5.0, -n);
  // Parallel to it: nothing.
  EXPECT_EQ(cast(scene, {0, 0, 3}, p.rotation.col(0)).shape, -1);
}

TEST(Scene, RotatedBoxIsHitWhereItsFaceIs) {
  // A cube of edge 2 at (5, 0, 0) turned 30 degrees about z (rpy): a ray
  // along +x through its centre meets its local -x face at t = 5 - 1/cos(30).
  const double yaw = kPi / 6;
  const qs::Scene scene(world_with({box({5, 0, 0}, {2, 2, 2}, {0, 0, yaw})}));
  expect_hit(scene, {0, 0, 0}, {1, 0, 0}, 5 - 1 / std::cos(yaw), {-std::cos(yaw), -std::sin(yaw), 0});
  // Pitched 90 degrees, a flat box [4, 2, 0.5] stands up: its local x is world -z.
  const qs::Scene pitched(world_with({box({0, 0, 0}, {4, 2, 0.5}, {0, kPi / 2, 0})}));
  EXPECT_NEAR(cast(pitched, {0, 0, 10}, {0, 0, -1}).distance, 8.0, 1e-9);
  EXPECT_NEAR(cast(pitched, {-10, 0, 0}, {1, 0, 0}).distance, 9.75, 1e-9);
}

TEST(Scene, MissesReadInfinityAndRangesHold) {
  const qs::Scene scene(world_with({box({1, 0, 0}, {2, 4, 6})}));
  OneHit h = cast(scene, {-5, 0, 0}, {-1, 0, 0});
  EXPECT_EQ(h.distance, kInf);
  EXPECT_EQ(h.shape, -1);
  EXPECT_EQ(h.normal, Vector3d::Zero());
  EXPECT_EQ(cast(scene, {-5, 0, 0}, {1, 0, 0}, 4.999).shape, -1);
  EXPECT_NEAR(cast(scene, {-5, 0, 0}, {1, 0, 0}, 5.0).distance, 5.0, 1e-12);
  EXPECT_EQ(cast(scene, {-5, 0, 0}, {1, 0, 0}, 0.0).shape, -1);
  EXPECT_NEAR(cast(scene, {-5, 0, 0}, {1, 0, 0}, 1e300).distance, 5.0, 1e-12);  // beyond float's range
  // Per-ray ranges, in one batch.
  qs::Rows3 o(3, 3), d(3, 3);
  o << -5, 0, 0, -5, 0, 0, -5, 0, 0;
  d << 1, 0, 0, 1, 0, 0, 1, 0, 0;
  Eigen::VectorXd range(3);
  range << 4, 6, kInf;
  qs::RayHits hits;
  scene.cast_rays(o, d, range, hits);
  EXPECT_EQ(hits.shape(0), -1);
  EXPECT_EQ(hits.distance(0), kInf);
  EXPECT_NEAR(hits.distance(1), 5.0, 1e-12);
  EXPECT_NEAR(hits.distance(2), 5.0, 1e-12);
}

TEST(Scene, NearestOfSeveralShapesWins) {
  qs::Shape s;
  s.type = qs::ShapeType::kSphere;
  s.position = {10, 0, 0};
  s.radius = 1;
  const qs::Scene scene(world_with({box({20, 0, 0}, {2, 2, 2}), s, box({5, 0, 0}, {1, 1, 1})}));
  const OneHit h = cast(scene, {0, 0, 0}, {1, 0, 0});
  EXPECT_EQ(h.shape, 2);
  EXPECT_NEAR(h.distance, 4.5, 1e-12);
  EXPECT_EQ(cast(scene, {7, 0, 0}, {1, 0, 0}).shape, 1);
  EXPECT_EQ(cast(scene, {15, 0, 0}, {1, 0, 0}).shape, 0);
}

TEST(Scene, GroundPlaneIsAnOption) {
  const qs::WorldGeometry w = world_with({box({0, 0, 5}, {1, 1, 1})});
  EXPECT_EQ(qs::Scene(w).shape_count(), 1);
  EXPECT_EQ(cast(qs::Scene(w), {3, 0, 1}, {0, 0, -1}).shape, -1);
  qs::SceneOptions options;
  options.ground_height = -0.25;
  const qs::Scene scene(w, options);
  ASSERT_EQ(scene.shape_count(), 2);
  EXPECT_EQ(scene.shape_name(1), "ground");
  const OneHit h = cast(scene, {3, 0, 1}, Vector3d(0.6, 0, -0.8));
  EXPECT_EQ(h.shape, 1);
  EXPECT_NEAR(h.distance, 1.25 / 0.8, 1e-12);
  expect_vector_near(h.normal, {0, 0, 1}, 1e-15);
  EXPECT_EQ(cast(scene, {0, 0, 1}, {0, 0, 1}).shape, 0);  // the box, above
  EXPECT_THROW(scene.shape_name(2), std::out_of_range);
}

TEST(Scene, GroundBeforeAShapeBeyondItAndTiesToTheShape) {
  // The ground is met after Embree's search, which then runs past it: a
  // shape beyond the ground along the ray must lose to it, and a shape
  // whose face lies in the ground's plane ties and wins (the lower index).
  const qs::WorldGeometry w = world_with({box({0, 0, -3}, {1, 1, 1}), box({5, 0, 0.5}, {1, 1, 1})});
  qs::SceneOptions options;
  options.ground_height = 0.0;
  const qs::Scene scene(w, options);
  const OneHit below = cast(scene, {0, 0, 2}, {0, 0, -1});  // the first box is 2.5 m below the ground
  EXPECT_EQ(below.shape, 2);
  EXPECT_EQ(below.distance, 2.0);
  const OneHit up = cast(scene, {5, 0, -1}, {0, 0, 1});  // out of the ground at z = 0, into the second box's bottom
  EXPECT_EQ(up.shape, 1);
  EXPECT_EQ(up.distance, 1.0);
  expect_vector_near(up.normal, {0, 0, -1}, 1e-15);
}

TEST(Scene, MeshFromAFileIsHitOnItsFaces) {
  TempFolder folder;
  qs::test::write_cube_models(folder);
  const qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - {type: mesh, name: crate, file: models/cube.obj, position: [10, 0, 0], scale: [1, 2, 3]}
  - {type: mesh, file: models/cube.stl, position: [0, 10, 0], rpy: [0, 0, 0.5235987755982988]}
)");
  const qs::Scene scene(w);
  // The scaled cube: x in [9, 11], y in [-2, 2], z in [-3, 3].
  EXPECT_EQ(expect_hit(scene, {0, 1.5, -2.5}, {1, 0, 0}, 9.0, {-1, 0, 0}, 1e-9).shape, 0);
  EXPECT_EQ(scene.shape_name(0), "crate");
  expect_hit(scene, {10.5, 0.3, 20}, {0, 0, -1}, 17.0, {0, 0, 1}, 1e-9);
  EXPECT_EQ(cast(scene, {0, 2.01, 0}, {1, 0, 0}).shape, -1);
  // The STL cube turned 30 degrees: as the box of the same pose.
  const Vector3d n(std::sin(kPi / 6), -std::cos(kPi / 6), 0);
  EXPECT_EQ(expect_hit(scene, {0, 5, 0}, {0, 1, 0}, 5 - 1 / std::cos(kPi / 6), n, 1e-9).shape, 1);
}

TEST(Scene, OctomapVoxelsAreHitAsBoxes) {
  TempFolder folder;
  octomap::OcTree tree = qs::test::octree_with(0.25, {{2.1f, 0.1f, 0.1f}, {2.1f, 0.1f, 0.35f}});
  ASSERT_TRUE(tree.writeBinary(folder.path("map.bt")));
  const qs::Scene scene(
      world_of(folder, "shapes:\n  - {type: octomap, name: map, file: map.bt, position: [0, 0, 1]}\n"));
  // The cells x in [2, 2.25], y in [0, 0.25], z in [1, 1.5] (moved up 1 m).
  EXPECT_EQ(expect_hit(scene, {0, 0.125, 1.125}, {1, 0, 0}, 2.0, {-1, 0, 0}).shape, 0);
  expect_hit(scene, {2.2, 0.2, 5}, {0, 0, -1}, 3.5, {0, 0, 1});
  EXPECT_EQ(cast(scene, {0, 0.125, 1.6}, {1, 0, 0}).shape, -1);
}

TEST(Scene, RoomWindowLetsARayThrough) {
  TempFolder folder;
  const qs::Scene scene(world_of(folder, R"(
shapes:
  - type: room
    size: [10, 6, 3]
    wall_thickness: 0.2
    openings: [{wall: +x, center: [0.5, 1.5], size: [1, 0.8]}]
    seed: 1
)"));
  // Through the window's centre: out of the room and on to nothing.
  EXPECT_EQ(cast(scene, {0, 0.5, 1.5}, {1, 0, 0}).shape, -1);
  EXPECT_EQ(cast(scene, {0, 0.95, 1.85}, {1, 0, 0}).shape, -1);  // near its corner
  // Beside it, below and above it: the wall's inner face at x = 5.
  for (const Vector3d& o :
       {Vector3d(0, 1.1, 1.5), Vector3d(0, -0.1, 1.5), Vector3d(0, 0.5, 1.0), Vector3d(0, 0.5, 2.0)}) {
    const OneHit h = expect_hit(scene, o, {1, 0, 0}, 5.0, {-1, 0, 0});
    EXPECT_EQ(scene.shape_name(h.shape).rfind("room0/wall+x", 0), 0u);
  }
  // The walls without openings hold.
  EXPECT_NEAR(cast(scene, {0, 0.5, 1.5}, {-1, 0, 0}).distance, 5.0, 1e-9);
  EXPECT_NEAR(cast(scene, {0, 0.5, 1.5}, {0, 1, 0}).distance, 2.5, 1e-9);
}

TEST(Scene, ShippedHallHasItsWindowOnTheWayOut) {
  qs::SceneOptions options;
  options.ground_height = 0.0;
  const qs::Scene scene(qs::load_world_geometry(std::string(QS_CONFIG_DIR) + "/worlds/indoor.yaml"), options);
  // From the origin at the window's height, along +x: out through it.
  EXPECT_EQ(cast(scene, {0, 0, 1.5}, {1, 0, 0}, 30.0).shape, -1);
  // Under it, the +x wall's inner face at x = 10; the ground below.
  const OneHit wall = cast(scene, {0, 0, 0.5}, {1, 0, 0}, 30.0);
  EXPECT_NEAR(wall.distance, 10.0, 1e-9);
  EXPECT_EQ(scene.shape_name(wall.shape).rfind("hall/wall+x", 0), 0u);
  EXPECT_EQ(scene.shape_name(cast(scene, {0, 0, 1.5}, {0, 0, -1}).shape), "ground");
  // A start at the origin is clear: nothing within 1 m of it.
  EXPECT_EQ(scene.deepest_contact({0, 0, 1.5}, 1.0).shape, -1);
}

TEST(Scene, ForestAgreesWithEveryTreeTriedInTurn) {
  TempFolder folder;
  const qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - {type: forest, area: [[-20, -20], [20, 20]], count: 400, trunk_radius: [0.1, 0.4], height: [2, 9], seed: 5}
)");
  const qs::Scene scene(w);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 4000;
  qs::Rows3 o(n, 3), d(n, 3);
  for (int i = 0; i < n; ++i) {
    o.row(i) = Vector3d(20 * u(rng), 20 * u(rng), 5 + 5 * u(rng));
    d.row(i) = Vector3d(u(rng), u(rng), 0.3 * u(rng)).normalized();
  }
  qs::RayHits hits;
  scene.cast_rays(o, d, 30.0, hits);
  int hit_count = 0;
  for (int i = 0; i < n; ++i) {
    double best = kInf;
    int best_shape = -1;
    for (std::size_t k = 0; k < w.shapes.size(); ++k) {
      const qs::Shape& s = w.shapes[k];
      qs::geometry::SurfaceHit hit;
      if (qs::geometry::ray_cylinder(s.rotation.transpose() * (Vector3d(o.row(i)) - s.position),
                                     s.rotation.transpose() * Vector3d(d.row(i)), s.radius, s.height / 2, hit) &&
          hit.t <= 30.0 && hit.t < best) {
        best = hit.t;
        best_shape = static_cast<int>(k);
      }
    }
    ASSERT_EQ(hits.shape(i), best_shape) << "ray " << i;
    if (best_shape >= 0) {
      ++hit_count;
      EXPECT_NEAR(hits.distance(i), best, 1e-12) << "ray " << i;
      EXPECT_LE(Vector3d(hits.normal.row(i)).dot(Vector3d(d.row(i))), 0.0);
      EXPECT_NEAR(hits.normal.row(i).norm(), 1.0, 1e-12);
    }
  }
  EXPECT_GT(hit_count, n / 10);
  EXPECT_LT(hit_count, n);
}

TEST(Scene, SeveralThreadsOnOneSceneAgreeWithOne) {
  const qs::Scene scene(qs::load_world_geometry(std::string(QS_CONFIG_DIR) + "/worlds/forest.yaml"));
  std::mt19937 rng(8);
  std::normal_distribution<double> g;
  const int n = 20000;
  qs::Rows3 o(n, 3), d(n, 3);
  for (int i = 0; i < n; ++i) {
    o.row(i) = Vector3d(20 + 10 * g(rng), 10 * g(rng), 2);
    d.row(i) = Vector3d(g(rng), g(rng), g(rng)).normalized();
  }
  qs::RayHits alone;
  scene.cast_rays(o, d, 30.0, alone);
  std::vector<qs::RayHits> each(3);
  std::vector<std::thread> threads;
  for (auto& h : each) threads.emplace_back([&] { scene.cast_rays(o, d, 30.0, h); });
  for (auto& t : threads) t.join();
  for (const auto& h : each) {
    EXPECT_EQ(h.shape, alone.shape);
    EXPECT_EQ(h.distance, alone.distance);
  }
  EXPECT_GT((alone.shape.array() >= 0).count(), n / 20);
}

TEST(Scene, RaysFromOnePointAsPacketsAgreeWithEachCastAlone) {
  // A batch's rays from one point go to Embree eight at a time as a packet;
  // each ray cast alone goes as a single ray. Every kind of shape, tilted
  // ones among them, per-ray ranges, and a count that leaves a tail of 5.
  TempFolder folder;
  qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - {type: forest, area: [[-15, -15], [15, 15]], count: 150, trunk_radius: [0.1, 0.4], height: [2, 9], seed: 11}
  - {type: box, position: [3, 2, 1], size: [1, 2, 0.5], rpy: [0.3, 0.2, 0.1]}
  - {type: sphere, position: [-2, 4, 2], radius: 0.8}
  - {type: cylinder, position: [1, -3, 2], radius: 0.5, height: 2, rpy: [1.1, 0, 0.4]}
)");
  qs::SceneOptions options;
  options.ground_height = 0.0;
  const qs::Scene scene(w, options);
  std::mt19937 rng(21);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 8 * 512 + 5;
  const Vector3d from(0.05, 0.1, 1.5);
  qs::Rows3 o(n, 3), d(n, 3);
  Eigen::VectorXd range(n);
  for (int i = 0; i < n; ++i) {
    o.row(i) = from;
    // Neighbours as a camera's: a slowly turning direction, some of them down to the ground.
    d.row(i) = Vector3d(std::cos(0.01 * i), std::sin(0.01 * i), 0.4 * std::sin(0.003 * i) + 0.05 * g(rng)).normalized();
    range(i) = i % 3 == 0 ? 40.0 * u(rng) : kInf;
  }
  qs::RayHits batch;
  scene.cast_rays(o, d, range, batch);
  int hit_count = 0, shapes_hit = 0;
  for (int i = 0; i < n; ++i) {
    qs::RayHits alone;
    scene.cast_rays(o.middleRows(i, 1), d.middleRows(i, 1), range.segment(i, 1), alone);
    ASSERT_EQ(batch.shape(i), alone.shape(0)) << "ray " << i;
    EXPECT_EQ(batch.distance(i), alone.distance(0)) << "ray " << i;
    EXPECT_EQ(Vector3d(batch.normal.row(i)), Vector3d(alone.normal.row(0))) << "ray " << i;
    hit_count += batch.shape(i) >= 0;
    shapes_hit += batch.shape(i) >= 0 && batch.shape(i) < static_cast<int>(w.shapes.size());
  }
  EXPECT_GT(shapes_hit, n / 4);
  EXPECT_GT(hit_count - shapes_hit, n / 20);  // the ground too
  EXPECT_LT(hit_count, n);
}

TEST(Scene, EveryKernelWidthFindsTheSameHitsBitForBit) {
  // Embree's search is in float and its kernels differ with the instruction
  // set; the hits are the closed forms' in double whichever it used, single
  // rays and packets alike. An unknown width is refused by name.
  TempFolder folder;
  const qs::WorldGeometry w = world_of(folder, R"(
shapes:
  - {type: forest, area: [[-15, -15], [15, 15]], count: 150, trunk_radius: [0.1, 0.4], height: [2, 9], seed: 5}
  - {type: box, position: [3, 2, 1], size: [1, 2, 0.5], rpy: [0.3, 0.2, 0.1]}
  - {type: sphere, position: [-2, 4, 2], radius: 0.8}
)");
  std::mt19937 rng(31);
  std::normal_distribution<double> g;
  const int n = 4096;
  qs::Rows3 o(n, 3), d(n, 3);
  for (int i = 0; i < n; ++i) {
    // The first half random rays from random points, the second from one point (packets).
    o.row(i) = i < n / 2 ? Vector3d(8 * g(rng), 8 * g(rng), 1 + std::abs(g(rng))) : Vector3d(0.05, 0.1, 1.5);
    d.row(i) = i < n / 2 ? Vector3d(g(rng), g(rng), g(rng)).normalized()
                         : Vector3d(std::cos(0.01 * i), std::sin(0.01 * i), 0.2 * std::sin(0.003 * i)).normalized();
  }
  qs::SceneOptions options;
  options.ground_height = 0.0;
  const qs::Scene chosen(w, options);
  qs::RayHits reference;
  chosen.cast_rays(o, d, 30.0, reference);
  EXPECT_GT((reference.shape.array() >= 0).count(), n / 2);
  EXPECT_GT((reference.shape.array() < 0).count(), n / 20);
  for (const char* isa : {"", "sse2", "sse4.2", "avx", "avx2", "avx512"}) {
    options.max_isa = isa;
    qs::RayHits hits;
    qs::Scene(w, options).cast_rays(o, d, 30.0, hits);
    EXPECT_EQ(hits.shape, reference.shape) << "max_isa \"" << isa << "\"";
    EXPECT_EQ(hits.distance, reference.distance) << "max_isa \"" << isa << "\"";
    EXPECT_EQ(hits.normal, reference.normal) << "max_isa \"" << isa << "\"";
  }
  options.max_isa = "avx3";
  try {
    qs::Scene bad(w, options);
    ADD_FAILURE() << "max_isa avx3 was taken";
  } catch (const qs::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("max_isa must be"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"avx3\""), std::string::npos) << e.what();
  }
}

TEST(Scene, RefusesBadRays) {
  const qs::Scene scene(world_with({box({1, 0, 0}, {2, 4, 6})}));
  qs::Rows3 o = qs::Rows3::Zero(3, 3), d(3, 3);
  d << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  qs::RayHits hits;
  const auto message = [&](const qs::Rows3& origins, const qs::Rows3& directions, const Eigen::VectorXd& range) {
    try {
      scene.cast_rays(origins, directions, range, hits);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const Eigen::VectorXd range = Eigen::VectorXd::Constant(3, 10.0);
  qs::Rows3 bad = d;
  bad(1, 1) = 2.0;
  EXPECT_NE(message(o, bad, range).find("ray 1: the direction is not a unit vector"), std::string::npos);
  bad = o;
  bad(2, 0) = std::nan("");
  EXPECT_NE(message(bad, d, range).find("ray 2: the origin is not finite"), std::string::npos);
  Eigen::VectorXd r = range;
  r(0) = -1;
  EXPECT_NE(message(o, d, r).find("ray 0: the range must be >= 0"), std::string::npos);
  EXPECT_NE(message(o, d.topRows(2), range).find("must be as many"), std::string::npos);
  EXPECT_THROW(scene.deepest_contact(Vector3d(0, kInf, 0), 1.0), std::invalid_argument);
  EXPECT_THROW(scene.deepest_contact(Vector3d::Zero(), -1.0), std::invalid_argument);
}

TEST(Scene, SpherePushedIntoABoxFace) {
  // Box x in [0, 2], y in [-2, 2], z in [-3, 3]; a sphere of radius 0.5 whose
  // centre is 0.4 above the top face reaches 0.1 m into it.
  const qs::Scene scene(world_with({box({1, 0, 0}, {2, 4, 6})}));
  qs::SphereContact c = scene.deepest_contact({1.3, 0.2, 3.4}, 0.5);
  EXPECT_EQ(c.shape, 0);
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, {0, 0, 1}, 1e-15);
  expect_vector_near(c.point, {1.3, 0.2, 3.0}, 1e-12);
  // Pushed into the -x face.
  c = scene.deepest_contact({-0.4, 1.0, 0.0}, 0.5);
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, {-1, 0, 0}, 1e-15);
  expect_vector_near(c.point, {0, 1.0, 0}, 1e-12);
  // Near an edge, outside: the distance to the edge.
  c = scene.deepest_contact({-0.3, 0, 3.4}, 0.6);
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, Vector3d(-0.6, 0, 0.8), 1e-12);
  // Centre inside: depth = radius + the depth of the centre below the nearest face.
  c = scene.deepest_contact({1.8, 0, 0}, 0.5);
  EXPECT_NEAR(c.depth, 0.7, 1e-12);
  expect_vector_near(c.normal, {1, 0, 0}, 1e-15);
  // Clear of it.
  EXPECT_EQ(scene.deepest_contact({1.3, 0.2, 3.6}, 0.5).shape, -1);
  // A rotated box: the same, in its frame.
  const qs::Scene turned(world_with({box({0, 0, 0}, {2, 2, 2}, {0, 0, kPi / 4})}));
  c = turned.deepest_contact(1.4 * Vector3d(1, 1, 0).normalized(), 0.5);  // 0.4 off its local +x face
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, Vector3d(1, 1, 0).normalized(), 1e-12);
}

TEST(Scene, DeepestOfTwoContactsWins) {
  // A cube of edge 1 on the ground (z from 0 to 1); a sphere of radius 0.5
  // beside it, low: 0.2 from its +x face, `z` above the ground.
  qs::SceneOptions options;
  options.ground_height = 0.0;
  const qs::Scene scene(world_with({box({0, 0, 0.5}, {1, 1, 1})}), options);
  qs::SphereContact c = scene.deepest_contact({0.7, 0, 0.3}, 0.5);
  EXPECT_EQ(c.shape, 0);  // 0.3 into the cube, 0.2 into the ground
  EXPECT_NEAR(c.depth, 0.3, 1e-12);
  expect_vector_near(c.normal, {1, 0, 0}, 1e-15);
  c = scene.deepest_contact({0.7, 0, 0.1}, 0.5);
  EXPECT_EQ(c.shape, 1);  // 0.4 into the ground
  EXPECT_NEAR(c.depth, 0.4, 1e-12);
  expect_vector_near(c.normal, {0, 0, 1}, 1e-15);
}

TEST(Scene, SphereContactsOfEachKind) {
  TempFolder folder;
  folder.write("cube.obj", qs::test::cube_obj());
  octomap::OcTree tree = qs::test::octree_with(0.5, {{0.25f, 0.25f, 0.25f}});
  ASSERT_TRUE(tree.writeBinary(folder.path("map.bt")));
  qs::SceneOptions options;
  options.ground_height = 0.0;
  const qs::Scene scene(world_of(folder, R"(
shapes:
  - {type: sphere, position: [0, 10, 5], radius: 1}
  - {type: cylinder, position: [10, 0, 5], radius: 0.5, height: 2}
  - {type: mesh, file: cube.obj, position: [-10, 0, 5]}
  - {type: octomap, file: map.bt, position: [0, -10, 5]}
)"),
                        options);
  // Sphere: centre 1.2 from the sphere's centre, radius 0.3: 0.1 deep.
  qs::SphereContact c = scene.deepest_contact({0, 10 + 0.96, 5 + 0.72}, 0.3);
  EXPECT_EQ(c.shape, 0);
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, {0, 0.8, 0.6}, 1e-12);
  expect_vector_near(c.point, {0, 10.8, 5.6}, 1e-12);
  // Cylinder side and cap.
  c = scene.deepest_contact({10.9, 0, 5.5}, 0.5);
  EXPECT_EQ(c.shape, 1);
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, {1, 0, 0}, 1e-15);
  c = scene.deepest_contact({10.1, 0.1, 6.3}, 0.4);
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, {0, 0, 1}, 1e-15);
  // Mesh: the cube's +x face at x = -9.
  c = scene.deepest_contact({-8.6, 0.2, 5.1}, 0.5);
  EXPECT_EQ(c.shape, 2);
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, {1, 0, 0}, 1e-12);
  expect_vector_near(c.point, {-9, 0.2, 5.1}, 1e-12);
  // A voxel: x, y, z in [0, 0.5] moved to (0, -10, 5); its top at z = 5.5.
  c = scene.deepest_contact({0.25, -9.75, 5.9}, 0.5);
  EXPECT_EQ(c.shape, 3);
  EXPECT_NEAR(c.depth, 0.1, 1e-12);
  expect_vector_near(c.normal, {0, 0, 1}, 1e-15);
  // The ground.
  c = scene.deepest_contact({3, 3, 0.2}, 0.5);
  EXPECT_EQ(c.shape, 4);
  EXPECT_NEAR(c.depth, 0.3, 1e-15);
  expect_vector_near(c.normal, {0, 0, 1}, 1e-15);
  expect_vector_near(c.point, {3, 3, 0}, 1e-15);
  // Nothing within reach; a point (radius 0) inside a solid touches it.
  EXPECT_EQ(scene.deepest_contact({20, 20, 20}, 1.0).shape, -1);
  c = scene.deepest_contact({10, 0, 5.8}, 0.0);
  EXPECT_EQ(c.shape, 1);
  EXPECT_NEAR(c.depth, 0.2, 1e-12);
}
