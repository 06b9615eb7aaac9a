// General source polygons for from-region queries (SPEC §8, issue 12):
// the source's header, its corners and normal; answers that do not depend
// on the frame (exact rigid maps of the scene and the source); every
// adversarial aperture in every pose, including sources that share an edge
// with an occluder and occluders crossing the source's plane; shaft
// culling, which must never change an answer.
#include "support.hpp"

#include "exact/core/query_scenes.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/source.hpp"
#include "exact/tools/ray_shoot.hpp"
#include "exact/query/visible.hpp"

#include <catch2/catch.hpp>

using namespace psp;

namespace {

Polygon poly(const std::vector<Point3>& v) { return test::polygon_of(v); }

// A point with positive weights on every corner: strictly inside.
Point3 inside(const Source& s, SplitMix64& g) {
  Rat x = 0, y = 0, z = 0, total = 0;
  for (const auto& c : s.corners) {
    const Rat w(g.uniform(1, 1000));
    x += w * c.x, y += w * c.y, z += w * c.z, total += w;
  }
  return {x / total, y / total, z / total};
}

// The witness from the outside: exact ray shooting from p towards q finds
// the target face first, at q, touching nothing else there.
void check_witness(const Scene& scene, const Source& source, const std::vector<int>& target, const VisibleAnswer& a) {
  REQUIRE(a.witness);
  const auto& [p, q] = *a.witness;
  CHECK(strictly_inside(source, p));
  CHECK(is_witness(scene, source, target, p, q));
  const RayHit hit = first_closed_hit(scene, p, Point3{q.x - p.x, q.y - p.y, q.z - p.z});
  CHECK(std::find(target.begin(), target.end(), hit.polygon) != target.end());
  CHECK(hit.t == 1);
  CHECK_FALSE(hit.tie);
}

using test::Frame;
using test::mapped;

}  // namespace

TEST_CASE("source: the window's header is the four-corner source's", "[visible][source]") {
  const Window w = parse_window("-3,1/2,7,9,-5/4");
  const auto a = header_normals(w);
  const auto b = source_header_normals(source_of(w));
  REQUIRE(b.size() == 4);
  for (size_t i = 0; i < 4; ++i) CHECK(a[i] == b[i]);
  CHECK(source_of(w).normal.z > 0);
}

TEST_CASE("source: corners drop repeats and collinear vertices; bad polygons are refused", "[visible][source]") {
  const Source s = make_source({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 1, 0}, {0, 0, 0}});
  CHECK(s.corners.size() == 4);
  CHECK(s.normal.z > 0);
  CHECK(make_source({{0, 0, 0}, {0, 2, 0}, {2, 2, 0}, {2, 0, 0}}).normal.z < 0);  // clockwise from +z
  CHECK_THROWS_AS(make_source({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), std::invalid_argument);
  CHECK_THROWS_AS(make_source({{0, 0, 0}, {1, 0, 0}}), std::invalid_argument);
  CHECK_THROWS_AS(make_source({{0, 0, 0}, {2, 0, 0}, {2, 2, 1}, {0, 2, 0}}), std::invalid_argument);  // not planar
  CHECK_THROWS_AS(make_source({{0, 0, 0}, {4, 0, 0}, {1, 1, 0}, {0, 4, 0}}), std::invalid_argument);  // not convex
  // An outline that doubles back along a line is no convex polygon, though
  // dropping the spike's vertex would leave one.
  CHECK_THROWS_WITH(make_source({{0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {2, 2, 0}}), Catch::Contains("doubles back"));
  CHECK_THROWS_WITH(make_source({{0, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1, 0, 0}, {1, 1, 0}}), Catch::Contains("doubles back"));
  // A vertex on an edge is dropped.
  CHECK(make_source({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 2, 0}}).corners.size() == 3);
  CHECK_THROWS_AS(parse_source("0,0,0;1,0,0;x,1,0"), std::invalid_argument);
  CHECK(to_string(parse_source("0,0,0;1/2,0,0;0,1/3,0")) == "0,0,0;1/2,0,0;0,1/3,0");
}

