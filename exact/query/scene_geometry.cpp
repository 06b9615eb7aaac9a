#include "exact/query/scene_geometry.hpp"

#include "exact/core/plucker.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/query/back_faces.hpp"

#include <algorithm>
#include <limits>
#include <unordered_map>
#include <utility>

namespace psp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

FilterSign dot_sign(const Interval3& n, const Interval3& x, const Interval3& a) {
  return (n[0] * (x[0] - a[0]) + n[1] * (x[1] - a[1]) + n[2] * (x[2] - a[2])).certain_sign();
}

}  // namespace

Interval3 to_intervals(const Point3& p) { return {to_interval(p.x), to_interval(p.y), to_interval(p.z)}; }

std::vector<Hyperplane<Int>> edge_hyperplanes(const Polygon& polygon) {
  const auto& v = polygon.vertices;
  std::vector<Hyperplane<Int>> out;
  out.reserve(v.size());
  for (size_t j = 0; j < v.size(); ++j) {
    // hyperplane_normal in place: the halves swapped, no integer copied
    // (a mesh's edges are made by the thousand on a query's first use).
    Vec6<Int> h = plucker_integer(v[j], v[(j + 1) % v.size()]);
    for (int k = 0; k < 3; ++k) std::swap(h[static_cast<size_t>(k)], h[static_cast<size_t>(k + 3)]);
    out.emplace_back(std::move(h));
  }
  return out;
}

SceneGeometry::SceneGeometry(const Scene& scene)
    : scene_(scene),
      plane_once_(new std::once_flag[scene.polygons.size()]),
      edges_once_(new std::once_flag[scene.polygons.size()]),
      plane_(scene.polygons.size()),
      edges_(scene.polygons.size()) {
  const RoundToNearestScope nearest;
  const size_t n = scene.polygons.size();
  // A mesh's polygons share a vertex table: each entry is converted once,
  // and the polygon's view reads it through the polygon's own indices (no
  // list per polygon). The other polygons' points go in one array, sized
  // first so that the views into it stay put.
  std::unordered_map<const PolygonVertices::Table*, size_t> tables;  // into tables_
  size_t owned = 0;
  for (const Polygon& polygon : scene.polygons) {
    const PolygonVertices::Table* t = polygon.vertices.table();
    if (!t) {
      owned += polygon.vertices.size();
    } else if (tables.emplace(t, tables_.size()).second) {
      tables_.emplace_back();
      tables_.back().reserve(t->size());
      for (const Point3& p : *t) tables_.back().push_back(to_intervals(p));
    }
  }
  owned_.reserve(owned);
  vertices_.reserve(n);
  normal_.reserve(n);
  std::vector<Box> boxes;
  boxes.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    const auto& v = scene.polygons[k].vertices;
    if (const PolygonVertices::Table* t = v.table()) {
      vertices_.emplace_back(tables_[tables.at(t)].data(), v.indices().data(), v.size());
    } else {
      const size_t first = owned_.size();
      for (const Point3& p : v) owned_.push_back(to_intervals(p));
      vertices_.emplace_back(owned_.data() + first, nullptr, v.size());
    }
    const VertexIntervals& iv = vertices_.back();
    Box b{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
    for (size_t i = 0; i < iv.size(); ++i)
      for (size_t a = 0; a < 3; ++a) b.lo[a] = std::min(b.lo[a], iv[i][a].lo), b.hi[a] = std::max(b.hi[a], iv[i][a].hi);
    // A NaN bound (a coordinate beyond double's range) makes the box the whole space.
    for (size_t a = 0; a < 3; ++a)
      if (!(b.lo[a] <= b.hi[a])) b.lo[a] = -kInf, b.hi[a] = kInf;
    boxes.push_back(b);
    // Newell's normal, as polygon_normal.hpp computes it, in intervals.
    Interval3 nn{Interval{0, 0}, Interval{0, 0}, Interval{0, 0}};
    for (size_t i = 0; i < iv.size(); ++i) {
      const Interval3& a = iv[i];
      const Interval3& c = iv[(i + 1) % iv.size()];
      nn[0] += (a[1] - c[1]) * (a[2] + c[2]);
      nn[1] += (a[2] - c[2]) * (a[0] + c[0]);
      nn[2] += (a[0] - c[0]) * (a[1] + c[1]);
    }
    normal_.push_back(nn);
  }
  boxes_ = BoxTree(std::move(boxes));
}

SceneGeometry::~SceneGeometry() = default;

