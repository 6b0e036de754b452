// The scene on Embree 3: one user geometry per analytic kind (boxes, with
// the octomap voxels among them; spheres; cylinders) whose callbacks run the
// closed forms of closed_forms.hpp in double precision on the caller's
// double rays, and one triangle geometry per mesh. Planes are infinite, so
// they stay outside the BVH: each ray meets them after its search.
//
// Embree carries rays in single precision. The double origin and direction
// of each ray reach the callbacks through the ray's id and the intersect
// context; the best double hit of each ray is kept there, and Embree's
// float tfar is only the bound of its search (rounded up, so that it never
// cuts off a closer hit). A triangle that Embree reports is measured again
// in double against its plane.
#include "quadrotor_sim/core/geometry/scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "closed_forms.hpp"
#include "scene_primitives.hpp"
#include "quadrotor_sim/core/config/config_error.hpp"

namespace quadrotor_sim {
namespace {

using namespace scene_primitives;  // NOLINT: the primitives are this file's
constexpr unsigned kInvalid = RTC_INVALID_GEOMETRY_ID;

struct SceneData;

// The deepest contact of one sphere so far.
struct SphereQuery {
  const SceneData* scene = nullptr;
  Vector3d centre = Vector3d::Zero();
  double radius = 0.0;
  SphereContact best;
  void offer(const Nearest& s, int shape, const Placed* frame) {
    const double depth = radius - s.distance;
    if (!(depth > 0.0)) return;
    if (best.shape >= 0 && !(depth > best.depth || (depth == best.depth && shape < best.shape))) return;
    best.shape = shape;
    best.depth = depth;
    best.normal = frame ? frame->to_world_direction(s.normal) : s.normal;
    best.point = frame ? Vector3d(frame->c + frame->to_world_direction(s.point)) : s.point;
  }
  template <typename Prim>
  void offer(const Prim& p) {
    offer(nearest_of(p, p.to_local(centre)), p.shape, &p);
  }
};

enum class Kind { kBoxes, kSpheres, kCylinders, kMesh };

struct Geometry {
  Kind kind = Kind::kMesh;
  int mesh = -1;  // kMesh: index into meshes
};

struct SceneData {
  std::vector<BoxPrim> boxes;
  std::vector<SpherePrim> spheres;
  std::vector<CylinderPrim> cylinders;
  std::vector<PlanePrim> planes;
  std::vector<Mesh> meshes;
  std::vector<Geometry> geometries;  // by Embree's geometry id
  std::vector<std::string> names;
};

bool point_query(RTCPointQueryFunctionArguments* args) {
  auto* query = static_cast<SphereQuery*>(args->userPtr);
  const SceneData& s = *query->scene;
  const Geometry& g = s.geometries[args->geomID];
  switch (g.kind) {
    case Kind::kBoxes:
      query->offer(s.boxes[args->primID]);
      break;
    case Kind::kSpheres:
      query->offer(s.spheres[args->primID]);
      break;
    case Kind::kCylinders:
      query->offer(s.cylinders[args->primID]);
      break;
    case Kind::kMesh: {
      const Mesh& m = s.meshes[g.mesh];
      const auto& t = m.triangles[args->primID];
      query->offer(geometry::nearest_on_triangle(query->centre, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]),
                   m.shape, nullptr);
      break;
    }
  }
  return false;  // the query's radius stays: the deepest, not the nearest, is sought
}

void report_error(void* user, RTCError, const char* message) {
  auto* last = static_cast<std::string*>(user);
  if (last->empty()) *last = message ? message : "unknown error";
}

// A new primitive of `prims` in the frame of shape `index`.
template <typename Prim>
Prim& add(std::vector<Prim>& prims, const Shape& s, int index) {
  Prim& p = prims.emplace_back();
  p.R = s.rotation;
  p.c = s.position;
  p.aligned = s.rotation == Matrix3d::Identity();
  p.shape = index;
  return p;
}

// Rays a packet holds (Embree's RTCRayHit8).
constexpr unsigned kPacket = 8;

// Whether the kPacket rays from `r` on start at one point (as Embree has them).
bool same_origin(const RTCRayHit* r) {
  for (unsigned j = 1; j < kPacket; ++j) {
    if (r[j].ray.org_x != r[0].ray.org_x || r[j].ray.org_y != r[0].ray.org_y || r[j].ray.org_z != r[0].ray.org_z) {
      return false;
    }
  }
  return true;
}

// The kPacket rays from `r` on as one packet: rtcIntersect8 on their copy in
// Embree's packet layout, then what it found (tfar, the hit's ids) copied back.
void intersect_packet(RTCScene scene, RTCIntersectContext& context, RTCRayHit* r) {
  alignas(32) RTCRayHit8 p;
  alignas(32) int valid[kPacket];
  for (unsigned j = 0; j < kPacket; ++j) {
    const RTCRay& ray = r[j].ray;
    valid[j] = -1;
    p.ray.org_x[j] = ray.org_x, p.ray.org_y[j] = ray.org_y, p.ray.org_z[j] = ray.org_z;
    p.ray.dir_x[j] = ray.dir_x, p.ray.dir_y[j] = ray.dir_y, p.ray.dir_z[j] = ray.dir_z;
    p.ray.tnear[j] = ray.tnear, p.ray.tfar[j] = ray.tfar, p.ray.time[j] = ray.time;
    p.ray.mask[j] = ray.mask, p.ray.id[j] = ray.id, p.ray.flags[j] = ray.flags;
    p.hit.geomID[j] = r[j].hit.geomID, p.hit.primID[j] = r[j].hit.primID, p.hit.instID[0][j] = r[j].hit.instID[0];
  }
  rtcIntersect8(valid, scene, &context, &p);
  for (unsigned j = 0; j < kPacket; ++j) {
    r[j].ray.tfar = p.ray.tfar[j];
    r[j].hit.geomID = p.hit.geomID[j];
    r[j].hit.primID = p.hit.primID[j];
  }
}

}  // namespace

