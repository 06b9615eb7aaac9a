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
#include <cstdint>
#include <functional>
#include <utility>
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
  // The same with a state handed down the tree: keep(box, state) says
  // whether to visit the box (a node's, then a polygon's), and may narrow
  // `state` for what lies inside that box (a node's children and polygons
  // start from the node's narrowed state). Shaft culling hands down the
  // hull planes that can still cull (Shaft::box_beyond's mask).
  template <class State, class Keep>
  void overlapping(const Box& query, std::vector<int>& out, State root, Keep&& keep) const;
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
  // The same for the planes whose bit is set in `active` (plane i < 64 is
  // bit i; later planes are always tested); clears the bit of each plane
  // that holds the whole box on its closed hull side, as no part of the box
  // can then be beyond it. all_planes() sets every bit.
  bool box_beyond(const Box& box, std::uint64_t& active) const;
  static constexpr std::uint64_t all_planes() { return ~std::uint64_t{0}; }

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

template <class State, class Keep>
void BoxTree::overlapping(const Box& query, std::vector<int>& out, State root, Keep&& keep) const {
  if (nodes_.empty()) return;
  std::vector<std::pair<int, State>> stack{{0, root}};
  while (!stack.empty()) {
    auto [id, state] = stack.back();
    stack.pop_back();
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    if (!overlap(n.box, query) || !keep(n.box, state)) continue;
    if (n.left < 0) {
      for (int i = 0; i < n.count; ++i) {
        const int k = order_[static_cast<std::size_t>(n.first + i)];
        const Box& b = boxes_[static_cast<std::size_t>(k)];
        State s = state;
        if (overlap(b, query) && keep(b, s)) out.push_back(k);
      }
    } else {
      stack.emplace_back(n.left, state);
      stack.emplace_back(n.right, state);
    }
  }
}

}  // namespace psp
