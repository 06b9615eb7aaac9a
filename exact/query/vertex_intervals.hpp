// A polygon's vertices in intervals, as a view: vertex i is base[index[i]]
// when the polygon indexes a mesh's shared vertex table (SceneGeometry
// converts each table entry once and copies nothing per polygon), base[i]
// when it has its own points. The intervals must outlive the view.
#pragma once

#include "exact/core/interval.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace psp {

using Interval3 = std::array<Interval, 3>;

class VertexIntervals {
 public:
  class const_iterator {
   public:
    const_iterator(const VertexIntervals* v, std::size_t i) : v_(v), i_(i) {}
    const Interval3& operator*() const { return (*v_)[i_]; }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator!=(const const_iterator& o) const { return i_ != o.i_; }
    bool operator==(const const_iterator& o) const { return i_ == o.i_; }

   private:
    const VertexIntervals* v_;
    std::size_t i_;
  };

  VertexIntervals() = default;
  VertexIntervals(const Interval3* base, const std::uint32_t* index, std::size_t size)
      : base_(base), index_(index), size_(size) {}
  VertexIntervals(const std::vector<Interval3>& v)  // NOLINT: implicit, a contiguous list
      : base_(v.data()), size_(v.size()) {}

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const Interval3& operator[](std::size_t i) const { return index_ ? base_[index_[i]] : base_[i]; }
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size_}; }

 private:
  const Interval3* base_ = nullptr;
  const std::uint32_t* index_ = nullptr;  // null: contiguous
  std::size_t size_ = 0;
};

}  // namespace psp
