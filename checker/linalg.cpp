#include "checker/linalg.hpp"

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

Vec6<Int> kernel_of_five(const Vec6<Int>* rows[5]) {
  Vec6<Int> v;
  for (int skip = 0; skip < 6; ++skip) {
    std::vector<Int> m;
    m.reserve(25);
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 6; ++c)
        if (c != skip) m.push_back((*rows[r])[c]);
    const Int d = determinant(m, 5);
    v[skip] = (skip % 2 == 0) ? d : Int(-d);
  }
  // Primitive, so that equal rays compare equal.
  Int g = 0;
  for (const auto& c : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
  if (g > 1)
    for (auto& c : v) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
  return v;
}

}  // namespace psp::check
