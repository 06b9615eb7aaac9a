// The checker's reader of a view cell's file, cells/C/cell.pspcell of a
// certified PVS of view cells (docs/visible-certificate-format.md, "View
// cells"):
//   PSPCELL 1.x
//   lo x y z
//   hi x y z
//   end
// Hostile input: at most kMaxCellBytes are read, numbers are exact
// rationals of at most 10,000 characters, lo < hi on every axis.
#pragma once

#include "exact/core/vec3.hpp"

#include <cstddef>
#include <istream>
#include <string>

namespace psp::check {

constexpr std::size_t kMaxCellBytes = 65536;

struct CellCorners {
  Point3 lo, hi;
};

// Throws Reject (checker/lines.hpp) naming the file and line; malformed
// for a file not in the format, a refuted claim (lo not below hi) otherwise.
CellCorners read_cell_file(std::istream& in, const std::string& name);

}  // namespace psp::check
