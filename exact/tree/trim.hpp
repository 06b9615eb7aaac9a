// Trimming (SPEC §6, the paper's Figs. 5 and 6). Each returns a new tree.
#pragma once

#include "exact/core/trims.hpp"
#include "exact/tree/tree.hpp"

#include <string>

namespace psp {

// The trims, their names and spellings: exact/core/trims.hpp (Trim,
// parse_trim, to_string).

// C: sibling leaves merge when both are transparent, or both stab exactly
// one polygon, the same one in the same direction; repeated upwards.
PspTree trim_constant_visibility(const PspTree& t);

// G: empty leaves (no real line in the open cell) are removed: a parent of
// two empty children becomes an empty leaf, a parent of one is replaced by
// the other child's subtree. The root stays. Needs every leaf's emptiness.
PspTree trim_empty(const PspTree& t);

// none, C, G, CG = G then C, and the visibility trims of exact/tree/visibility.hpp:
// V (split until one polygon is seen first, merge equal visible polygons) and
// CGV (G, then V with the new pieces' emptiness). V and CGV throw
// std::invalid_argument for scenes they do not support.
PspTree trim(const PspTree& t, Trim mode);

// The scene a tree was built from, recovered from its edge lines.
Scene scene_of(const PspTree& t);

}  // namespace psp
