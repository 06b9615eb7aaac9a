// Where a build keeps its rays and facet normals: one slot per vector, with
// a floating-point enclosure beside each exact one (the filter), reused
// stack-wise as the depth-first build backtracks, so that the exact integers
// are allocated once and then overwritten in place.
#pragma once

#include "exact/core/arith.hpp"
#include "exact/core/interval.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <deque>
#include <vector>

namespace psp {

// The filter of a number type: an enclosure of a vector, and the sign of a
// dot product from the enclosures when they decide it.
template <class T>
struct Filter;

template <>
struct Filter<Int> {
  // Each vector scaled by its own power of 2 (signs of dot products do not
  // change under positive scaling of either factor) and rounded to double:
  // every coordinate within a relative 2^-52 of the scaled exact one.
  struct Approx {
    std::array<double, 6> v;
  };
  static Approx approx(const Vec6<Int>& x) {
    long bits = 0;
    for (const auto& c : x) bits = std::max(bits, bit_length(c));
    Approx a;
    for (int k = 0; k < 6; ++k) {
      long e = 0;
      const double m = mpz_get_d_2exp(&e, x[k].get_mpz_t());
      a.v[k] = std::ldexp(m, static_cast<int>(std::max(e - bits, -1100L)));
    }
    return a;
  }
  // The sign of a . b from the approximations, or Uncertain. A static error
  // bound (proofs-notes/interval-filter.md, "The static dot-product filter"),
  // valid in each of the four IEEE rounding modes, so that this hot path
  // needs no rounding-mode guard:
  //  * the doubles: A_k = a_k (1 + alpha_k) + sigma_k for the exact scaled
  //    coordinate A_k, |alpha_k| < 2^-52 (mpz_get_d_2exp truncates to 53
  //    bits, with a mantissa >= 1/2), |sigma_k| <= 2^-1073 (ldexp rounding
  //    into the subnormals, or the clamp at 2^-1100); |a_k| <= 1;
  //  * so with P_k = a_k b_k, |sum A_k B_k - sum P_k| <= (2^-51 + 2^-103)
  //    sum |P_k| + 2^-1070;
  //  * one rounding in any mode errs by less than 2^-52 relative, plus
  //    2^-1074 for an underflowing product; s = fl(sum fl(P_k)) takes six
  //    product and five sum roundings, each on a value of at most
  //    sum |P_k| (1 + 2^-49): |s - sum P_k| <= 6 2^-52 sum |P_k| (1 + 2^-48)
  //    + 2^-1071;
  //  * together |s - a.b| < 2^-49 (1 + 2^-40) sum |P_k| + 2^-1067, while
  //    m = fl(sum fl|P_k|) >= (1 - 2^-49) sum |P_k| - 2^-1071 and the
  //    computed bound fl(m 2^-47 + 2^-1000) >= 2^-48 sum |P_k| + 2^-1001.
  // Hence s > bound implies a.b > 0 and s < -bound implies a.b < 0, with a
  // factor 2 to spare (4 in round-to-nearest, where each rounding errs by
  // half as much). tests/test_filter_rounding.cpp checks it in every mode.
  static FilterSign certain_dot_sign(const Approx& a, const Approx& b) {
    double s = 0, m = 0;
    for (int k = 0; k < 6; ++k) {
      const double p = a.v[k] * b.v[k];
      s += p;
      m += std::fabs(p);
    }
    assert(std::isfinite(s) && std::isfinite(m));  // |a_k|, |b_k| <= 1
    const double bound = m * 0x1p-47 + 0x1p-1000;
    return s > bound ? FilterSign::Positive : s < -bound ? FilterSign::Negative : FilterSign::Uncertain;
  }
  // The sign of Q(x) = x0 x3 + x1 x4 + x2 x5 from x's approximation, or
  // Uncertain: the bound above with the factors (a0, a1, a2, 0, 0, 0) and
  // (a3, a4, a5, 0, 0, 0) -- zeros are exact, so its premises hold.
  static FilterSign certain_quadric_sign(const Approx& a) {
    Approx u, w;
    for (int k = 0; k < 3; ++k) {
      u.v[k] = a.v[k];
      u.v[k + 3] = 0;
      w.v[k] = a.v[k + 3];
      w.v[k + 3] = 0;
    }
    return certain_dot_sign(u, w);
  }
  // Intervals enclosing the scaled exact coordinates: each within 2^-52 of
  // its double, relative, plus the subnormal error, so two ulps (|v| 2^-51)
  // and 2^-1074 cover it. Computed in round-to-nearest whatever the
  // caller's mode (the widening's own rounding is proven for that mode).
  // Defined out of line (exact/polyhedra/gram.cpp), so that the compiler cannot move
  // its arithmetic across the mode switches.
  static std::array<Interval, 6> enclosure(const Approx& a);
};

template <>
struct Filter<double> {
  struct Approx {};
  static Approx approx(const Vec6<double>&) { return {}; }
  static FilterSign certain_dot_sign(const Approx&, const Approx&) { return FilterSign::Uncertain; }
  static FilterSign certain_quadric_sign(const Approx&) { return FilterSign::Uncertain; }
};

// Sign statistics of one build: how often the filter decided.
struct SignCounters {
  long filtered = 0;  // decided by the enclosures
  long exact = 0;     // needed the exact (or plain float) value
  long zeros = 0;     // came out zero: a hyperplane through a ray (degenerate)
  // Exact operations of the double-description step and the leaf analysis
  // that did not fit the fixed-width integers and ran in GMP instead.
  long fixed_width_fallbacks = 0;
  // A parallel build's tasks each count their own; the totals add up.
  SignCounters& operator+=(const SignCounters& o) {
    filtered += o.filtered, exact += o.exact, zeros += o.zeros;
    fixed_width_fallbacks += o.fixed_width_fallbacks;
    return *this;
  }
};

template <class T>
class VectorStore {
 public:
  using Approx = typename Filter<T>::Approx;
  // filter: use the enclosures to decide signs (the exact build may turn it
  // off to measure it; the float build has none). tolerance: float build only.
  explicit VectorStore(bool filter = Arith<T>::exact, double tolerance = 0)
      : filter_(filter && Arith<T>::exact), tolerance_(tolerance) {}

