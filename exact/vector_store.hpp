// Where a build keeps its rays and facet normals: one slot per vector, with
// a floating-point enclosure beside each exact one (the filter), reused
// stack-wise as the depth-first build backtracks, so that the exact integers
// are allocated once and then overwritten in place.
#pragma once

#include "exact/arith.hpp"
#include "exact/interval.hpp"

#include <array>
#include <deque>

namespace psp {

// The filter of a number type: an enclosure of a vector, and the sign of a
// dot product from the enclosures when they decide it.
template <class T>
struct Filter;

template <>
struct Filter<Int> {
  // Each vector scaled by its own power of 2 (signs of dot products do not
  // change under positive scaling of either factor).
  using Approx = std::array<Interval, 6>;
  static Approx approx(const Vec6<Int>& v) {
    long bits = 0;
    for (const auto& c : v) bits = std::max(bits, bit_length(c));
    Approx a;
    for (int k = 0; k < 6; ++k) a[k] = to_interval(v[k], bits);
    return a;
  }
  // +-1 when certain, 0 when the enclosure contains zero.
  static int certain_dot_sign(const Approx& a, const Approx& b) {
    Interval s = a[0] * b[0];
    for (int k = 1; k < 6; ++k) s += a[k] * b[k];
    return s.certain_sign();
  }
};

template <>
struct Filter<double> {
  struct Approx {};
  static Approx approx(const Vec6<double>&) { return {}; }
  static int certain_dot_sign(const Approx&, const Approx&) { return 0; }
};

// Sign statistics of one build: how often the filter decided.
struct SignCounters {
  long filtered = 0;  // decided by the enclosures
  long exact = 0;     // needed the exact (or plain float) value
};

template <class T>
class VectorStore {
 public:
  struct Entry {
    Vec6<T> v;
    typename Filter<T>::Approx approx;
  };
  // filter: use the enclosures to decide signs (the exact build may turn it
  // off to measure it; the float build has none). tolerance: float build only.
  explicit VectorStore(bool filter = Arith<T>::exact, double tolerance = 0)
      : filter_(filter && Arith<T>::exact), tolerance_(tolerance) {}

  // A new slot holding v.
  int add(const Vec6<T>& v) {
    Entry& e = next_slot();
    e.v = v;
    e.approx = Filter<T>::approx(e.v);
    return static_cast<int>(size_++);
  }
  // A new slot filled in place by fill(Vec6<T>&), then normalised.
  template <class Fill>
  int emplace(Fill&& fill) {
    Entry& e = next_slot();
    fill(e.v);
    Arith<T>::normalize(e.v);
    e.approx = Filter<T>::approx(e.v);
    return static_cast<int>(size_++);
  }

  const Vec6<T>& vec(int id) const { return slots_[static_cast<size_t>(id)].v; }
  const Entry& entry(int id) const { return slots_[static_cast<size_t>(id)]; }
  size_t mark() const { return size_; }
  void rollback(size_t m) { size_ = m; }

  // sign(a . b) for a stored vector and a given one with its enclosure.
  int dot_sign(int id, const Vec6<T>& b, const typename Filter<T>::Approx& ba) {
    if (filter_) {
      const int s = Filter<T>::certain_dot_sign(entry(id).approx, ba);
      if (s != 0) {
        ++counters.filtered;
        return s;
      }
    }
    ++counters.exact;
    return Arith<T>::sign(dot(vec(id), b), tolerance_);
  }

  bool filter() const { return filter_; }
  double tolerance() const { return tolerance_; }
  SignCounters counters;

 private:
  Entry& next_slot() {
    if (size_ == slots_.size()) slots_.emplace_back();
    return slots_[size_];
  }
  std::deque<Entry> slots_;  // a deque: slots never move
  size_t size_ = 0;
  bool filter_;
  double tolerance_;
};

}  // namespace psp
