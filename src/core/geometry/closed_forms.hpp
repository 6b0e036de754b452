// The exact ray intersections and closest points of the analytic shapes
// and of a triangle, in double precision, each in its shape's own frame.
// Private to the scene (src/core/geometry/scene.cpp), which calls them from
// Embree's callbacks: inline, so that they inline there. No ROS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace quadrotor_sim::geometry {

/// The first surface a ray o + t d (t >= 0) crosses: the entry where the
/// ray starts outside the solid (t >= 0), else the exit (t > 0). n is the
/// surface's outward normal there, in the same frame.
struct SurfaceHit {
  double t = std::numeric_limits<double>::infinity();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
};

/// The interval of t in which o + t d lies inside a solid, and the outward
/// normals of the surfaces at its two ends.
struct Interval {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  Eigen::Vector3d n0 = Eigen::Vector3d::Zero(), n1 = Eigen::Vector3d::Zero();
  bool empty() const { return !(t0 <= t1); }
  /// Intersection with another interval (Kay and Kajiya, "Ray tracing
  /// complex scenes", SIGGRAPH 1986: the latest entry and the earliest exit).
  void clip(const Interval& o) {
    if (o.t0 > t0) t0 = o.t0, n0 = o.n0;
    if (o.t1 < t1) t1 = o.t1, n1 = o.n1;
  }
  /// The first surface crossed at t >= 0 (see SurfaceHit), if any.
  bool first(SurfaceHit& hit) const {
    if (empty()) return false;
    if (t0 >= 0.0) {
      hit.t = t0, hit.n = n0;
      return true;
    }
    if (t1 > 0.0 && t1 < std::numeric_limits<double>::infinity()) {  // inside a half-space: no exit
      hit.t = t1, hit.n = n1;
      return true;
    }
    return false;
  }
};

/// The slab between two parallel planes: o_k + t d_k in [lo, hi] along
/// axis k (Kay and Kajiya 1986; the slab method of Williams, Barrus, Morley
/// and Shirley, "An efficient and robust ray-box intersection algorithm",
/// JGT 10(1), 2005: t = (plane - o_k) / d_k).
inline Interval slab(double o_k, double d_k, double lo, double hi, int k) {
  Interval s;
  if (d_k == 0.0) {
    if (o_k < lo || o_k > hi) s.t0 = 1.0, s.t1 = 0.0;  // parallel and outside: empty
    return s;
  }
  const double t_lo = (lo - o_k) / d_k, t_hi = (hi - o_k) / d_k;
  Eigen::Vector3d n_lo = Eigen::Vector3d::Zero(), n_hi = Eigen::Vector3d::Zero();
  n_lo(k) = -1.0;
  n_hi(k) = 1.0;
  if (d_k > 0.0) {
    s.t0 = t_lo, s.n0 = n_lo, s.t1 = t_hi, s.n1 = n_hi;
  } else {
    s.t0 = t_hi, s.n0 = n_hi, s.t1 = t_lo, s.n1 = n_lo;
  }
  return s;
}

/// The roots of a t^2 + 2 b t + c = 0 (a > 0) in increasing order without
/// cancellation (Press et al., "Numerical Recipes", 3rd ed., 2007, sec. 5.6:
/// q = -(b + sign(b) sqrt(b^2 - a c)), t = q / a and c / q); false if none.
/// `discriminant` is b^2 - a c, computed by the caller in its stable form.
inline bool quadratic_roots(double a, double b, double c, double discriminant, double& t0, double& t1) {
  if (discriminant < 0.0) return false;
  const double q = -(b + std::copysign(std::sqrt(discriminant), b));
  if (q == 0.0) {
    t0 = t1 = 0.0;
    return true;
  }
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

/// Ray and axis-aligned box of half edges h centred at the origin.
inline bool ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h, SurfaceHit& hit) {
  Interval inside = slab(o.x(), d.x(), -h.x(), h.x(), 0);
  inside.clip(slab(o.y(), d.y(), -h.y(), h.y(), 1));
  inside.clip(slab(o.z(), d.z(), -h.z(), h.z(), 2));
  return inside.first(hit);
}

