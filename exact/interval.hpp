// Interval arithmetic for floating-point filters of exact predicates.
//
// Each operation is computed in double with round-to-nearest and its result
// widened outwards by at least two ulps, which encloses the exact result of
// the operation on the enclosed reals: the rounding error of one IEEE
// operation is at most half an ulp. No rounding-mode switches, so it is
// portable; the project builds with -ffp-contract=off so that no fused
// multiply-add changes the rounding (proofs-notes/interval-filter.md).
#pragma once

#include "exact/numbers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace psp {

struct Interval {
  double lo = 0, hi = 0;

  // Moving a round-to-nearest result by |x| 2^-51 (at least two ulps) plus
  // the smallest subnormal steps over its rounding error, and the step's
  // own rounding cannot undo that. An infinite x gives NaN, which every
  // caller reads as "undecided".
  static double down(double x) { return x - (std::fabs(x) * 0x1p-51 + 0x1p-1074); }
  static double up(double x) { return x + (std::fabs(x) * 0x1p-51 + 0x1p-1074); }

  static Interval exact(double x) { return {x, x}; }

  // +1 or -1 when the sign is certain, 0 when the interval contains zero
  // (which decides nothing: use the exact value).
  int certain_sign() const { return lo > 0 ? 1 : hi < 0 ? -1 : 0; }  // NaN: 0
  bool contains_zero() const { return lo <= 0 && hi >= 0; }
};

inline Interval operator+(const Interval& a, const Interval& b) {
  return {Interval::down(a.lo + b.lo), Interval::up(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
  return {Interval::down(a.lo - b.hi), Interval::up(a.hi - b.lo)};
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator*(const Interval& a, const Interval& b) {
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  // NaN from 0 * inf can only arise from infinite bounds: give up (whole line).
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4))
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  return {Interval::down(std::min({p1, p2, p3, p4})), Interval::up(std::max({p1, p2, p3, p4}))};
}
inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) { return a = a - b; }

// An interval enclosing x * 2^-shift (shift chosen by the caller so that
// values stay in double's range; a common shift scales every value alike).
inline Interval to_interval(const Int& x, long shift = 0) {
  long e = 0;
  const double m = mpz_get_d_2exp(&e, x.get_mpz_t());  // |m| in [0.5, 1), truncated
  const double d = std::ldexp(m, static_cast<int>(std::clamp(e - shift, -2000L, 2000L)));
  return {Interval::down(d), Interval::up(d)};
}

// The binary exponent of |x| (0 for x = 0): |x| < 2^bits(x).
inline long bit_length(const Int& x) { return static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2)); }

}  // namespace psp
