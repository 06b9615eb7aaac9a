#include "exact/core/source.hpp"

#include "exact/core/polygon_normal.hpp"
#include "exact/core/query_hints.hpp"
#include "exact/core/window.hpp"

#include <stdexcept>

namespace psp {

namespace {

Vec3 newell(const std::vector<Point3>& v) {
  Polygon p;
  p.vertices = v;
  const Normal3 n = newell_normal(p);
  return {n.x, n.y, n.z};
}

}  // namespace

Source make_source(const std::vector<Point3>& vertices) {
  // Repeated vertices first (consecutive, cyclically), then collinear ones.
  std::vector<Point3> v;
  for (const auto& p : vertices)
    if (v.empty() || !(p == v.back())) v.push_back(p);
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  if (v.size() < 3) throw std::invalid_argument("the source polygon needs three distinct vertices");
  const Vec3 n = newell(v);
  if (is_zero(n)) throw std::invalid_argument("the source polygon's vertices are collinear");
  for (const auto& p : v)
    if (dot(n, p - v[0]) != 0) throw std::invalid_argument("the source polygon is not planar");
  // Drop corners collinear with their neighbours until none is left.
  for (bool changed = true; changed && v.size() >= 3;) {
    changed = false;
    for (size_t i = 0; i < v.size() && v.size() >= 3; ++i) {
      const Point3& a = v[(i + v.size() - 1) % v.size()];
      const Point3& b = v[(i + 1) % v.size()];
      if (is_zero(cross(v[i] - a, b - v[i]))) {
        // Collinear and between its neighbours: a vertex on an edge. Not
        // between them: the outline doubles back, which no convex polygon does.
        if (!(dot(v[i] - a, b - v[i]) > 0))
          throw std::invalid_argument("the source polygon is not convex: its outline doubles back at a vertex");
        v.erase(v.begin() + static_cast<long>(i));
        changed = true;
        break;
      }
    }
  }
  if (v.size() < 3) throw std::invalid_argument("the source polygon's vertices are collinear");
  // Strictly convex, turning one way about n: every corner turns left, and
  // the turns add up to one revolution (a star polygon turns left too).
  for (size_t i = 0; i < v.size(); ++i) {
    const Point3& a = v[(i + v.size() - 1) % v.size()];
    const Point3& b = v[(i + 1) % v.size()];
    if (dot(cross(v[i] - a, b - v[i]), n) <= 0) throw std::invalid_argument("the source polygon is not convex");
  }
  Polygon p;
  p.vertices = v;
  if (auto defect = polygon_defect(p)) throw std::invalid_argument("the source polygon: " + *defect);
  return Source{v, newell(v)};
}

Source source_of(const Window& w) {
  return make_source({{w.x0, w.y0, w.z}, {w.x1, w.y0, w.z}, {w.x1, w.y1, w.z}, {w.x0, w.y1, w.z}});
}

std::optional<Window> window_of(const Source& s) {
  const auto& c = s.corners;
  if (c.size() != 4) return std::nullopt;
  const Window w{c[0].x, c[0].y, c[2].x, c[2].y, c[0].z};
  if (!(w.x0 < w.x1) || !(w.y0 < w.y1)) return std::nullopt;
  const Point3 want[4] = {{w.x0, w.y0, w.z}, {w.x1, w.y0, w.z}, {w.x1, w.y1, w.z}, {w.x0, w.y1, w.z}};
  for (int i = 0; i < 4; ++i)
    if (!(c[static_cast<size_t>(i)] == want[i])) return std::nullopt;
  return w;
}

bool same_corners(const Source& a, const Source& b) {
  if (a.corners.size() != b.corners.size()) return false;
  for (size_t i = 0; i < a.corners.size(); ++i)
    if (!(a.corners[i] == b.corners[i])) return false;
  return true;
}

Point3 corner_centroid(const Source& s) {
  Rat x = 0, y = 0, z = 0;
  for (const auto& p : s.corners) x += p.x, y += p.y, z += p.z;
  const Rat k(static_cast<long>(s.corners.size()));
  return {x / k, y / k, z / k};
}

Source parse_source(const std::string& text) { return make_source(parse_source_hint(text)); }

std::string to_string(const Source& s) { return source_hint(s.corners); }

std::vector<Vec6<Int>> source_header_normals(const Source& s) {
  std::vector<Vec6<Int>> out;
  const size_t k = s.corners.size();
  for (size_t i = 0; i < k; ++i)
    out.push_back(hyperplane_normal(plucker_integer(s.corners[i], s.corners[(i + 1) % k])));
  return out;
}

Rat height_above(const Source& s, const Point3& x) { return dot(s.normal, x - s.corners[0]); }

namespace {

// In the plane through corners[0] with normal n, strictly left of every
// edge about n (the corners turn counter-clockwise about n).
template <class Corners>
bool strictly_inside_about(const Corners& corners, const Vec3& n, const Point3& x) {
  if (dot(n, x - corners[0]) != 0) return false;
  const size_t k = corners.size();
  for (size_t i = 0; i < k; ++i) {
    const Point3& a = corners[i];
    const Point3& b = corners[(i + 1) % k];
    if (dot(cross(n, b - a), x - a) <= 0) return false;
  }
  return true;
}

}  // namespace

bool strictly_inside(const Source& s, const Point3& x) { return strictly_inside_about(s.corners, s.normal, x); }

bool strictly_inside(const Polygon& polygon, const Point3& x) {
  const Normal3 n = newell_normal(polygon);
  return strictly_inside_about(polygon.vertices, Vec3{n.x, n.y, n.z}, x);
}

std::optional<Polygon> beyond_source(const Source& s, const Polygon& polygon) {
  return clip_to_halfspace(polygon, s.normal, dot(s.normal, s.corners[0]));
}

std::optional<Polygon> clip_to_halfspace(const Polygon& polygon, const Vec3& n, const Rat& offset) {
  const auto& v = polygon.vertices;
  std::vector<Rat> h;
  bool above = false, below = false;
  for (const auto& p : v) {
    h.push_back(dot(n, p) - offset);
    above = above || h.back() > 0;
    below = below || h.back() < 0;
  }
  if (!above) return std::nullopt;
  if (!below) return polygon;
  // Keep the vertices at height >= 0, add the crossing point of every edge
  // that changes sign.
  Polygon out;
  out.source_line = polygon.source_line;
  for (size_t i = 0; i < v.size(); ++i) {
    const size_t j = (i + 1) % v.size();
    if (h[i] >= 0) out.vertices.push_back(v[i]);
    if ((h[i] > 0 && h[j] < 0) || (h[i] < 0 && h[j] > 0)) {
      const Rat t = h[i] / (h[i] - h[j]);
      out.vertices.push_back({v[i].x + t * (v[j].x - v[i].x), v[i].y + t * (v[j].y - v[i].y),
                              v[i].z + t * (v[j].z - v[i].z)});
    }
  }
  return out;
}

std::string to_off(const Scene& scene, const Source& source) {
  if (const auto w = window_of(source)) return to_off(scene, &*w);
  Scene copy = scene;
  copy.source_hint = to_string(source);
  return to_off(copy);
}

}  // namespace psp
