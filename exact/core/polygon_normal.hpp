// The normal of a planar polygon by Newell's formula: twice its vector
// area, so it vanishes only when every vertex is collinear -- never for a
// polygon the parser accepts, whatever its first three vertices are (a
// pentagon may start with three collinear ones; the cross product of its
// first corner is then zero, which once made two non-coplanar polygons
// look coplanar: issue 10). Right-hand rule along the vertex order.
#pragma once

#include "exact/core/scene.hpp"

namespace psp {

struct Normal3 {
  Rat x, y, z;
  bool zero() const { return x == 0 && y == 0 && z == 0; }
  Rat dot(const Point3& p) const { return x * p.x + y * p.y + z * p.z; }
};

inline Normal3 newell_normal(const Polygon& p) {
  Normal3 n{0, 0, 0};
  const auto& v = p.vertices;
  for (size_t i = 0; i < v.size(); ++i) {
    const Point3& a = v[i];
    const Point3& b = v[(i + 1) % v.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

}  // namespace psp
