// Vertex identity by exact coordinates: two vertices are one when their
// coordinates are equal as rationals, whatever table or index holds them.
// Mesh objects (components) and mesh edges use it, so that a mesh whose
// faces repeat a vertex's coordinates instead of sharing its index (an OFF
// written face by face, a polygon soup) is connected all the same.
#pragma once

#include "exact/core/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace psp {

// A hash of the exact value (numerators and denominators, limb by limb).
struct ExactPointHash {
  std::size_t operator()(const Point3& p) const;
};
struct ExactPointEqual {
  bool operator()(const Point3& a, const Point3& b) const { return a == b; }
};

// For each entry of the table, the number of its coordinates: entries with
// equal coordinates get one number; numbers go 0, 1, ... in table order.
std::vector<std::uint32_t> distinct_vertex_ids(const PolygonVertices::Table& table, std::uint32_t* count = nullptr);

// The same for the vertices of a scene's polygons: id(k, i) is the number
// of vertex i of polygon k. Shared tables are numbered once per table.
class SceneVertexIds {
 public:
  explicit SceneVertexIds(const Scene& scene);
  std::uint32_t id(std::size_t polygon, std::size_t vertex) const {
    return ids_[first_[polygon] + vertex];
  }
  std::uint32_t count() const { return count_; }

 private:
  std::vector<std::size_t> first_;  // where polygon k's ids start
  std::vector<std::uint32_t> ids_;
  std::uint32_t count_ = 0;
};

}  // namespace psp
