// Where a cone lies with respect to a hyperplane: the answer of the cut
// test (SPEC §4), shared by the polyhedra layer (which decides it) and the
// tree layer (which records it).
#pragma once

#include <cstdint>

namespace psp {

enum class Side : std::int8_t { Negative = -1, Cut = 0, Positive = 1 };

inline int to_int(Side s) { return static_cast<int>(s); }

}  // namespace psp
