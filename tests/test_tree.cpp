#include "exact/builder.hpp"
#include "exact/lp_cut.hpp"
#include "exact/random_scene.hpp"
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
Scene random(int n, std::uint64_t seed, std::int64_t size = 65536) {
  RandomSceneOptions o;
  o.triangles = n;
  o.seed = seed;
  o.size = size;
  return random_scene(o);
}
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
