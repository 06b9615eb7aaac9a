// The checker's own exact linear algebra on tiny integer matrices.
#pragma once

#include "exact/plucker.hpp"

#include <vector>

namespace psp::check {

// Determinant by fraction-free (Bareiss) elimination; m is n x n, row-major.
Int determinant(std::vector<Int> m, int n);

// Rank of a set of 6-vectors.
int rank(const std::vector<Vec6<Int>>& rows);

// For five rows of rank 5: the primitive kernel vector (the generalised
// cross product, up to sign); the zero vector when the rank is lower.
Vec6<Int> kernel_of_five(const Vec6<Int>* rows[5]);

}  // namespace psp::check
