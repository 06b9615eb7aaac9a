// Exact (or float) dense linear algebra on tiny systems (k <= 7): solving,
// rank and a null vector. Gaussian elimination over T's field.
#pragma once

#include "exact/core/arith.hpp"

#include <vector>

namespace psp {

template <class F>
using Matrix = std::vector<std::vector<F>>;

// Reduced row echelon form in place; returns the pivot column of each row.
template <class F>
std::vector<int> row_reduce(Matrix<F>& m, double tolerance = 0) {
  std::vector<int> pivots;
  const size_t rows = m.size();
  if (rows == 0) return pivots;
  const size_t cols = m[0].size();
  size_t r = 0;
  for (size_t c = 0; c < cols && r < rows; ++c) {
    size_t p = r;
    while (p < rows && Arith<F>::sign(m[p][c], tolerance) == 0) ++p;
    if (p == rows) continue;
    std::swap(m[p], m[r]);
    const F inv = F(1) / m[r][c];
    for (size_t k = c; k < cols; ++k) m[r][k] *= inv;
    for (size_t i = 0; i < rows; ++i) {
      if (i == r || Arith<F>::sign(m[i][c]) == 0) continue;
      const F f = m[i][c];
      for (size_t k = c; k < cols; ++k) m[i][k] -= f * m[r][k];
    }
    pivots.push_back(static_cast<int>(c));
    ++r;
  }
  return pivots;
}

// Solves A x = b for square A; false when A is singular.
template <class F>
bool solve_square(Matrix<F> a, const std::vector<F>& b, std::vector<F>& x,
                  double tolerance = 0) {
  const size_t n = a.size();
  for (size_t i = 0; i < n; ++i) a[i].push_back(b[i]);
  const auto piv = row_reduce(a, tolerance);
  if (piv.size() != n || (n > 0 && piv.back() != static_cast<int>(n) - 1)) return false;
  x.resize(n);
  for (size_t i = 0; i < n; ++i) x[i] = a[i][n];
  return true;
}

template <class F>
int rank_of(Matrix<F> m, double tolerance = 0) {
  return static_cast<int>(row_reduce(m, tolerance).size());
}

// When the null space of A (rows x cols) has dimension exactly one, its
// generator; otherwise an empty vector.
template <class F>
std::vector<F> unique_null_vector(Matrix<F> a, double tolerance = 0) {
  const size_t cols = a.empty() ? 0 : a[0].size();
  const auto piv = row_reduce(a, tolerance);
  if (piv.size() + 1 != cols) return {};
  std::vector<char> is_pivot(cols, 0);
  for (int p : piv) is_pivot[static_cast<size_t>(p)] = 1;
  size_t free_col = 0;
  while (is_pivot[free_col]) ++free_col;
  std::vector<F> v(cols, F(0));
  v[free_col] = 1;
  for (size_t r = 0; r < piv.size(); ++r) v[static_cast<size_t>(piv[r])] = -a[r][free_col];
  return v;
}

}  // namespace psp
