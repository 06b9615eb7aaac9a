// A scene: convex planar polygons with exact rational vertices (SPEC §3),
// and the directed edge lines it contributes, in insertion order.
#pragma once

#include "exact/core/plucker.hpp"

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <istream>
#include <iterator>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace psp {

// The vertices of one polygon, used like a std::vector<Point3>. A polygon
// made in code owns its points; a polygon read from a file holds indices
// into the file's vertex table, shared by every polygon of that file, so a
// mesh stores each vertex once (a 55 MB OFF mesh took 2.9 GB when every face
// copied its points: issue 10). Reading goes through either; the first
// *mutable* access to a shared list (non-const operator[], begin(), front(),
// push_back, ...) copies its points into owned storage first (copy on
// write), so code that edits a parsed polygon works unchanged and never
// touches the other polygons. Read through a const reference to keep the
// sharing: on a non-const polygon even `for (const auto& v : p.vertices)`
// calls the non-const begin() and copies.
class PolygonVertices {
 public:
  using value_type = Point3;
  using size_type = std::size_t;
  using difference_type = std::ptrdiff_t;
  using reference = Point3&;
  using const_reference = const Point3&;
  using pointer = Point3*;
  using const_pointer = const Point3*;
  using iterator = Point3*;
  using Table = std::vector<Point3>;

  // Walks owned points (index == nullptr) or the table through indices.
  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = Point3;
    using difference_type = std::ptrdiff_t;
    using pointer = const Point3*;
    using reference = const Point3&;
    const_iterator() = default;
    const_iterator(const Point3* p) : base_(p) {}  // NOLINT: from iterator
    const_iterator(const Point3* table, const std::uint32_t* index) : base_(table), index_(index) {}
    reference operator*() const { return index_ ? base_[*index_] : *base_; }
    pointer operator->() const { return &**this; }
    reference operator[](difference_type n) const { return *(*this + n); }
    const_iterator& operator+=(difference_type n) {
      if (index_)
        index_ += n;
      else
        base_ += n;
      return *this;
    }
    const_iterator& operator-=(difference_type n) { return *this += -n; }
    const_iterator& operator++() { return *this += 1; }
    const_iterator& operator--() { return *this += -1; }
    const_iterator operator++(int) {
      const_iterator t = *this;
      ++*this;
      return t;
    }
    const_iterator operator--(int) {
      const_iterator t = *this;
      --*this;
      return t;
    }
    friend const_iterator operator+(const_iterator a, difference_type n) { return a += n; }
    friend const_iterator operator+(difference_type n, const_iterator a) { return a += n; }
    friend const_iterator operator-(const_iterator a, difference_type n) { return a -= n; }
    friend difference_type operator-(const const_iterator& a, const const_iterator& b) {
      return a.index_ ? a.index_ - b.index_ : a.base_ - b.base_;
    }
    friend bool operator==(const const_iterator& a, const const_iterator& b) {
      return a.base_ == b.base_ && a.index_ == b.index_;
    }
    friend bool operator!=(const const_iterator& a, const const_iterator& b) { return !(a == b); }
    friend bool operator<(const const_iterator& a, const const_iterator& b) { return a - b < 0; }
    friend bool operator>(const const_iterator& a, const const_iterator& b) { return b < a; }
    friend bool operator<=(const const_iterator& a, const const_iterator& b) { return !(b < a); }
    friend bool operator>=(const const_iterator& a, const const_iterator& b) { return !(a < b); }

   private:
    const Point3* base_ = nullptr;
    const std::uint32_t* index_ = nullptr;
  };

  PolygonVertices() = default;
  PolygonVertices(std::initializer_list<Point3> points) : own_(points) {}
  PolygonVertices(std::vector<Point3> points) : own_(std::move(points)) {}  // NOLINT: implicit
  template <class It, class = typename std::iterator_traits<It>::iterator_category>
  PolygonVertices(It first, It last) : own_(first, last) {}
  // Shared: vertex i is (*table)[index[i]] (every index < table->size()).
  PolygonVertices(std::shared_ptr<const Table> table, std::vector<std::uint32_t> index)
      : table_(std::move(table)), index_(std::move(index)) {}
  PolygonVertices& operator=(std::initializer_list<Point3> points) {
    release();
    own_ = points;
    return *this;
  }

  size_type size() const { return table_ ? index_.size() : own_.size(); }
  bool empty() const { return size() == 0; }
  bool shared() const { return table_ != nullptr; }
  // A shared list's table and indices (nullptr and empty when owned): for
  // code that identifies vertices by index (mesh objects and edges).
  const Table* table() const { return table_.get(); }
  const std::vector<std::uint32_t>& indices() const { return index_; }

  const Point3& operator[](size_type i) const { return table_ ? (*table_)[index_[i]] : own_[i]; }
  const Point3& at(size_type i) const {
    if (i >= size()) throw std::out_of_range("PolygonVertices::at");
    return (*this)[i];
  }
  const Point3& front() const { return (*this)[0]; }
  const Point3& back() const { return (*this)[size() - 1]; }
  const_iterator begin() const {
    return table_ ? const_iterator(table_->data(), index_.data()) : const_iterator(own_.data());
  }
  const_iterator end() const {
    return table_ ? const_iterator(table_->data(), index_.data() + index_.size())
                  : const_iterator(own_.data() + own_.size());
  }
  const_iterator cbegin() const { return begin(); }
  const_iterator cend() const { return end(); }

  // Mutable access: owned storage (a shared list is copied out first).
  Point3& operator[](size_type i) { return owned()[i]; }
  Point3& at(size_type i) { return owned().at(i); }
  Point3& front() { return owned().front(); }
  Point3& back() { return owned().back(); }
  iterator begin() { return owned().data(); }
  iterator end() {
    auto& o = owned();
    return o.data() + o.size();
  }
  void push_back(const Point3& p) { owned().push_back(p); }
  void push_back(Point3&& p) { owned().push_back(std::move(p)); }
  template <class... A>
  Point3& emplace_back(A&&... a) {
    return owned().emplace_back(std::forward<A>(a)...);
  }
  void pop_back() { owned().pop_back(); }
  void reserve(size_type n) { owned().reserve(n); }
  void resize(size_type n) { owned().resize(n); }
  void clear() {
    release();
    own_.clear();
  }

  std::vector<Point3> to_vector() const { return std::vector<Point3>(begin(), end()); }
  operator std::vector<Point3>() const { return to_vector(); }  // NOLINT: implicit

  friend bool operator==(const PolygonVertices& a, const PolygonVertices& b) {
    if (a.size() != b.size()) return false;
    for (size_type i = 0; i < a.size(); ++i)
      if (!(a[i] == b[i])) return false;
    return true;
  }
  friend bool operator!=(const PolygonVertices& a, const PolygonVertices& b) { return !(a == b); }

 private:
  std::vector<Point3>& owned() {
    if (table_) {
      std::vector<Point3> copy;
      copy.reserve(index_.size());
      for (std::uint32_t i : index_) copy.push_back((*table_)[i]);
      own_ = std::move(copy);
      release();
    }
    return own_;
  }
  void release() {
    table_.reset();
    index_.clear();
    index_.shrink_to_fit();
  }
  std::vector<Point3> own_;
  std::shared_ptr<const Table> table_;
  std::vector<std::uint32_t> index_;
};

