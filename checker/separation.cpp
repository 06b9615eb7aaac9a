#include "checker/separation.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace psp::check {

namespace {

Rat along(const Rat n[3], const Point3& p) { return n[0] * p.x + n[1] * p.y + n[2] * p.z; }

}  // namespace

std::optional<std::string> separation_defect(const Polygon& first, const Polygon& second, const Rat n[3]) {
  if (n[0] == 0 && n[1] == 0 && n[2] == 0) return "the normal is zero";
  auto range = [&](const Polygon& p) {
    Rat lo = along(n, p.vertices[0]), hi = lo;
    for (const auto& v : p.vertices) lo = std::min(lo, along(n, v)), hi = std::max(hi, along(n, v));
    return std::make_pair(lo, hi);
  };
  const auto [amin, amax] = range(first);
  const auto [bmin, bmax] = range(second);
  if (amax > bmin) return "the first polygon reaches above the second along the normal";
  // Touching (amax = bmin) is fine while one polygon leaves the common plane:
  // its relative interior is then strictly on its side.
  if (amax == bmin && amin == amax && bmin == bmax) return "both polygons lie in the separating plane";
  return std::nullopt;
}

// The checker's own test, deliberately not the solver's (which uses Newell's
// normal): find a corner that spans a plane -- the first vertex, the first
// vertex different from it, the first vertex off their line, scanning both
// polygons -- so no choice of vertex order can make the normal vanish; then
// every vertex must lie on that plane. With no such corner at all the
// vertices are collinear, which no accepted polygon is; it counts as not
// in one plane, so the checker then demands a separator fact.
bool in_one_plane(const Polygon& a, const Polygon& b) {
  std::vector<const Point3*> all;
  for (const auto& x : a.vertices) all.push_back(&x);
  for (const auto& x : b.vertices) all.push_back(&x);
  const Point3& o = *all[0];
  auto diff = [&](const Point3& p) { return std::array<Rat, 3>{p.x - o.x, p.y - o.y, p.z - o.z}; };
  size_t i = 1;
  while (i < all.size() && *all[i] == o) ++i;
  if (i == all.size()) return false;
  const auto u = diff(*all[i]);
  for (size_t j = i + 1; j < all.size(); ++j) {
    const auto w = diff(*all[j]);
    const Rat n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;  // on the line through o and all[i]
    const Rat c = along(n, o);
    for (const Point3* x : all)
      if (along(n, *x) != c) return false;
    return true;
  }
  return false;
}

std::optional<std::string> visibility_precondition(const Scene& scene, const Source& source) {
  const bool window = window_of(source).has_value();  // a window keeps its own words
  for (size_t k = 0; k < scene.polygons.size(); ++k)
    for (const auto& v : scene.polygons[k].vertices)
      if (!(height_above(source, v) > 0))
        return "polygon " + std::to_string(k) +
               (window ? " is not strictly above the window" : " is not strictly beyond the source's plane");
  // The line from the corners' centroid along n_S (a window's: up through
  // its centre) lies in the header cone with d . n_S > 0; the real lines of
  // the cone form a connected set on which d . n_S never vanishes, so every
  // one of them travels along n_S (proofs-notes/visibility-map.md §1).
  const Point3 c = corner_centroid(source);
  const Vec3& n = source.normal;
  const Vec6<Rat> x = plucker_rational(c, Point3{c.x + n.x, c.y + n.y, c.z + n.z});
  for (const auto& h : source_header_normals(source)) {
    Rat s = 0;
    for (int k = 0; k < 6; ++k) s += Rat(h[k]) * x[k];
    if (s <= 0)
      return window ? "the header cone does not hold the upward vertical line through the window"
                    : "the header cone does not hold the line along n_S through the source's centroid";
  }
  if (n.x * x[0] + n.y * x[1] + n.z * x[2] <= 0)
    return window ? "the upward vertical line has no positive d_z" : "the line along n_S has no positive d . n_S";
  return std::nullopt;
}

}  // namespace psp::check
