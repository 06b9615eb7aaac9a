// The few number-type operations the templated algorithms need beyond + - *.
//
// Exact types decide signs exactly. The float build's tolerance is an
// explicit, named parameter of the float instantiation (issue 5); it never
// appears in the exact build.
#pragma once

#include "exact/core/numbers.hpp"
#include "exact/core/plucker.hpp"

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
};

}  // namespace psp
