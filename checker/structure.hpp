// That a tree file is a tree (issue 10): ids 0..N-1 each given once (the
// reader), and every node reached from the root exactly once -- no shared
// subtree, no cycle, no orphan. Checked without recursion, in O(N).
#pragma once

#include "checker/checker.hpp"

#include <optional>
#include <string>

namespace psp::check {

// Why `t` is not a tree rooted at node 0, or nullopt.
std::optional<std::string> structure_defect(const TreeFile& t);

}  // namespace psp::check
