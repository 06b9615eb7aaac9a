#include "exact/query/back_faces.hpp"

#include "exact/core/interval.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/query/scene_geometry.hpp"

#include <cstdint>
#include <cstring>
#include <algorithm>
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

Rat det(const Point3& a, const Point3& b, const Point3& c) {
  return a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
}

std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

std::uint64_t mixed(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return h;
}

size_t power_of_two_above(size_t n) {
  size_t c = 16;
  while (c < n) c *= 2;
  return c;
}

// Vertex numbers by exact value, as vertex_ids.hpp identifies vertices (so
// a mesh given face by face, its coordinates repeated, is closed all the
// same), hashed on the vertices' intervals: equal rationals convert to
// equal intervals, so only points whose intervals are equal are compared
// exactly. Open addressing: no node per vertex.
class ValueNumbering {
 public:
  // At most `most` vertices: the slots at most 80% full.
  explicit ValueNumbering(size_t most) : slot_(power_of_two_above(most + most / 4 + 1), UINT32_MAX) {
    seen_.reserve(most);
  }
  std::uint32_t count() const { return static_cast<std::uint32_t>(seen_.size()); }
  std::uint32_t number(const Point3& p, const Interval3& ip) {
    std::uint64_t h = 0;
    for (const Interval& x : ip) h = mixed(h ^ bits(x.lo)) + bits(x.hi);
    const size_t mask = slot_.size() - 1;
    for (size_t i = mixed(h) & mask;; i = (i + 1) & mask) {
      const std::uint32_t id = slot_[i];
      if (id == UINT32_MAX) {
        slot_[i] = static_cast<std::uint32_t>(seen_.size());
        seen_.push_back({&p, &ip});
        return slot_[i];
      }
      const Seen& s = seen_[id];
      if (same(*s.iv, ip) && *s.p == p) return id;
    }
  }

 private:
  static bool same(const Interval3& a, const Interval3& b) {
    for (size_t k = 0; k < 3; ++k)
      if (a[k].lo != b[k].lo || a[k].hi != b[k].hi) return false;
    return true;
  }
  struct Seen {
    const Point3* p;
    const Interval3* iv;
  };
  std::vector<std::uint32_t> slot_;
  std::vector<Seen> seen_;
};

// The undirected edges {a, b} (a < b, vertex numbers) with, per use, its
// polygon and direction: bucketed by a, each bucket sorted by b, so that
// an edge's uses are one run (no hash table: less memory to touch).
class EdgeRuns {
 public:
  struct Use {
    std::uint32_t b;
    std::uint32_t polygon2;  // polygon << 1 | (1 when the polygon goes b -> a)
  };
  // `count` vertex numbers; ends(k, f) calls f(a, b) per edge of polygon k.
  template <class Ends>
  EdgeRuns(size_t polygons, std::uint32_t count, Ends&& ends) : first_(std::size_t{count} + 2, 0) {
    for (size_t k = 0; k < polygons; ++k) ends(k, [&](std::uint32_t a, std::uint32_t b) { ++first_[std::min(a, b) + 2]; });
    for (size_t a = 2; a < first_.size(); ++a) first_[a] += first_[a - 1];
    use_.resize(first_.back());
    for (size_t k = 0; k < polygons; ++k)
      ends(k, [&](std::uint32_t a, std::uint32_t b) {
        use_[first_[std::min(a, b) + 1]++] = {std::max(a, b), static_cast<std::uint32_t>(k << 1 | (a > b ? 1 : 0))};
      });
    // Bucket a is now use_[first_[a], first_[a + 1]).
    for (size_t a = 0; a + 1 < first_.size(); ++a) {
      Use* lo = use_.data() + first_[a];
      Use* hi = use_.data() + first_[a + 1];
      auto by_b = [](const Use& x, const Use& y) { return x.b < y.b; };
      if (hi - lo <= 16) {
        for (Use* i = lo + 1; i < hi; ++i)  // insertion sort: most buckets hold a few edges
          for (Use* j = i; j > lo && by_b(*j, j[-1]); --j) std::swap(*j, j[-1]);
      } else {
        std::sort(lo, hi, by_b);
      }
    }
  }
  // f(first, last) for each edge's run of uses.
  template <class F>
  void each_edge(F&& f) const {
    for (size_t a = 0; a + 1 < first_.size(); ++a)
      for (size_t i = first_[a], end = first_[a + 1]; i < end;) {
        size_t j = i + 1;
        while (j < end && use_[j].b == use_[i].b) ++j;
        f(use_.data() + i, use_.data() + j);
        i = j;
      }
  }

 private:
  std::vector<std::uint32_t> first_;  // a mesh's edges are far fewer than 2^32
  std::vector<Use> use_;
};

}  // namespace

