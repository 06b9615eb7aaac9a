// The oracle: what a PSP tree answers for one rational line (issue 4).
#pragma once

#include "exact/tree/tree.hpp"

#include <optional>
#include <string>
#include <vector>

namespace psp {

struct QueryHit {
  int polygon;
  int direction;  // +1 / -1 as in the leaf labels (SPEC §5)
  Rat t;          // where the line p + t (q - p) meets the polygon's plane
};

struct QueryResult {
  // Crosses the source's interior along n_S (a window's: towards +z); the
  // name stays from when every header was a window.
  bool through_window = false;
  // Strictly inside the header cone (all k header sides > 0), the tree's
  // domain; for a line (a real point of Plücker space) the same as
  // through_window (proofs-notes/from-region.md). Only then is a leaf located.
  bool in_tree = false;
  bool on_boundary = false;     // meets an edge line (a zero side), or lies on a split hyperplane
  int leaf = -1;                // the leaf (in_tree and not on a split hyperplane), else -1
  std::string path;             // '+'/'-' from the root
  std::vector<QueryHit> stabbed;   // polygons the line crosses (strictly)
  std::optional<int> visible;      // the first stabbed polygon beyond the source
  bool visible_tie = false;        // two stabbed polygons hit at the same point
  std::optional<int> leaf_visible;  // V trees: the visible polygon the leaf claims (-1: none)
};

// For a line p -> q inside the tree's domain (in_tree), locates its leaf by
// the signs of its sides with the splits and reports the leaf's stabbed
// polygons (from the tree's label; V trees: from the line's signs, and the
// leaf's visible polygon). A line outside the domain is in no leaf (leaf -1):
// the tree's label there would belong to other lines. Its stabbed set, like
// that of a line on a boundary (a zero side), comes from its own edge-line
// signs (label_from_signs): the polygons whose edge sides all have one strict
// sign, i.e. whose interior it crosses (SPEC §5, proofs-notes/stabbing.md).
// Hit parameters are exact; `visible` is the first stabbed polygon beyond
// the source (the window), only for lines through it.
QueryResult query_line(const PspTree& tree, const Scene& scene, const Point3& p, const Point3& q);

}  // namespace psp
