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
PspTree build(const Scene& s, const Window& w, LpBackend b = LpBackend::Simplex) {
  PspTree t = empty_tree(s, w);
  LpEngine e(b);
  build_depth_first(t, e);
  return t;
}
Scene random(int n, std::uint64_t seed, std::int64_t size = 65536) { return random_scene(n, seed, size); }
}  // namespace

TEST_CASE("the untrimmed trees of the shared test vectors match node for node counts",
          "[exact][tree][vectors]") {
  const auto vectors = load_vectors();
  REQUIRE(vectors.size() == 4);
  for (const auto& v : vectors) {
    CAPTURE(v.name);
    const PspTree t = build(v.scene, v.window);
    const TreeStats s = t.stats();
    CHECK(s.leaves == v.leaves);
    CHECK(s.transparent_leaves == v.transparent_leaves);
    CHECK(s.nodes == v.nodes);
    CHECK(s.height == v.height);
  }
}

TEST_CASE("one triangle over the window: 7 leaves, one stabs it in the direction of the lines "
          "that cross it", "[exact][tree]") {
  // The shape, worked out and cross-checked with Fig. 4's builder and CGAL:
  // e0 cuts the root, e1 cuts both children, e2 cuts three of the four
  // cells; the cell {side(.,e0) <= 0, side(.,e1) <= 0} lies in
  // side(.,e2) >= 0, which is recorded there. 4 + 3 = 7 leaves, of which only
  // the all-positive one stabs the triangle.
  const Scene s = read_scene(data_path("vectors/one_above.off"));
  const Window w{0, 0, 4, 4, 0};
  const PspTree t = build(s, w);
  const TreeStats st = t.stats();
  CHECK(st.leaves == 7);
  CHECK(st.nodes == 13);
  CHECK(st.height == 3);
  const Node& root = t.nodes[0];
  REQUIRE(root.split == 0);
  const Node& neg = t.nodes[static_cast<size_t>(root.negative())];
  REQUIRE(neg.split == 1);
  const Node& negneg = t.nodes[static_cast<size_t>(neg.negative())];
  CHECK(negneg.is_leaf());
  REQUIRE(negneg.records.size() == 1);
  CHECK(negneg.records[0].line == 2);
  CHECK(negneg.records[0].side == Side::Positive);
  int stabbing = 0, direction = 0;
  for (const auto& n : t.nodes)
    if (n.is_leaf() && !n.stabs.empty()) {
      ++stabbing;
      REQUIRE(n.stabs.size() == 1);
      direction = n.stabs[0].direction;
    }
  CHECK(stabbing == 1);
  // The vertical line through the triangle's centroid crosses the window
  // going up; its sides with the edges give the direction.
  const auto& v = s.polygons[0].vertices;
  const Rat cx = (v[0].x + v[1].x + v[2].x) / 3, cy = (v[0].y + v[1].y + v[2].y) / 3;
  const Vec6<Int> up = plucker_integer({cx, cy, 0}, {cx, cy, 1});
  const auto lines = edge_lines(s);
  const int expected = sign(side(up, lines[0].plucker));
  for (const auto& l : lines) CHECK(sign(side(up, l.plucker)) == expected);
  CHECK(direction == expected);
  // ...and the oracle locates that line in the stabbing leaf.
  const auto leaf = locate_leaf(t, up);
  REQUIRE(leaf);
  CHECK(t.nodes[static_cast<size_t>(*leaf)].stabs.size() == 1);
}

TEST_CASE("the depth-first builder and Fig. 4's insertion build the same tree",
          "[exact][tree]") {
  for (const auto& v : load_vectors()) {
    CAPTURE(v.name);
    PspTree a = build(v.scene, v.window);
    PspTree b = empty_tree(v.scene, v.window);
    LpEngine e(LpBackend::Simplex);
    build_sequential(b, e);
    CHECK(first_difference(a, b) == "");
  }
  for (int n = 1; n <= 4; ++n)
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const Scene s = random(n, seed);
      const Window w = default_window(s);
      PspTree a = build(s, w);
      PspTree b = empty_tree(s, w);
      LpEngine e(LpBackend::Simplex);
      build_sequential(b, e);
      CAPTURE(n, seed);
      CHECK(first_difference(a, b) == "");
    }
}

