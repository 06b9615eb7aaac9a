// Exact triangle-triangle contact with CGAL's exact kernel.
#include "exact/core/random_scene.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace psp {

namespace {
using K = CGAL::Exact_predicates_exact_constructions_kernel;
K::Point_3 to_cgal(const Point3& p) {
  return K::Point_3(K::FT(p.x), K::FT(p.y), K::FT(p.z));
}
}  // namespace

bool triangles_touch(const Polygon& a, const Polygon& b) {
  K::Triangle_3 s(to_cgal(a.vertices[0]), to_cgal(a.vertices[1]), to_cgal(a.vertices[2]));
  K::Triangle_3 t(to_cgal(b.vertices[0]), to_cgal(b.vertices[1]), to_cgal(b.vertices[2]));
  return CGAL::do_intersect(s, t);
}

}  // namespace psp
