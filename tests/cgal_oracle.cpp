// The tests' independent 3-D geometry: CGAL's exact kernel.
#include "support.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace psp::test {

namespace {
using K = CGAL::Exact_predicates_exact_constructions_kernel;
K::Point_3 cg(const Point3& p) { return K::Point_3(K::FT(p.x), K::FT(p.y), K::FT(p.z)); }
}  // namespace

bool cgal_line_meets_polygon(const Point3& p, const Point3& q, const Polygon& polygon) {
  const K::Line_3 line(cg(p), cg(q));
  const auto& v = polygon.vertices;
  for (size_t i = 1; i + 1 < v.size(); ++i)  // a convex polygon is a fan of triangles
    if (CGAL::do_intersect(line, K::Triangle_3(cg(v[0]), cg(v[i]), cg(v[i + 1])))) return true;
  return false;
}

}  // namespace psp::test
