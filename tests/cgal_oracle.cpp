// The tests' independent 3-D geometry: CGAL's exact kernel.
#include "support.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace psp::test {

namespace {
using K = CGAL::Exact_predicates_exact_constructions_kernel;
K::Point_3 cg(const Point3& p) { return K::Point_3(K::FT(p.x), K::FT(p.y), K::FT(p.z)); }
}  // namespace

bool cgal_triangles_touch(const Polygon& a, const Polygon& b) {
  const K::Triangle_3 s(cg(a.vertices[0]), cg(a.vertices[1]), cg(a.vertices[2]));
  const K::Triangle_3 t(cg(b.vertices[0]), cg(b.vertices[1]), cg(b.vertices[2]));
  return CGAL::do_intersect(s, t);
}

bool cgal_line_meets_polygon(const Point3& p, const Point3& q, const Polygon& polygon) {
  const K::Line_3 line(cg(p), cg(q));
  const auto& v = polygon.vertices;
  for (size_t i = 1; i + 1 < v.size(); ++i)  // a convex polygon is a fan of triangles
    if (CGAL::do_intersect(line, K::Triangle_3(cg(v[0]), cg(v[i]), cg(v[i + 1])))) return true;
  return false;
}

std::vector<Hit> cgal_hits(const Point3& p, const Point3& q, const Scene& scene) {
  std::vector<Hit> out;
  const K::Point_3 a = cg(p), b = cg(q);
  const K::Line_3 line(a, b);
  for (int k = 0; k < static_cast<int>(scene.polygons.size()); ++k) {
    const auto& v = scene.polygons[static_cast<size_t>(k)].vertices;
    for (size_t i = 1; i + 1 < v.size(); ++i) {
      const K::Triangle_3 tri(cg(v[0]), cg(v[i]), cg(v[i + 1]));
      const auto x = CGAL::intersection(line, tri);
      if (!x) continue;
      const K::Point_3* pt = boost::get<K::Point_3>(&*x);
      if (!pt) continue;  // a segment: the line lies in the polygon's plane
      // t along the line: from the largest coordinate of the direction.
      const K::Vector_3 d = b - a, w = *pt - a;
      const K::FT t = d.x() != 0 ? w.x() / d.x() : d.y() != 0 ? w.y() / d.y() : w.z() / d.z();
      Rat exact_t(CGAL::exact(t));
      exact_t.canonicalize();  // CGAL's value need not be in lowest terms
      out.push_back({k, exact_t});
      break;
    }
  }
  return out;
}

}  // namespace psp::test
