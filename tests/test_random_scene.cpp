#include "support.hpp"

#include "exact/core/random_scene.hpp"
#include "exact/core/window.hpp"

#include <catch2/catch.hpp>

using namespace psp;

TEST_CASE("SplitMix64 matches the reference sequence", "[exact][random]") {
  SplitMix64 g(0);
  CHECK(g.next() == 0xE220A8397B1DCDAFull);
  CHECK(g.next() == 0x6E789E6AA1B965F4ull);
  SplitMix64 h(5);
  for (int i = 0; i < 10000; ++i) {
    auto v = h.uniform(-3, 3);
    REQUIRE(v >= -3);
    REQUIRE(v <= 3);
  }
}

TEST_CASE("random scenes are reproducible from the seed (golden scene)", "[exact][random]") {
  RandomSceneOptions o;
  o.triangles = 3;
  o.seed = 2;
  const Scene a = random_scene(o), b = random_scene(o);
  REQUIRE(a.polygons.size() == 3);
  for (size_t k = 0; k < 3; ++k)
    for (size_t i = 0; i < 3; ++i) CHECK(a.polygons[k].vertices[i] == b.polygons[k].vertices[i]);
  // Written down once from this generator; any compiler must reproduce it.
  const Point3 golden[3] = {{1530, 0, 44320}, {60214, 0, 22612}, {27968, 804, 65536}};
  for (int i = 0; i < 3; ++i) CHECK(a.polygons[0].vertices[i] == golden[i]);
  o.seed = 3;
  const Scene c = random_scene(o);
  CHECK_FALSE(c.polygons[0].vertices[0] == a.polygons[0].vertices[0]);
  CHECK(a.window_hint.value() == to_string(spec_window(Int(65536))));
}

TEST_CASE("random scenes are disjoint integer triangles inside the box", "[exact][random]") {
  auto n = GENERATE(1, 2, 5, 14, 30);
  auto size = GENERATE(as<std::int64_t>{}, 64, 65536);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    RandomSceneOptions o;
    o.triangles = n;
    o.seed = seed;
    o.size = size;
    const Scene s = random_scene(o);
    CAPTURE(n, seed, size);
    REQUIRE(static_cast<int>(s.polygons.size()) == n);
    for (const auto& t : s.polygons) {
      REQUIRE(t.vertices.size() == 3);
      CHECK_FALSE(polygon_defect(t).has_value());
      for (const auto& v : t.vertices)
        for (const Rat* c : {&v.x, &v.y, &v.z}) {
          CHECK(c->get_den() == 1);
          CHECK(*c >= 0);
          CHECK(*c <= size);
        }
    }
    for (size_t i = 0; i < s.polygons.size(); ++i)
      for (size_t j = i + 1; j < s.polygons.size(); ++j)
        CHECK_FALSE(triangles_touch(s.polygons[i], s.polygons[j]));
  }
}

TEST_CASE("touching triangles are detected exactly", "[exact][random][degenerate]") {
  Polygon a, b, c;
  a.vertices = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  b.vertices = {{4, 0, 0}, {9, 9, 9}, {9, 0, 1}};             // shares a vertex
  c.vertices = {{1, 1, Rat(1, 1000000)}, {3, 0, 1}, {0, 3, 1}};  // just above
  CHECK(triangles_touch(a, b));
  CHECK_FALSE(triangles_touch(a, c));
}

// Our separating-axis contact test (exact/core/triangle_contact.cpp) against
// CGAL's exact kernel, on triangles with coordinates in a tiny grid so that
// shared vertices, shared edges, edge crossings, coplanar overlaps and
// touching corners are common.
TEST_CASE("triangle contact agrees with CGAL on degenerate configurations", "[exact][random][degenerate]") {
  SplitMix64 g(20261216);
  auto point = [&](int range) {
    return Point3{Rat(static_cast<long>(g.uniform(0, range))), Rat(static_cast<long>(g.uniform(0, range))),
                  Rat(static_cast<long>(g.uniform(0, range))) / Rat(static_cast<long>(g.uniform(1, 2)))};
  };
  auto triangle = [&](int range) {
    for (;;) {
      Polygon t;
      t.vertices = {point(range), point(range), point(range)};
      if (!polygon_defect(t)) return t;
    }
  };
  long touching = 0, pairs = 0;
  for (int k = 0; k < 6000; ++k) {
    const int range = k % 3 == 0 ? 2 : 4;
    Polygon a = triangle(range), b = triangle(range);
    if (k % 5 == 0) b.vertices[0] = a.vertices[1];                                 // a shared vertex
    if (k % 7 == 0) b.vertices[1] = a.vertices[0], b.vertices[0] = a.vertices[1];  // a shared edge
    if (polygon_defect(b)) continue;
    const bool ours = triangles_touch(a, b), cgal = test::cgal_triangles_touch(a, b);
    INFO("pair " << k);
    REQUIRE(ours == cgal);
    REQUIRE(triangles_touch(b, a) == ours);
    touching += ours;
    ++pairs;
  }
  // Both answers occur often (the grid is small enough to make contacts common).
  CHECK(touching > pairs / 5);
  CHECK(touching < pairs * 4 / 5);
}
