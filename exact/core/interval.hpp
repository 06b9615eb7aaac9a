// Interval arithmetic for floating-point filters of exact predicates.
//
// Each operation is computed in double with round-to-nearest and its result
// widened outwards by at least two ulps, which encloses the exact result of
// the operation on the enclosed reals: the rounding error of one IEEE
// operation is at most half an ulp. The project builds with -ffp-contract=off
// so that no fused multiply-add changes the rounding
// (proofs-notes/interval-filter.md).
//
// That proof is for round-to-nearest. The filtered predicates built on these
// intervals (FilteredGram, Filter<Int>::enclosure) therefore open a
// RoundToNearestScope on entry: whatever mode the caller left the FPU in
// (the Parma Polyhedra Library leaves it rounding upwards), they compute in
// round-to-nearest and give the caller's mode back on exit.
#pragma once

#include "exact/core/numbers.hpp"

#include <algorithm>
#include <cassert>
#include <cfenv>
#include <cmath>
#include <limits>

#if defined(__SSE2_MATH__)
#include <xmmintrin.h>
#define PSP_ROUNDING_FROM_MXCSR 1
#endif

namespace psp {

// What a filter says about a sign: certainly negative, certainly positive,
// or uncertain (then the exact computation decides). Its value as an int is
// the sign, 0 for Uncertain -- never read it as "zero".
enum class FilterSign : signed char { Negative = -1, Uncertain = 0, Positive = 1 };
inline bool decided(FilterSign s) { return s != FilterSign::Uncertain; }
inline int sign_of(FilterSign s) {  // only for a decided sign
  assert(decided(s));
  return static_cast<int>(s);
}
inline FilterSign negate(FilterSign s) { return static_cast<FilterSign>(-static_cast<int>(s)); }

// The current rounding mode of double arithmetic, as a FE_* value. On
// x86-64 doubles are computed in SSE, whose mode is in MXCSR (fegetround
// reads the x87 control word, which a program may have set apart).
inline int rounding_mode() {
#ifdef PSP_ROUNDING_FROM_MXCSR
  switch ((_mm_getcsr() >> 13) & 3u) {
    case 0: return FE_TONEAREST;
    case 1: return FE_DOWNWARD;
    case 2: return FE_UPWARD;
    default: return FE_TOWARDZERO;
  }
#else
  return std::fegetround();
#endif
}

// Round-to-nearest for its lifetime, the caller's mode restored after. Costs
// one read of the mode when it is already round-to-nearest (the usual case);
// switches only when it is not.
class RoundToNearestScope {
 public:
  RoundToNearestScope() : saved_(rounding_mode()) {
    if (saved_ != FE_TONEAREST) std::fesetround(FE_TONEAREST);
  }
  ~RoundToNearestScope() {
    if (saved_ != FE_TONEAREST) std::fesetround(saved_);
  }
  RoundToNearestScope(const RoundToNearestScope&) = delete;
  RoundToNearestScope& operator=(const RoundToNearestScope&) = delete;
  bool switched() const { return saved_ != FE_TONEAREST; }

 private:
  int saved_;
};

struct Interval {
  double lo = 0, hi = 0;

  // Moving a round-to-nearest result x by r = |x| 2^-51 + 2^-1074 steps over
  // its rounding error (proofs-notes/interval-filter.md): the error is at
  // most half an ulp of x, r is at least two ulps of x (|x| 2^-51 is exact,
  // or subnormal and then 2^-1074 is an ulp), and the rounding of x - r
  // itself moves it by at most half an ulp of x - r <= one ulp of x: so
  // down(x) <= x - r + ulp(x) <= x - ulp(x) < the exact value. Likewise up.
  // An infinite x gives NaN, which every caller reads as "uncertain".
  static double down(double x) { return x - (std::fabs(x) * 0x1p-51 + 0x1p-1074); }
  static double up(double x) { return x + (std::fabs(x) * 0x1p-51 + 0x1p-1074); }

  static Interval exact(double x) { return {x, x}; }

  // The invariant: lo <= hi, or a NaN bound (an overflowed computation,
  // read as "uncertain").
  bool valid() const { return !(lo > hi); }
  bool finite() const { return std::isfinite(lo) && std::isfinite(hi); }

  // Positive or Negative when the interval excludes zero; Uncertain when it
  // contains zero or a bound is NaN.
  FilterSign certain_sign() const {
    assert(valid());
    return lo > 0 ? FilterSign::Positive : hi < 0 ? FilterSign::Negative : FilterSign::Uncertain;
  }
  bool contains_zero() const { return lo <= 0 && hi >= 0; }
};

inline Interval operator+(const Interval& a, const Interval& b) {
  assert(a.valid() && b.valid());
  return {Interval::down(a.lo + b.lo), Interval::up(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
  assert(a.valid() && b.valid());
  return {Interval::down(a.lo - b.hi), Interval::up(a.hi - b.lo)};
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator*(const Interval& a, const Interval& b) {
  assert(a.valid() && b.valid());
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  // NaN from 0 * inf can only arise from infinite bounds: give up (whole line).
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4))
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const Interval r{Interval::down(std::min({p1, p2, p3, p4})), Interval::up(std::max({p1, p2, p3, p4}))};
  assert(r.valid());
  return r;
}
inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) { return a = a - b; }

// An interval enclosing x * 2^-shift (shift chosen by the caller so that
// values stay in double's range; a common shift scales every value alike).
// Round-to-nearest is the caller's to ensure (a RoundToNearestScope).
inline Interval to_interval(const Int& x, long shift = 0) {
  long e = 0;
  const double m = mpz_get_d_2exp(&e, x.get_mpz_t());  // |m| in [0.5, 1), truncated
  const double d = std::ldexp(m, static_cast<int>(std::clamp(e - shift, -2000L, 2000L)));
  return {Interval::down(d), Interval::up(d)};
}

// An interval enclosing the rational x: the point x when x is an integer
// that a double holds exactly; otherwise mpq_get_d truncates towards zero,
// an error below one ulp (or below the least subnormal), which the outward
// steps of down/up cover; a value beyond double's range gives the whole line.
inline Interval to_interval(const Rat& x) {
  // An integer (most scenes' coordinates): mpz_get_d truncates too, and is
  // much cheaper than mpq_get_d's division.
  if (mpz_cmp_ui(x.get_den_mpz_t(), 1) == 0) {
    const double d = mpz_get_d(x.get_num_mpz_t());
    // At most 53 significant bits: d is x exactly, the point interval. (The
    // outward step would make an exact 0 into [-2^-1074, 2^-1074], whose
    // subnormal bounds cost a microcode assist in every product with them:
    // measured on the cities' shaft planes and vertices at z = 0, issue 12.)
    if (mpz_sizeinbase(x.get_num_mpz_t(), 2) <= 53) return {d, d};
    if (std::isfinite(d)) return {Interval::down(d), Interval::up(d)};
  }
  const double d = mpq_get_d(x.get_mpq_t());
  if (!std::isfinite(d))
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  return {Interval::down(d), Interval::up(d)};
}

// The binary exponent of |x| (0 for x = 0): |x| < 2^bits(x).
inline long bit_length(const Int& x) { return static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2)); }

}  // namespace psp
