// A set of facet indices of one cone, of any size (issue 10: a cell of a
// 125-gon's tree has more than 128 facets).
//
// The first 128 indices live in two inline words, as they did when 128 was
// the capacity: for those sets the double description's inner loops touch no
// heap, and pay one well-predicted test of a null pointer. Indices from 128
// on spill into a heap block of further words, allocated only when such an
// index is set (or copied from a set that has one). A word beyond the end of
// the block reads as zero, so sets of different lengths compare, intersect
// and unite as the sets they are. 24 bytes (16 before).
#pragma once

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace psp {

class FacetSet {
 public:
  static constexpr int kInline = 128;  // indices held without allocating

  FacetSet() = default;
  FacetSet(const FacetSet& o) : w_{o.w_[0], o.w_[1]} {
    if (o.x_) x_ = clone(o.x_);
  }
  FacetSet(FacetSet&& o) noexcept : w_{o.w_[0], o.w_[1]}, x_(o.x_) { o.x_ = nullptr; }
  FacetSet& operator=(const FacetSet& o) {
    w_[0] = o.w_[0];
    w_[1] = o.w_[1];
    if (x_ || o.x_) assign_extra(o);
    return *this;
  }
  FacetSet& operator=(FacetSet&& o) noexcept {
    w_[0] = o.w_[0];
    w_[1] = o.w_[1];
    std::swap(x_, o.x_);
    return *this;
  }
  ~FacetSet() { delete[] x_; }

  void set(int i) {
    if (static_cast<unsigned>(i) < static_cast<unsigned>(kInline)) {
      w_[i >> 6] |= std::uint64_t{1} << (i & 63);
      return;
    }
    set_far(i);
  }
  bool test(int i) const {
    assert(i >= 0);
    return (word_at(i >> 6) >> (i & 63)) & 1u;
  }
  FacetSet operator&(const FacetSet& o) const {
    FacetSet r;
    r.w_[0] = w_[0] & o.w_[0];
    r.w_[1] = w_[1] & o.w_[1];
    if (__builtin_expect(x_ != nullptr && o.x_ != nullptr, 0)) r.and_extra(*this, o);
    return r;
  }
  bool subset_of(const FacetSet& o) const {
    if ((w_[0] & ~o.w_[0]) != 0 || (w_[1] & ~o.w_[1]) != 0) return false;
    if (__builtin_expect(x_ != nullptr, 0)) return extra_subset_of(o);
    return true;
  }
  int count() const {
    int c = __builtin_popcountll(w_[0]) + __builtin_popcountll(w_[1]);
    if (__builtin_expect(x_ != nullptr, 0))
      for (std::uint64_t k = 1; k <= x_[0]; ++k) c += __builtin_popcountll(x_[k]);
    return c;
  }
  bool operator==(const FacetSet& o) const {
    if (w_[0] != o.w_[0] || w_[1] != o.w_[1]) return false;
    if (__builtin_expect(x_ != nullptr || o.x_ != nullptr, 0)) {
      const int n = std::max(extra_words(), o.extra_words());
      for (int word = 2; word < 2 + n; ++word)
        if (word_at(word) != o.word_at(word)) return false;
    }
    return true;
  }
  bool operator!=(const FacetSet& o) const { return !(*this == o); }
  FacetSet& operator|=(const FacetSet& o) {
    w_[0] |= o.w_[0];
    w_[1] |= o.w_[1];
    if (__builtin_expect(o.x_ != nullptr, 0))
      for (int word = 2 + o.extra_words() - 1; word >= 2; --word)  // the top first: one growth
        if (const std::uint64_t b = o.word_at(word)) word_ref(word) |= b;
    return *this;
  }
  // The set of the first n indices.
  static FacetSet first(int n) {
    FacetSet r;
    if (n <= 0) return r;
    if (n <= kInline) {  // the common case, without the general loop
      r.w_[0] = n >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
      r.w_[1] = n == kInline ? ~std::uint64_t{0} : n > 64 ? (std::uint64_t{1} << (n - 64)) - 1 : 0;
      return r;
    }
    check(n - 1);
    const int full = n >> 6, rest = n & 63;
    if (rest) r.word_ref(full) = (std::uint64_t{1} << rest) - 1;
    for (int word = full - 1; word >= 0; --word) r.word_ref(word) = ~std::uint64_t{0};
    return r;
  }
  // Keeps the members of `keep` only, renumbered 0, 1, ... in order.
  FacetSet compacted(const FacetSet& keep) const {
    FacetSet r;
    int to = 0;
    if (!keep.x_) {  // the common case: keep has no index above 127
      for (int word = 0; word < 2; ++word)
        for (std::uint64_t k = keep.w_[word]; k; k &= k - 1) {
          const int bit = __builtin_ctzll(k);
          if ((w_[word] >> bit) & 1u) r.w_[to >> 6] |= std::uint64_t{1} << (to & 63);
          ++to;
        }
      return r;
    }
    const int words = 2 + keep.extra_words();
    for (int word = 0; word < words; ++word) {
      const std::uint64_t mine = word_at(word);
      for (std::uint64_t k = keep.word_at(word); k; k &= k - 1) {
        const int bit = __builtin_ctzll(k);
        if ((mine >> bit) & 1u) r.set(to);
        ++to;
      }
    }
    return r;
  }
  // A facet index is non-negative and below 2^30 (so that every word count
  // fits an int); there is no other capacity.
  static void check(int i) {
    if (i < 0 || i >= (1 << 30))
      throw std::length_error("facet index " + std::to_string(i) + " out of range");
  }

 private:
  [[gnu::noinline]] void set_far(int i) {  // i >= 128, or out of range
    check(i);
    word_ref(i >> 6) |= std::uint64_t{1} << (i & 63);
  }
  // x_[0]: the number of further words; x_[1 + k]: indices 128 + 64k ...
  int extra_words() const { return x_ ? static_cast<int>(x_[0]) : 0; }
  std::uint64_t word_at(int word) const {
    if (word < 2) return w_[word];
    return word - 2 < extra_words() ? x_[word - 1] : 0;
  }
  std::uint64_t& word_ref(int word) {
    if (word < 2) return w_[word];
    if (word - 2 >= extra_words()) grow(word - 1);
    return x_[word - 1];
  }
  void grow(int n) {  // to n further words, keeping the old ones
    auto* x = new std::uint64_t[static_cast<size_t>(n) + 1]();
    x[0] = static_cast<std::uint64_t>(n);
    if (x_) std::memcpy(x + 1, x_ + 1, sizeof(std::uint64_t) * x_[0]);
    delete[] x_;
    x_ = x;
  }
  static std::uint64_t* clone(const std::uint64_t* x) {
    auto* c = new std::uint64_t[x[0] + 1];
    std::memcpy(c, x, sizeof(std::uint64_t) * (x[0] + 1));
    return c;
  }
  void assign_extra(const FacetSet& o) {
    if (x_ == o.x_) return;  // self-assignment (or both null)
    if (o.x_ && x_ && x_[0] == o.x_[0]) {
      std::memcpy(x_, o.x_, sizeof(std::uint64_t) * (o.x_[0] + 1));
      return;
    }
    delete[] x_;
    x_ = o.x_ ? clone(o.x_) : nullptr;
  }
  void and_extra(const FacetSet& a, const FacetSet& b) {
    int n = std::min(a.extra_words(), b.extra_words());
    while (n > 0 && (a.x_[n] & b.x_[n]) == 0) --n;  // no trailing zero words
    if (n == 0) return;
    grow(n);
    for (int k = 1; k <= n; ++k) x_[k] = a.x_[k] & b.x_[k];
  }
  bool extra_subset_of(const FacetSet& o) const {
    for (int word = 2; word < 2 + extra_words(); ++word)
      if ((word_at(word) & ~o.word_at(word)) != 0) return false;
    return true;
  }

  std::uint64_t w_[2] = {0, 0};  // indices 0..127
  std::uint64_t* x_ = nullptr;   // further words (see extra_words), or none
};

}  // namespace psp