TEST_CASE("source: lines across the interior along n_S have every header side > 0", "[visible][source]") {
  SplitMix64 g(5);
  const std::vector<std::vector<Point3>> polygons = {
      {{0, 0, 0}, {4, 0, 1}, {0, 4, 2}},                                  // a tilted triangle
      {{1, 0, 0}, {3, 0, 0}, {4, 2, 0}, {2, 4, 0}, {0, 2, 0}},            // a pentagon, clockwise from -z
      {{0, 0, 0}, {0, 0, 5}, {0, 2, 5}, {0, 3, 3}, {0, 2, 0}},            // vertical, facing -x
  };
  for (const auto& v : polygons) {
    for (const bool reversed : {false, true}) {
      std::vector<Point3> w = v;
      if (reversed) std::reverse(w.begin(), w.end());
      const Source s = make_source(w);
      const auto header = source_header_normals(s);
      for (int i = 0; i < 200; ++i) {
        const Point3 p = inside(s, g);
        const Point3 lateral{Rat(g.uniform(-50, 50)), Rat(g.uniform(-50, 50)), Rat(g.uniform(-50, 50))};
        Point3 q{p.x + s.normal.x + lateral.x, p.y + s.normal.y + lateral.y, p.z + s.normal.z + lateral.z};
        const Rat h = height_above(s, q);
        if (h == 0) continue;
        const auto line = plucker_integer(h > 0 ? p : q, h > 0 ? q : p);  // along n_S
        for (const auto& n : header) CHECK(dot(n, line) > 0);
        const auto back = plucker_integer(h > 0 ? q : p, h > 0 ? p : q);
        for (const auto& n : header) CHECK(dot(n, back) < 0);
      }
      // A line crossing the plane outside the source has mixed signs.
      const Point3 far{s.corners[0].x * 3 - s.corners[1].x - s.corners[2].x,
                       s.corners[0].y * 3 - s.corners[1].y - s.corners[2].y,
                       s.corners[0].z * 3 - s.corners[1].z - s.corners[2].z};
      const Point3 up{far.x + s.normal.x, far.y + s.normal.y, far.z + s.normal.z};
      const auto line = plucker_integer(far, up);
      bool all_positive = true;
      for (const auto& n : header) all_positive = all_positive && dot(n, line) > 0;
      CHECK_FALSE(all_positive);
    }
  }
}

