#include "checker/linalg.hpp"

#include "checker/column_masks.hpp"

#include <set>

namespace psp::check {

Int determinant(std::vector<Int> m, int n) {
  Int previous = 1;
  int sign = 1;
  for (int k = 0; k < n; ++k) {
    int p = k;
    while (p < n && m[static_cast<size_t>(p * n + k)] == 0) ++p;
    if (p == n) return 0;
    if (p != k) {
      for (int c = 0; c < n; ++c) std::swap(m[static_cast<size_t>(p * n + c)], m[static_cast<size_t>(k * n + c)]);
      sign = -sign;
    }
    const Int pivot = m[static_cast<size_t>(k * n + k)];
    for (int i = k + 1; i < n; ++i)
      for (int j = k + 1; j < n; ++j) {
        Int& x = m[static_cast<size_t>(i * n + j)];
        x = (x * pivot - m[static_cast<size_t>(i * n + k)] * m[static_cast<size_t>(k * n + j)]) / previous;
      }
    previous = pivot;
  }
  return sign * m[static_cast<size_t>(n * n - 1)];
}

int rank(const std::vector<Vec6<Int>>& rows) {
  std::vector<Vec6<Int>> m = rows;
  int r = 0;
  for (int c = 0; c < 6 && r < static_cast<int>(m.size()); ++c) {
    int p = r;
    while (p < static_cast<int>(m.size()) && m[static_cast<size_t>(p)][c] == 0) ++p;
    if (p == static_cast<int>(m.size())) continue;
    std::swap(m[static_cast<size_t>(p)], m[static_cast<size_t>(r)]);
    for (int i = r + 1; i < static_cast<int>(m.size()); ++i) {
      const Int f = m[static_cast<size_t>(i)][c], g = m[static_cast<size_t>(r)][c];
      for (int k = 0; k < 6; ++k)
        m[static_cast<size_t>(i)][k] = m[static_cast<size_t>(i)][k] * g - m[static_cast<size_t>(r)][k] * f;
    }
    ++r;
  }
  return r;
}

void for_each_kernel_of_five(const std::vector<Vec6<Int>>& rows,
                             const std::function<void(const Vec6<Int>&)>& visit, WorkBudget& budget) {
  // minor[L][mask]: the L x L minor of the first L chosen rows on the columns
  // of mask (|mask| = L). Expanding along the newest row: for the columns
  // c_0 < ... < c_{L-1} of mask, det = sum_j (-1)^(L-1+j) r[c_j] minor[L-1][mask - c_j].
  Int minor[6][64];
  const int k = static_cast<int>(rows.size());
  std::function<void(int, int)> choose = [&](int from, int level) {
    for (int i = from; i < k; ++i) {
      const Vec6<Int>& r = rows[static_cast<size_t>(i)];
      const int L = level + 1;
      budget.charge(1);
      bool nonzero = false;
      for (int mask : column_masks().of_size[L]) {
        Int& out = minor[L][mask];
        if (L == 1) {
          out = r[__builtin_ctz(static_cast<unsigned>(mask))];
        } else {
          out = 0;
          int j = 0;
          for (int c = 0; c < 6; ++c) {
            if (!(mask & (1 << c))) continue;
            const Int& sub = minor[L - 1][mask & ~(1 << c)];
            if (sub != 0 && r[c] != 0) {
              if ((L - 1 + j) % 2 == 0) mpz_addmul(out.get_mpz_t(), r[c].get_mpz_t(), sub.get_mpz_t());
              else mpz_submul(out.get_mpz_t(), r[c].get_mpz_t(), sub.get_mpz_t());
            }
            ++j;
          }
        }
        nonzero = nonzero || out != 0;
      }
      if (!nonzero) continue;  // the chosen rows are dependent: no extension helps
      if (L < 5) {
        choose(i + 1, L);
        continue;
      }
      Vec6<Int> v;
      for (int skip = 0; skip < 6; ++skip) {
        const Int& d = minor[5][63 & ~(1 << skip)];
        v[skip] = skip % 2 == 0 ? d : Int(-d);
      }
      visit(v);
    }
  };
  choose(0, 0);
}

int sign_of_product(const Vec6<Int>& a, const Vec6<Int>& b) {
  thread_local Int s;
  mpz_mul(s.get_mpz_t(), a[0].get_mpz_t(), b[0].get_mpz_t());
  for (int k = 1; k < 6; ++k) mpz_addmul(s.get_mpz_t(), a[k].get_mpz_t(), b[k].get_mpz_t());
  return sgn(s);
}

// extreme_rays: checker/extreme_rays.cpp.

}  // namespace psp::check
