// The line-sampling oracle: random rational lines through the window are
// located in the tree by their signs; the leaf's label must be what exact
// 3-D line-polygon intersection (CGAL) says, and every recorded side on the
// path must agree with the line's own sign.
#include "exact/tree/builder.hpp"
#include "exact/tree/lp_engine.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/tree/trim.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

using namespace psp;
using namespace psp::test;

namespace {

struct OracleReport {
  int located = 0, on_boundary = 0, stabbing = 0;
};

OracleReport run_oracle(const PspTree& t, const Scene& s, std::uint64_t seed, int samples) {
  SplitMix64 rng(seed);
  OracleReport r;
  for (int i = 0; i < samples; ++i) {
    const TestLine tl = random_window_line(rng, *t.window);
    const Vec6<Int> l = plucker_integer(tl.p, tl.q);
    // Inside the header: all four window sides positive.
    for (const auto& h : header_normals(*t.window)) REQUIRE(sign(dot(h, l)) > 0);
    const auto leaf = locate_leaf(t, l);
    bool degenerate = !leaf;
    for (const auto& e : t.lines) degenerate = degenerate || sign(side(l, e.plucker)) == 0;
    if (degenerate) {
      ++r.on_boundary;
      continue;
    }
    ++r.located;
    // Recorded sides along the path agree with the line.
    for (int v = *leaf; v >= 0; v = t.nodes[static_cast<size_t>(v)].parent)
      for (const auto& rec : t.nodes[static_cast<size_t>(v)].records)
        REQUIRE(sign(side(l, t.lines[static_cast<size_t>(rec.line)].plucker)) == to_int(rec.side));
    std::vector<Stab> expected;
    for (int k = 0; k < static_cast<int>(s.polygons.size()); ++k)
      if (cgal_line_meets_polygon(tl.p, tl.q, s.polygons[static_cast<size_t>(k)])) {
        const int d = sign(side(l, t.lines[static_cast<size_t>(t.polygon_first_line[k])].plucker));
        expected.push_back(Stab{k, static_cast<std::int8_t>(d)});
      }
    CAPTURE(i, tl.p, tl.q);
    REQUIRE(t.nodes[static_cast<size_t>(*leaf)].stabs == expected);
    r.stabbing += !expected.empty();
  }
  return r;
}

PspTree build(const Scene& s, const Window& w) {
  PspTree t = empty_tree(s, w);
  LpEngine e(LpBackend::Simplex);
  build_depth_first(t, e);
  return t;
}

}  // namespace

TEST_CASE("sampled lines land in leaves whose labels match exact 3-D intersection (vectors)",
          "[exact][oracle][vectors]") {
  for (const auto& v : load_vectors()) {
    CAPTURE(v.name);
    const PspTree t = build(v.scene, v.window);
    const auto r = run_oracle(t, v.scene, 5, 2000);
    CHECK(r.located > 1900);
    CHECK(r.stabbing > 0);
  }
}

TEST_CASE("sampled lines land in leaves whose labels match exact 3-D intersection (random)",
          "[exact][oracle]") {
  for (int n = 1; n <= 5; ++n) {
    const Scene s = random_scene(n, static_cast<std::uint64_t>(10 + n));
    const PspTree t = build(s, default_window(s));
    CAPTURE(n);
    const auto r = run_oracle(t, s, 77, 1500);
    CHECK(r.located > 1400);
  }
}

TEST_CASE("degenerate scenes pass the same oracle", "[exact][oracle][degenerate]") {
  const char* scenes[] = {
      "OFF\n4 2 0\n0 0 3\n4 0 3\n4 4 4\n0 4 6\n3 0 1 2\n3 0 2 3\n",  // shared edge
      "OFF\n3 2 0\n1 1 2\n3 1 2\n2 3 4\n3 0 1 2\n3 0 1 2\n",          // duplicate
      "OFF\n3 2 0\n1 1 2\n3 1 2\n2 3 4\n3 0 1 2\n3 0 2 1\n",          // duplicate, reversed
      "OFF\n3 1 0\n1 0 2\n3 0 2\n2 2 3\n3 0 1 2\n",                    // edge coplanar with y=0
      "OFF\n3 1 0\n0 0 0\n4 4 0\n0 4 3\n3 0 1 2\n",                    // edge through corners
      "OFF\n4 4 0\n1 1 2\n2 3 2\n3 1 2\n2 2 5\n3 0 1 2\n3 0 2 3\n3 2 1 3\n3 1 0 3\n",  // tetra
  };
  const Window w{0, 0, 4, 4, 0};
  for (const char* text : scenes) {
    CAPTURE(text);
    const Scene s = scene_from_text(text);
    const PspTree t = build(s, w);
    const auto r = run_oracle(t, s, 3, 1500);
    CHECK(r.located > 1000);
  }
}

TEST_CASE("trimmed trees answer sampled real lines like exact 3-D intersection",
          "[exact][oracle][trim]") {
  std::vector<std::pair<Scene, Window>> cases;
  for (const auto& v : load_vectors()) cases.emplace_back(v.scene, v.window);
  for (int n = 2; n <= 5; ++n) {
    Scene s = random_scene(n, static_cast<std::uint64_t>(30 + n));
    const Window w = default_window(s);
    cases.emplace_back(std::move(s), w);
  }
  for (const auto& [s, w] : cases) {
    PspTree t = empty_tree(s, w);
    RayEngine e;
    build_depth_first(t, e);
    const PspTree trimmed[3] = {trim(t, Trim::C), trim(t, Trim::G), trim(t, Trim::CG)};
    SplitMix64 rng(9);
    int located = 0;
    for (int i = 0; i < 800; ++i) {
      const TestLine tl = random_window_line(rng, w);
      const Vec6<Int> l = plucker_integer(tl.p, tl.q);
      bool degenerate = false;
      for (const auto& e2 : t.lines) degenerate = degenerate || sign(side(l, e2.plucker)) == 0;
      if (degenerate) continue;
      const auto leaf = locate_leaf(t, l);
      REQUIRE(leaf);
      // A real line in a leaf's open cell: that leaf cannot be empty.
      REQUIRE(t.nodes[static_cast<size_t>(*leaf)].emptiness == Emptiness::NonEmpty);
      std::vector<Stab> expected;
      for (int k = 0; k < static_cast<int>(s.polygons.size()); ++k)
        if (cgal_line_meets_polygon(tl.p, tl.q, s.polygons[static_cast<size_t>(k)]))
          expected.push_back(Stab{k, static_cast<std::int8_t>(sign(
                                         side(l, t.lines[static_cast<size_t>(t.polygon_first_line[k])].plucker)))});
      CAPTURE(i, tl.p, tl.q);
      for (const auto& u : trimmed) {
        const auto at = locate_leaf(u, l);
        REQUIRE(at);
        REQUIRE(u.nodes[static_cast<size_t>(*at)].stabs == expected);
      }
      ++located;
    }
    CHECK(located > 700);
  }
}
