// The few number-type operations the templated algorithms need beyond + - *.
//
// Exact types decide signs exactly. The float build's tolerance is an
// explicit, named parameter of the float instantiation (issue 5); it never
// appears in the exact build.
#pragma once

#include "exact/core/numbers.hpp"
#include "exact/core/plucker.hpp"
#include "exact/core/wide_int.hpp"
#include "exact/core/wide_primitive.hpp"

#include <algorithm>
#include <cmath>

namespace psp {

template <class T>
struct Arith;

template <>
struct Arith<Rat> {
  static constexpr bool exact = true;
  using Field = Rat;
  static int sign(const Rat& x, double /*tolerance*/ = 0) { return sgn(x); }
};

template <>
struct Arith<Int> {
  static constexpr bool exact = true;
  using Field = Rat;  // where divisions land
  static int sign(const Int& x, double /*tolerance*/ = 0) { return sgn(x); }
  // out = (a*p - b*q) / d, the division being exact (fraction-free pivoting).
  static void pivot(Int& out, const Int& a, const Int& p, const Int& b, const Int& q,
                    const Int& d, Int& scratch) {
    mpz_mul(scratch.get_mpz_t(), a.get_mpz_t(), p.get_mpz_t());
    mpz_submul(scratch.get_mpz_t(), b.get_mpz_t(), q.get_mpz_t());
    mpz_divexact(out.get_mpz_t(), scratch.get_mpz_t(), d.get_mpz_t());
  }
  // A canonical positive multiple: the primitive integer vector.
  static void normalize(Vec6<Int>& v) { make_primitive(v); }
  // out = cu * v - cv * u, in place (out's limbs are reused).
  static void combine(Vec6<Int>& out, const Int& cu, const Vec6<Int>& v, const Int& cv,
                      const Vec6<Int>& u) {
    for (int k = 0; k < 6; ++k) {
      mpz_mul(out[k].get_mpz_t(), cu.get_mpz_t(), v[k].get_mpz_t());
      mpz_submul(out[k].get_mpz_t(), cv.get_mpz_t(), u[k].get_mpz_t());
    }
  }
  static double magnitude(const Int& x) { return std::fabs(x.get_d()); }
  static void dot_into(Int& out, const Vec6<Int>& a, const Vec6<Int>& b) {
    mpz_mul(out.get_mpz_t(), a[0].get_mpz_t(), b[0].get_mpz_t());
    for (int k = 1; k < 6; ++k) mpz_addmul(out.get_mpz_t(), a[k].get_mpz_t(), b[k].get_mpz_t());
  }

