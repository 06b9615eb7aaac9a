// The fraction-free square solve of the guided cone membership
// (simplex.cpp) in fixed-width integers on the stack (exact/core/wide_int.hpp):
// the certified build asks it for every Farkas fact, on 6 x 6 systems whose
// entries are facet normals, and GMP's allocations dominated it.
//
// The same elimination as the GMP version (Bareiss, the same pivot rows,
// the same back substitution), so the same integers when it succeeds: the
// solution x = num / den with den = |det M| is unique anyway. Anything that
// would not fit is reported (Overflow) and the caller runs the GMP version.
#pragma once

#include "exact/core/wide_int.hpp"

#include <utility>

namespace psp {

enum class WideSolve { Solved, Singular, Overflow };

namespace wide_solve_detail {
// x = s / g exactly, g != 0 of either sign; false when the quotient does not
// fit in L limbs.
template <int L, int LS, int LG>
bool exact_quotient(WideInt<L>& x, WideInt<LS>& s, const WideInt<LG>& g) {
  if (!(g.limbs() == 1 && g.d[0] == 1)) divexact(s, g);  // by |g|, keeps s's sign
  if (s.limbs() > L) return false;
  x.size = g.size < 0 ? -s.size : s.size;
  for (int i = 0; i < s.limbs(); ++i) x.d[i] = s.d[i];
  return true;
}
}  // namespace wide_solve_detail

// a: the n x (n+1) row-major augmented matrix [M | b], overwritten. On
// Solved: num[0..n-1] and den > 0 with M (num / den) = b.
template <int L>
WideSolve solve_fraction_free_wide(WideInt<L>* a, int n, WideInt<L>* num, WideInt<L>& den) {
  using wide_solve_detail::exact_quotient;
  const int w = n + 1;
  auto at = [&](int r, int c) -> WideInt<L>& { return a[r * w + c]; };
  WideInt<L> previous;
  previous.set_i64(1);
  WideInt<2 * L> t;
  for (int k = 0; k < n; ++k) {
    int p = k;
    while (p < n && at(p, k).is_zero()) ++p;
    if (p == n) return WideSolve::Singular;
    if (p != k)
      for (int c = 0; c < w; ++c) std::swap(at(p, c), at(k, c));
    for (int i = k + 1; i < n; ++i) {
      for (int j = k + 1; j < w; ++j) {
        // (a_ij a_kk - a_ik a_kj) / previous
        if (!mul(t, at(i, j), at(k, k)) || !add_product(t, at(i, k), at(k, j), -1) ||
            !exact_quotient(at(i, j), t, previous))
          return WideSolve::Overflow;
      }
      at(i, k).size = 0;
    }
    previous = at(k, k);
  }
  den = at(n - 1, n - 1);
  for (int i = n - 1; i >= 0; --i) {
    if (!mul(t, den, at(i, n))) return WideSolve::Overflow;
    for (int j = i + 1; j < n; ++j)
      if (!add_product(t, at(i, j), num[j], -1)) return WideSolve::Overflow;
    if (!exact_quotient(num[i], t, at(i, i))) return WideSolve::Overflow;
  }
  if (den.sign() < 0) {
    den.negate();
    for (int i = 0; i < n; ++i) num[i].negate();
  }
  return WideSolve::Solved;
}

}  // namespace psp