TEST_CASE("first_difference notices a changed tree", "[exact][tree]") {
  const Scene s = random(2, 1);
  PspTree a = build(s, default_window(s));
  PspTree b = a;
  REQUIRE(first_difference(a, b) == "");
  for (auto& n : b.nodes)
    if (!n.records.empty()) {
      n.records[0].side = n.records[0].side == Side::Positive ? Side::Negative : Side::Positive;
      break;
    }
  CHECK(first_difference(a, b) != "");
}

TEST_CASE("the tree does not depend on the LP backend", "[exact][tree][lp]") {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Scene s = random(3, seed);
    const Window w = default_window(s);
    CHECK(first_difference(build(s, w, LpBackend::Simplex), build(s, w, LpBackend::Cgal)) == "");
  }
}

TEST_CASE("leaves are threaded left to right and labels follow from recorded sides",
          "[exact][tree]") {
  const Scene s = random(4, 3);
  PspTree t = build(s, default_window(s));
  const TreeStats st = t.stats();
  CHECK(st.nodes == 2 * st.leaves - 1);
  long count = 0;
  int prev = -1;
  for (int v = t.first_leaf; v >= 0; v = t.nodes[static_cast<size_t>(v)].next_leaf) {
    const Node& n = t.nodes[static_cast<size_t>(v)];
    REQUIRE(n.is_leaf());
    CHECK(n.prev_leaf == prev);
    prev = v;
    ++count;
  }
  CHECK(prev == t.last_leaf);
  CHECK(count == st.leaves);
  // Recomputing every label from the records alone gives the same labels.
  PspTree u = t;
  for (auto& n : u.nodes) n.stabs.clear();
  compute_labels(u);
  CHECK(first_difference(t, u) == "");
}

TEST_CASE("degenerate scenes build: shared edges, duplicates, coplanar edges", "[exact][tree][degenerate]") {
  const char* scenes[] = {
      // two triangles sharing an edge
      "OFF\n4 2 0\n0 0 3\n4 0 3\n4 4 4\n0 4 6\n3 0 1 2\n3 0 2 3\n",
      // a duplicated triangle
      "OFF\n3 2 0\n1 1 2\n3 1 2\n2 3 4\n3 0 1 2\n3 0 1 2\n",
      // an edge coplanar with the window edge y = 0 (it lies in the plane y = 0)
      "OFF\n3 1 0\n1 0 2\n3 0 2\n2 2 3\n3 0 1 2\n",
      // an edge in the window's own plane z = 0, over the window
      "OFF\n3 1 0\n1 1 0\n3 1 0\n2 3 2\n3 0 1 2\n",
      // an edge through two window corners
      "OFF\n3 1 0\n0 0 0\n4 4 0\n0 4 3\n3 0 1 2\n",
  };
  const Window w{0, 0, 4, 4, 0};
  for (const char* text : scenes) {
    CAPTURE(text);
    const Scene s = scene_from_text(text);
    PspTree t = build(s, w);
    CHECK(t.stats().leaves >= 1);
    PspTree f = empty_tree(s, w);
    LpEngine e(LpBackend::Simplex);
    build_sequential(f, e);
    CHECK(first_difference(t, f) == "");
  }
}

TEST_CASE("witness reuse changes the LP count but not the tree", "[exact][tree][lp][skip]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene s = random(4, seed);
    const Window w = default_window(s);
    PspTree a = empty_tree(s, w), b = empty_tree(s, w);
    LpEngine on(LpBackend::Simplex, true), off(LpBackend::Simplex, false);
    build_depth_first(a, on);
    build_depth_first(b, off);
    CAPTURE(seed);
    CHECK(first_difference(a, b) == "");
    CHECK(on.lp_solves < off.lp_solves);
    CHECK(on.decided_by_witnesses > 0);
    CHECK(off.decided_by_witnesses == 0);
  }
}

TEST_CASE("the ray cut test and the exact simplex build the same tree", "[exact][tree][dd]") {
  for (const auto& v : load_vectors()) {
    PspTree a = empty_tree(v.scene, v.window), b = empty_tree(v.scene, v.window);
    RayEngine rays(LeafAnalysisOptions{false, false});
    LpEngine lp(LpBackend::Simplex);
    build_depth_first(a, rays);
    build_depth_first(b, lp);
    CAPTURE(v.name);
    CHECK(first_difference(a, b) == "");
  }
  for (int n = 1; n <= 5; ++n)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Scene s = random(n, seed);
      const Window w = default_window(s);
      PspTree a = empty_tree(s, w), b = empty_tree(s, w);
      RayEngine rays(LeafAnalysisOptions{false, false});
      LpEngine lp(LpBackend::Simplex);
      build_depth_first(a, rays);
      build_depth_first(b, lp);
      CAPTURE(n, seed);
      CHECK(first_difference(a, b) == "");
    }
}

