// From-region visibility (SPEC §8, issue 12): is a target polygon (or an
// object: a set of polygons) VISIBLE from the window -- does the set of
// lines crossing the window's interior upwards whose first hit lies in the
// target have interior in line space? -- with a rational witness line when
// it is.
//
// The search partitions the lines that cross both the window and one target
// face (a cone of Plücker space: the window's header halfspaces and the
// face's edge halfspaces, for either crossing direction) lazily: a cell is
//   blocked  when every line of it crosses one occluder before the target
//            (all of the occluder's edge sides have one strict sign on the
//            cell, and the separator of occluder and target puts the
//            occluder first);
//   free     when no occluder can be crossed by its lines before the target;
//            a free cell with a real line (the Grassmann test) proves
//            VISIBLE, and its real line is the witness;
//   empty    when it holds no real line;
// and is otherwise split by a hyperplane (an occluder edge, or a separator)
// that cuts it. Only occluders some line of the cell can cross are carried
// down (lazy insertion). proofs-notes/from-region.md proves the rules.
//
// This first step takes SPEC §2's rectangular window as the source and
// scenes the visibility trim supports (every polygon above the window's
// plane, every pair apart); the general source polygon of SPEC §8 follows.
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/window.hpp"

#include <optional>
#include <string>
#include <vector>

namespace psp {

struct VisibleOptions {
  bool early_exit = true;     // stop at the first witness (off: count every cell)
  bool emptiness_on_split = true;  // close empty cells as soon as they appear
  bool simple_witness = true;  // round the witness to the coarsest dyadic grid that still passes
};

struct VisibleStats {
  long occluders = 0;          // polygons of the scene outside the target
  long occluders_in_play = 0;  // ... that some line to the target can cross (at the root)
  long cells = 0, splits = 0, blocked = 0, empty = 0, free_cells = 0;
  long emptiness_tests = 0;
  double seconds = 0;
};

struct VisibleAnswer {
  bool visible = false;
  // VISIBLE: p strictly inside the window, q strictly inside a target face,
  // the segment [p, q] meeting no other closed polygon (checked exactly).
  std::optional<std::pair<Point3, Point3>> witness;
  int witness_face = -1;
  VisibleStats stats;
};

// Throws std::invalid_argument for a target outside the scene, an empty
// target, or a scene the search does not support yet (why names it).
VisibleAnswer visible_from_window(const Scene& scene, const Window& window, const std::vector<int>& target,
                                  const VisibleOptions& options = {});

// A witness with small numbers: p and q (in the face's affine coordinates)
// rounded to the grid 2^-k for the least k at which p stays strictly inside
// the window, q strictly inside the face and the segment misses every other
// closed polygon -- all checked exactly; the witness itself when no k <= 64
// does. (The free set is open, so near the search's witness such points exist.)
std::pair<Point3, Point3> simpler_witness(const Scene& scene, const Window& window, int face,
                                          const std::vector<int>& target, const std::pair<Point3, Point3>& witness);

// Does the segment [p, q] meet a closed polygon of the scene other than
// those of `except`? (Exact; the witness check.)
bool segment_meets_other(const Scene& scene, const Point3& p, const Point3& q, const std::vector<int>& except);

}  // namespace psp
