#include "exact/core/mesh_edges.hpp"

#include "exact/core/vertex_ids.hpp"

#include <unordered_map>

namespace psp {

namespace {

// The support line as a key: the primitive integer Plücker vector, signed
// so that its first nonzero entry is positive (one key for both directions).
struct LineHash {
  std::size_t operator()(const Vec6<Int>& v) const {
    std::size_t h = 0;
    for (const Int& x : v) {
      h ^= static_cast<std::size_t>(mpz_sgn(x.get_mpz_t()) + 1) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      for (std::size_t i = 0, n = mpz_size(x.get_mpz_t()); i < n; ++i)
        h ^= static_cast<std::size_t>(mpz_getlimbn(x.get_mpz_t(), static_cast<mp_size_t>(i))) +
             0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return h;
  }
};

Vec6<Int> unoriented(const Point3& p, const Point3& q) {
  Vec6<Int> v = plucker_integer(p, q);
  for (const Int& x : v) {
    if (sgn(x) == 0) continue;
    if (sgn(x) < 0)
      for (Int& y : v) y = -y;
    break;
  }
  return v;
}

}  // namespace

std::size_t MeshEdges::boundary() const {
  std::size_t n = 0;
  for (const MeshEdge& e : edges) n += e.uses == 1;
  return n;
}

std::size_t MeshEdges::non_manifold() const {
  std::size_t n = 0;
  for (const MeshEdge& e : edges) n += e.uses >= 3;
  return n;
}

const Point3& edge_from(const Scene& scene, const MeshEdge& e) {
  return scene.polygons[e.polygon].vertices[static_cast<std::size_t>(e.edge)];
}

const Point3& edge_to(const Scene& scene, const MeshEdge& e) {
  const auto& v = scene.polygons[e.polygon].vertices;
  return v[(static_cast<std::size_t>(e.edge) + 1) % v.size()];
}

MeshEdges mesh_edges(const Scene& scene) {
  const SceneVertexIds ids(scene);
  MeshEdges out;
  out.vertices = ids.count();
  std::size_t total = 0;
  for (const Polygon& p : scene.polygons) total += p.vertices.size();
  std::unordered_map<std::uint64_t, std::uint32_t> edge_of;
  edge_of.reserve(total);
  std::vector<std::uint32_t> from_id;                   // per edge: the id of its `from` vertex
  std::vector<std::pair<std::uint32_t, EdgeUse>> order;  // every use, in SPEC §3's order
  order.reserve(total);
  for (std::size_t k = 0; k < scene.polygons.size(); ++k) {
    const std::size_t m = scene.polygons[k].vertices.size();
    for (std::size_t i = 0; i < m; ++i) {
      const std::uint32_t a = ids.id(k, i), b = ids.id(k, (i + 1) % m);
      const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      const auto [at, added] = edge_of.emplace(key, static_cast<std::uint32_t>(out.edges.size()));
      if (added) {
        MeshEdge e;
        e.polygon = static_cast<int>(k);
        e.edge = static_cast<int>(i);
        out.edges.push_back(e);
        from_id.push_back(a);
      }
      const std::uint32_t e = at->second;
      order.push_back({e, EdgeUse{static_cast<int>(k), static_cast<int>(i), from_id[e] == a ? 1 : -1}});
    }
  }
  // Group the uses by edge, keeping their order (a counting sort).
  for (const auto& u : order) ++out.edges[u.first].uses;
  std::uint32_t at = 0;
  for (MeshEdge& e : out.edges) {
    e.first_use = at;
    at += e.uses;
  }
  out.uses.resize(order.size());
  std::vector<std::uint32_t> filled(out.edges.size(), 0);
  for (const auto& u : order) out.uses[out.edges[u.first].first_use + filled[u.first]++] = u.second;
  // Support lines.
  std::unordered_map<Vec6<Int>, int, LineHash> line_of;
  line_of.reserve(out.edges.size());
  for (MeshEdge& e : out.edges)
    e.line = line_of.emplace(unoriented(edge_from(scene, e), edge_to(scene, e)), static_cast<int>(line_of.size()))
                 .first->second;
  out.lines = line_of.size();
  return out;
}

}  // namespace psp
