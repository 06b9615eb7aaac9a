// A cheap exact pre-test for the witness of a VISIBLE answer (issue 13,
// item 5): the segment p -> q is tested against every polygon of the
// scene, and on a mesh nearly all of them are far from it. may_meet() is
// false only when the closed polygon provably misses the closed segment --
// all its vertices strictly beyond one face of the segment's bounding box,
// or strictly on one side of a plane through the segment -- so a polygon
// it skips is one segment_meets_polygon() would have passed. Exact
// comparisons of rationals, no tolerance; the checker's own code.
#pragma once

#include "exact/core/scene.hpp"

#include <vector>

namespace psp::check {

class SegmentFilter {
 public:
  SegmentFilter(const Point3& p, const Point3& q);
  // False: no point of the polygon lies on [p, q]. True: it may.
  bool may_meet(const Polygon& polygon) const;

 private:
  Rat lo_[3], hi_[3];  // the segment's bounding box
  struct Plane {
    int axis;    // n's zero component: n = (q - p) x e_axis
    Rat n[3], c; // n . x = c holds the segment
  };
  std::vector<Plane> planes_;
};

}  // namespace psp::check
