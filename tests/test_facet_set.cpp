// FacetSet has no capacity (issue 10): a cell of a convex m-gon's tree has
// up to m + 4 facets, and a 125-gon used to stop the build ("a cell has more
// than 128 facets"). The set against a plain reference, and the cells of a
// 200-gon's tree with more than 128 facets against cddlib.
#include "exact/tree/builder.hpp"
#include "exact/polyhedra/facet_set.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/core/window.hpp"
#include "support.hpp"
#ifdef PSP_HAVE_CDD_REFERENCE  // cddlib is there (PSP_WITH_CDD)
#include "reference/reference_dd.hpp"
#endif

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

using namespace psp;

namespace {

using Ref = std::vector<bool>;

FacetSet from(const Ref& r) {
  FacetSet s;
  for (size_t i = 0; i < r.size(); ++i)
    if (r[i]) s.set(static_cast<int>(i));
  return s;
}

// Equal as sets: test() on every index up to (and past) the reference's end.
bool same(const FacetSet& s, const Ref& r) {
  int n = 0;
  for (size_t i = 0; i < r.size() + 130; ++i) {
    const bool want = i < r.size() && r[i];
    if (s.test(static_cast<int>(i)) != want) return false;
    n += want;
  }
  return s.count() == n;
}

Ref random_ref(SplitMix64& g) {
  // Sizes around the inline boundary (128) and well beyond; sparse and dense.
  static const int sizes[] = {0, 1, 63, 64, 65, 127, 128, 129, 191, 192, 193, 300, 700};
  const int n = sizes[g.uniform(0, 12)];
  const int density = static_cast<int>(g.uniform(0, 4));  // 0: empty ... 4: full
  Ref r(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) r[static_cast<size_t>(i)] = g.uniform(0, 3) < density;
  return r;
}

Ref resized(Ref r, size_t n) {
  r.resize(std::max(r.size(), n), false);
  return r;
}

}  // namespace

TEST_CASE("facet set: FacetSet behaves as the set it holds, below and above 128 indices",
          "[exact][facet]") {
  SplitMix64 g(128);
  for (int trial = 0; trial < 20000; ++trial) {
    const Ref ra = random_ref(g), rb = random_ref(g);
    const FacetSet a = from(ra), b = from(rb);
    CAPTURE(trial, ra.size(), rb.size());
    REQUIRE(same(a, ra));
    const size_t n = std::max(ra.size(), rb.size());
    const Ref xa = resized(ra, n), xb = resized(rb, n);
    Ref inter(n), uni(n);
    bool subset = true, equal = true;
    for (size_t i = 0; i < n; ++i) {
      inter[i] = xa[i] && xb[i];
      uni[i] = xa[i] || xb[i];
      subset = subset && (!xa[i] || xb[i]);
      equal = equal && xa[i] == xb[i];
    }
    REQUIRE(same(a & b, inter));
    FacetSet u = a;
    u |= b;
    REQUIRE(same(u, uni));
    REQUIRE(a.subset_of(b) == subset);
    REQUIRE((a == b) == equal);  // also when one has spilled words of zeros
    REQUIRE((a & b) == from(inter));
    // compacted: keep b's members, renumbered in order.
    Ref packed;
    for (size_t i = 0; i < n; ++i)
      if (xb[i]) packed.push_back(xa[i]);
    REQUIRE(same(a.compacted(b), packed));
    // first(n)
    const int k = static_cast<int>(g.uniform(0, 400));
    REQUIRE(same(FacetSet::first(k), Ref(static_cast<size_t>(k), true)));
    // Copies are independent; moves and self-assignment keep the value.
    FacetSet c = a;
    c.set(static_cast<int>(g.uniform(0, 500)));
    REQUIRE(same(a, ra));
    FacetSet d = std::move(c);
    c = d;
    REQUIRE(c == d);
    FacetSet& alias = c;
    c = alias;
    REQUIRE(c == d);
    d = std::move(u);
    REQUIRE(same(d, uni));
  }
  // Indices far beyond the inline words.
  FacetSet big;
  big.set(100000);
  big.set(3);
  CHECK(big.count() == 2);
  CHECK(big.test(100000));
  CHECK_FALSE(big.test(99999));
  CHECK_FALSE(big.subset_of(FacetSet::first(100000)));
  CHECK(big.subset_of(FacetSet::first(100001)));
  CHECK_THROWS_AS(big.set(-1), std::length_error);
}

#ifdef PSP_HAVE_CDD_REFERENCE
using namespace psp::test;

