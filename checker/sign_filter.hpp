// A floating-point filter for the signs of sums of integer products (the
// checker's own; issue 12). It only ever *skips* exact work: a sign is
// taken from doubles when the computed value is farther from zero than a
// proven bound on its error, and "undecided" sends the caller to GMP. No
// geometric sign is ever compared to an epsilon: the bound is a rigorous
// forward error bound (docs/trust-base.md, "Floating-point filters").
//
// The bound. Every value here is a sum of terms, each a signed product of
// at most 6 integers, evaluated in double arithmetic (round to nearest)
// from entries converted by mpz_get_d (truncation: relative error below
// 2^-52). A term sees at most m = 26 roundings (a 6 x 6 cofactor
// expansion: 6 conversions, 5 products, 15 additions), so the computed
// value is off by at most gamma_m * P, gamma_m = m u / (1 - m u) < 6e-15
// with u = 2^-52, where P is the same sum over the terms' absolute values.
// P -- or an upper bound on it, such as the product of the rows' 1-norms
// (extreme_rays.cpp) -- is computed alongside in doubles, from below by at
// most that factor; kRelative = 1e-13 covers gamma_m / (1 - gamma_m) more
// than fifteen times.
// Integers have magnitude >= 1, so no term underflows; P above kMaxBound
// (or infinite, or NaN) means "undecided", so nothing overflows unseen.
#pragma once

#include "exact/core/plucker.hpp"

#include <array>
#include <cmath>

namespace psp::check {

struct SignFilter {
  static constexpr double kRelative = 1e-13;
  static constexpr double kMaxBound = 1e290;
  // Entries longer than this many bits are not converted (mpz_get_d of a
  // huge number is system dependent): their values are undecided.
  static constexpr size_t kMaxBits = 900;

  // +1, -1 or 0 when the value v with absolute-value sum p decides its
  // sign; 2 when it does not. 0 is decided only by p == 0 (every term is
  // exactly zero: a product of doubles each of magnitude >= 1 or 0).
  static int sign(double v, double p) {
    if (!(p < kMaxBound)) return 2;
    if (p == 0) return 0;
    if (v > kRelative * p) return 1;
    if (v < -kRelative * p) return -1;
    return 2;
  }
};

// An integer 6-vector as doubles, or not representable (ok == false).
struct Approx6 {
  std::array<double, 6> v{};
  bool ok = true;
  Approx6() = default;
  explicit Approx6(const Vec6<Int>& x) {
    for (int k = 0; k < 6; ++k) {
      if (mpz_sizeinbase(x[k].get_mpz_t(), 2) > SignFilter::kMaxBits) {
        ok = false;
        return;
      }
      v[k] = mpz_get_d(x[k].get_mpz_t());
    }
  }
};

// sign(a . b) by the filter when both are representable, else exactly.
inline int filtered_sign_of_product(const Vec6<Int>& a, const Approx6& ad, const Vec6<Int>& b, const Approx6& bd,
                                    int (*exact)(const Vec6<Int>&, const Vec6<Int>&)) {
  if (ad.ok && bd.ok) {
    double s = 0, p = 0;
    for (int k = 0; k < 6; ++k) {
      s += ad.v[k] * bd.v[k];
      p += std::fabs(ad.v[k] * bd.v[k]);
    }
    const int t = SignFilter::sign(s, p);
    if (t != 2) return t;
  }
  return exact(a, b);
}

}  // namespace psp::check
