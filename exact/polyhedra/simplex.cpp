#include "exact/polyhedra/simplex.hpp"

#include <cmath>

namespace psp {

namespace {

// Solves the square system M x = b (M is n x n, given with b as an n x (n+1)
// row-major augmented matrix) exactly: x = num / den with den > 0. False when
// M is singular. Fraction-free: Bareiss forward elimination, then the
// fraction-free back substitution, every division exact.
bool solve_fraction_free(std::vector<Int> a, int n, std::vector<Int>& num, Int& den) {
  const int w = n + 1;
  auto at = [&](int r, int c) -> Int& { return a[static_cast<size_t>(r * w + c)]; };
  Int previous = 1;
  for (int k = 0; k < n; ++k) {
    int p = k;
    while (p < n && at(p, k) == 0) ++p;
    if (p == n) return false;
    if (p != k)
      for (int c = 0; c < w; ++c) std::swap(at(p, c), at(k, c));
    for (int i = k + 1; i < n; ++i) {
      for (int j = k + 1; j < w; ++j) {
        at(i, j) = at(i, j) * at(k, k) - at(i, k) * at(k, j);
        mpz_divexact(at(i, j).get_mpz_t(), at(i, j).get_mpz_t(), previous.get_mpz_t());
      }
      at(i, k) = 0;
    }
    previous = at(k, k);
  }
  den = at(n - 1, n - 1);  // det M up to the sign of the row swaps
  num.assign(static_cast<size_t>(n), Int(0));
  for (int i = n - 1; i >= 0; --i) {
    Int s = den * at(i, n);
    for (int j = i + 1; j < n; ++j) s -= at(i, j) * num[static_cast<size_t>(j)];
    mpz_divexact(num[static_cast<size_t>(i)].get_mpz_t(), s.get_mpz_t(), at(i, i).get_mpz_t());
  }
  if (den < 0) {
    den = -den;
    for (auto& x : num) x = -x;
  }
  return true;
}

}  // namespace

MembershipAnswer<Int> cone_membership_guided(const std::vector<std::vector<Int>>& columns,
                                             const std::vector<Int>& b, GuidedStats* stats) {
  const size_t d = b.size(), m = columns.size();
  // The double run on an equilibrated copy: each coordinate (row) scaled by
  // its largest entry, then each column to unit size. Row scaling keeps
  // every lambda, column scaling multiplies it by a positive factor: the
  // optimal bases are the same.
  std::vector<double> row_scale(d, 0.0);
  for (const auto& c : columns)
    for (size_t k = 0; k < d; ++k) row_scale[k] = std::max(row_scale[k], std::fabs(c[k].get_d()));
  for (size_t k = 0; k < d; ++k) row_scale[k] = row_scale[k] > 0 ? 1 / row_scale[k] : 1;
  auto to_double = [&](const std::vector<Int>& v) {
    std::vector<double> out(v.size());
    double big = 0;
    for (size_t k = 0; k < v.size(); ++k) {
      out[k] = v[k].get_d() * row_scale[k];
      big = std::max(big, std::fabs(out[k]));
    }
    if (big > 0)
      for (auto& x : out) x /= big;
    return out;
  };
  std::vector<std::vector<double>> dc;
  dc.reserve(m);
  for (const auto& c : columns) dc.push_back(to_double(c));
  SimplexOptions loose;
  loose.tolerance = 1e-6;  // loose: the exact check below has the last word
  loose.max_pivots = 500;
  bool ok = false;
  MembershipAnswer<double> guess;
  try {
    guess = cone_membership(dc, to_double(b), loose);
    ok = guess.member;
  } catch (const std::exception&) {
    ok = false;
  }
  if (ok) {
    // The exact solution on the proposed basis.
    const int n = static_cast<int>(d);
    std::vector<Int> aug(static_cast<size_t>(n * (n + 1)));
    for (int k = 0; k < n; ++k) {
      const int col = guess.basis[static_cast<size_t>(k)];
      for (int r = 0; r < n; ++r)
        aug[static_cast<size_t>(r * (n + 1) + k)] =
            col < static_cast<int>(m) ? columns[static_cast<size_t>(col)][static_cast<size_t>(r)]
                                      : Int(r == col - static_cast<int>(m) ? 1 : 0);
      aug[static_cast<size_t>(k * (n + 1) + n)] = b[static_cast<size_t>(k)];
    }
    std::vector<Int> x;
    Int den;
    if (solve_fraction_free(aug, n, x, den)) {
      bool valid = true;
      MembershipAnswer<Int> out;
      out.member = true;
      out.lambda.assign(m, Int(0));
      out.denominator = den;
      for (int k = 0; k < n && valid; ++k) {
        const int col = guess.basis[static_cast<size_t>(k)];
        if (col < static_cast<int>(m)) {
          valid = x[static_cast<size_t>(k)] >= 0;
          out.lambda[static_cast<size_t>(col)] = x[static_cast<size_t>(k)];
        } else {
          valid = x[static_cast<size_t>(k)] == 0;  // artificials must vanish
        }
      }
      if (valid) {
        if (stats) ++stats->guided;
        return out;
      }
    }
  }
  if (stats) ++stats->fallbacks;
  return cone_membership(columns, b);
}

std::optional<FarkasCombination> farkas_combination(const std::vector<Vec6<Int>>& a,
                                                    const Vec6<Int>& t, GuidedStats* stats) {
  std::vector<std::vector<Int>> columns;
  columns.reserve(a.size());
  for (const auto& row : a) columns.emplace_back(row.begin(), row.end());
  MembershipAnswer<Int> r = cone_membership_guided(columns, std::vector<Int>(t.begin(), t.end()), stats);
  if (!r.member) return std::nullopt;
  return FarkasCombination{std::move(r.lambda), r.denominator};
}

}  // namespace psp
