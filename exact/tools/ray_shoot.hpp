// Exact ray shooting without a tree: the first CLOSED polygon a ray meets
// (SPEC §8's first hit). The view uses it where the tree gives no answer --
// a pixel whose line lies on a leaf boundary -- so that every pixel of a
// picture still has its exact answer.
#pragma once

#include "exact/core/scene.hpp"

namespace psp {

struct RayHit {
  int polygon = -1;  // -1: the ray meets no polygon
  Rat t;             // p + t d, t > 0
  bool tie = false;  // another polygon is met at the same t (they touch there)
};

// The first polygon (closed: boundary included) met by p + t d at some
// t > 0, the smallest id on a tie. A ray in a polygon's plane meets it along
// a segment; its first point counts. Every sign is exact.
RayHit first_closed_hit(const Scene& scene, const Point3& p, const Point3& d);

}  // namespace psp
