#include "checker/segment_filter.hpp"

#include <algorithm>

namespace psp::check {

namespace {

const Rat& at(const Point3& x, int a) { return a == 0 ? x.x : a == 1 ? x.y : x.z; }

}  // namespace

SegmentFilter::SegmentFilter(const Point3& p, const Point3& q) {
  for (int a = 0; a < 3; ++a) {
    lo_[a] = std::min(at(p, a), at(q, a));
    hi_[a] = std::max(at(p, a), at(q, a));
  }
  // The planes through the segment's line spanned by its direction d and
  // an axis e_k: normal d x e_k, zero in component k (none when d is
  // parallel to e_k; all when p = q, where the box alone decides).
  const Rat d[3] = {q.x - p.x, q.y - p.y, q.z - p.z};
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    Plane h;
    h.axis = k;
    h.n[k] = 0;
    h.n[i] = d[j];   // (d x e_k)_i = d_j for the cyclic order (k, i, j)
    h.n[j] = -d[i];
    if (h.n[i] == 0 && h.n[j] == 0) continue;
    h.c = h.n[i] * at(p, i) + h.n[j] * at(p, j);
    planes_.push_back(std::move(h));
  }
}

bool SegmentFilter::may_meet(const Polygon& polygon) const {
  const auto& v = polygon.vertices;
  if (v.size() == 0) return true;  // nothing to bound: the full test decides
  // The box: a polygon (the hull of its vertices) wholly below lo_a or
  // above hi_a in one coordinate has no point in the box, so none on the
  // segment. Strict: a polygon touching the box's face is kept.
  for (int a = 0; a < 3; ++a) {
    if (std::all_of(v.begin(), v.end(), [&](const Point3& x) { return at(x, a) < lo_[a]; })) return false;
    if (std::all_of(v.begin(), v.end(), [&](const Point3& x) { return at(x, a) > hi_[a]; })) return false;
  }
  // A plane through the segment with every vertex strictly on one side:
  // the polygon is in that open halfspace, the segment in the plane.
  for (const Plane& h : planes_) {
    const int i = (h.axis + 1) % 3, j = (h.axis + 2) % 3;
    int side = 0;
    bool apart = true;
    for (const Point3& x : v) {
      const int s = sgn(Rat(h.n[i] * at(x, i) + h.n[j] * at(x, j) - h.c));
      if (s == 0 || (side != 0 && s != side)) {
        apart = false;
        break;
      }
      side = s;
    }
    if (apart) return false;
  }
  return true;
}

}  // namespace psp::check
