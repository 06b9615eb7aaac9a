// psp query is right for every line (issue 10): a line outside the tree's
// domain (not through the window) is in no leaf, and its stabbed set is its
// own; only lines through the window get a leaf and a visible polygon. Each
// answer is compared with what the line's own edge-line signs say
// (label_from_signs) and, for generic lines, with CGAL's exact ray
// shooting, in every trim.
#include "exact/tree/builder.hpp"
#include "exact/tree/query.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/tree/trim.hpp"
#include "exact/tree/visibility.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

using namespace psp;
using namespace psp::test;

namespace {

Rat random_rational(SplitMix64& rng, const Rat& lo, const Rat& hi) {
  const std::int64_t den = 1 << 12;
  Rat u(rng.uniform(0, den), den);
  u.canonicalize();
  return lo + (hi - lo) * u;
}

struct Box {
  Rat lo[3], hi[3];
};

// The scene's bounding box, grown by its size on every side (so that
// random lines miss the window more often than they cross it).
Box around(const Scene& s, const Window& w) {
  Box b;
  const Point3& v0 = s.polygons[0].vertices[0];
  b.lo[0] = b.hi[0] = v0.x, b.lo[1] = b.hi[1] = v0.y, b.lo[2] = b.hi[2] = v0.z;
  for (const auto& p : s.polygons)
    for (const auto& v : p.vertices) {
      const Rat c[3] = {v.x, v.y, v.z};
      for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], c[k]), b.hi[k] = std::max(b.hi[k], c[k]);
    }
  b.lo[2] = std::min(b.lo[2], w.z);
  for (int k = 0; k < 3; ++k) {
    const Rat span = b.hi[k] - b.lo[k] + 1;
    b.lo[k] -= span;
    b.hi[k] += span;
  }
  return b;
}

Point3 random_point(SplitMix64& rng, const Box& b) {
  return {random_rational(rng, b.lo[0], b.hi[0]), random_rational(rng, b.lo[1], b.hi[1]),
          random_rational(rng, b.lo[2], b.hi[2])};
}

// A point strictly inside a random polygon (positive weights on its vertices).
Point3 random_point_on_polygon(SplitMix64& rng, const Scene& s) {
  const Polygon& poly = s.polygons[static_cast<size_t>(rng.uniform(0, static_cast<std::int64_t>(s.polygons.size()) - 1))];
  Rat total = 0, x = 0, y = 0, z = 0;
  for (const auto& v : poly.vertices) {
    const Rat wgt = random_rational(rng, Rat(1, 8), Rat(1));
    total += wgt, x += wgt * v.x, y += wgt * v.y, z += wgt * v.z;
  }
  return {x / total, y / total, z / total};
}

// Lines of four kinds: through the window, the same reversed (crossing it
// towards -z: outside the domain), random, and random lines through a
// polygon's interior (most of them outside the domain, all of them stabbing).
std::vector<TestLine> test_lines(const Scene& s, const Window& w, std::uint64_t seed, int per_kind) {
  SplitMix64 rng(seed);
  const Box box = around(s, w);
  std::vector<TestLine> lines;
  for (int i = 0; i < per_kind; ++i) {
    const TestLine up = random_window_line(rng, w);
    lines.push_back(up);
    lines.push_back({up.q, up.p});
    lines.push_back({random_point(rng, box), random_point(rng, box)});
    const Point3 on = random_point_on_polygon(rng, s), off = random_point(rng, box);
    lines.push_back(rng.uniform(0, 1) ? TestLine{on, off} : TestLine{off, on});
  }
  return lines;
}

// Crosses the window's interior towards +z, decided in 3-D (not in Plücker
// space, as query_line does).
bool crosses_window(const TestLine& l, const Window& w) {
  const Rat dz = l.q.z - l.p.z;
  if (dz <= 0) return false;
  const Rat t = (w.z - l.p.z) / dz;
  const Rat x = l.p.x + t * (l.q.x - l.p.x), y = l.p.y + t * (l.q.y - l.p.y);
  return w.x0 < x && x < w.x1 && w.y0 < y && y < w.y1;
}

// The pentagon, the quad and a triangle above the window [0,8]^2 at z = 0,
// in three disjoint slabs (so the visibility trims support the scene).
const char* kPolygonScene = R"(OFF
12 3 0
1 1 2
6 1 2
1 6 2
2 2 4
7 2 4
7 7 5
2 7 5
4 0 7
8 3 7
7 8 7
1 8 7
0 3 7
3 0 1 2
4 3 4 5 6
5 7 8 9 10 11
)";

struct Counts {
  long lines = 0, in_tree = 0, outside_stabbing = 0, visible = 0, v_checked = 0;
};

