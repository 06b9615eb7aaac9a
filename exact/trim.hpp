// Trimming (SPEC §6, the paper's Figs. 5 and 6). Each returns a new tree.
#pragma once

#include "exact/tree.hpp"

#include <string>

namespace psp {

enum class Trim { None, C, G, CG };

Trim parse_trim(const std::string& name);  // none | c | g | cg
std::string to_string(Trim t);

// C: sibling leaves merge when both are transparent, or both stab exactly
// one polygon, the same one in the same direction; repeated upwards.
PspTree trim_constant_visibility(const PspTree& t);

// G: empty leaves (no real line in the open cell) are removed: a parent of
// two empty children becomes an empty leaf, a parent of one is replaced by
// the other child's subtree. The root stays. Needs every leaf's emptiness.
PspTree trim_empty(const PspTree& t);

// none, C, G, or CG = G then C.
PspTree trim(const PspTree& t, Trim mode);

}  // namespace psp
