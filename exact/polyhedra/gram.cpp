#include "exact/polyhedra/gram.hpp"

#include "exact/polyhedra/vector_store.hpp"

#include <cassert>
#include <cmath>

namespace psp {

std::array<Interval, 6> Filter<Int>::enclosure(const Approx& a) {
  const RoundToNearestScope nearest;
  std::array<Interval, 6> out;
  for (int k = 0; k < 6; ++k) {
    assert(std::isfinite(a.v[k]) && std::fabs(a.v[k]) <= 1);
    const double r = std::fabs(a.v[k]) * 0x1p-51 + 0x1p-1074;
    out[k] = {a.v[k] - r, a.v[k] + r};
    assert(out[k].valid() && out[k].finite());
  }
  return out;
}

FilteredGram::FilteredGram(const Generators<Int>& g,
                           const std::vector<std::array<double, 6>>& approx,
                           const std::vector<long>& bits)
    : g_(g), n_(static_cast<int>(g.size())), bits_(bits) {
  const RoundToNearestScope nearest;  // the enclosures' proof is for this mode
  top_ = 0;
  for (long b : bits) top_ = std::max(top_, b);
  const size_t n = g.size();
  approx_.resize(n * n);
  // G_ij enclosed by the static dot-product bound (proofs-notes/
  // interval-filter.md, "The static Gram enclosure"): s = fl(side) of the
  // doubles, m = fl(sum |products|), r = m 2^-46 + 2^-999 covers both the
  // error of s and the rounding of s -+ r, so [s - r, s + r] contains the
  // exact G_ij of the scaled generators.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) {
      const auto& a = approx[i];
      const auto& b = approx[j];
      const double p0 = a[0] * b[3], p1 = a[1] * b[4], p2 = a[2] * b[5];
      const double p3 = a[3] * b[0], p4 = a[4] * b[1], p5 = a[5] * b[2];
      const double s = ((p0 + p1) + (p2 + p3)) + (p4 + p5);
      const double m = ((std::fabs(p0) + std::fabs(p1)) + (std::fabs(p2) + std::fabs(p3))) +
                       (std::fabs(p4) + std::fabs(p5));
      const double r = m * 0x1p-46 + 0x1p-999;
      const Interval e{s - r, s + r};
      assert(e.valid() && e.finite());  // entries of size <= 1: |G_ij| <= 6
      approx_[i * n + j] = approx_[j * n + i] = e;
    }
}

Vec6<Rat> FilteredGram::generator(int i) const {
  Vec6<Rat> v;
  const auto shift = static_cast<mp_bitcnt_t>(top_ - bits_[static_cast<size_t>(i)]);
  for (int k = 0; k < 6; ++k) {
    Int c = g_[static_cast<size_t>(i)][k];
    mpz_mul_2exp(c.get_mpz_t(), c.get_mpz_t(), shift);
    v[k] = Rat(c);
  }
  return v;
}

const Int& FilteredGram::exact(int i, int j) {
  if (exact_.empty()) {
    exact_.resize(static_cast<size_t>(n_ * n_));
    have_exact_.assign(static_cast<size_t>(n_ * n_), 0);
  }
  const size_t at = static_cast<size_t>(i * n_ + j);
  if (!have_exact_[at]) {
    Int s = side(g_[static_cast<size_t>(i)], g_[static_cast<size_t>(j)]);
    const auto shift = static_cast<mp_bitcnt_t>(2 * top_ - bits_[static_cast<size_t>(i)] -
                                                bits_[static_cast<size_t>(j)]);
    mpz_mul_2exp(s.get_mpz_t(), s.get_mpz_t(), shift);
    exact_[at] = s;
    exact_[static_cast<size_t>(j * n_ + i)] = s;
    have_exact_[at] = have_exact_[static_cast<size_t>(j * n_ + i)] = 1;
  }
  return exact_[at];
}

int FilteredGram::sign(int i, int j, int sigma) {
  // Comparisons only: no rounding, no guard needed.
  const FilterSign s = approx_[static_cast<size_t>(i * n_ + j)].certain_sign();
  if (decided(s)) return sigma * sign_of(s);
  ++fallbacks;
  return sigma * sgn(exact(i, j));
}

bool FilteredGram::negative_point(const std::vector<int>& j, int sigma, std::vector<Rat>& x) {
  // Filter: Cramer's rule in intervals; the common scale multiplies every
  // x_i by one positive factor, so it keeps their signs.
  const RoundToNearestScope nearest;
  const Interval minus_one = Interval::exact(-1);
  Interval det;
  std::vector<Interval> num;
  gram_detail::cramer<Interval>(
      j,
      [&](int r, int c) {
        const Interval v = approx_[static_cast<size_t>(r * n_ + c)];
        return sigma < 0 ? -v : v;
      },
      minus_one, det, num);
  const FilterSign ds = det.certain_sign();
  if (decided(ds)) {
    bool all_positive = true;
    for (const auto& v : num) {
      const FilterSign s = v.certain_sign();
      if (decided(s) && s != ds) return false;  // some x_i < 0 for sure
      all_positive = all_positive && s == ds;
    }
    // Every x_i = num_i / det > 0 for sure: a witness exists; its exact
    // coordinates only when asked (proofs-notes/skips.md).
    if (all_positive && !points) {
      x.clear();
      return true;
    }
  }
  // Undecided, or a candidate witness: compute it exactly.
  ++fallbacks;
  Int d;
  std::vector<Int> n;
  gram_detail::cramer<Int>(
      j, [&](int r, int c) { return sigma < 0 ? Int(-exact(r, c)) : exact(r, c); }, Int(-1), d, n);
  const int s = sgn(d);
  if (s == 0) return false;
  for (const auto& v : n)
    if (sgn(v) != s) return false;
  x.resize(n.size());
  for (size_t i = 0; i < n.size(); ++i) {
    x[i] = Rat(n[i], d);
    x[i].canonicalize();
  }
  return true;
}

bool FilteredGram::zero_point(const std::vector<int>& j, int sigma, std::vector<Rat>& v) {
  const RoundToNearestScope nearest;
  Interval det;
  std::vector<Interval> num;
  gram_detail::cramer<Interval>(
      j, [&](int r, int c) { return approx_[static_cast<size_t>(r * n_ + c)]; },
      Interval::exact(-1), det, num);
  if (decided(det.certain_sign())) return false;  // nonsingular for sure
  ++fallbacks;
  Matrix<Rat> mj(j.size(), std::vector<Rat>(j.size()));
  for (size_t r = 0; r < j.size(); ++r)
    for (size_t c = 0; c < j.size(); ++c) {
      mj[r][c] = Rat(exact(j[r], j[c]));
      if (sigma < 0) mj[r][c] = -mj[r][c];
    }
  return gram_detail::unique_positive_null(g_, j, mj, v, 0);
}

}  // namespace psp