ClosedMeshes closed_meshes_of(const SceneGeometry& geometry) {
  const Scene& scene = geometry.scene();
  const size_t n = scene.polygons.size();
  ClosedMeshes out;
  out.component.assign(n, -1);
  if (n == 0) return out;
  // Per polygon vertex, its number by value; a shared table's entries are
  // numbered once (a cache per table, UINT32_MAX before).
  size_t corners = 0, most = 0;
  std::unordered_map<const PolygonVertices::Table*, std::vector<std::uint32_t>> tables;
  for (const Polygon& polygon : scene.polygons) {
    corners += polygon.vertices.size();
    const PolygonVertices::Table* t = polygon.vertices.table();
    if (!t) most += polygon.vertices.size();
    else if (tables.emplace(t, std::vector<std::uint32_t>()).second) most += t->size();
  }
  std::vector<std::uint32_t> id(corners);
  std::vector<size_t> first(n + 1);
  std::uint32_t count = 0;  // distinct vertices
  {
    ValueNumbering numbers(most);
    size_t at = 0;
    for (size_t k = 0; k < n; ++k) {
      first[k] = at;
      const PolygonVertices& v = scene.polygons[k].vertices;
      const VertexIntervals& iv = geometry.vertices(static_cast<int>(k));
      if (const PolygonVertices::Table* t = v.table()) {
        auto& cache = tables[t];
        if (cache.empty()) cache.assign(t->size(), UINT32_MAX);
        for (size_t i = 0; i < v.size(); ++i) {
          std::uint32_t& c = cache[v.indices()[i]];
          if (c == UINT32_MAX) c = numbers.number(v[i], iv[i]);
          id[at++] = c;
        }
      } else {
        for (size_t i = 0; i < v.size(); ++i) id[at++] = numbers.number(v[i], iv[i]);
      }
    }
    first[n] = at;
    count = numbers.count();
  }
  // Polygons sharing an edge are connected; a component is closed and
  // oriented when each of its edges is used twice, once each way.
  const EdgeRuns edges(n, count, [&](size_t k, auto&& edge) {
    const size_t m = first[k + 1] - first[k];
    const std::uint32_t* ids = id.data() + first[k];
    for (size_t i = 0; i < m; ++i)
      if (ids[i] != ids[(i + 1) % m]) edge(ids[i], ids[(i + 1) % m]);
  });
  UnionFind uf(n);
  std::vector<int> bad;  // a polygon on each edge that is not used once each way
  edges.each_edge([&](const EdgeRuns::Use* lo, const EdgeRuns::Use* hi) {
    const int p = static_cast<int>(lo->polygon2 >> 1);
    for (const EdgeRuns::Use* u = lo + 1; u < hi; ++u) uf.unite(static_cast<int>(u->polygon2 >> 1), p);
    if (hi - lo != 2 || ((lo[0].polygon2 ^ lo[1].polygon2) & 1) == 0) bad.push_back(p);
  });
  std::vector<char> open(n, 0);
  for (const int p : bad) open[static_cast<size_t>(uf.find(p))] = 1;
  // Per closed component: its signed volume (6 V, by fans from the origin)
  // gives the orientation -- in intervals, exactly only if they straddle
  // zero -- and its exact bounding box (pointers to the scene's numbers:
  // nothing copied).
  struct Component {
    Interval volume6{0, 0};
    const Rat *lo[3], *hi[3];
    Interval3 ilo, ihi;  // lo, hi in intervals
    bool closed;
  };
  std::vector<int> index(n, -1);  // per root: its component, in order of first polygon
  std::vector<int> of(n);         // per polygon: its component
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
    const auto& v = scene.polygons[k].vertices;
    const VertexIntervals& iv = geometry.vertices(static_cast<int>(k));
    if (index[static_cast<size_t>(r)] < 0) {
      index[static_cast<size_t>(r)] = static_cast<int>(comps.size());
      Component c;
      const Point3& p = v[0];
      c.lo[0] = c.hi[0] = &p.x, c.lo[1] = c.hi[1] = &p.y, c.lo[2] = c.hi[2] = &p.z;
      c.ilo = c.ihi = iv[0];
      c.closed = !open[static_cast<size_t>(r)];
      comps.push_back(c);
    }
    of[k] = index[static_cast<size_t>(r)];
    Component& c = comps[static_cast<size_t>(of[k])];
    if (!c.closed) continue;
    for (size_t i = 1; i + 1 < iv.size(); ++i) {
      const Interval3 &a = iv[0], &b = iv[i], &d = iv[i + 1];
      c.volume6 += a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
                   a[2] * (b[0] * d[1] - b[1] * d[0]);
    }
    for (size_t i = 0; i < v.size(); ++i) {
      const Rat* p[3] = {&v[i].x, &v[i].y, &v[i].z};
      for (size_t a = 0; a < 3; ++a) {
        if (less(*p[a], iv[i][a], *c.lo[a], c.ilo[a])) c.lo[a] = p[a], c.ilo[a] = iv[i][a];
        if (less(*c.hi[a], c.ihi[a], *p[a], iv[i][a])) c.hi[a] = p[a], c.ihi[a] = iv[i][a];
      }
    }
  }
  out.connected = static_cast<long>(comps.size());
  // The signs the intervals leave open, exactly: each such component's faces.
  std::vector<Rat> exact_volume6;
  for (const Component& c : comps)
    if (c.closed && !decided(c.volume6.certain_sign())) {
      exact_volume6.assign(comps.size(), Rat(0));
      for (size_t k = 0; k < n; ++k) {
        const Component& ck = comps[static_cast<size_t>(of[k])];
        if (!ck.closed || decided(ck.volume6.certain_sign())) continue;
        const auto& v = scene.polygons[k].vertices;
        for (size_t i = 1; i + 1 < v.size(); ++i) exact_volume6[static_cast<size_t>(of[k])] += det(v[0], v[i], v[i + 1]);
      }
      break;
    }
  std::vector<int> kept(comps.size(), -1);
  for (size_t i = 0; i < comps.size(); ++i) {
    const Component& c = comps[i];
    if (!c.closed) continue;
    const FilterSign f = c.volume6.certain_sign();
    const int sign = decided(f) ? sign_of(f) : sgn(exact_volume6[i]);
    if (sign == 0) continue;
    kept[i] = static_cast<int>(out.components.size());
    out.components.push_back({sign, {*c.lo[0], *c.lo[1], *c.lo[2]}, {*c.hi[0], *c.hi[1], *c.hi[2]}});
  }
  for (size_t k = 0; k < n; ++k) out.component[k] = kept[static_cast<size_t>(of[k])];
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