  // A new slot holding v.
  int add(const Vec6<T>& v) {
    Vec6<T>& slot = next_slot();
    slot = v;
    return finish(slot);
  }
  // A new slot filled in place by fill(Vec6<T>&), then normalised.
  template <class Fill>
  int emplace(Fill&& fill) {
    Vec6<T>& slot = next_slot();
    fill(slot);
    Arith<T>::normalize(slot);
    return finish(slot);
  }
  // The same, for a fill that leaves the vector in canonical form itself
  // (Arith<T>::combine_primitive).
  template <class Fill>
  int emplace_normalized(Fill&& fill) {
    Vec6<T>& slot = next_slot();
    fill(slot);
    return finish(slot);
  }

  const Vec6<T>& vec(int id) const { return exact_[static_cast<size_t>(id)]; }
  const Approx& approx(int id) const { return approx_[static_cast<size_t>(id)]; }
  size_t mark() const { return size_; }
  void rollback(size_t m) { size_ = m; }

  // sign(a . b) for a stored vector and a given one with its enclosure.
  int dot_sign(int id, const Vec6<T>& b, const Approx& ba) {
    if (filter_) {
      const FilterSign s = Filter<T>::certain_dot_sign(approx_[static_cast<size_t>(id)], ba);
      if (decided(s)) {
        ++counters.filtered;
        return sign_of(s);
      }
    }
    ++counters.exact;
    int s;
    if constexpr (Arith<T>::exact) s = Arith<T>::dot_sign(vec(id), b, filter_);
    else s = Arith<T>::sign(dot(vec(id), b), tolerance_);
    counters.zeros += s == 0;
    return s;
  }

  // sign(Q(v)) for a stored vector (the leaf analysis): the filter, then the
  // exact value in fixed width (GMP past it).
  int quadric_sign(int id) {
    if (filter_) {
      const FilterSign s = Filter<T>::certain_quadric_sign(approx_[static_cast<size_t>(id)]);
      if (decided(s)) return sign_of(s);
    }
    return Arith<T>::quadric_sign(vec(id), tolerance_, filter_, counters.fixed_width_fallbacks);
  }

  bool filter() const { return filter_; }
  // The exact build's fixed-width integer paths go with its filters: the
  // unfiltered build (--arith exact) stays GMP only, the reference.
  bool fixed_width() const { return filter_; }
  double tolerance() const { return tolerance_; }
  SignCounters counters;

 private:
  Vec6<T>& next_slot() {
    if (size_ == exact_.size()) {
      exact_.emplace_back();
      approx_.emplace_back();
    }
    return exact_[size_];
  }
  int finish(const Vec6<T>& slot) {
    approx_[size_] = Filter<T>::approx(slot);
    return static_cast<int>(size_++);
  }
  std::deque<Vec6<T>> exact_;   // a deque: slots never move
  std::vector<Approx> approx_;  // contiguous, for fast scans (read by index only)
  size_t size_ = 0;
  bool filter_;
  double tolerance_;
};

}  // namespace psp
