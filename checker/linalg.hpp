// The checker's own exact linear algebra on tiny integer matrices.
#pragma once

#include "exact/core/plucker.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

namespace psp::check {

// The work the checker may still spend on enumerations, in steps (one step:
// the minors of one more chosen row, at most 6 * 20 products). Every
// enumeration charges it, so no input can make the checker run longer than
// its budget (docs/trust-base.md: the budget grows with the certificate's
// size). Spent: throws WorkBudget::Spent.
struct WorkBudget {
  struct Spent {};
  std::int64_t left = INT64_MAX;
  void charge(std::int64_t steps) {
    left -= steps;
    if (left < 0) throw Spent{};
    if (shared && (unsynced += steps) >= kSync) sync();
  }

  // Facts checked on several threads (fact_pool.hpp) also count their steps
  // on one total, every kSync steps: past `shared_cap` (the budget of the
  // latest fact read) a check stops with SharedSpent, so the work of facts
  // in flight stays within one budget however many of them wait.
  struct SharedSpent {};
  static constexpr std::int64_t kSync = 4096;
  std::atomic<std::int64_t>* shared = nullptr;
  const std::atomic<std::int64_t>* shared_cap = nullptr;
  std::int64_t unsynced = 0;
  void sync() {
    const std::int64_t total = shared->fetch_add(unsynced) + unsynced;
    unsynced = 0;
    if (total > shared_cap->load()) throw SharedSpent{};
  }
};

// Determinant by fraction-free (Bareiss) elimination; m is n x n, row-major.
Int determinant(std::vector<Int> m, int n);

// Rank of a set of 6-vectors.
int rank(const std::vector<Vec6<Int>>& rows);

// For every five rows i1 < ... < i5 of `rows`: the kernel vector of those
// five (their generalised cross product, v_j = (-1)^j det of the 5x5 minor
// without column j), when it is not zero. Prefix minors are shared.
void for_each_kernel_of_five(const std::vector<Vec6<Int>>& rows,
                             const std::function<void(const Vec6<Int>&)>& visit, WorkBudget& budget);

// The extreme rays of the pointed cone {x : a . x >= 0} (rank(a) = 6), as
// primitive integer vectors, sorted: the kernels of five independent rows
// that satisfy every row after a sign change (proofs-notes/certificates.md,
// Rule 6). Each candidate costs |a| dot products, charged to the budget.
// Its arithmetic is filtered in doubles (extreme_rays.cpp): the same rays
// and charges as the exact enumeration of for_each_kernel_of_five.
std::vector<Vec6<Int>> extreme_rays(const std::vector<Vec6<Int>>& a, WorkBudget& budget);

// sign(a . b), exactly.
int sign_of_product(const Vec6<Int>& a, const Vec6<Int>& b);

}  // namespace psp::check