// Builds the tree once and checks every trim on every test line.
void check_scene(const Scene& s, const Window& w, std::uint64_t seed, int per_kind, Counts& counts) {
  PspTree untrimmed = empty_tree(s, w);
  RayEngine engine;
  build_depth_first(untrimmed, engine);
  std::vector<std::pair<Trim, PspTree>> trees;
  const bool v_supported = !visibility_unsupported(s, w);
  for (Trim mode : {Trim::None, Trim::C, Trim::G, Trim::CG, Trim::V, Trim::CGV})
    if (v_supported || (mode != Trim::V && mode != Trim::CGV)) trees.emplace_back(mode, trim(untrimmed, mode));
  for (const TestLine& l : test_lines(s, w, seed, per_kind)) {
    if (l.p == l.q) continue;
    ++counts.lines;
    const Vec6<Int> li = primitive_integer_multiple(plucker_rational(l.p, l.q));
    // What the line's own signs say it stabs.
    std::vector<std::int8_t> sign(untrimmed.lines.size());
    bool meets_edge = false;
    for (size_t e = 0; e < sign.size(); ++e) {
      sign[e] = static_cast<std::int8_t>(sgn(side(li, untrimmed.lines[e].plucker)));
      meets_edge = meets_edge || sign[e] == 0;
    }
    const std::vector<Stab> expected = label_from_signs(untrimmed, sign);
    const bool through = crosses_window(l, w);
    // For a generic line, CGAL's ray shooting must agree, and gives the
    // visible polygon: the nearest hit beyond the window.
    const auto hits = cgal_hits(l.p, l.q, s);
    std::optional<int> visible;
    if (!meets_edge) {
      std::vector<int> a, b;
      for (const auto& st : expected) a.push_back(st.polygon);
      for (const auto& h : hits) b.push_back(h.polygon);
      CAPTURE(l.p, l.q);
      REQUIRE(a == b);
      if (through) {
        const Rat tw = (w.z - l.p.z) / (l.q.z - l.p.z);
        Rat best;
        for (const auto& h : hits)
          if (h.t > tw && (!visible || h.t < best)) visible = h.polygon, best = h.t;
      }
    }
    counts.in_tree += through;
    counts.outside_stabbing += !through && !expected.empty();
    counts.visible += visible.has_value();
    for (const auto& [mode, tree] : trees) {
      CAPTURE(s.source, to_string(mode), l.p, l.q, through);
      const QueryResult r = query_line(tree, s, l.p, l.q);
      REQUIRE(r.in_tree == through);
      REQUIRE(r.through_window == through);
      if (!through) REQUIRE(r.leaf == -1);
      else REQUIRE((r.leaf >= 0 || r.on_boundary));
      REQUIRE(r.stabbed.size() == expected.size());
      for (size_t k = 0; k < expected.size(); ++k) {
        REQUIRE(r.stabbed[k].polygon == expected[k].polygon);
        REQUIRE(r.stabbed[k].direction == expected[k].direction);
      }
      if (!through) REQUIRE_FALSE(r.visible);
      if (meets_edge) continue;
      REQUIRE(r.visible == visible);
      // A V leaf's claim: every real line in it sees that polygon first.
      if (tree.visibility && r.leaf >= 0) {
        REQUIRE(r.leaf_visible);
        REQUIRE(*r.leaf_visible == (visible ? *visible : -1));
        ++counts.v_checked;
      }
    }
  }
}

}  // namespace

TEST_CASE("query_line answers every line by its own stabbed set, in every trim",
          "[exact][query][oracle]") {
  Counts counts;
  for (int n = 2; n <= 5; ++n) {
    const Scene s = random_scene(n, static_cast<std::uint64_t>(70 + n));
    check_scene(s, default_window(s), static_cast<std::uint64_t>(n), 60, counts);
  }
  // The random lines must have exercised both sides of the window.
  CHECK(counts.in_tree > 100);
  CHECK(counts.outside_stabbing > 100);
  CHECK(counts.visible > 20);
  CHECK(counts.v_checked > 100);
}

TEST_CASE("query_line on a scene with a quad and a pentagon", "[exact][query][oracle]") {
  const Scene s = scene_from_text(kPolygonScene, "polygons.off");
  const Window w = parse_window("0,0,8,8,0");
  REQUIRE_FALSE(visibility_unsupported(s, w));  // so V and CGV are checked too
  Counts counts;
  check_scene(s, w, 5, 150, counts);
  CHECK(counts.outside_stabbing > 50);
  CHECK(counts.visible > 50);
  CHECK(counts.v_checked > 100);
}