/// Ray and sphere of radius r centred at the origin, d unit: |o + t d|^2 =
/// r^2 with b = o.d and the discriminant r^2 - |o - b d|^2, which keeps its
/// digits for far and grazing rays (Haines, Guenther and Akenine-Moeller,
/// "Precision improvements for ray/sphere intersection", Ray Tracing Gems,
/// 2019, ch. 7, eq. 7.7).
inline bool ray_sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, SurfaceHit& hit) {
  const double b = o.dot(d);
  const Eigen::Vector3d l = o - b * d;
  double t0 = 0.0, t1 = 0.0;
  if (!quadratic_roots(1.0, b, o.squaredNorm() - r * r, r * r - l.squaredNorm(), t0, t1)) return false;
  Interval inside;
  inside.t0 = t0, inside.t1 = t1;
  inside.n0 = (o + t0 * d) / r;
  inside.n1 = (o + t1 * d) / r;
  return inside.first(hit);
}

/// Ray and cylinder of radius r, axis z, from z = -half_height to
/// +half_height, centred at the origin: the interval inside the infinite
/// cylinder x^2 + y^2 <= r^2 (a quadratic in t, a = dx^2 + dy^2, b = ox dx
/// + oy dy, the discriminant as r^2 a - (ox dy - oy dx)^2, Lagrange's
/// identity, without cancellation) clipped by the slab of the caps
/// (Ericson, "Real-Time Collision Detection", 2005, sec. 5.3.7); the normal
/// is worked out for the one surface crossed only.
inline bool ray_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double half_height,
                         SurfaceHit& hit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // The caps' slab: entry t0, exit t1 (the entry's cap on the side the ray comes from).
  double t0 = -kInf, t1 = kInf;
  if (d.z() == 0.0) {
    if (std::abs(o.z()) > half_height) return false;
  } else {
    const double inv = 1.0 / d.z(), t_a = (-half_height - o.z()) * inv, t_b = (half_height - o.z()) * inv;
    t0 = std::min(t_a, t_b);
    t1 = std::max(t_a, t_b);
  }
  bool side0 = false, side1 = false;  // whether t0, t1 are on the side rather than a cap
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a == 0.0) {
    if (c > 0.0) return false;  // along the axis, outside it
  } else {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double cross = o.x() * d.y() - o.y() * d.x();
    double s0 = 0.0, s1 = 0.0;
    if (!quadratic_roots(a, b, c, r * r * a - cross * cross, s0, s1)) return false;
    if (s0 > t0) t0 = s0, side0 = true;
    if (s1 < t1) t1 = s1, side1 = true;
  }
  if (!(t0 <= t1)) return false;
  const bool at_entry = t0 >= 0.0;
  if (!at_entry && !(t1 > 0.0 && t1 < kInf)) return false;
  hit.t = at_entry ? t0 : t1;
  const bool side = at_entry ? side0 : side1;
  if (side) {
    hit.n = Eigen::Vector3d((o.x() + hit.t * d.x()) / r, (o.y() + hit.t * d.y()) / r, 0.0);
  } else {
    // The cap entered faces against the ray, the cap left faces along it.
    hit.n = Eigen::Vector3d(0.0, 0.0, at_entry == (d.z() < 0.0) ? 1.0 : -1.0);
  }
  return true;
}

/// Ray and the plane z = 0 (solid below): t = -o_z / d_z, entering from
/// above at t >= 0 or leaving from below at t > 0.
inline bool ray_plane(const Eigen::Vector3d& o, const Eigen::Vector3d& d, SurfaceHit& hit) {
  const bool entering = d.z() < 0.0 && o.z() >= 0.0, leaving = d.z() > 0.0 && o.z() < 0.0;
  if (!entering && !leaving) return false;
  hit.t = -o.z() / d.z();
  hit.n = Eigen::Vector3d::UnitZ();
  return true;
}

/// The distance along o + t d to the plane of the triangle (v0, v1, v2):
/// t = n.(v0 - o) / n.d, n = (v1 - v0) x (v2 - v0) (Moeller and Trumbore,
/// "Fast, minimum storage ray-triangle intersection", JGT 2(1), 1997,
/// whose t this is); the triangle itself was found by the caller.
inline double ray_triangle_plane(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& v0,
                                 const Eigen::Vector3d& v1, const Eigen::Vector3d& v2, Eigen::Vector3d& n) {
  const Eigen::Vector3d m = (v1 - v0).cross(v2 - v0);
  const double n_d = m.dot(d);
  n = m.normalized();
  return n_d == 0.0 ? std::numeric_limits<double>::infinity() : m.dot(v0 - o) / n_d;
}