struct Scene::Impl : SceneData {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::string error;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void check(const char* what) {
    if (device && rtcGetDeviceError(device) != RTC_ERROR_NONE && error.empty()) error = "error";
    if (!error.empty()) throw std::runtime_error(std::string("Scene: Embree failed to ") + what + ": " + error);
  }

  template <typename Prim>
  void add_user_geometry(std::vector<Prim>& prims, Kind kind) {
    if (prims.empty()) return;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(prims.size()));
    rtcSetGeometryUserData(g, prims.data());
    rtcSetGeometryBoundsFunction(g, bounds<Prim>, nullptr);
    rtcSetGeometryIntersectFunction(g, intersect<Prim>);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    if (geometries.size() <= id) geometries.resize(id + 1);
    geometries[id] = {kind, -1};
  }

  void add_mesh(std::size_t index) {
    const Mesh& m = meshes[index];
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.vertices.size()));
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), m.triangles.size()));
    check("allocate a mesh's buffers");
    for (std::size_t k = 0; k < m.vertices.size(); ++k) {
      for (int j = 0; j < 3; ++j) v[3 * k + j] = static_cast<float>(m.vertices[k](j));
    }
    for (std::size_t k = 0; k < m.triangles.size(); ++k) {
      for (int j = 0; j < 3; ++j) t[3 * k + j] = m.triangles[k][j];
    }
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    if (geometries.size() <= id) geometries.resize(id + 1);
    geometries[id] = {Kind::kMesh, static_cast<int>(index)};
  }
};

Scene::Scene(const WorldGeometry& world, SceneOptions options) : impl_(std::make_unique<Impl>()) {
  validate_world_geometry(world, "Scene");
  if (options.ground_height && !std::isfinite(*options.ground_height)) {
    throw ConfigError("Scene: the ground height must be finite");
  }
  constexpr std::array<const char*, 6> kIsas = {"", "sse2", "sse4.2", "avx", "avx2", "avx512"};
  if (std::find(kIsas.begin(), kIsas.end(), options.max_isa) == kIsas.end()) {
    throw ConfigError("Scene: max_isa must be \"sse2\", \"sse4.2\", \"avx\", \"avx2\", \"avx512\" or \"\", got \"" +
                      options.max_isa + "\"");
  }
  Impl& s = *impl_;
  for (std::size_t i = 0; i < world.shapes.size(); ++i) {
    const Shape& shape = world.shapes[i];
    const int index = static_cast<int>(i);
    s.names.push_back(shape.name);
    switch (shape.type) {
      case ShapeType::kBox:
        add(s.boxes, shape, index).h = shape.size / 2;
        break;
      case ShapeType::kSphere:
        add(s.spheres, shape, index).r = shape.radius;
        break;
      case ShapeType::kCylinder: {
        CylinderPrim& c = add(s.cylinders, shape, index);
        c.r = shape.radius;
        c.half_height = shape.height / 2;
        break;
      }
      case ShapeType::kPlane:
        add(s.planes, shape, index);
        break;
      case ShapeType::kMesh: {
        Mesh m;
        m.shape = index;
        for (const Vector3d& v : shape.vertices) m.vertices.push_back(shape.position + shape.rotation * v);
        m.triangles = shape.triangles;
        s.meshes.push_back(std::move(m));
        break;
      }
      case ShapeType::kVoxels:
        for (const Voxel& v : shape.voxels) {
          BoxPrim& b = add(s.boxes, shape, index);
          b.c = shape.position + shape.rotation * v.centre;
          b.h = Vector3d::Constant(v.size / 2);
        }
        break;
    }
  }
  if (options.ground_height) {
    PlanePrim ground;
    ground.c = Vector3d(0.0, 0.0, *options.ground_height);
    ground.shape = static_cast<int>(s.names.size());
    s.names.push_back("ground");
    s.planes.push_back(ground);
  }

  // Embree starts no threads of its own: the scene is built on this one,
  // and the queries run on the callers'. Its kernels are capped at
  // options.max_isa: on the benchmarks' AVX-512 processor its AVX2 kernels
  // cast more random rays a CPU second than its AVX-512 ones
  // (core_raycast_isa_ratio, docs/benchmarks.md "The world: the forest").
  // The hits are the same whichever kernels ran
  // (test/core/geometry/test_scene.cpp).
  std::string config = "threads=1";
  if (!options.max_isa.empty()) config += ",max_isa=" + options.max_isa;
  s.device = rtcNewDevice(config.c_str());
  if (!s.device) throw std::runtime_error("Scene: Embree could not create a device");
  rtcSetDeviceErrorFunction(s.device, report_error, &s.error);
  s.scene = rtcNewScene(s.device);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);
  s.add_user_geometry(s.boxes, Kind::kBoxes);
  s.add_user_geometry(s.spheres, Kind::kSpheres);
  s.add_user_geometry(s.cylinders, Kind::kCylinders);
  for (std::size_t m = 0; m < s.meshes.size(); ++m) s.add_mesh(m);
  rtcCommitScene(s.scene);
  s.check("build the scene");
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

