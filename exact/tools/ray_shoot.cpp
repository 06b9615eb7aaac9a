#include "exact/tools/ray_shoot.hpp"

#include "exact/core/polygon_normal.hpp"

#include <optional>
#include <stdexcept>

namespace psp {

namespace {

Point3 minus(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Rat dot(const Normal3& n, const Point3& a) { return n.dot(a); }

// The smallest t > 0 with p + t d in the closed convex polygon, if any.
// Inside means, for every edge v_i -> v_{i+1}, ((v_{i+1} - v_i) x (x - v_i)) . n >= 0
// with n the Newell normal (the vertex order turns about n), which along the
// ray is a_i + t b_i >= 0: an interval of t, cut with the polygon's plane.
std::optional<Rat> first_t(const Polygon& poly, const Point3& p, const Point3& d) {
  const auto& v = poly.vertices;
  const Normal3 n = newell_normal(poly);
  const Rat nd = dot(n, d), np = dot(n, minus(v[0], p));
  std::optional<Rat> lo, hi;  // the interval of t allowed so far (unbounded when unset)
  auto at_least = [&](const Rat& t) { if (!lo || t > *lo) lo = t; };
  auto at_most = [&](const Rat& t) { if (!hi || t < *hi) hi = t; };
  if (nd != 0) {  // the plane meets the ray at one t
    at_least(np / nd);
    at_most(np / nd);
  } else if (np != 0) {
    return std::nullopt;  // parallel to the plane, off it
  }
  for (size_t i = 0; i < v.size(); ++i) {
    const Point3 e = minus(v[(i + 1) % v.size()], v[i]);
    const Rat a = dot(n, cross(e, minus(p, v[i]))), b = dot(n, cross(e, d));
    if (b > 0) at_least(-a / b);
    else if (b < 0) at_most(-a / b);
    else if (a < 0) return std::nullopt;
  }
  if (lo && hi && *lo > *hi) return std::nullopt;
  if (hi && *hi <= 0) return std::nullopt;
  // The ray starts at t = 0, open: a segment that begins at or before p has
  // points arbitrarily close to it, and its first point beyond is t -> 0.
  return lo && *lo > 0 ? *lo : Rat(0);
}

}  // namespace

RayHit first_closed_hit(const Scene& scene, const Point3& p, const Point3& d) {
  if (d.x == 0 && d.y == 0 && d.z == 0) throw std::invalid_argument("first_closed_hit: a zero direction");
  RayHit best;
  for (size_t k = 0; k < scene.polygons.size(); ++k) {
    const auto t = first_t(scene.polygons[k], p, d);
    if (!t) continue;
    if (best.polygon < 0 || *t < best.t) {
      best = {static_cast<int>(k), *t, false};
    } else if (*t == best.t) {
      best.tie = true;
    }
  }
  return best;
}

}  // namespace psp
