// A tree file (docs/tree-format.md, read by the checker's reader) turned
// into the library's PspTree, so that query_line can answer from it. The
// file is taken at its word -- its labels are what a picture of it shows;
// `psp check` and `psp audit` are the tools that judge it.
#pragma once

#include "checker/checker.hpp"
#include "exact/tree/tree.hpp"

namespace psp {

// Throws std::invalid_argument naming the problem when the file does not fit
// the scene (another number of edge lines, a polygon or split id out of
// range) or is not one tree.
PspTree tree_from_file(const Scene& scene, const check::TreeFile& file);

}  // namespace psp
