#include "exact/query/back_faces.hpp"

#include "exact/core/polygon_normal.hpp"
#include "exact/core/vertex_ids.hpp"

#include <numeric>
#include <unordered_map>

namespace psp {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  }
  void unite(int a, int b) { parent[static_cast<size_t>(find(a))] = find(b); }
};

struct Use {
  int uses = 0, balance = 0;  // how many faces use the edge; +1 per a->b, -1 per b->a (a < b)
  int polygon = -1;
};

Rat det(const Point3& a, const Point3& b, const Point3& c) {
  return a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
}

}  // namespace

std::vector<bool> droppable_back_faces(const Scene& scene, const Source& source, BackFaceStats* stats) {
  const size_t n = scene.polygons.size();
  std::vector<bool> out(n, false);
  BackFaceStats st;
  if (n == 0) return out;
  const SceneVertexIds ids(scene);
  std::unordered_map<std::uint64_t, Use> edges;
  edges.reserve(n * 3);
  UnionFind uf(n);
  for (size_t k = 0; k < n; ++k) {
    const size_t m = scene.polygons[k].vertices.size();
    for (size_t i = 0; i < m; ++i) {
      const std::uint32_t a = ids.id(k, i), b = ids.id(k, (i + 1) % m);
      if (a == b) continue;
      const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      Use& u = edges[key];
      ++u.uses;
      u.balance += a < b ? 1 : -1;
      if (u.polygon >= 0) uf.unite(u.polygon, static_cast<int>(k));
      u.polygon = static_cast<int>(k);
    }
  }
  // A component is closed and oriented when each of its edges is used
  // twice, once each way.
  std::vector<char> open(n, 0);
  for (size_t k = 0; k < n; ++k) {
    const size_t m = scene.polygons[k].vertices.size();
    for (size_t i = 0; i < m; ++i) {
      const std::uint32_t a = ids.id(k, i), b = ids.id(k, (i + 1) % m);
      if (a == b) continue;
      const Use& u = edges[(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b)];
      if (u.uses != 2 || u.balance != 0) open[static_cast<size_t>(uf.find(static_cast<int>(k)))] = 1;
    }
  }
  // Per closed component: its signed volume (6 V, by fans from the origin)
  // gives the orientation; its box must hold the source strictly outside.
  struct Component {
    Rat volume6 = 0;
    Point3 lo, hi;
    bool seen = false;
  };
  std::vector<Component> comp(n);
  for (size_t k = 0; k < n; ++k) {
    const int r = uf.find(static_cast<int>(k));
    Component& c = comp[static_cast<size_t>(r)];
    const auto& v = scene.polygons[k].vertices;
    if (!c.seen) {
      ++st.components;
      c.lo = c.hi = v[0];
      c.seen = true;
    }
    if (open[static_cast<size_t>(r)]) continue;
    for (size_t i = 1; i + 1 < v.size(); ++i) c.volume6 += det(v[0], v[i], v[i + 1]);
    for (const auto& p : v) {
      c.lo = {std::min(c.lo.x, p.x), std::min(c.lo.y, p.y), std::min(c.lo.z, p.z)};
      c.hi = {std::max(c.hi.x, p.x), std::max(c.hi.y, p.y), std::max(c.hi.z, p.z)};
    }
  }
  auto outside = [&](const Component& c) {
    auto all = [&](auto&& pred) {
      for (const auto& s : source.corners)
        if (!pred(s)) return false;
      return true;
    };
    return all([&](const Point3& s) { return s.x < c.lo.x; }) || all([&](const Point3& s) { return s.x > c.hi.x; }) ||
           all([&](const Point3& s) { return s.y < c.lo.y; }) || all([&](const Point3& s) { return s.y > c.hi.y; }) ||
           all([&](const Point3& s) { return s.z < c.lo.z; }) || all([&](const Point3& s) { return s.z > c.hi.z; });
  };
  std::vector<char> usable(n, 0);
  for (size_t r = 0; r < n; ++r)
    if (comp[r].seen && !open[r] && comp[r].volume6 != 0) {
      ++st.closed;
      usable[r] = outside(comp[r]) ? 1 : 0;
    }
  for (size_t k = 0; k < n; ++k) {
    const size_t r = static_cast<size_t>(uf.find(static_cast<int>(k)));
    if (!usable[r]) continue;
    const auto& v = scene.polygons[k].vertices;
    const Normal3 nn = newell_normal(scene.polygons[k]);
    const int sign = comp[r].volume6 > 0 ? 1 : -1;  // outward normals: +1
    bool back = true;
    for (const auto& s : source.corners) {
      const Rat h = nn.x * (s.x - v[0].x) + nn.y * (s.y - v[0].y) + nn.z * (s.z - v[0].z);
      if ((sign > 0 && h > 0) || (sign < 0 && h < 0)) {
        back = false;
        break;
      }
    }
    if (back) {
      out[k] = true;
      ++st.dropped;
    }
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace psp
