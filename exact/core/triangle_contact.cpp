// Exact triangle-triangle contact by separating axes (no CGAL: the random
// scene generator needs it, and CGAL is optional). proofs-notes/
// triangle-contact.md proves the candidate axes complete; tests/
// test_random_scene.cpp compares with CGAL's exact do_intersect.
#include "exact/core/random_scene.hpp"
#include "exact/core/vec3.hpp"

#include <array>
#include <vector>

namespace psp {

namespace {

// Do the projections of the two closed triangles on `axis` miss each other?
bool separates(const Vec3& axis, const Polygon& a, const Polygon& b) {
  Rat amin = dot(axis, a.vertices[0]), amax = amin, bmin = dot(axis, b.vertices[0]), bmax = bmin;
  for (int i = 1; i < 3; ++i) {
    const Rat x = dot(axis, a.vertices[i]), y = dot(axis, b.vertices[i]);
    if (x < amin) amin = x;
    if (x > amax) amax = x;
    if (y < bmin) bmin = y;
    if (y > bmax) bmax = y;
  }
  return amax < bmin || bmax < amin;
}

}  // namespace

// Two compact convex sets are disjoint iff some plane strictly separates
// them, i.e. iff 0 is not in A - B; for polytopes a facet normal of A - B
// does it. Those normals are among the triangles' normals, the cross
// products of an edge of each, and -- when A - B is flat (coplanar
// triangles) -- the in-plane normals n x e of the edges.
bool triangles_touch(const Polygon& a, const Polygon& b) {
  std::array<Vec3, 3> ea, eb;
  for (int i = 0; i < 3; ++i) {
    ea[i] = a.vertices[(i + 1) % 3] - a.vertices[i];
    eb[i] = b.vertices[(i + 1) % 3] - b.vertices[i];
  }
  const Vec3 na = cross(ea[0], ea[1]), nb = cross(eb[0], eb[1]);
  std::vector<Vec3> axes = {na, nb};
  for (const auto& e : ea)
    for (const auto& f : eb) axes.push_back(cross(e, f));
  for (const auto& e : ea) axes.push_back(cross(na, e));
  for (const auto& f : eb) axes.push_back(cross(nb, f));
  for (const auto& axis : axes)
    if (!is_zero(axis) && separates(axis, a, b)) return false;
  return true;
}

}  // namespace psp