/// The point of a surface nearest to p: the signed distance from it
/// (negative inside a solid), the outward normal there (the direction that
/// takes p out), and the point, in the shape's frame.
struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// Outside: the clamp of p to the box (Ericson 2005, sec. 5.1.4). Inside:
/// the nearest face, at depth h_k - |p_k| along the axis k where that is least.
inline Nearest nearest_on_box(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  Nearest s;
  const Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
  const Eigen::Vector3d gap = p - q;
  if (gap.squaredNorm() > 0.0) {
    s.distance = gap.norm();
    s.normal = gap / s.distance;
    s.point = q;
    return s;
  }
  Eigen::Index k = 0;
  (h - p.cwiseAbs()).minCoeff(&k);
  const double side = p(k) >= 0.0 ? 1.0 : -1.0;
  s.distance = -(h(k) - std::abs(p(k)));
  s.normal = Eigen::Vector3d::Zero();
  s.normal(k) = side;
  s.point = p;
  s.point(k) = side * h(k);
  return s;
}

/// |p| - r along p / |p| (+z from the centre itself).
inline Nearest nearest_on_sphere(const Eigen::Vector3d& p, double r) {
  Nearest s;
  const double rho = p.norm();
  s.normal = rho > 0.0 ? Eigen::Vector3d(p / rho) : Eigen::Vector3d::UnitZ();
  s.distance = rho - r;
  s.point = r * s.normal;
  return s;
}

/// A capped cylinder's signed distance (Quilez, "Distance functions",
/// iquilezles.org, sdCappedCylinder: w = (rho - r, |z| - h); outside
/// |max(w, 0)|, inside max(w_x, w_z)), with the nearest point: outside, p
/// clamped radially to r and axially to [-h, h]; inside, on the side or the
/// cap, whichever is nearer.
inline Nearest nearest_on_cylinder(const Eigen::Vector3d& p, double r, double half_height) {
  Nearest s;
  const double rho = std::hypot(p.x(), p.y());
  const Eigen::Vector2d radial = rho > 0.0 ? Eigen::Vector2d(p.x() / rho, p.y() / rho) : Eigen::Vector2d(1.0, 0.0);
  const double w_r = rho - r, w_z = std::abs(p.z()) - half_height;
  const double side = p.z() >= 0.0 ? 1.0 : -1.0;
  if (w_r <= 0.0 && w_z <= 0.0) {
    s.point = p;
    if (w_r >= w_z) {
      s.distance = w_r;
      s.normal = Eigen::Vector3d(radial.x(), radial.y(), 0.0);
      s.point.head<2>() = r * radial;
    } else {
      s.distance = w_z;
      s.normal = Eigen::Vector3d(0.0, 0.0, side);
      s.point.z() = side * half_height;
    }
    return s;
  }
  const double rho_q = std::min(rho, r);
  s.point = Eigen::Vector3d(rho_q * radial.x(), rho_q * radial.y(), std::clamp(p.z(), -half_height, half_height));
  const Eigen::Vector3d gap = p - s.point;
  s.distance = gap.norm();
  s.normal = gap / s.distance;
  return s;
}

/// The plane z = 0, solid below: distance p_z along +z.
inline Nearest nearest_on_plane(const Eigen::Vector3d& p) {
  Nearest s;
  s.distance = p.z();
  s.normal = Eigen::Vector3d::UnitZ();
  s.point = Eigen::Vector3d(p.x(), p.y(), 0.0);
  return s;
}

/// The point of triangle (a, b, c) nearest to p by its Voronoi regions
/// (Ericson 2005, sec. 5.1.5, ClosestPtPointTriangle); the distance is
/// unsigned (a mesh is a surface), the normal from the point towards p, or
/// the face's towards p's side where p lies on the triangle.
inline Nearest nearest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  Eigen::Vector3d q;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if (d1 <= 0.0 && d2 <= 0.0) {
    q = a;  // vertex region a
  } else if (d3 >= 0.0 && d4 <= d3) {
    q = b;
  } else if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    q = a + d1 / (d1 - d3) * ab;  // edge ab
  } else if (d6 >= 0.0 && d5 <= d6) {
    q = c;
  } else if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    q = a + d2 / (d2 - d6) * ac;  // edge ac
  } else if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    q = b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);  // edge bc
  } else {
    const double denom = 1.0 / (va + vb + vc);
    q = a + ab * (vb * denom) + ac * (vc * denom);  // inside the face
  }
  Nearest s;
  s.point = q;
  const Eigen::Vector3d gap = p - q;
  s.distance = gap.norm();
  if (s.distance > 0.0) {
    s.normal = gap / s.distance;
  } else {
    const Eigen::Vector3d n = ab.cross(ac).normalized();
    s.normal = n;
  }
  return s;
}

}  // namespace quadrotor_sim::geometry
