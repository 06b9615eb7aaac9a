#include "exact/query/back_faces.hpp"

#include "exact/core/interval.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/core/vertex_ids.hpp"

#include <numeric>
#include <optional>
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
  // gives the orientation -- in intervals, exactly only if they straddle
  // zero; its box must hold the source strictly outside.
  struct Component {
    Interval volume6{0, 0};
    int sign = 0;
    Point3 lo, hi;
    std::vector<int> faces;
  };
  std::vector<int> index(n, -1);
  std::vector<Component> comps;
  const RoundToNearestScope nearest;
  for (size_t k = 0; k < n; ++k) {
    const int r = uf.find(static_cast<int>(k));
    if (index[static_cast<size_t>(r)] < 0) {
      index[static_cast<size_t>(r)] = static_cast<int>(comps.size());
      comps.emplace_back();
      comps.back().lo = comps.back().hi = scene.polygons[k].vertices[0];
    }
    if (open[static_cast<size_t>(r)]) continue;
    Component& c = comps[static_cast<size_t>(index[static_cast<size_t>(r)])];
    c.faces.push_back(static_cast<int>(k));
    const auto& v = scene.polygons[k].vertices;
    for (size_t i = 1; i + 1 < v.size(); ++i) {
      const Interval ax = to_interval(v[0].x), ay = to_interval(v[0].y), az = to_interval(v[0].z);
      const Interval bx = to_interval(v[i].x), by = to_interval(v[i].y), bz = to_interval(v[i].z);
      const Interval cx = to_interval(v[i + 1].x), cy = to_interval(v[i + 1].y), cz = to_interval(v[i + 1].z);
      c.volume6 += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    }
    for (const auto& p : v) {
      if (p.x < c.lo.x) c.lo.x = p.x;
      if (p.y < c.lo.y) c.lo.y = p.y;
      if (p.z < c.lo.z) c.lo.z = p.z;
      if (p.x > c.hi.x) c.hi.x = p.x;
      if (p.y > c.hi.y) c.hi.y = p.y;
      if (p.z > c.hi.z) c.hi.z = p.z;
    }
  }
  st.components = static_cast<long>(comps.size());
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
  for (size_t r = 0; r < n; ++r) {
    if (index[r] < 0 || open[r]) continue;
    Component& c = comps[static_cast<size_t>(index[r])];
    const FilterSign f = c.volume6.certain_sign();
    if (decided(f)) {
      c.sign = sign_of(f);
    } else {
      Rat volume6 = 0;
      for (const int k : c.faces) {
        const auto& v = scene.polygons[static_cast<size_t>(k)].vertices;
        for (size_t i = 1; i + 1 < v.size(); ++i) volume6 += det(v[0], v[i], v[i + 1]);
      }
      c.sign = sgn(volume6);
    }
    if (c.sign == 0) continue;
    ++st.closed;
    usable[r] = outside(c) ? 1 : 0;
  }
  for (size_t k = 0; k < n; ++k) {
    const size_t r = static_cast<size_t>(uf.find(static_cast<int>(k)));
    if (!usable[r]) continue;
    const auto& v = scene.polygons[k].vertices;
    const int sign = comps[static_cast<size_t>(index[r])].sign;  // outward normals: +1
    // Newell's normal and each corner's height over the face's plane, in
    // intervals first; exactly only when an interval straddles zero.
    Interval ix{0, 0}, iy{0, 0}, iz{0, 0};
    for (size_t i = 0; i < v.size(); ++i) {
      const Point3& a = v[i];
      const Point3& b = v[(i + 1) % v.size()];
      const Interval ax = to_interval(a.x), ay = to_interval(a.y), az = to_interval(a.z);
      const Interval bx = to_interval(b.x), by = to_interval(b.y), bz = to_interval(b.z);
      ix += (ay - by) * (az + bz);
      iy += (az - bz) * (ax + bx);
      iz += (ax - bx) * (ay + by);
    }
    const Interval v0x = to_interval(v[0].x), v0y = to_interval(v[0].y), v0z = to_interval(v[0].z);
    std::optional<Normal3> exact;
    bool back = true;
    for (const auto& s : source.corners) {
      const Interval h = ix * (to_interval(s.x) - v0x) + iy * (to_interval(s.y) - v0y) + iz * (to_interval(s.z) - v0z);
      int hs;
      if (decided(h.certain_sign())) {
        hs = sign_of(h.certain_sign());
      } else {
        if (!exact) exact = newell_normal(scene.polygons[k]);
        hs = sgn(exact->x * (s.x - v[0].x) + exact->y * (s.y - v[0].y) + exact->z * (s.z - v[0].z));
      }
      if (hs * sign > 0) {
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