const ExactPlane& SceneGeometry::plane(int k) const {
  const size_t i = static_cast<size_t>(k);
  std::call_once(plane_once_[i], [&] { plane_[i] = std::make_unique<const ExactPlane>(plane_of(scene_.polygons[i])); });
  return *plane_[i];
}

const std::vector<Hyperplane<Int>>& SceneGeometry::edges(int k) const {
  const size_t i = static_cast<size_t>(k);
  std::call_once(edges_once_[i], [&] { edges_[i] = edge_hyperplanes(scene_.polygons[i]); });
  return edges_[i];
}

const ClosedMeshes& SceneGeometry::closed_meshes() const {
  std::call_once(closed_once_, [&] { closed_ = std::make_unique<ClosedMeshes>(closed_meshes_of(*this)); });
  return *closed_;
}

int SceneGeometry::side(int k, const Point3& x, const Interval3& ix) const {
  const RoundToNearestScope nearest;
  const FilterSign f = dot_sign(normal_[static_cast<size_t>(k)], ix, vertices_[static_cast<size_t>(k)][0]);
  if (decided(f)) return sign_of(f);
  const ExactPlane& p = plane(k);
  return sgn(dot(p.normal, x) - p.offset);
}

bool SceneGeometry::segment_meets(int k, const Point3& p, const Point3& q, const Interval3& ip,
                                  const Interval3& iq) const {
  const int sp = side(k, p, ip), sq = side(k, q, iq);
  if (sp * sq > 0) return false;  // both strictly on one side of the plane
  if (sp != sq) {
    // The segment meets the plane at one point: it meets the polygon iff
    // the line pq has no two of its sides with the edge lines of strictly
    // opposite signs (proofs-notes/stabbing.md). Intervals decide most.
    const RoundToNearestScope nearest;
    const Interval3 d{iq[0] - ip[0], iq[1] - ip[1], iq[2] - ip[2]};
    const Interval3 m{ip[1] * iq[2] - ip[2] * iq[1], ip[2] * iq[0] - ip[0] * iq[2], ip[0] * iq[1] - ip[1] * iq[0]};
    const auto& v = vertices_[static_cast<size_t>(k)];
    bool pos = false, neg = false, unsure = false;
    for (size_t i = 0; i < v.size(); ++i) {
      const Interval3& a = v[i];
      const Interval3& b = v[(i + 1) % v.size()];
      const Interval3 e{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const Interval3 em{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      const FilterSign f =
          (d[0] * em[0] + d[1] * em[1] + d[2] * em[2] + e[0] * m[0] + e[1] * m[1] + e[2] * m[2]).certain_sign();
      pos = pos || f == FilterSign::Positive;
      neg = neg || f == FilterSign::Negative;
      unsure = unsure || f == FilterSign::Uncertain;
    }
    if (pos && neg) return false;
    if (!unsure) return true;
  }
  const ExactPlane& plane_k = plane(k);
  return segment_meets_polygon(scene_.polygons[static_cast<size_t>(k)], plane_k, p, q);
}

bool segment_meets_polygon(const Polygon& poly, const ExactPlane& plane, const Point3& p, const Point3& q) {
  const Vec3& n = plane.normal;
  const Rat hp = dot(n, p) - plane.offset, hq = dot(n, q) - plane.offset;
  if ((hp > 0 && hq > 0) || (hp < 0 && hq < 0)) return false;
  // Cyrus-Beck in the polygon's plane after cutting the segment there: the
  // part of the segment in the plane is one point, or all of it.
  Rat lo = 0, hi = 1;
  if (hp != hq) lo = hi = hp / (hp - hq);
  const Vec3 d = q - p;
  const size_t m = poly.vertices.size();
  for (size_t i = 0; i < m; ++i) {
    const Point3& a = poly.vertices[i];
    const Point3& b = poly.vertices[(i + 1) % m];
    const Vec3 inward = cross(n, b - a);  // the polygon turns counter-clockwise about n
    const Rat at = dot(inward, p - a), slope = dot(inward, d);
    // at + t slope >= 0
    if (slope == 0) {
      if (at < 0) return false;
    } else if (slope > 0) {
      lo = std::max(lo, Rat(-at / slope));
    } else {
      hi = std::min(hi, Rat(-at / slope));
    }
    if (lo > hi) return false;
  }
  return true;
}

ExactPlane plane_of(const Polygon& polygon) {
  const Normal3 nn = newell_normal(polygon);
  const Vec3 normal{nn.x, nn.y, nn.z};
  return {normal, dot(normal, polygon.vertices[0])};
}

}  // namespace psp
