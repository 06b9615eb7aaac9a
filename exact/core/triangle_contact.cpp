// Exact triangle-triangle contact by separating axes (no CGAL: the random
// scene generator needs it, and CGAL is optional). proofs-notes/
// triangle-contact.md proves the candidate axes complete; tests/
// test_random_scene.cpp compares with CGAL's exact do_intersect.
#include "exact/core/random_scene.hpp"

#include <array>
#include <vector>

namespace psp {

namespace {

using V3 = std::array<Rat, 3>;

V3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool zero(const V3& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }
Rat dot(const V3& a, const Point3& p) { return a[0] * p.x + a[1] * p.y + a[2] * p.z; }

// Do the projections of the two closed triangles on `axis` miss each other?
bool separates(const V3& axis, const Polygon& a, const Polygon& b) {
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
  std::array<V3, 3> ea, eb;
  for (int i = 0; i < 3; ++i) {
    ea[i] = sub(a.vertices[(i + 1) % 3], a.vertices[i]);
    eb[i] = sub(b.vertices[(i + 1) % 3], b.vertices[i]);
  }
  const V3 na = cross(ea[0], ea[1]), nb = cross(eb[0], eb[1]);
  std::vector<V3> axes = {na, nb};
  for (const auto& e : ea)
    for (const auto& f : eb) axes.push_back(cross(e, f));
  for (const auto& e : ea) axes.push_back(cross(na, e));
  for (const auto& f : eb) axes.push_back(cross(nb, f));
  for (const auto& axis : axes)
    if (!zero(axis) && separates(axis, a, b)) return false;
  return true;
}

}  // namespace psp
