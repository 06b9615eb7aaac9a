// Writing a tree in the documented, versioned text format of
// docs/tree-format.md ("PSPTREE 1.0"), which other implementations can emit
// for `psp check` and `psp audit`. (The reader lives in checker/, which
// trusts nothing of exact/ but numbers, Plücker primitives and the parser.)
#pragma once

#include "exact/tree/tree.hpp"
#include "exact/tree/trim.hpp"

#include <ostream>
#include <string>

namespace psp {

// with_records: also write the recorded sides (the untrimmed tree's, which
// the checker compares with its own derivation).
void write_tree(std::ostream& out, const PspTree& tree, Trim trim, bool with_records = true);
std::string tree_text(const PspTree& tree, Trim trim, bool with_records = true);

}  // namespace psp
