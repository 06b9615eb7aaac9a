#include "exact/query/back_faces.hpp"

#include "exact/core/interval.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/core/vertex_ids.hpp"
#include "exact/query/scene_geometry.hpp"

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

ClosedMeshes closed_meshes_of(const SceneGeometry& geometry) {
  const Scene& scene = geometry.scene();
  const size_t n = scene.polygons.size();
  ClosedMeshes out;
  out.component.assign(n, -1);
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
  // zero -- and its exact bounding box.
  struct Component {
    Interval volume6{0, 0};
    Point3 lo, hi;
    Interval3 ilo, ihi;  // lo, hi in intervals
    std::vector<int> faces;
  };
  std::vector<int> index(n, -1);
  std::vector<Component> comps;
  const RoundToNearestScope nearest;
  // x < y for one coordinate: intervals first, exactly when they overlap.
  auto less = [](const Rat& x, const Interval& ix, const Rat& y, const Interval& iy) {
    if (ix.hi < iy.lo) return true;
    if (ix.lo > iy.hi) return false;
    return x < y;
  };
  for (size_t k = 0; k < n; ++k) {
    const int r = uf.find(static_cast<int>(k));
    const auto& iv = geometry.vertices(static_cast<int>(k));
    if (index[static_cast<size_t>(r)] < 0) {
      index[static_cast<size_t>(r)] = static_cast<int>(comps.size());
      comps.emplace_back();
      comps.back().lo = comps.back().hi = scene.polygons[k].vertices[0];
      comps.back().ilo = comps.back().ihi = iv[0];
    }
    if (open[static_cast<size_t>(r)]) continue;
    Component& c = comps[static_cast<size_t>(index[static_cast<size_t>(r)])];
    c.faces.push_back(static_cast<int>(k));
    for (size_t i = 1; i + 1 < iv.size(); ++i) {
      const Interval3 &a = iv[0], &b = iv[i], &d = iv[i + 1];
      c.volume6 += a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
                   a[2] * (b[0] * d[1] - b[1] * d[0]);
    }
    const auto& v = scene.polygons[k].vertices;
    for (size_t i = 0; i < v.size(); ++i) {
      const Rat* p[3] = {&v[i].x, &v[i].y, &v[i].z};
      Rat* lo[3] = {&c.lo.x, &c.lo.y, &c.lo.z};
      Rat* hi[3] = {&c.hi.x, &c.hi.y, &c.hi.z};
      for (size_t a = 0; a < 3; ++a) {
        if (less(*p[a], iv[i][a], *lo[a], c.ilo[a])) *lo[a] = *p[a], c.ilo[a] = iv[i][a];
        if (less(*hi[a], c.ihi[a], *p[a], iv[i][a])) *hi[a] = *p[a], c.ihi[a] = iv[i][a];
      }
    }
  }
  out.connected = static_cast<long>(comps.size());
  std::vector<int> kept(comps.size(), -1);
  for (size_t r = 0; r < n; ++r) {
    if (index[r] < 0 || open[r]) continue;
    Component& c = comps[static_cast<size_t>(index[r])];
    const FilterSign f = c.volume6.certain_sign();
    int sign;
    if (decided(f)) {
      sign = sign_of(f);
    } else {
      Rat volume6 = 0;
      for (const int k : c.faces) {
        const auto& v = scene.polygons[static_cast<size_t>(k)].vertices;
        for (size_t i = 1; i + 1 < v.size(); ++i) volume6 += det(v[0], v[i], v[i + 1]);
      }
      sign = sgn(volume6);
    }
    if (sign == 0) continue;
    kept[static_cast<size_t>(index[r])] = static_cast<int>(out.components.size());
    out.components.push_back({sign, c.lo, c.hi});
  }
  for (size_t k = 0; k < n; ++k)
    out.component[k] = kept[static_cast<size_t>(index[static_cast<size_t>(uf.find(static_cast<int>(k)))])];
  return out;
}

std::vector<bool> droppable_back_faces(const SceneGeometry& geometry, const Source& source, BackFaceStats* stats) {
  const Scene& scene = geometry.scene();
  const size_t n = scene.polygons.size();
  std::vector<bool> out(n, false);
  BackFaceStats st;
  if (n == 0) {
    if (stats) *stats = st;
    return out;
  }
  const ClosedMeshes& closed = geometry.closed_meshes();
  st.components = closed.connected;
  st.closed = static_cast<long>(closed.components.size());
  // A closed mesh's box must hold the source strictly outside.
  auto outside = [&](const ClosedMeshes::Component& c) {
    auto all = [&](auto&& pred) {
      for (const auto& s : source.corners)
        if (!pred(s)) return false;
      return true;
    };
    return all([&](const Point3& s) { return s.x < c.lo.x; }) || all([&](const Point3& s) { return s.x > c.hi.x; }) ||
           all([&](const Point3& s) { return s.y < c.lo.y; }) || all([&](const Point3& s) { return s.y > c.hi.y; }) ||
           all([&](const Point3& s) { return s.z < c.lo.z; }) || all([&](const Point3& s) { return s.z > c.hi.z; });
  };
  std::vector<char> usable(closed.components.size());
  for (size_t c = 0; c < usable.size(); ++c) usable[c] = outside(closed.components[c]) ? 1 : 0;
  const RoundToNearestScope nearest;
  std::vector<Interval3> corners;
  for (const auto& s : source.corners) corners.push_back(to_intervals(s));
  for (size_t k = 0; k < n; ++k) {
    const int c = closed.component[k];
    if (c < 0 || !usable[static_cast<size_t>(c)]) continue;
    const int sign = closed.components[static_cast<size_t>(c)].sign;  // outward normals: +1
    // Each corner's height over the face's plane (filtered, SceneGeometry::side):
    // a back face has every corner weakly inside.
    bool back = true;
    for (size_t i = 0; i < corners.size(); ++i)
      if (geometry.side(static_cast<int>(k), source.corners[i], corners[i]) * sign > 0) {
        back = false;
        break;
      }
    if (back) {
      out[k] = true;
      ++st.dropped;
    }
  }
  if (stats) *stats = st;
  return out;
}

std::vector<bool> droppable_back_faces(const Scene& scene, const Source& source, BackFaceStats* stats) {
  return droppable_back_faces(SceneGeometry(scene), source, stats);
}

}  // namespace psp
