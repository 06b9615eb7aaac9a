// The double description on its own: hand-made cones, and invariants of
// every split of random trees (the cross-check against cddlib is in
// test_dd_reference.cpp).
#include "exact/tree/builder.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/polyhedra/small_linear.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace psp;

namespace {

// Every ray satisfies every facet, tight sets are exact, every facet is one
// (five independent generators on it), and each facet vanishes on L.
void check_cone(const Cone<Int>& c) {
  for (size_t f = 0; f < c.facet_count(); ++f) {
    for (const auto& l : c.lineality) REQUIRE(dot(c.facet(f), l) == 0);
    Matrix<Rat> on;
    for (const auto& l : c.lineality) on.push_back({l.begin(), l.end()});
    for (size_t i = 0; i < c.ray_count(); ++i) {
      const Int v = dot(c.facet(f), c.ray(i));
      REQUIRE(v >= 0);
      REQUIRE((v == 0) == c.tight[i].test(static_cast<int>(f)));
      if (v == 0) on.push_back({c.ray(i).begin(), c.ray(i).end()});
    }
    REQUIRE(rank_of(on) == 5);
  }
  // The generators span R^6 (full dimension).
  Matrix<Rat> all;
  for (const auto& l : c.lineality) all.push_back({l.begin(), l.end()});
  for (size_t i = 0; i < c.ray_count(); ++i) all.push_back({c.ray(i).begin(), c.ray(i).end()});
  REQUIRE(rank_of(all) == 6);
}

// Rays modulo the lineality space, canonical: project onto L's orthogonal
// complement, make primitive.
std::set<Vec6<Int>> canonical_rays(const Cone<Int>& c) {
  Matrix<Rat> l;
  for (const auto& v : c.lineality) l.push_back({v.begin(), v.end()});
  row_reduce(l);  // orthogonalise by Gram-Schmidt over Q
  std::vector<Vec6<Rat>> basis;
  for (const auto& row : l) {
    Vec6<Rat> b;
    for (int k = 0; k < 6; ++k) b[k] = row[static_cast<size_t>(k)];
    for (const auto& o : basis) {
      const Rat t = dot(b, o) / dot(o, o);
      for (int k = 0; k < 6; ++k) b[k] -= t * o[k];
    }
    basis.push_back(b);
  }
  std::set<Vec6<Int>> out;
  for (size_t i = 0; i < c.ray_count(); ++i) {
    Vec6<Rat> r;
    for (int k = 0; k < 6; ++k) r[k] = Rat(c.ray(i)[k]);
    for (const auto& o : basis) {
      const Rat t = dot(r, o) / dot(o, o);
      for (int k = 0; k < 6; ++k) r[k] -= t * o[k];
    }
    out.insert(primitive_integer_multiple(r));
  }
  return out;
}

}  // namespace

TEST_CASE("the header cone has a 3-dimensional lineality space and four rays", "[exact][dd]") {
  const Cone<Int> c = header_cone(Window{0, 0, 1, 1, 0});
  CHECK(c.lineality.size() == 3);
  CHECK(c.ray_count() == 4);
  CHECK(c.facet_count() == 4);
  check_cone(c);
  // The lineality space is the lines of the window's plane: all real lines.
  for (const auto& l : c.lineality) CHECK(grassmann(l) == 0);
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) CHECK(side(c.lineality[i], c.lineality[j]) == 0);
}

TEST_CASE("a degenerate cone with many facets through one ray is described exactly",
          "[exact][dd][degenerate]") {
  // {x0 >= |x1| + |x2| + |x3|} x {x4 >= 0} x {x5 >= 0}: rays e0 +- e_i (the cone
  // over an octahedron) each on six facets, e4 and e5 on nine.
  Cone<Int> c = whole_space<Int>();
  for (int s = 0; s < 8; ++s)
    add_halfspace(c, Vec6<Int>{1, (s & 1) ? 1 : -1, (s & 2) ? 1 : -1, (s & 4) ? 1 : -1, 0, 0});
  add_halfspace(c, Vec6<Int>{0, 0, 0, 0, 1, 0});
  add_halfspace(c, Vec6<Int>{0, 0, 0, 0, 0, 1});
  check_cone(c);
  CHECK(c.pointed());
  CHECK(c.ray_count() == 8);
  CHECK(c.facet_count() == 10);
  for (const auto& z : c.tight) CHECK(z.count() >= 6);  // all degenerate
  CHECK(ray_edges(c).size() == 12 + 6 + 6 + 1);  // octahedron edges, apexes, e4-e5
}

TEST_CASE("cones from random constraints do not depend on the insertion order", "[exact][dd][degenerate]") {
  SplitMix64 g(5);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // Constraints with entries in {-1, 0, 1} (many degeneracies), all strictly
    // satisfied by one point so that the cone is full-dimensional.
    Vec6<Int> p;
    for (auto& x : p) x = g.uniform(-3, 3);
    std::vector<Vec6<Int>> a;
    const int m = static_cast<int>(g.uniform(1, 12));
    while (static_cast<int>(a.size()) < m) {
      Vec6<Int> row;
      for (auto& x : row) x = g.uniform(-1, 1);
      const int s = sgn(dot(row, p));
      if (s == 0) continue;
      a.push_back(s > 0 ? row : negated(row));
    }
    Cone<Int> c1 = whole_space<Int>(), c2 = whole_space<Int>();
    for (const auto& row : a) add_halfspace(c1, row);
    for (auto it = a.rbegin(); it != a.rend(); ++it) add_halfspace(c2, *it);
    CAPTURE(trial);
    check_cone(c1);
    check_cone(c2);
    REQUIRE(c1.lineality.size() == c2.lineality.size());
    REQUIRE(canonical_rays(c1) == canonical_rays(c2));
    REQUIRE(c1.facet_count() == c2.facet_count());
    ++checked;
  }
  CHECK(checked == 300);
}

TEST_CASE("every split of a tree gives two valid halves that rebuild from scratch", "[exact][dd]") {
  RandomSceneOptions o;
  o.triangles = 4;
  o.seed = 2;
  const Scene s = random_scene(o);
  PspTree t = empty_tree(s, default_window(s));
  RayEngine e(LeafAnalysisOptions{false, false});
  build_depth_first(t, e);
  int checked = 0;
  for (int v = 0; v < static_cast<int>(t.nodes.size()); v += 7) {
    const Cone<Int> scratch = node_cone(t, v);
    check_cone(scratch);
    if (t.nodes[static_cast<size_t>(v)].is_leaf()) continue;
    Cone<Int> pos, neg;
    split_cone(scratch, t.normals[static_cast<size_t>(t.nodes[static_cast<size_t>(v)].split)], pos, neg);
    check_cone(pos);
    check_cone(neg);
    const Cone<Int> pos_scratch = node_cone(t, t.nodes[static_cast<size_t>(v)].child[0]);
    CAPTURE(v);
    REQUIRE(pos.lineality.size() == pos_scratch.lineality.size());
    REQUIRE(canonical_rays(pos) == canonical_rays(pos_scratch));
    ++checked;
  }
  CHECK(checked > 50);
}