namespace {

// A convex m-gon at z = 7 above the window [0, 2R+20]^2 at z = 0, with
// integer vertices on a circle of radius R (strictly convex for these m, R).
Scene regular_gon(int m, long r) {
  std::ostringstream off;
  off << "OFF\n# psp-window: 0,0," << 2 * r + 20 << "," << 2 * r + 20 << ",0\n" << m << " 1 0\n";
  for (int k = 0; k < m; ++k) {
    const double a = 2 * M_PI * k / m;
    off << std::lround(r * std::cos(a)) + r + 10 << ' ' << std::lround(r * std::sin(a)) + r + 10
        << " 7\n";
  }
  off << m;
  for (int k = 0; k < m; ++k) off << ' ' << k;
  off << '\n';
  return parse_off(off.str(), std::to_string(m) + "-gon.off");
}

// The RayEngine, keeping a copy of some cells with more than `threshold`
// facets as the build held them (incremental cones).
class BigCellEngine {
 public:
  using Cell = RayEngine::Cell;
  RayEngine inner{LeafAnalysisOptions{false, false}};
  size_t threshold = 128;
  long big_cells = 0;       // cells seen with more than threshold facets
  size_t most_facets = 0;
  std::int32_t widest = -1;  // a node with most_facets facets
  std::map<std::int32_t, OurCone> kept;  // node -> cell as built, a sample

  Cell root(const PspTree& t) {
    tree_ = &t;
    return inner.root(t);
  }
  Side decide(Cell& c, int line) { return inner.decide(c, line); }
  void split(const Cell& parent, int line, Cell& positive, Cell& negative) {
    note(parent, tree_->nodes.back().parent);
    inner.split(parent, line, positive, negative);
  }
  void at_leaf(Cell& c, PspTree& t, int node) {
    note(c, node);
    inner.at_leaf(c, t, node);
  }
  size_t mark() const { return inner.mark(); }
  void rollback(size_t m) { inner.rollback(m); }
  void begin_node(int node) { inner.begin_node(node); }
  bool leaf_cells_needed() const { return true; }
  void end_node(Cell& c, PspTree& t, int node) { inner.end_node(c, t, node); }

 private:
  void note(const Cell& c, std::int32_t node) {
    if (c.facet_count() <= threshold) return;
    ++big_cells;
    if (big_cells % 29 == 0 && kept.size() < 4) kept[node] = view_of(c);
    if (c.facet_count() > most_facets) {
      most_facets = c.facet_count();
      widest = node;
    }
  }
  const PspTree* tree_ = nullptr;
};

}  // namespace

TEST_CASE("facet set: a convex 200-gon and a 300-gon build, cells of more than 128 facets agree with cddlib",
          "[exact][facet][dd][cdd]") {
  for (int m : {200, 300}) {
    const Scene s = regular_gon(m, 100000);
    const Window w = default_window(s);
    BigCellEngine engine;
    PspTree t = empty_tree(s, w);
    build_depth_first(t, engine);
    CAPTURE(m);
    // The tree: the lines through the window cross the polygon's plane
    // anywhere, and the m edge lines cut it into m^2/2 + 1 cells (measured
    // value, the same for every m tried; a change would want explaining).
    long leaves = 0;
    for (const auto& n : t.nodes) leaves += n.is_leaf();
    CHECK(leaves == static_cast<long>(m) * m / 2 + 1);
    // The cell of the lines crossing the polygon has all m + 4 facets.
    CHECK(engine.most_facets == static_cast<size_t>(m + 4));
    CHECK(engine.big_cells > 50);
    REQUIRE(engine.kept.size() >= 2);
    // Cells as the build made them (incrementally), and the widest one from
    // scratch (node_cone: one add_halfspace per constraint), against cddlib
    // from their constraints: rays, lineality, facets, and every ray's tight
    // set (the FacetSets) exactly the facets vanishing at it.
    std::map<std::int32_t, OurCone> cells = engine.kept;
    cells[engine.widest] = view_of(node_cone(t, engine.widest));
    CHECK(cells.at(engine.widest).facets.size() == static_cast<size_t>(m + 4));
    {
      // Directly: each ray's tight set is the set of facets vanishing there.
      const OurCone& w = cells.at(engine.widest);
      for (size_t i = 0; i < w.rays.size(); ++i) {
        FacetSet expected;
        for (size_t f = 0; f < w.facets.size(); ++f)
          if (sgn(dot(w.facets[f], w.rays[i])) == 0) expected.set(static_cast<int>(f));
        REQUIRE(expected == w.tight[i]);
      }
    }
    if (m == 300) continue;  // cddlib on the 300-gon's cells takes long; the 200-gon's suffice
    for (const auto& [v, cell] : cells) {
      const std::vector<Vec6<Int>> cs = node_constraints(t, v);
      const ReferenceCone ref = cdd_cone(cs);
      INFO("node " << v << " with " << cell.facets.size() << " facets, " << cell.rays.size()
                   << " rays");
      CHECK(cell.facets.size() > 128);
      REQUIRE(compare_cones(cell, ref) == "");
      REQUIRE(compare_facets(cell, ref) == "");
    }
  }
}
#endif  // PSP_HAVE_CDD_REFERENCE