struct Polygon {
  PolygonVertices vertices;
  int source_line = 0;  // line of the file that defined it (0: generated)
};

struct Window;

struct Scene {
  std::vector<Polygon> polygons;
  std::string source;              // file name, or a description
  std::optional<std::string> window_hint;  // "x0,y0,x1,y1,z" from a file comment
  // The object each polygon belongs to (from-region queries, SPEC §8):
  // empty, each polygon is its own object (the default); otherwise one
  // entry per polygon, an index into object_names (mesh_scene.hpp makes
  // them from a mesh file: faces, OBJ groups, components or face ranges).
  std::vector<int> object_of_polygon;
  std::vector<std::string> object_names;
  // A from-region query (SPEC §8) named by file comments, checked by
  // exact/core/query_hints.hpp: "# psp-source:", "# psp-target:", "# psp-objects:".
  std::optional<std::string> source_hint, target_hint, objects_hint;
};

// The objects of a scene, either way it stores them.
std::size_t object_count(const Scene& scene);
int object_of(const Scene& scene, std::size_t polygon);
std::string object_name(const Scene& scene, std::size_t object);  // "face k" by default

// One directed edge line v_i -> v_{i+1} of a polygon (SPEC §3).
struct EdgeLine {
  int polygon = 0;
  int edge = 0;
  Point3 from, to;
  Vec6<Int> plucker;  // primitive integer, positive multiple of (d, m)
};

// The edge lines in SPEC §3's insertion order: polygon after polygon in
// file order, v0->v1, v1->v2, ..., v(m-1)->v0 within a polygon.
std::vector<EdgeLine> edge_lines(const Scene& scene);

// Why a polygon is not a convex planar polygon with distinct consecutive
// vertices, or nullopt when it is one.
std::optional<std::string> polygon_defect(const Polygon& polygon);

// An error in an input file: names the file, the line and the problem.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// Input limits of the scene readers (docs/conventions.md): a longer line,
// or a longer number (a coordinate, a count or an index), is an error that
// names the file and the line. They bound what one line can make the parser
// allocate; the whole file is never held in memory.
constexpr std::size_t kMaxSceneLineBytes = std::size_t{16} << 20;  // 16 MiB
constexpr std::size_t kMaxNumberChars = 100000;

// Reads an OFF, OBJ or PLY file (by extension; OFF when unknown), line by
// line (binary PLY: record by record). Throws InputError on any malformed
// content, degenerate, non-planar or non-convex face. The polygons of one
// file share its vertex table (PolygonVertices). mesh_scene.hpp's
// read_mesh_scene reads the same files with options: objects,
// triangulation, skipping degenerate faces.
Scene read_scene(const std::string& path);
// The same from a stream (standard input, `-`): PLY when it starts with the
// line "ply", OBJ when its first statement is one, else OFF. `name` stands
// for the file in messages ("stdin:3: ...").
Scene read_scene(std::istream& in, const std::string& name);
Scene parse_off(const std::string& text, const std::string& name);
Scene parse_obj(const std::string& text, const std::string& name);

// OFF text of the scene (exact coordinates). The window, if given, is
// written as a "# psp-window:" comment that read_scene picks up again, and
// so are the scene's query hints (source, target, objects) when it has them.
std::string to_off(const Scene& scene, const Window* window = nullptr);
// The same with each distinct point written once (in order of first use)
// and the faces indexing them: the same polygons, a file a mesh's size
// rather than three times it (the visible certificates' scene.off).
std::string to_off_shared(const Scene& scene);

}  // namespace psp