TEST_CASE("source: the part of a polygon beyond the source's plane", "[visible][source]") {
  const Source s = make_source({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  CHECK_FALSE(beyond_source(s, poly({{0, 0, -1}, {1, 0, -1}, {0, 1, -2}})));
  CHECK_FALSE(beyond_source(s, poly({{0, 0, 0}, {1, 0, 0}, {0, 1, -2}})));  // touches the plane only
  CHECK_FALSE(beyond_source(s, poly({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})));   // in the plane
  const auto cut = beyond_source(s, poly({{0, 0, -1}, {2, 0, 1}, {0, 2, 1}}));
  REQUIRE(cut);
  CHECK(cut->vertices.size() == 4);
  for (const auto& v : cut->vertices) CHECK(v.z >= 0);
  CHECK_FALSE(polygon_defect(*cut));
}

TEST_CASE("visible: every aperture in every pose, from its own source", "[visible][source][apertures]") {
  // The apertures turn and mirror their scenes; shared-edge and
  // plane-crossing ones need the general source. Each answer is known by
  // construction (docs/query-scenes.md), each witness checked from outside.
  long visible = 0, hidden = 0, culled = 0;
  for (const auto& info : apertures())
    for (int k : {1, 9, 30, 60})
      for (std::uint64_t seed : {1, 2, 3})
        for (bool upright : {false, true}) {
          ApertureOptions o;
          o.name = info.name;
          o.k = k;
          o.seed = seed;
          o.upright = upright;
          o.grid = 3;
          const QueryScene q = aperture_scene(o);
          CAPTURE(q.name, upright);
          const Source source = make_source(q.source);
          const std::vector<int> target = object_faces(q, q.target);
          const VisibleAnswer a = visible_from(q.scene, source, target);
          CHECK(a.visible == (q.expected == Expected::Visible));
          if (a.visible) {
            check_witness(q.scene, source, target, a);
            ++visible;
          } else {
            CHECK_FALSE(a.witness);
            ++hidden;
          }
          culled += a.stats.culled;
          VisibleOptions uncut;
          uncut.shaft_culling = false;
          CHECK(visible_from(q.scene, source, target, uncut).visible == a.visible);
        }
  CHECK(visible > 50);
  CHECK(hidden > 50);
  CHECK(culled > 0);  // the culling had something to do
}

TEST_CASE("visible: answers do not depend on the frame (exact rigid maps)", "[visible][source]") {
  // A small square window under random triangles and a blocking square,
  // mapped by all 48 axis permutations and sign flips.
  const std::vector<Frame> frames = test::all_frames();
  long checked = 0, seen = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Scene s = random_scene(5, seed, 64);
    s.polygons.push_back(poly({{26, 26, -12}, {38, 26, -12}, {38, 38, -12}, {26, 38, -12}}));
    const Source source = source_of(parse_window("28,28,36,36,-16"));
    std::vector<bool> answer;
    for (int f = 0; f < static_cast<int>(s.polygons.size()); ++f) answer.push_back(visible_from(s, source, {f}).visible);
    for (size_t i = 0; i < frames.size(); i += 5) {  // every fifth frame keeps the test quick
      const Frame& fr = frames[i];
      Scene m;
      for (const auto& p : s.polygons) m.polygons.push_back(poly(mapped(fr, p.vertices)));
      const Source ms = make_source(mapped(fr, source.corners));
      for (int f = 0; f < static_cast<int>(s.polygons.size()); ++f) {
        CAPTURE(seed, i, f);
        const VisibleAnswer a = visible_from(m, ms, {f});
        CHECK(a.visible == answer[static_cast<size_t>(f)]);
        if (a.visible) check_witness(m, ms, {f}, a);
        ++checked;
        seen += a.visible;
      }
    }
  }
  CHECK(checked > 100);
  CHECK(seen > 10);
  CHECK(seen < checked);
}

TEST_CASE("visible: an occluder crossing the source's plane blocks only the lines that must cross it",
          "[visible][source][degenerate]") {
  // The source is the unit square at z = 0 facing +z; the plane z = x
  // crosses it. Lines from its x < 0 half start on the target's side of the
  // big tilted square, lines from its x > 0 half must cross it.
  Scene s;
  s.polygons.push_back(poly({{-100, -100, -100}, {100, -100, 100}, {100, 100, 100}, {-100, 100, -100}}));
  s.polygons.push_back(poly({{-2, -1, 10}, {-1, -1, 10}, {-1, 1, 10}, {-2, 1, 10}}));   // target, x < 0
  s.polygons.push_back(poly({{-1, -1, -5}, {1, -1, -5}, {0, 1, -5}}));                  // behind the source
  const Source src = make_source({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
  const VisibleAnswer a = visible_from(s, src, {1});
  REQUIRE(a.visible);
  check_witness(s, src, {1}, a);
  CHECK(a.witness->first.x < 0);
  CHECK(a.stats.behind_source == 1);
  // On the other side (z < x), lines from the x > 0 half see it.
  s.polygons.push_back(poly({{50, -1, 10}, {51, -1, 10}, {51, 1, 10}, {50, 1, 10}}));
  const VisibleAnswer other = visible_from(s, src, {3});
  REQUIRE(other.visible);
  check_witness(s, src, {3}, other);
  CHECK(other.witness->first.x > 0);
  // A target whose every line from the source must cross the tilted
  // square: above it (z > x) and only reachable from x > 0... none is, so
  // close the x < 0 half's way with a roof: HIDDEN.
  s.polygons.push_back(poly({{-3, -3, 8}, {0, -3, 8}, {0, 3, 8}, {-3, 3, 8}}));
  CHECK_FALSE(visible_from(s, src, {1}).visible);
  // The same source facing -z sees nothing above it, and the triangle below.
  const Source down = make_source({{-1, 1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, -1, 0}});
  CHECK_FALSE(visible_from(s, down, {1}).visible);
  const VisibleAnswer below = visible_from(s, down, {2});
  REQUIRE(below.visible);
  check_witness(s, down, {2}, below);
}

TEST_CASE("visible: a source that is a face of the scene ignores itself", "[visible][source]") {
  // The source face lies in its own plane: no line from it meets it beyond.
  Scene s;
  s.polygons.push_back(poly({{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}));
  s.polygons.push_back(poly({{1, 1, 3}, {3, 1, 3}, {3, 3, 3}, {1, 3, 3}}));
  s.polygons.push_back(poly({{0, 0, 6}, {4, 0, 6}, {4, 4, 6}, {0, 4, 6}}));
  const Source src = make_source(s.polygons[0].vertices);
  const VisibleAnswer a = visible_from(s, src, {2});
  CHECK(a.visible);  // around the small square
  CHECK(a.stats.behind_source == 1);
  s.polygons[1] = poly({{-1, -1, 3}, {5, -1, 3}, {5, 5, 3}, {-1, 5, 3}});
  CHECK_FALSE(visible_from(s, src, {2}).visible);
}

TEST_CASE("shaft: the box tree finds every overlapping box, and culling is exact", "[visible][shaft]") {
  SplitMix64 g(11);
  std::vector<Box> boxes;
  for (int i = 0; i < 300; ++i) {
    Box b;
    for (int k = 0; k < 3; ++k) {
      b.lo[static_cast<size_t>(k)] = static_cast<double>(g.uniform(0, 1000));
      b.hi[static_cast<size_t>(k)] = b.lo[static_cast<size_t>(k)] + static_cast<double>(g.uniform(0, 60));
    }
    boxes.push_back(b);
  }
  const BoxTree tree(boxes);
  for (int i = 0; i < 50; ++i) {
    Box q;
    for (int k = 0; k < 3; ++k) {
      q.lo[static_cast<size_t>(k)] = static_cast<double>(g.uniform(0, 1000));
      q.hi[static_cast<size_t>(k)] = q.lo[static_cast<size_t>(k)] + static_cast<double>(g.uniform(0, 300));
    }
    std::vector<int> found;
    tree.overlapping(q, found);
    std::sort(found.begin(), found.end());
    std::vector<int> brute;
    for (int k = 0; k < 300; ++k)
      if (overlap(boxes[static_cast<size_t>(k)], q)) brute.push_back(k);
    CHECK(found == brute);
  }
  // Outward rounding: a box of 1/3 contains 1/3.
  const Box third = outward_box(std::vector<Point3>{{Rat(1, 3), Rat(1, 3), Rat(1, 3)}});
  CHECK(Rat(third.lo[0]) < Rat(1, 3));
  CHECK(Rat(third.hi[0]) > Rat(1, 3));
  // The shaft of a unit square source and a unit square 10 above it.
  const Source s = make_source({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const Shaft shaft(s, poly({{0, 0, 10}, {1, 0, 10}, {1, 1, 10}, {0, 1, 10}}));
  CHECK(shaft.misses(poly({{2, 0, 5}, {3, 0, 5}, {2, 1, 5}})));                      // beside it
  CHECK_FALSE(shaft.misses(poly({{1, 0, 5}, {3, 0, 5}, {2, 1, 5}})));                // touching its side
  CHECK_FALSE(shaft.misses(poly({{-5, -5, 5}, {5, -5, 5}, {0, 5, 5}})));             // across it
  // A slanted shaft: the source [0,1]^2 at z = 0, the face over [4,5]^2 at
  // z = 4; a triangle inside the bounding box but off the hull is culled by
  // a plane, one on the hull's boundary is not.
  const Shaft slant(s, poly({{4, 0, 4}, {5, 0, 4}, {5, 1, 4}, {4, 1, 4}}));
  CHECK(slant.misses(poly({{0, 0, 3}, {1, 0, 3}, {0, 1, 3}})));
  CHECK_FALSE(slant.misses(poly({{3, 0, 3}, {4, 0, 3}, {3, 1, 3}})));
}

TEST_CASE("shaft: a box beyond a hull plane holds only missed polygons, and pruning the box tree keeps the rest",
          "[visible][shaft]") {
  // Two unit squares 10 apart: the hull is a box, six facets, each found
  // once although several triples of points span it.
  const Source s = make_source({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const Shaft box_shaft(s, poly({{0, 0, 10}, {1, 0, 10}, {1, 1, 10}, {0, 1, 10}}));
  CHECK(box_shaft.planes() == 6);
  // A box inside the hull is on every plane's hull side: each plane's bit
  // is cleared, as nothing in it can be beyond one. One beside it keeps the
  // bits of the planes it crosses (x = 1 and x = 0 here: it spans x 0.5..3).
  std::uint64_t active = Shaft::all_planes();
  CHECK_FALSE(box_shaft.box_beyond(Box{{0.25, 0.25, 2}, {0.75, 0.75, 8}}, active));
  CHECK(active == ~std::uint64_t{0x3f});
  active = Shaft::all_planes();
  CHECK_FALSE(box_shaft.box_beyond(Box{{0.5, 0.25, 2}, {3, 0.75, 8}}, active));
  CHECK(active != Shaft::all_planes());
  CHECK(active != ~std::uint64_t{0x3f});
  active = Shaft::all_planes();
  CHECK(box_shaft.box_beyond(Box{{2, 0.25, 2}, {3, 0.75, 8}}, active));
  SplitMix64 g(5);
  auto coordinate = [&] { return Rat(static_cast<long>(g.uniform(0, 90)) - 30, static_cast<long>(g.uniform(1, 3))); };
  int culled = 0, kept = 0;
  for (int shaft_no = 0; shaft_no < 20; ++shaft_no) {
    // A slanted face above the source, at rational positions.
    const Rat x = coordinate(), y = coordinate(), z = Rat(static_cast<long>(g.uniform(5, 40)), 3);
    const Shaft shaft(s, poly({{x, y, z}, {x + 2, y, z + 1}, {x + 2, y + 2, z + 1}, {x, y + 2, z}}));
    std::vector<Polygon> polygons;
    std::vector<Box> boxes;
    for (int i = 0; i < 200; ++i) {
      const Point3 a{coordinate(), coordinate(), coordinate()};
      polygons.push_back(poly({a, {a.x + 1, a.y, a.z + Rat(1, 3)}, {a.x, a.y + 1, a.z}}));
      boxes.push_back(outward_box(polygons.back().vertices));
    }
    // Polygons touching a hull plane: the plane through the source's edge
    // y = 0 and the face's edge: never "beyond".
    polygons.push_back(poly({{0, 0, 0}, {Rat(1, 2), 0, 0}, {0, -1, 0}}));
    boxes.push_back(outward_box(polygons.back().vertices));
    const BoxTree tree(boxes);
    std::vector<int> all, pruned;
    const Box everywhere{{-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9}};
    tree.overlapping(everywhere, all);
    tree.overlapping(everywhere, pruned, [&](const Box& b) { return shaft.box_beyond(b); });
    // Handing down the planes that can still cull prunes the same boxes.
    std::vector<int> masked;
    tree.overlapping(everywhere, masked, Shaft::all_planes(),
                     [&](const Box& b, std::uint64_t& planes) { return !shaft.box_beyond(b, planes); });
    std::sort(masked.begin(), masked.end());
    std::sort(all.begin(), all.end());
    std::sort(pruned.begin(), pruned.end());
    REQUIRE(all.size() == polygons.size());
    CHECK(masked == pruned);
    for (const int k : all) {
      const bool beyond = shaft.box_beyond(boxes[static_cast<size_t>(k)]);
      const bool in_pruned = std::binary_search(pruned.begin(), pruned.end(), k);
      INFO("shaft " << shaft_no << " polygon " << k);
      if (beyond) CHECK(shaft.misses(polygons[static_cast<size_t>(k)]));  // sound
      if (!shaft.misses(polygons[static_cast<size_t>(k)])) CHECK(in_pruned);  // nothing wanted is lost
      CHECK(in_pruned == !beyond);  // a subtree is culled only when each of its boxes would be
      (in_pruned ? kept : culled) += 1;
    }
    CHECK_FALSE(shaft.box_beyond(boxes.back()));
  }
  CHECK(culled > 1000);  // the test culls something
  CHECK(kept > 0);
}

TEST_CASE("visible: an occluder crossing the target cuts it into pieces searched alone", "[visible][source][degenerate]") {
  // A wall in the plane x = 5 pierces the target square at z = 10.
  Scene s;
  s.polygons.push_back(poly({{0, 0, 10}, {10, 0, 10}, {10, 10, 10}, {0, 10, 10}}));  // 0: the target
  s.polygons.push_back(poly({{5, -1, 5}, {5, 11, 5}, {5, 11, 15}, {5, -1, 15}}));    // 1: the wall
  const Source src = make_source({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}});
  const VisibleAnswer a = visible_from(s, src, {0});
  REQUIRE(a.visible);
  check_witness(s, src, {0}, a);
  CHECK(a.stats.target_pieces >= 1);
  // The wall is seen too; its answer needs no cut of the wall (it is the target there,
  // and the square crosses it: the wall is cut instead).
  const VisibleAnswer w = visible_from(s, src, {1});
  REQUIRE(w.visible);
  check_witness(s, src, {1}, w);
  // A roof under everything but a slit over x in (6, 7) hides the target's
  // x < 5 piece; lines through the slit reach the x > 5 piece: VISIBLE.
  s.polygons.push_back(poly({{-20, -20, 2}, {6, -20, 2}, {6, 30, 2}, {-20, 30, 2}}));
  s.polygons.push_back(poly({{7, -20, 2}, {30, -20, 2}, {30, 30, 2}, {7, 30, 2}}));
  const VisibleAnswer slit = visible_from(s, src, {0});
  REQUIRE(slit.visible);
  check_witness(s, src, {0}, slit);
  // Closing the slit: HIDDEN (the roof alone may block every cell first).
  s.polygons.push_back(poly({{6, -20, 2}, {7, -20, 2}, {7, 30, 2}, {6, 30, 2}}));
  CHECK_FALSE(visible_from(s, src, {0}).visible);
  // HIDDEN only because of the wall: a ledge hides the square's x > 5 part
  // from a source far to the right, and every line to its x < 5 part crosses
  // x = 5 at a height in (5, 10), through the wall. The cut is needed.
  Scene ledge;
  ledge.polygons = {s.polygons[0], s.polygons[1], poly({{7, -5, 8}, {15, -5, 8}, {15, 15, 8}, {7, 15, 8}})};
  const Source right = make_source({{20, 0, 0}, {30, 0, 0}, {30, 10, 0}, {20, 10, 0}});
  const VisibleAnswer hidden = visible_from(ledge, right, {0});
  CHECK_FALSE(hidden.visible);
  CHECK(hidden.stats.target_pieces >= 1);
  VisibleOptions uncut;
  uncut.shaft_culling = false;
  CHECK_FALSE(visible_from(ledge, right, {0}, uncut).visible);
}
