// The visibility trims (issue 6, beyond the paper): every leaf of a V or CGV
// tree names the polygon its real lines see first, checked against exact
// ray shooting (CGAL), and the trees are smaller than CG.
#include "exact/builder.hpp"
#include "exact/query.hpp"
#include "exact/random_scene.hpp"
#include "exact/ray_engine.hpp"
#include "exact/trim.hpp"
#include "exact/visibility.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

using namespace psp;
using namespace psp::test;

namespace {
std::optional<int> first_hit(const std::vector<Hit>& hits, const Rat& t_window) {
  std::optional<int> best;
  Rat tb;
  for (const auto& h : hits)
    if (h.t > t_window && (!best || h.t < tb)) best = h.polygon, tb = h.t;
  return best;
}
}  // namespace

TEST_CASE("separating planes put each polygon strictly on its side", "[exact][visibility]") {
  Polygon a, b, c;
  a.vertices = {{0, 0, 1}, {4, 0, 1}, {0, 4, 1}};
  b.vertices = {{0, 0, 3}, {4, 0, 3}, {0, 4, 2}};
  c.vertices = {{4, 0, 1}, {0, 4, 1}, {4, 4, 5}};  // shares an edge with a
  for (const auto& [p, q] : {std::pair{a, b}, std::pair{a, c}, std::pair{b, c}}) {
    const auto s = separating_plane(p, q);
    REQUIRE(s);
    auto at = [&](const Point3& v) -> Rat {
      return Rat(s->normal[0]) * v.x + Rat(s->normal[1]) * v.y + Rat(s->normal[2]) * v.z;
    };
    Rat pmax = at(p.vertices[0]), qmin = at(q.vertices[0]);
    for (const auto& v : p.vertices) pmax = std::max(pmax, at(v));
    for (const auto& v : q.vertices) qmin = std::min(qmin, at(v));
    CHECK(pmax <= qmin);
  }
  // Two triangles through each other have none.
  Polygon d, e;
  d.vertices = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  e.vertices = {{1, 1, -1}, {1, 1, 1}, {2, 0, 1}};
  CHECK_FALSE(separating_plane(d, e));
}

TEST_CASE("V and CGV leaves name the polygon every real line sees first", "[exact][visibility][oracle]") {
  std::vector<std::pair<Scene, Window>> cases;
  for (const auto& v : load_vectors())
    if (!visibility_unsupported(v.scene, v.window)) cases.emplace_back(v.scene, v.window);
  for (int n = 2; n <= 5; ++n) {
    RandomSceneOptions o;
    o.triangles = n;
    o.seed = static_cast<std::uint64_t>(40 + n);
    Scene s = random_scene(o);
    const Window w = default_window(s);
    cases.emplace_back(std::move(s), w);
  }
  REQUIRE(cases.size() >= 6);
  for (const auto& [s, w] : cases) {
    PspTree t = empty_tree(s, w);
    RayEngine e;
    build_depth_first(t, e);
    const PspTree v = trim(t, Trim::V), cgv = trim(t, Trim::CGV), cg = trim(t, Trim::CG);
    CHECK(cgv.stats().nodes <= cg.stats().nodes);
    for (const PspTree* x : {&v, &cgv})
      for (const auto& n : x->nodes)
        if (n.is_leaf()) CHECK(n.stabs.size() <= 1);
    SplitMix64 rng(21);
    int seen = 0;
    for (int i = 0; i < 600; ++i) {
      const TestLine tl = random_window_line(rng, w);
      const auto hits = cgal_hits(tl.p, tl.q, s);
      const Rat tw = (w.z - tl.p.z) / (tl.q.z - tl.p.z);
      const std::optional<int> expected = first_hit(hits, tw);
      for (const PspTree* x : {&v, &cgv}) {
        const QueryResult r = query_line(*x, s, tl.p, tl.q);
        if (r.on_boundary) continue;
        CAPTURE(s.source, i, tl.p, tl.q);
        REQUIRE(r.leaf_visible);
        REQUIRE(*r.leaf_visible == (expected ? *expected : -1));
      }
      seen += expected.has_value();
    }
    CHECK(seen > 0);
  }
}