  // The double-description step's arithmetic in fixed-width integers on the
  // stack (exact/core/wide_int.hpp), with GMP as the fallback when an operand
  // or a result would not fit; every fallback adds 1 to `fallbacks`. The
  // widths: a vector's coordinates up to kVecLimbs limbs, a dot product up
  // to kDotLimbs, a combination before its gcd up to kCombLimbs
  // (proofs-notes/bit-bounds.md: at the paper's S = 2^16 rays need 3 limbs).
  static constexpr int kVecLimbs = 4, kDotLimbs = 6, kCombLimbs = 10;
  using WideVec = WideInt<kVecLimbs>;
  // a . r, kept in fixed width when it fits (`wide`), else in `big`.
  struct Dot {
    bool wide = false;
    WideInt<kDotLimbs> w;
    Int big;
  };
  static bool read(WideVec* out, const Vec6<Int>& v) {
    for (int k = 0; k < 6; ++k)
      if (!out[k].set(v[k].get_mpz_t())) return false;
    return true;
  }
  // fixed = false: GMP only (--arith exact, the reference), nothing counted.
  static void dot_into(Dot& out, const Vec6<Int>& a, const Vec6<Int>& b, bool fixed,
                       long& fallbacks) {
    WideVec wa[6], wb[6];
    out.wide = false;
    if (!fixed) {
      dot_into(out.big, a, b);
      return;
    }
    if (read(wa, a) && read(wb, b)) {
      out.w.size = 0;
      bool ok = true;
      for (int k = 0; k < 6 && ok; ++k) ok = add_product(out.w, wa[k], wb[k]);
      if (ok) {
        out.wide = true;
        return;
      }
    }
    ++fallbacks;
    dot_into(out.big, a, b);
  }
  // sign(a . b), exactly: in fixed width when it fits (no allocation: the
  // filter's undecided signs are mostly exact zeros, a hyperplane through a
  // ray), in GMP otherwise. Nothing is counted (not a step's arithmetic).
  static int dot_sign(const Vec6<Int>& a, const Vec6<Int>& b, bool fixed) {
    thread_local Dot d;
    long ignored = 0;
    dot_into(d, a, b, fixed, ignored);
    return d.wide ? d.w.sign() : sgn(d.big);
  }
  static void to_int(Int& out, const Dot& d) {
    if (d.wide)
      d.w.get(out.get_mpz_t());
    else
      out = d.big;
  }
  // out = primitive(cu * v - cv * u) for cu, cv > 0: the new ray of a split.
  static void combine_primitive(Vec6<Int>& out, const Dot& cu, const Vec6<Int>& v, const Dot& cv,
                                const Vec6<Int>& u, bool fixed, long& fallbacks) {
    if (fixed && cu.wide && cv.wide) {
      WideVec wv[6], wu[6];
      if (read(wv, v) && read(wu, u)) {
        // (Dividing gcd(cu, cv) out first was measured: it costs more gcd
        // time than it saves, the content of x lies elsewhere.)
        WideInt<kCombLimbs> x[6];
        bool ok = true;
        for (int k = 0; k < 6 && ok; ++k) {
          ok = mul(x[k], cu.w, wv[k]);
          if (ok) ok = add_product(x[k], cv.w, wu[k], -1);
        }
        if (ok) {
          make_primitive_wide(x);  // one gcd, then Hensel divisions
          for (int k = 0; k < 6; ++k) x[k].get(out[k].get_mpz_t());
          return;
        }
      }
    }
    fallbacks += fixed;
    thread_local Int a, b;
    to_int(a, cu);
    to_int(b, cv);
    combine(out, a, v, b, u);
    normalize(out);
  }
  // sign(Q(x)) = sign(x0 x3 + x1 x4 + x2 x5), exactly.
  static int quadric_sign(const Vec6<Int>& x, double /*tolerance*/, bool fixed,
                          long& fallbacks) {
    WideVec w[6];
    if (fixed && read(w, x)) {
      WideInt<2 * kVecLimbs + 1> s;
      bool ok = true;
      for (int k = 0; k < 3 && ok; ++k) ok = add_product(s, w[k], w[k + 3]);
      if (ok) return s.sign();
    }
    fallbacks += fixed;
    return sgn(grassmann(x));
  }
};

template <>
struct Arith<double> {
  static constexpr bool exact = false;
  using Field = double;
  // Sign with an absolute tolerance: |x| <= tolerance counts as zero.
  static int sign(double x, double tolerance = 0) {
    return (x > tolerance) - (x < -tolerance);
  }
  static void pivot(double& out, double a, double p, double b, double q, double d,
                    double& /*scratch*/) {
    out = (a * p - b * q) / d;
  }
  // A canonical positive multiple: largest entry of magnitude 1.
  static void normalize(Vec6<double>& v) {
    double m = 0;
    for (double c : v) m = std::max(m, std::fabs(c));
    if (m > 0)
      for (double& c : v) c /= m;
  }
  static void combine(Vec6<double>& out, double cu, const Vec6<double>& v, double cv,
                      const Vec6<double>& u) {
    for (int k = 0; k < 6; ++k) out[k] = cu * v[k] - cv * u[k];
  }
  static double magnitude(double x) { return std::fabs(x); }
  static void dot_into(double& out, const Vec6<double>& a, const Vec6<double>& b) {
    out = dot(a, b);
  }
  // The same interface as Arith<Int>'s fixed-width paths (no fallbacks).
  using Dot = double;
  static void dot_into(double& out, const Vec6<double>& a, const Vec6<double>& b, bool, long&) {
    out = dot(a, b);
  }
  static void combine_primitive(Vec6<double>& out, double cu, const Vec6<double>& v, double cv,
                                const Vec6<double>& u, bool, long&) {
    combine(out, cu, v, cv, u);
    normalize(out);
  }
  static int quadric_sign(const Vec6<double>& x, double tolerance, bool, long&) {
    return sign(grassmann(x), tolerance);
  }
};

}  // namespace psp
