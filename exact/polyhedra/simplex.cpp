#include "exact/polyhedra/simplex.hpp"

#include "exact/polyhedra/wide_solve.hpp"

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

namespace {

// The exact solution on a proposed basis, checked: lambda >= 0 and every
// artificial in the basis zero. The fixed-width solve first (the same
// integers when it fits), GMP past it.
bool exact_on_basis(const std::vector<const Int*>& columns, const Int* b, size_t d,
                    const std::vector<int>& basis, MembershipAnswer<Int>& out) {
  const int n = static_cast<int>(d), m = static_cast<int>(columns.size());
  auto entry = [&](int r, int k) -> const Int* {  // row r of the basis's column k, or nullptr: 0/1
    const int col = basis[static_cast<size_t>(k)];
    return col < m ? &columns[static_cast<size_t>(col)][r] : nullptr;
  };
  auto unit = [&](int r, int k) { return r == basis[static_cast<size_t>(k)] - m ? 1 : 0; };
  std::vector<Int> x;
  Int den;
  bool solved = false;
  constexpr int kMaxWide = 8, kLimbs = 4;
  if (n <= kMaxWide) {
    WideInt<kLimbs> aug[kMaxWide * (kMaxWide + 1)], num[kMaxWide], wden;
    bool fits = true;
    for (int r = 0; r < n && fits; ++r) {
      for (int k = 0; k < n && fits; ++k) {
        const Int* e = entry(r, k);
        if (e) fits = aug[r * (n + 1) + k].set(e->get_mpz_t());
        else aug[r * (n + 1) + k].set_i64(unit(r, k));
      }
      if (fits) fits = aug[r * (n + 1) + n].set(b[r].get_mpz_t());
    }
    const WideSolve w = fits ? solve_fraction_free_wide(aug, n, num, wden) : WideSolve::Overflow;
    if (w == WideSolve::Singular) return false;
    if (w == WideSolve::Solved) {
      // Check the signs before anything is converted.
      for (int k = 0; k < n; ++k) {
        const bool lambda = basis[static_cast<size_t>(k)] < m;
        if (lambda ? num[k].sign() < 0 : !num[k].is_zero()) return false;
      }
      out.member = true;
      out.lambda.assign(static_cast<size_t>(m), Int(0));
      wden.get(out.denominator.get_mpz_t());
      for (int k = 0; k < n; ++k)
        if (basis[static_cast<size_t>(k)] < m && !num[k].is_zero())
          num[k].get(out.lambda[static_cast<size_t>(basis[static_cast<size_t>(k)])].get_mpz_t());
      return true;
    }
  }
  std::vector<Int> aug(static_cast<size_t>(n * (n + 1)));
  for (int r = 0; r < n; ++r) {
    for (int k = 0; k < n; ++k) {
      const Int* e = entry(r, k);
      aug[static_cast<size_t>(r * (n + 1) + k)] = e ? *e : Int(unit(r, k));
    }
    aug[static_cast<size_t>(r * (n + 1) + n)] = b[r];
  }
  solved = solve_fraction_free(std::move(aug), n, x, den);
  if (!solved) return false;
  out.member = true;
  out.lambda.assign(static_cast<size_t>(m), Int(0));
  out.denominator = den;
  for (int k = 0; k < n; ++k) {
    const int col = basis[static_cast<size_t>(k)];
    if (col < m) {
      if (x[static_cast<size_t>(k)] < 0) return false;
      out.lambda[static_cast<size_t>(col)] = x[static_cast<size_t>(k)];
    } else if (x[static_cast<size_t>(k)] != 0) {
      return false;  // artificials must vanish
    }
  }
  return true;
}

// The guided membership over columns given as pointers to d integers each
// (no copies of the integers; the exact simplex fallback copies them).
MembershipAnswer<Int> guided(const std::vector<const Int*>& columns, const Int* b, size_t d,
                             GuidedStats* stats) {
  const size_t m = columns.size();
  // The double run on an equilibrated copy: each coordinate (row) scaled by
  // its largest entry, then each column to unit size. Row scaling keeps
  // every lambda, column scaling multiplies it by a positive factor: the
  // optimal bases are the same. Scratch reused across calls.
  thread_local std::vector<double> row_scale;
  thread_local std::vector<std::vector<double>> dc;
  thread_local std::vector<double> db;
  row_scale.assign(d, 0.0);
  for (const Int* c : columns)
    for (size_t k = 0; k < d; ++k) row_scale[k] = std::max(row_scale[k], std::fabs(c[k].get_d()));
  for (size_t k = 0; k < d; ++k) row_scale[k] = row_scale[k] > 0 ? 1 / row_scale[k] : 1;
  auto to_double = [&](const Int* v, std::vector<double>& out) {
    out.resize(d);
    double big = 0;
    for (size_t k = 0; k < d; ++k) {
      out[k] = v[k].get_d() * row_scale[k];
      big = std::max(big, std::fabs(out[k]));
    }
    if (big > 0)
      for (auto& x : out) x /= big;
  };
  dc.resize(m);
  for (size_t j = 0; j < m; ++j) to_double(columns[j], dc[j]);
  to_double(b, db);
  SimplexOptions loose;
  loose.tolerance = 1e-6;  // loose: the exact check below has the last word
  loose.max_pivots = 500;
  bool ok = false;
  MembershipAnswer<double> guess;
  try {
    guess = cone_membership(dc, db, loose);
    ok = guess.member;
  } catch (const std::exception&) {
    ok = false;
  }
  MembershipAnswer<Int> out;
  if (ok && exact_on_basis(columns, b, d, guess.basis, out)) {
    if (stats) ++stats->guided;
    return out;
  }
  if (stats) ++stats->fallbacks;
  std::vector<std::vector<Int>> copy;
  copy.reserve(m);
  for (const Int* c : columns) copy.emplace_back(c, c + d);
  return cone_membership(copy, std::vector<Int>(b, b + d));
}

}  // namespace

MembershipAnswer<Int> cone_membership_guided(const std::vector<std::vector<Int>>& columns,
                                             const std::vector<Int>& b, GuidedStats* stats) {
  std::vector<const Int*> cols;
  cols.reserve(columns.size());
  for (const auto& c : columns) cols.push_back(c.data());
  return guided(cols, b.data(), b.size(), stats);
}

std::optional<FarkasCombination> farkas_combination(const std::vector<const Vec6<Int>*>& a,
                                                    const Vec6<Int>& t, GuidedStats* stats) {
  std::vector<const Int*> cols;
  cols.reserve(a.size());
  for (const auto* row : a) cols.push_back(row->data());
  MembershipAnswer<Int> r = guided(cols, t.data(), 6, stats);
  if (!r.member) return std::nullopt;
  return FarkasCombination{std::move(r.lambda), r.denominator};
}

std::optional<FarkasCombination> farkas_combination(const std::vector<Vec6<Int>>& a,
                                                    const Vec6<Int>& t, GuidedStats* stats) {
  std::vector<const Vec6<Int>*> rows;
  rows.reserve(a.size());
  for (const auto& row : a) rows.push_back(&row);
  return farkas_combination(rows, t, stats);
}

}  // namespace psp
