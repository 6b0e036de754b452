// The scene's primitives on Embree 3 (private to scene.cpp): each analytic
// solid placed in the world, its closed-form hit and nearest point
// (closed_forms.hpp), its bounds rounded outwards to float, and the user
// geometry callbacks that run the closed forms in double precision on the
// caller's double rays (see scene.cpp's head for why).
#pragma once

#include <embree3/rtcore.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "closed_forms.hpp"

namespace quadrotor_sim::scene_primitives {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using geometry::Nearest;
using geometry::SurfaceHit;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A solid placed in the world: centre c, rotation R (shape -> world).
struct Placed {
  Matrix3d R = Matrix3d::Identity();
  Vector3d c = Vector3d::Zero();
  bool aligned = true;  // R is the identity (walls, most voxels): no rotation to apply
  int shape = -1;
  Vector3d to_local(const Vector3d& p) const { return aligned ? Vector3d(p - c) : Vector3d(R.transpose() * (p - c)); }
  Vector3d to_local_direction(const Vector3d& d) const { return aligned ? d : Vector3d(R.transpose() * d); }
  Vector3d to_world_direction(const Vector3d& n) const { return aligned ? n : Vector3d(R * n); }
};

struct BoxPrim : Placed {
  Vector3d h;  // half edges
};
struct SpherePrim : Placed {
  double r = 0.0;
};
struct CylinderPrim : Placed {
  double r = 0.0, half_height = 0.0;
};
struct PlanePrim : Placed {};  // the plane z = 0 of its frame, solid below

struct Mesh {
  int shape = -1;
  std::vector<Vector3d> vertices;  // world
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

inline bool hit_of(const BoxPrim& p, const Vector3d& o, const Vector3d& d, SurfaceHit& hit) {
  return geometry::ray_box(o, d, p.h, hit);
}
inline bool hit_of(const SpherePrim& p, const Vector3d& o, const Vector3d& d, SurfaceHit& hit) {
  return geometry::ray_sphere(o, d, p.r, hit);
}
inline bool hit_of(const CylinderPrim& p, const Vector3d& o, const Vector3d& d, SurfaceHit& hit) {
  return geometry::ray_cylinder(o, d, p.r, p.half_height, hit);
}
inline bool hit_of(const PlanePrim&, const Vector3d& o, const Vector3d& d, SurfaceHit& hit) {
  return geometry::ray_plane(o, d, hit);
}
inline Nearest nearest_of(const BoxPrim& p, const Vector3d& q) { return geometry::nearest_on_box(q, p.h); }
inline Nearest nearest_of(const SpherePrim& p, const Vector3d& q) { return geometry::nearest_on_sphere(q, p.r); }
inline Nearest nearest_of(const CylinderPrim& p, const Vector3d& q) {
  return geometry::nearest_on_cylinder(q, p.r, p.half_height);
}
inline Nearest nearest_of(const PlanePrim&, const Vector3d& q) { return geometry::nearest_on_plane(q); }

// World half extents of each kind's bounding box. A box's: |R| h (Arvo,
// "Transforming axis-aligned bounding boxes", Graphics Gems, 1990).
inline Vector3d half_extents(const BoxPrim& p) { return p.R.cwiseAbs() * p.h; }
inline Vector3d half_extents(const SpherePrim& p) { return Vector3d::Constant(p.r); }
// A cylinder of axis a and half height h: |a_k| h + r sqrt(1 - a_k^2) along
// world axis k (Quilez, "Cylinder bounding box", iquilezles.org, 2016).
inline Vector3d half_extents(const CylinderPrim& p) {
  const Vector3d a = p.R.col(2);
  return (a.cwiseAbs() * p.half_height + p.r * (Vector3d::Ones() - a.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt());
}

// The float next to f towards -inf or +inf (f finite). round_down and
// round_up: the float nearest x on that side of it (x not NaN; beyond the
// floats' range, their largest or infinity).
inline float float_step(float f, bool up) {
  if (f == 0.0f) return up ? std::numeric_limits<float>::denorm_min() : -std::numeric_limits<float>::denorm_min();
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits += ((f > 0.0f) == up) ? 1 : -1;  // the magnitude grows or shrinks by one unit in the last place
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
inline float round_down(double x) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (x > kMax) return std::numeric_limits<float>::max();
  if (x < -kMax) return -std::numeric_limits<float>::infinity();
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? float_step(f, false) : f;
}
inline float round_up(double x) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (x > kMax) return std::numeric_limits<float>::infinity();
  if (x < -kMax) return -std::numeric_limits<float>::max();
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? float_step(f, true) : f;
}

// The best hit of one ray so far.
struct Best {
  double t = kInf;
  int shape = -1;
  Vector3d n = Vector3d::Zero();  // outward, world
  // Closer, or as close and of a lower shape index (so that the answer does
  // not depend on the order Embree visits the shapes in).
  bool beaten_by(double t_new, int shape_new) const {
    if (shape < 0) return t_new <= t;
    return t_new < t || (t_new == t && shape_new < shape);
  }
};

// The context of one chunk of rays: Embree's, then the rays in double and
// their best hits, indexed by the ray's id.
struct RayContext {
  RTCIntersectContext embree;
  const double* origins = nullptr;
  const double* directions = nullptr;
  Eigen::Index origin_stride = 3, direction_stride = 3;
  Best* best = nullptr;
  Vector3d origin(unsigned id) const { return Eigen::Map<const Vector3d>(origins + id * origin_stride); }
  Vector3d direction(unsigned id) const { return Eigen::Map<const Vector3d>(directions + id * direction_stride); }
};

template <typename Prim>
void bounds(const RTCBoundsFunctionArguments* args) {
  const Prim& p = static_cast<const Prim*>(args->geometryUserPtr)[args->primID];
  // Padded by a millionth (relative) and rounded outwards to float, so that
  // Embree's single-precision search never drops a surface the double
  // intersection would find.
  const Vector3d e = half_extents(p);
  const Vector3d pad = 1e-6 * (Vector3d::Ones() + p.c.cwiseAbs() + e);
  const Vector3d lo = p.c - e - pad, hi = p.c + e + pad;
  RTCBounds& b = *args->bounds_o;
  b.lower_x = round_down(lo.x()), b.lower_y = round_down(lo.y()), b.lower_z = round_down(lo.z());
  b.upper_x = round_up(hi.x()), b.upper_y = round_up(hi.y()), b.upper_z = round_up(hi.z());
}

template <typename Prim>
void intersect(const RTCIntersectFunctionNArguments* args) {
  const auto* context = reinterpret_cast<const RayContext*>(args->context);
  const Prim& p = static_cast<const Prim*>(args->geometryUserPtr)[args->primID];
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit_n = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned id = RTCRayN_id(ray, args->N, i);
    const Vector3d d = context->direction(id);
    SurfaceHit hit;
    if (!hit_of(p, p.to_local(context->origin(id)), p.to_local_direction(d), hit)) continue;
    float& tfar = RTCRayN_tfar(ray, args->N, i);
    Best& best = context->best[id];
    // Within what Embree still searches (a triangle it found may be nearer).
    if (!(hit.t <= static_cast<double>(tfar)) || !best.beaten_by(hit.t, p.shape)) continue;
    best.t = hit.t;
    best.shape = p.shape;
    best.n = p.to_world_direction(hit.n);
    tfar = round_up(hit.t);
    RTCHitN_geomID(hit_n, args->N, i) = args->geomID;
    RTCHitN_primID(hit_n, args->N, i) = args->primID;
  }
}

}  // namespace quadrotor_sim::scene_primitives
