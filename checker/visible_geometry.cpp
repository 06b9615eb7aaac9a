#include "checker/visible_geometry.hpp"

#include "exact/core/source.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace psp::check {

namespace {

using V3 = std::array<Rat, 3>;

V3 minus(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross3(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Rat dot3(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Twice the vector area, sum of v_i x v_{i+1} (about the first vertex):
// it cannot vanish for a polygon of positive area, whatever its first
// corner, and turns counter-clockwise about the vertex order.
V3 area_normal(const Polygon& p) {
  V3 n{0, 0, 0};
  const auto& v = p.vertices;
  for (size_t i = 1; i + 1 < v.size(); ++i) {
    const V3 c = cross3(minus(v[i], v[0]), minus(v[i + 1], v[0]));
    for (int k = 0; k < 3; ++k) n[k] += c[k];
  }
  return n;
}

// Inward normals of the edges in the polygon's plane: x is in the closed
// polygon iff inward_i . (x - v_i) >= 0 for every edge (convex).
V3 inward(const V3& n, const Point3& a, const Point3& b) { return cross3(n, minus(b, a)); }

}  // namespace

bool strictly_inside_polygon(const Polygon& polygon, const Point3& x) {
  const auto& v = polygon.vertices;
  if (v.size() < 3) return false;
  const V3 n = area_normal(polygon);
  if (n[0] == 0 && n[1] == 0 && n[2] == 0) return false;
  if (dot3(n, minus(x, v[0])) != 0) return false;
  for (size_t i = 0; i < v.size(); ++i)
    if (dot3(inward(n, v[i], v[(i + 1) % v.size()]), minus(x, v[i])) <= 0) return false;
  return true;
}

bool segment_meets_polygon(const Polygon& polygon, const Point3& p, const Point3& q) {
  const auto& v = polygon.vertices;
  const V3 n = area_normal(polygon);
  const Rat hp = dot3(n, minus(p, v[0])), hq = dot3(n, minus(q, v[0]));
  if ((hp > 0 && hq > 0) || (hp < 0 && hq < 0)) return false;  // one side of the plane
  // The segment's parameters t in [lo, hi] (x = p + t (q - p)) in the
  // plane: one point when it crosses, all of it when it lies there; then
  // clipped by each edge's closed halfplane.
  Rat lo = 0, hi = 1;
  if (hp != hq) lo = hi = hp / (hp - hq);
  const V3 d = minus(q, p);
  for (size_t i = 0; i < v.size(); ++i) {
    const V3 w = inward(n, v[i], v[(i + 1) % v.size()]);
    const Rat at = dot3(w, minus(p, v[i])), rate = dot3(w, d);  // at + t rate >= 0
    if (rate == 0) {
      if (at < 0) return false;
    } else if (rate > 0) {
      lo = std::max(lo, Rat(-at / rate));
    } else {
      hi = std::min(hi, Rat(-at / rate));
    }
    if (lo > hi) return false;
  }
  return true;
}

std::optional<std::string> plane_defect(const Polygon& first, const Polygon& second, const Rat n[3], const Rat& c) {
  if (n[0] == 0 && n[1] == 0 && n[2] == 0) return "the plane's normal is zero";
  auto along = [&](const Point3& x) -> Rat { return n[0] * x.x + n[1] * x.y + n[2] * x.z; };
  bool first_flat = true, second_flat = true;
  for (const auto& x : first.vertices) {
    const Rat h = along(x);
    if (h > c) return "the occluder reaches above the plane";
    first_flat = first_flat && h == c;
  }
  for (const auto& x : second.vertices) {
    const Rat h = along(x);
    if (h < c) return "the target face reaches below the plane";
    second_flat = second_flat && h == c;
  }
  if (first_flat && second_flat) return "both polygons lie in the plane";
  return std::nullopt;
}

std::optional<Polygon> part_above_plane(const Polygon& polygon, const Rat n[3], const Rat& c) {
  // Core's exact Sutherland-Hodgman step (as beyond_source uses it): the
  // same vertex order the format spells out.
  return clip_to_halfspace(polygon, Vec3{n[0], n[1], n[2]}, c);
}

}  // namespace psp::check
