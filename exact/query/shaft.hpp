// Shaft culling for from-region queries (issue 12, proofs-notes/shaft.md):
// an occluder can block a line from the source to a target face only if it
// meets a segment from the source to the face, so only if it meets the
// convex hull of both. Two exact tests discard the others: boxes (a
// bounding-volume hierarchy of outward-rounded double boxes finds the
// candidates, their exact rational boxes decide), then planes that hold
// the hull on one closed side and the occluder strictly on the other.
#pragma once

#include "exact/core/interval.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"
#include "exact/query/vertex_intervals.hpp"

#include <array>
#include <functional>
#include <vector>

namespace psp {

// A box of doubles that contains a set of rational points (rounded outward).
struct Box {
  std::array<double, 3> lo, hi;
};
Box outward_box(const PolygonVertices& points);
Box outward_box(const std::vector<Point3>& points);
bool overlap(const Box& a, const Box& b);  // closed boxes

// A bounding-volume hierarchy of boxes (median splits on the longest axis).
class BoxTree {
 public:
  BoxTree() = default;
  explicit BoxTree(std::vector<Box> boxes);
  // Appends to `out` every box index whose box meets `query` (closed).
  void overlapping(const Box& query, std::vector<int>& out) const;
  // The same, skipping every subtree (and box) for which skip(its box) is
  // true: skip must hold only of boxes none of whose points is wanted.
  void overlapping(const Box& query, std::vector<int>& out, const std::function<bool(const Box&)>& skip) const;
  std::size_t size() const { return boxes_.size(); }
  const Box& box(int i) const { return boxes_[static_cast<std::size_t>(i)]; }

 private:
  struct Node {
    Box box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // a leaf's run of order_
  };
  int build(int first, int count, const std::vector<double>& centres);
  std::vector<Box> boxes_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// The hull of the source and one (clipped) target face, as the exact tests
// see it: its rational bounding box and supporting planes.
class Shaft {
 public:
  Shaft(const Source& source, const Polygon& face);
  const Box& box() const { return box_; }
  // True when the polygon cannot meet a segment from the source to the
  // face: it is strictly outside the hull's box, or strictly beyond one of
  // the hull's supporting planes. Exact.
  bool misses(const Polygon& polygon) const;
  // The same, with the polygon's vertices in intervals (SceneGeometry's).
  bool misses(const Polygon& polygon, const VertexIntervals& vertices) const;
  std::size_t planes() const { return planes_.size(); }
  // True when every point of the box is strictly beyond one of the hull's
  // supporting planes, shown in interval arithmetic (conservative: false
  // when unsure). A polygon inside such a box misses: the box hierarchy's
  // subtrees are culled whole (proofs-notes/shaft.md).
  bool box_beyond(const Box& box) const;

 private:
  struct Plane {
    Vec3 n;  // the hull lies where n . x >= c
    Rat c;
    Interval nx, ny, nz, ic;  // the same in intervals: the filter before the exact test
  };
  std::vector<Plane> planes_;
  Point3 lo_, hi_;
  std::array<Interval, 3> ilo_, ihi_;  // lo_, hi_ in intervals
  Box box_;
};

}  // namespace psp
