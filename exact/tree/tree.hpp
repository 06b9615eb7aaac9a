// The Plücker space partition tree (the paper's Fig. 3, SPEC §2-§5).
#pragma once

#include "exact/core/plucker.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/side.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"
#include "exact/polyhedra/emptiness.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace psp {

// A line that reached a node without cutting it: the node's cone lies in the
// closed halfspace side(., line) >= 0 (Positive) or <= 0 (Negative).
struct SideRecord {
  std::int32_t line;
  Side side;
};

// A polygon stabbed by every line of a leaf's interior, and the direction:
// +1 when all of its edge sides are > 0, -1 when all are < 0 (SPEC §5).
struct Stab {
  std::int32_t polygon;
  std::int8_t direction;
  bool operator==(const Stab& o) const { return polygon == o.polygon && direction == o.direction; }
  bool operator!=(const Stab& o) const { return !(*this == o); }
};


struct Node {
  std::int32_t split = -1;  // edge line index, -1 for a leaf
  std::int32_t child[2] = {-1, -1};  // [0] positive, [1] negative
  std::int32_t parent = -1;
  std::int32_t depth = 0;
  std::vector<SideRecord> records;  // lines that reached here without cutting
  // Leaf data.
  std::int32_t prev_leaf = -1, next_leaf = -1;  // the threaded leaf list
  std::vector<Stab> stabs;                      // the label, by polygon index
  Emptiness emptiness = Emptiness::Unknown;
  std::int32_t visible = -1;  // V trees: the polygon every real line of the leaf sees first
  bool is_leaf() const { return split < 0; }
  std::int32_t positive() const { return child[0]; }
  std::int32_t negative() const { return child[1]; }
};

// A split of the visibility trim (issue 6): the hyperplane d . n = 0 of a
// plane n . x = c that separates polygons `first` and `second`. Lines with
// d . n > 0 (the positive side) meet `first` before `second`.
struct Separator {
  std::int32_t first, second;
  Vec6<Int> normal;  // (n, 0, 0, 0): dot(normal, x) = d . n
};

struct TreeStats {
  long leaves = 0;
  long transparent_leaves = 0;
  long nodes = 0;
  int height = 0;
};

class PspTree {
 public:
  // The header (SPEC §2, §8): the source polygon whose edge lines bound the
  // tree's domain, and their halfspace normals. `window` is the window whose
  // source_of() the source is (window_of), if any: it only decides that the
  // files write SPEC §2's window line.
  Source source;
  std::optional<Window> window;
  std::vector<Vec6<Int>> header;     // source_header_normals(source)
  std::vector<EdgeLine> lines;       // insertion order
  std::vector<Vec6<Int>> normals;    // normals[e] . x = side(x, line e)
  std::vector<int> polygon_first_line;  // polygon k owns lines [first[k], first[k+1])
  std::vector<Node> nodes;           // nodes[0] is the root
  std::int32_t first_leaf = -1, last_leaf = -1;
  // Split ids >= lines.size() are separators[id - lines.size()] (V trees).
  std::vector<Separator> separators;
  bool visibility = false;  // a V or CGV tree: leaves carry `visible`

  bool is_separator(std::int32_t split) const { return split >= static_cast<std::int32_t>(lines.size()); }
  // The halfspace normal of a split: side(x, line) for edge lines, d . n for separators.
  const Vec6<Int>& split_normal(std::int32_t split) const {
    return is_separator(split) ? separators[static_cast<size_t>(split) - lines.size()].normal
                               : normals[static_cast<size_t>(split)];
  }

  int polygon_count() const { return static_cast<int>(polygon_first_line.size()) - 1; }

  // Rebuilds prev_leaf/next_leaf in left-to-right (positive first) order.
  void thread_leaves();
  TreeStats stats() const;
};

// The lines and polygon bookkeeping of a tree for this scene and header,
// with only the root node (a leaf). A window is its source_of(): the same
// tree, node for node.
PspTree empty_tree(const Scene& scene, const Source& source);
PspTree empty_tree(const Scene& scene, const Window& window);

// The label of a leaf whose sign vector (one entry per line, each +-1) is given.
std::vector<Stab> label_from_signs(const PspTree& tree, const std::vector<std::int8_t>& sign);

// Structural equality: same shape, splits, recorded sides and labels.
// Returns "" when equal, otherwise where they first differ.
std::string first_difference(const PspTree& a, const PspTree& b);

}  // namespace psp
