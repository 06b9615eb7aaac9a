// A set of facet indices of one cone (at most FacetSet::kCapacity facets).
#pragma once

#include <cstdint>
#include <stdexcept>

namespace psp {

class FacetSet {
 public:
  static constexpr int kCapacity = 128;
  void set(int i) {
    check(i);
    w_[i >> 6] |= std::uint64_t{1} << (i & 63);
  }
  bool test(int i) const { return (w_[i >> 6] >> (i & 63)) & 1u; }
  FacetSet operator&(const FacetSet& o) const {
    FacetSet r;
    r.w_[0] = w_[0] & o.w_[0];
    r.w_[1] = w_[1] & o.w_[1];
    return r;
  }
  bool subset_of(const FacetSet& o) const {
    return (w_[0] & ~o.w_[0]) == 0 && (w_[1] & ~o.w_[1]) == 0;
  }
  int count() const { return __builtin_popcountll(w_[0]) + __builtin_popcountll(w_[1]); }
  bool operator==(const FacetSet& o) const { return w_[0] == o.w_[0] && w_[1] == o.w_[1]; }
  FacetSet& operator|=(const FacetSet& o) {
    w_[0] |= o.w_[0];
    w_[1] |= o.w_[1];
    return *this;
  }
  // The set of the first n indices.
  static FacetSet first(int n) {
    FacetSet r;
    for (int i = 0; i < n; ++i) r.set(i);
    return r;
  }
  // Keeps the members of `keep` only, renumbered 0, 1, ... in order.
  FacetSet compacted(const FacetSet& keep) const {
    FacetSet r;
    int to = 0;
    for (int word = 0; word < 2; ++word)
      for (std::uint64_t k = keep.w_[word]; k; k &= k - 1) {
        const int bit = __builtin_ctzll(k);
        if ((w_[word] >> bit) & 1u) r.set(to);
        ++to;
      }
    return r;
  }
  static void check(int i) {
    if (i < 0 || i >= kCapacity)
      throw std::length_error("a cell has more than 128 facets (FacetSet::kCapacity)");
  }

 private:
  std::uint64_t w_[2] = {0, 0};
};

}  // namespace psp
