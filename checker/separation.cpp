#include "checker/separation.hpp"

#include <algorithm>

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

bool in_one_plane(const Polygon& a, const Polygon& b) {
  const auto& v = a.vertices;
  const Rat e1[3] = {v[1].x - v[0].x, v[1].y - v[0].y, v[1].z - v[0].z};
  const Rat e2[3] = {v[2].x - v[0].x, v[2].y - v[0].y, v[2].z - v[0].z};
  const Rat n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const Rat c = along(n, v[0]);
  for (const auto& x : a.vertices)
    if (along(n, x) != c) return false;
  for (const auto& x : b.vertices)
    if (along(n, x) != c) return false;
  return true;
}

std::optional<std::string> visibility_precondition(const Scene& scene, const Window& w) {
  for (size_t k = 0; k < scene.polygons.size(); ++k)
    for (const auto& v : scene.polygons[k].vertices)
      if (!(v.z > w.z)) return "polygon " + std::to_string(k) + " is not strictly above the window";
  // The vertical line up through the window's centre lies in the header
  // cone with a positive d_z; the real lines of the cone form a connected
  // set on which d_z never vanishes, so every one of them points up.
  const Rat cx = (w.x0 + w.x1) / 2, cy = (w.y0 + w.y1) / 2;
  const Vec6<Rat> x = plucker_rational(Point3{cx, cy, w.z}, Point3{cx, cy, w.z + 1});
  for (const auto& h : header_normals(w)) {
    Rat s = 0;
    for (int k = 0; k < 6; ++k) s += Rat(h[k]) * x[k];
    if (s <= 0) return "the header cone does not hold the upward vertical line through the window";
  }
  if (x[2] <= 0) return "the upward vertical line has no positive d_z";
  return std::nullopt;
}

}  // namespace psp::check
