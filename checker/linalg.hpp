// The checker's own exact linear algebra on tiny integer matrices.
#pragma once

#include "exact/plucker.hpp"

#include <functional>
#include <vector>

namespace psp::check {

// Determinant by fraction-free (Bareiss) elimination; m is n x n, row-major.
Int determinant(std::vector<Int> m, int n);

// Rank of a set of 6-vectors.
int rank(const std::vector<Vec6<Int>>& rows);

// For every five rows i1 < ... < i5 of `rows`: the kernel vector of those
// five (their generalised cross product, v_j = (-1)^j det of the 5x5 minor
// without column j), when it is not zero. Prefix minors are shared.
void for_each_kernel_of_five(const std::vector<Vec6<Int>>& rows,
                             const std::function<void(const Vec6<Int>&)>& visit);

}  // namespace psp::check
