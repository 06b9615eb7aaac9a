// The column sets of a 6-column matrix as bit masks, grouped by size: the
// minors' index sets of the kernel-of-five enumerations (linalg.cpp's exact
// one and extreme_rays.cpp's filtered one walk them in the same order).
#pragma once

#include <vector>

namespace psp::check {

struct ColumnMasks {
  std::vector<int> of_size[7];
  ColumnMasks() {
    for (int m = 0; m < 64; ++m) of_size[__builtin_popcount(static_cast<unsigned>(m))].push_back(m);
  }
};

inline const ColumnMasks& column_masks() {
  static const ColumnMasks m;
  return m;
}

}  // namespace psp::check
