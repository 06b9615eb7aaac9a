// SceneGeometry (exact/query/scene_geometry.hpp): what every from-region
// query of a scene shares. Its interval filters must give the exact signs
// and answers: here against the exact computations, on lattice scenes where
// degenerate contacts (a segment through a vertex, along an edge, in a
// polygon's plane) are common, and with thirds, which no double holds.
#include "exact/core/polygon_normal.hpp"
#include "exact/query/scene_geometry.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <random>

using namespace psp;

namespace {

// A convex polygon on a small lattice: a triangle, or a square / a square
// with a collinear extra vertex in an axis plane, scaled by `scale`.
Polygon lattice_polygon(std::mt19937& rng, const Rat& scale) {
  std::uniform_int_distribution<int> c(0, 4), kind(0, 2);
  auto at = [&](int x, int y, int z) { return Point3{Rat(x) * scale, Rat(y) * scale, Rat(z) * scale}; };
  Polygon p;
  if (kind(rng) == 0) {
    const int z = c(rng), x = c(rng) % 3, y = c(rng) % 3;
    p.vertices = {at(x, y, z), at(x + 2, y, z), at(x + 2, y + 2, z), at(x + 1, y + 2, z), at(x, y + 2, z)};
    return p;
  }
  for (;;) {
    const Point3 a = at(c(rng), c(rng), c(rng)), b = at(c(rng), c(rng), c(rng)), d = at(c(rng), c(rng), c(rng));
    if (!is_zero(cross(b - a, d - a))) {
      p.vertices = {a, b, d};
      return p;
    }
  }
}

}  // namespace

TEST_CASE("scene geometry: the filtered segment test is the exact one", "[query][geometry]") {
  for (const Rat& scale : {Rat(1), Rat(1, 3)}) {
    std::mt19937 rng(7);
    Scene scene;
    for (int k = 0; k < 60; ++k) scene.polygons.push_back(lattice_polygon(rng, scale));
    const SceneGeometry g(scene);
    std::uniform_int_distribution<int> c(0, 4);
    long meets = 0, misses = 0, touching = 0;
    for (int t = 0; t < 3000; ++t) {
      const Point3 p{Rat(c(rng)) * scale, Rat(c(rng)) * scale, Rat(c(rng)) * scale};
      const Point3 q{Rat(c(rng)) * scale, Rat(c(rng)) * scale, Rat(c(rng)) * scale};
      const Interval3 ip = to_intervals(p), iq = to_intervals(q);
      for (int k = 0; k < static_cast<int>(scene.polygons.size()); ++k) {
        const Polygon& poly = scene.polygons[static_cast<size_t>(k)];
        const ExactPlane plane = plane_of(poly);
        const bool exact = segment_meets_polygon(poly, plane, p, q);
        INFO("polygon " << k << " scale " << scale);
        REQUIRE(g.segment_meets(k, p, q, ip, iq) == exact);
        REQUIRE(g.side(k, p, ip) == sgn(dot(plane.normal, p) - plane.offset));
        (exact ? meets : misses) += 1;
        if (exact && (dot(plane.normal, p) == plane.offset || dot(plane.normal, q) == plane.offset)) ++touching;
      }
    }
    // The cases are mixed, and contacts at an endpoint in a plane occur.
    CHECK(meets > 1000);
    CHECK(misses > 1000);
    CHECK(touching > 100);
  }
}

TEST_CASE("scene geometry: boxes hold their polygons, planes and edges are the polygons' own", "[query][geometry]") {
  std::mt19937 rng(11);
  Scene scene;
  for (int k = 0; k < 40; ++k) scene.polygons.push_back(lattice_polygon(rng, Rat(1, 3)));
  const SceneGeometry g(scene);
  REQUIRE(g.size() == scene.polygons.size());
  for (int k = 0; k < 40; ++k) {
    const Polygon& poly = scene.polygons[static_cast<size_t>(k)];
    const Box& b = g.box(k);
    for (const Point3& v : poly.vertices) {
      const Rat* xyz[3] = {&v.x, &v.y, &v.z};
      for (int a = 0; a < 3; ++a) {
        CHECK(Rat(b.lo[static_cast<size_t>(a)]) <= *xyz[a]);
        CHECK(*xyz[a] <= Rat(b.hi[static_cast<size_t>(a)]));
      }
    }
    const Normal3 n = newell_normal(poly);
    CHECK(g.plane(k).normal.x == n.x);
    CHECK(g.plane(k).normal.y == n.y);
    CHECK(g.plane(k).normal.z == n.z);
    const auto& e = g.edges(k);
    const auto fresh = edge_hyperplanes(poly);
    REQUIRE(e.size() == poly.vertices.size());
    for (size_t i = 0; i < e.size(); ++i) CHECK(e[i].normal == fresh[i].normal);
    // Every box the hierarchy reports for a polygon's own box includes it.
    std::vector<int> near;
    g.boxes().overlapping(b, near);
    CHECK(std::find(near.begin(), near.end(), k) != near.end());
  }
}

TEST_CASE("scene geometry: a mesh's polygons read its shared table's intervals", "[query][geometry]") {
  // Polygons of two shared tables and polygons with their own points, mixed:
  // each polygon's view gives its own vertices' intervals, in its order.
  std::mt19937 rng(5);
  Scene scene;
  auto a = std::make_shared<PolygonVertices::Table>(), b = std::make_shared<PolygonVertices::Table>();
  for (int k = 0; k < 60; ++k) {
    const Polygon p = lattice_polygon(rng, Rat(1, 3));
    if (k % 3 == 2) {
      scene.polygons.push_back(p);
      continue;
    }
    auto& t = k % 3 == 0 ? a : b;
    std::vector<std::uint32_t> index;
    for (const Point3& v : p.vertices) {
      index.push_back(static_cast<std::uint32_t>(t->size()));
      t->push_back(v);
    }
    std::reverse(index.begin(), index.end());  // reversed indices, reversed points: the same polygon
    std::reverse(t->end() - static_cast<long>(index.size()), t->end());
    Polygon q;
    q.vertices = PolygonVertices(t, index);
    REQUIRE(q.vertices == p.vertices);
    scene.polygons.push_back(q);
  }
  const SceneGeometry g(scene);
  const RoundToNearestScope nearest;
  for (int k = 0; k < 60; ++k) {
    const Polygon& poly = scene.polygons[static_cast<size_t>(k)];
    const VertexIntervals& iv = g.vertices(k);
    REQUIRE(iv.size() == poly.vertices.size());
    size_t i = 0;
    for (const Interval3& x : iv) {
      const Interval3 want = to_intervals(poly.vertices[i++]);
      for (size_t c = 0; c < 3; ++c) CHECK((x[c].lo == want[c].lo && x[c].hi == want[c].hi));
    }
  }
}