TEST_CASE("the interval filter changes no decision", "[exact][tree][filter][skip]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene s = random(5, seed);
    const Window w = default_window(s);
    PspTree a = empty_tree(s, w), b = empty_tree(s, w);
    RayEngine on, off;
    off.filter = false;
    build_depth_first(a, on);
    build_depth_first(b, off);
    CAPTURE(seed);
    CHECK(first_difference(a, b) == "");
    for (size_t i = 0; i < a.nodes.size(); ++i)
      REQUIRE(a.nodes[i].emptiness == b.nodes[i].emptiness);
    CHECK(on.sign_counters().filtered > 10 * on.sign_counters().exact);
    CHECK(off.sign_counters().filtered == 0);
  }
}

TEST_CASE("trimmed trees of the shared vectors match the independent implementation",
          "[exact][tree][trim][vectors]") {
  for (const auto& v : load_vectors()) {
    CAPTURE(v.name);
    PspTree t = empty_tree(v.scene, v.window);
    RayEngine e;
    build_depth_first(t, e);
    const TreeStats c = trim(t, Trim::C).stats(), g = trim(t, Trim::G).stats(),
                    cg = trim(t, Trim::CG).stats();
    CHECK(c.leaves == v.c_leaves);
    CHECK(c.nodes == v.c_nodes);
    CHECK(g.leaves == v.g_leaves);
    CHECK(g.nodes == v.g_nodes);
    CHECK(cg.leaves == v.cg_leaves);
    CHECK(cg.nodes == v.cg_nodes);
    // The same through the LP cut test and leaf cones from scratch.
    PspTree u = empty_tree(v.scene, v.window);
    LpEngine lp(LpBackend::Simplex, true, LeafAnalysisOptions{true, false});
    build_depth_first(u, lp);
    CHECK(trim(u, Trim::CG).stats().nodes == v.cg_nodes);
  }
}

TEST_CASE("C trimming merges only equal single labels and G removes only empty leaves",
          "[exact][tree][trim]") {
  const Scene s = random(5, 4);
  PspTree t = empty_tree(s, default_window(s));
  RayEngine e;
  build_depth_first(t, e);
  const PspTree c = trim(t, Trim::C);
  // Every C leaf's label is the label of some untrimmed leaf below it; no
  // two sibling leaves of the C tree could still merge.
  for (const auto& n : c.nodes) {
    if (n.is_leaf()) continue;
    const Node& a = c.nodes[static_cast<size_t>(n.child[0])];
    const Node& b = c.nodes[static_cast<size_t>(n.child[1])];
    if (a.is_leaf() && b.is_leaf()) {
      const bool both_clear = a.stabs.empty() && b.stabs.empty();
      const bool same_one = a.stabs.size() == 1 && b.stabs.size() == 1 && a.stabs[0] == b.stabs[0];
      CHECK_FALSE((both_clear || same_one));
    }
  }
  const PspTree g = trim(t, Trim::G);
  long empty = 0;
  for (const auto& n : t.nodes) empty += n.is_leaf() && n.emptiness == Emptiness::Empty;
  REQUIRE(empty > 0);
  CHECK(g.stats().leaves == t.stats().leaves - empty);
  for (const auto& n : g.nodes)
    if (n.is_leaf()) CHECK(n.emptiness == Emptiness::NonEmpty);
  CHECK(g.stats().nodes == 2 * g.stats().leaves - 1);
}

TEST_CASE("skipping the cells of unanalysed leaves changes no tree", "[exact][tree][skip]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene s = random(5, seed);
    const Window w = default_window(s);
    PspTree a = empty_tree(s, w), b = empty_tree(s, w);
    RayEngine e1(LeafAnalysisOptions{false, false}), e2(LeafAnalysisOptions{false, false});
    long skipped_on = 0, skipped_off = 0;
    build_depth_first(a, e1, {}, true, &skipped_on);
    build_depth_first(b, e2, {}, false, &skipped_off);
    CAPTURE(seed);
    CHECK(first_difference(a, b) == "");
    CHECK(skipped_on > 0);
    CHECK(skipped_off == 0);
    CHECK(e1.dd_steps < e2.dd_steps);
  }
}
