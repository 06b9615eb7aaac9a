// The distinct edges of a scene, as a mesh has them: the edge v_i -> v_{i+1}
// of one polygon and the edge v_{i+1} -> v_i (or v_i -> v_{i+1}) of another
// are one edge, one line up to orientation -- for from-region queries, which
// insert each such line once (SPEC §3's build still inserts every polygon's
// edges; nothing here changes its order). Vertices are identified by exact
// coordinates (vertex_ids.hpp). Collinear edges that are different segments
// (a T-junction) are different edges on one support line: `line` groups
// them.
#pragma once

#include "exact/core/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace psp {

// A polygon's edge `edge` runs from its vertex `edge` to the next one;
// direction +1 when that is the mesh edge's orientation, -1 when reversed.
struct EdgeUse {
  int polygon = 0;
  int edge = 0;
  int direction = 1;
};

struct MeshEdge {
  // The first use in SPEC §3's order, which orients the edge: from vertex
  // `edge` of polygon `polygon` to its next vertex.
  int polygon = 0, edge = 0;
  int line = 0;  // its support line (0, 1, ... in order of first use)
  std::uint32_t first_use = 0, uses = 0;  // MeshEdges::uses[first_use .. first_use + uses)
};

struct MeshEdges {
  std::vector<MeshEdge> edges;  // in order of first use
  std::vector<EdgeUse> uses;    // grouped by edge, each group in SPEC §3's order
  std::size_t lines = 0;        // distinct support lines
  std::size_t vertices = 0;     // distinct vertex positions of the polygons
  std::size_t boundary() const;      // edges with one use
  std::size_t non_manifold() const;  // edges with three or more
  const EdgeUse* begin_uses(const MeshEdge& e) const { return uses.data() + e.first_use; }
  const EdgeUse* end_uses(const MeshEdge& e) const { return uses.data() + e.first_use + e.uses; }
};

MeshEdges mesh_edges(const Scene& scene);

const Point3& edge_from(const Scene& scene, const MeshEdge& e);
const Point3& edge_to(const Scene& scene, const MeshEdge& e);

}  // namespace psp