int Scene::shape_count() const { return static_cast<int>(impl_->names.size()); }

const std::string& Scene::shape_name(int index) const {
  if (index < 0 || index >= shape_count()) {
    throw std::out_of_range("Scene: no shape " + std::to_string(index) + " (" + std::to_string(shape_count()) +
                            " shapes)");
  }
  return impl_->names[index];
}

void Scene::cast_rays(const Eigen::Ref<const Rows3>& origins, const Eigen::Ref<const Rows3>& directions,
                      double max_range, RayHits& out) const {
  cast_rays(origins, directions, Eigen::VectorXd::Constant(origins.rows(), max_range), out);
}

void Scene::cast_rays(const Eigen::Ref<const Rows3>& origins, const Eigen::Ref<const Rows3>& directions,
                      const Eigen::Ref<const Eigen::VectorXd>& max_range, RayHits& out) const {
  const Eigen::Index n = origins.rows();
  if (directions.rows() != n || max_range.size() != n) {
    throw std::invalid_argument("Scene::cast_rays: " + std::to_string(n) + " origins, " +
                                std::to_string(directions.rows()) + " directions and " +
                                std::to_string(max_range.size()) + " ranges: they must be as many");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto ray = [&](const std::string& why) {
      return std::invalid_argument("Scene::cast_rays: ray " + std::to_string(i) + ": " + why);
    };
    if (!origins.row(i).allFinite()) throw ray("the origin is not finite");
    if (!directions.row(i).allFinite()) throw ray("the direction is not finite");
    if (!(std::abs(directions.row(i).squaredNorm() - 1.0) <= 2e-6)) {  // |d| within 1e-6 of 1
      throw ray("the direction is not a unit vector (norm " + std::to_string(directions.row(i).norm()) + ")");
    }
    if (!(max_range(i) >= 0.0)) throw ray("the range must be >= 0, got " + std::to_string(max_range(i)));
  }
  out.distance.resize(n);
  out.normal.resize(n, 3);
  out.shape.resize(n);

  const Impl& s = *impl_;
  constexpr Eigen::Index kChunk = 256;
  std::array<RTCRayHit, kChunk> rays;
  std::array<Best, kChunk> best;
  RayContext context;
  rtcInitIntersectContext(&context.embree);
  context.origin_stride = origins.outerStride();
  context.direction_stride = directions.outerStride();
  context.best = best.data();
  for (Eigen::Index first = 0; first < n; first += kChunk) {
    const auto m = static_cast<unsigned>(std::min(kChunk, n - first));
    context.origins = origins.data() + first * origins.outerStride();
    context.directions = directions.data() + first * directions.outerStride();
    for (unsigned k = 0; k < m; ++k) {
      const Vector3d o = context.origin(k), d = context.direction(k);
      Best& b = best[k];
      b = Best();
      b.t = max_range(first + k);
      RTCRay& r = rays[k].ray;
      r.org_x = static_cast<float>(o.x()), r.org_y = static_cast<float>(o.y()), r.org_z = static_cast<float>(o.z());
      r.dir_x = static_cast<float>(d.x()), r.dir_y = static_cast<float>(d.y()), r.dir_z = static_cast<float>(d.z());
      r.tnear = 0.0f;
      r.tfar = round_up(b.t);
      r.time = 0.0f;
      r.mask = ~0u;
      r.id = k;
      r.flags = 0;
      rays[k].hit.geomID = kInvalid;
      rays[k].hit.primID = kInvalid;
      rays[k].hit.instID[0] = kInvalid;
    }
    // Eight rays from one point (a camera's or a lidar's neighbours: they
    // visit much the same nodes) as one packet, any others one at a time:
    // on the depth camera's rays in the forest (quadrotor_sim_world_bench
    // depth) the packets give more frames than single rays, and packets of
    // 16 no more than of 8; on random rays (quadrotor_sim_bench --raycast)
    // single rays are faster than packets and than rtcIntersect1M's stream,
    // as measured when this was chosen. The hits are the same either way: the bounds are padded beyond Embree's
    // float error, and the callbacks keep each ray's best in double.
    for (unsigned k = 0; k < m;) {
      if (k + kPacket <= m && same_origin(&rays[k])) {
        intersect_packet(s.scene, context.embree, &rays[k]);
        k += kPacket;
      } else {
        rtcIntersect1(s.scene, &context.embree, &rays[k++]);
      }
    }
    for (unsigned k = 0; k < m; ++k) {
      Best& b = best[k];
      // The planes after Embree's search rather than as the bound of it:
      // the same nearest hit (Best keeps the nearest, ties to the lower
      // shape, whatever the order), and on random rays in the forest with
      // the ground (bench/core_bench.cpp --raycast) faster than cutting the
      // search at each ray's ground hit, measured in turns.
      const Vector3d o = context.origin(k), d = context.direction(k);
      for (const PlanePrim& p : s.planes) {
        SurfaceHit hit;
        if (hit_of(p, p.to_local(o), p.to_local_direction(d), hit) && b.beaten_by(hit.t, p.shape)) {
          b.t = hit.t;
          b.shape = p.shape;
          b.n = p.to_world_direction(hit.n);
        }
      }
      const RTCHit& h = rays[k].hit;
      if (h.geomID != kInvalid && s.geometries[h.geomID].kind == Kind::kMesh) {
        // Embree's triangle, measured again in double against its plane.
        const Mesh& mesh = s.meshes[s.geometries[h.geomID].mesh];
        const auto& tri = mesh.triangles[h.primID];
        Vector3d normal;
        double t = geometry::ray_triangle_plane(context.origin(k), context.direction(k), mesh.vertices[tri[0]],
                                                mesh.vertices[tri[1]], mesh.vertices[tri[2]], normal);
        if (!(t >= 0.0 && t < kInf)) t = rays[k].ray.tfar;
        if (t <= max_range(first + k) && b.beaten_by(t, mesh.shape)) {
          b.t = t;
          b.shape = mesh.shape;
          b.n = normal;
        }
      }
      const Eigen::Index i = first + k;
      out.shape(i) = b.shape;
      if (b.shape < 0) {
        out.distance(i) = kInf;
        out.normal.row(i).setZero();
      } else {
        out.distance(i) = b.t;
        const Vector3d d = context.direction(k);
        out.normal.row(i) = b.n.dot(d) > 0.0 ? Vector3d(-b.n) : b.n;  // unit: each closed form's is
      }
    }
  }
}

SphereContact Scene::deepest_contact(const Eigen::Vector3d& centre, double radius) const {
  if (!centre.allFinite()) throw std::invalid_argument("Scene::deepest_contact: the centre is not finite");
  if (!(radius >= 0.0 && radius < kInf)) {
    throw std::invalid_argument("Scene::deepest_contact: the radius must be finite and >= 0, got " +
                                std::to_string(radius));
  }
  const Impl& s = *impl_;
  SphereQuery query;
  query.scene = &s;
  query.centre = centre;
  query.radius = radius;
  for (const PlanePrim& p : s.planes) query.offer(p);
  if (s.scene) {
    alignas(16) RTCPointQuery q;
    q.x = static_cast<float>(centre.x()), q.y = static_cast<float>(centre.y()), q.z = static_cast<float>(centre.z());
    q.time = 0.0f;
    // Wide enough for the centre's rounding to float.
    q.radius = round_up(radius + 1e-6 * (1.0 + centre.cwiseAbs().maxCoeff()));
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(s.scene, &q, &context, point_query, &query);
  }
  return query.best;
}

}  // namespace quadrotor_sim
