// The oracle: what a PSP tree answers for one rational line (issue 4).
#pragma once

#include "exact/tree.hpp"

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
  bool through_window = false;  // crosses the window's interior towards +z
  bool on_boundary = false;     // lies on a split hyperplane (meets an edge line)
  int leaf = -1;                // the leaf (when not on a boundary)
  std::string path;             // '+'/'-' from the root
  std::vector<QueryHit> stabbed;   // polygons the line crosses (strictly)
  std::optional<int> visible;      // the first stabbed polygon after the window
  bool visible_tie = false;        // two stabbed polygons hit at the same point
  std::optional<int> leaf_visible;  // V trees: the visible polygon the leaf claims (-1: none)
};

// Locates the line p -> q in the tree by the signs of its sides with the
// splits and reports the leaf's stabbed polygons (from the tree's label),
// their exact hit parameters, and the visible one. On a boundary (a zero
// side) the stabbed set is computed from the line's own signs instead.
QueryResult query_line(const PspTree& tree, const Scene& scene, const Point3& p, const Point3& q);

}  // namespace psp
