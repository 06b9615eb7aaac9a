// Our double description (exact/polyhedra/cone.hpp) against cddlib's exact one: the
// cells of real trees, from scratch (node_cone) and incrementally (the
// split_cone steps the RayEngine takes), and a few hand-made cones with
// known answers, among them degenerate ones.
#include "exact/tree/builder.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/core/window.hpp"
#include "support.hpp"
#include "reference/reference_dd.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>

using namespace psp;
using namespace psp::test;

namespace {

// The RayEngine as the depth-first builder drives it, keeping a copy of each
// node's cell as the engine held it: the incremental cone, made by one
// split_cone per level from the header cone. Copied at once, because the
// engine reuses its vector store as the build backtracks.
class RecordingEngine {
 public:
  using Cell = RayEngine::Cell;
  RayEngine inner{LeafAnalysisOptions{false, false}};
  std::map<std::int32_t, OurCone> cells;

  Cell root(const PspTree& t) {
    tree_ = &t;
    return inner.root(t);
  }
  Side decide(Cell& c, int line) { return inner.decide(c, line); }
  void split(const Cell& parent, int line, Cell& positive, Cell& negative) {
    // The builder has just appended the children of the node it splits.
    const std::int32_t v = tree_->nodes.back().parent;
    if (v < 0 || tree_->nodes[static_cast<size_t>(v)].split != line)
      throw std::logic_error("RecordingEngine: cannot tell which node is split");
    cells[v] = view_of(parent);
    inner.split(parent, line, positive, negative);
  }
  void at_leaf(Cell& c, PspTree& t, int node) {
    cells[node] = view_of(c);
    inner.at_leaf(c, t, node);
  }
  size_t mark() const { return inner.mark(); }
  void rollback(size_t m) { inner.rollback(m); }
  void begin_node(int node) { inner.begin_node(node); }
  bool leaf_cells_needed() const { return true; }  // it records them
  void end_node(Cell& c, PspTree& t, int node) { inner.end_node(c, t, node); }

 private:
  const PspTree* tree_ = nullptr;
};

// Builds the tree with the RayEngine (no leaf analysis), recording the cells.
PspTree ray_tree(const Scene& s, const Window& w, RecordingEngine& e) {
  PspTree t = empty_tree(s, w);
  build_depth_first(t, e);
  return t;
}

Scene random_of(int n, std::uint64_t seed) { return random_scene(n, seed); }

// Everything that can differ between a cone of ours and cdd's.
std::string differences(const OurCone& ours, const ReferenceCone& ref) {
  return compare_cones(ours, ref) + compare_facets(ours, ref);
}
std::string differences(const Cone<Int>& ours, const ReferenceCone& ref) {
  return differences(view_of(ours), ref);
}

Cone<Int> cone_of(const std::vector<Vec6<Int>>& constraints) {
  Cone<Int> c = whole_space<Int>();
  for (const auto& a : constraints) add_halfspace(c, a);
  return c;
}

Vec6<Int> v6(long a, long b, long c, long d, long e, long f) { return {a, b, c, d, e, f}; }

// The cone over a pyramid whose base is a k-cube, k = 4 or 2, in the
// coordinates (u_1..u_k, s, t, free...): s >= 0 and t - s +- u_i >= 0. Its
// apex ray e_s + e_t is tight at all 2k side facets; the 6 - (k + 2) free
// coordinates span the lineality space.
std::vector<Vec6<Int>> pyramid_constraints(int k) {
  std::vector<Vec6<Int>> cs;
  const int s = k, t = k + 1;
  Vec6<Int> base = v6(0, 0, 0, 0, 0, 0);
  base[s] = 1;
  cs.push_back(base);
  for (int i = 0; i < k; ++i)
    for (int sign : {1, -1}) {
      Vec6<Int> a = v6(0, 0, 0, 0, 0, 0);
      a[t] = 1;
      a[s] = -1;
      a[i] = sign;
      cs.push_back(a);
    }
  return cs;
}

// Does the hyperplane a . x = 0 cut the cone (generators on both sides)?
bool cuts(const OurCone& c, const Vec6<Int>& a) {
  for (const auto& l : c.lineality)
    if (sgn(dot(a, l)) != 0) return true;
  bool pos = false, neg = false;
  for (const auto& r : c.rays) {
    pos = pos || sgn(dot(a, r)) > 0;
    neg = neg || sgn(dot(a, r)) < 0;
  }
  return pos && neg;
}

int max_tight(const OurCone& c) {
  int m = 0;
  for (const auto& z : c.tight) m = std::max(m, z.count());
  return m;
}
int max_tight(const Cone<Int>& c) { return max_tight(view_of(c)); }

}  // namespace

TEST_CASE("our double description agrees with cddlib ray for ray on thousands of cells",
          "[exact][dd][cdd]") {
  long cells = 0, leaves = 0, non_pointed = 0, degenerate = 0;
  for (int n = 2; n <= 5; ++n)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Scene scene = random_of(n, seed);
      RecordingEngine engine;
      const PspTree t = ray_tree(scene, default_window(scene), engine);
      REQUIRE(engine.cells.size() == t.nodes.size());
      // All nodes of the small trees, every stride-th of the larger ones, and
      // always the first levels, whose cones have a lineality space.
      const long budget = 170;
      const long stride = std::max<long>(1, static_cast<long>(t.nodes.size()) / budget);
      for (const auto& [v, incremental] : engine.cells) {
        const Node& node = t.nodes[static_cast<size_t>(v)];
        if (node.depth > 3 && v % stride != 0) continue;
        const std::vector<Vec6<Int>> cs = node_constraints(t, v);
        const ReferenceCone ref = cdd_cone(cs);
        const OurCone scratch = view_of(node_cone(t, v));
        INFO("random scene n=" << n << " seed=" << seed << ", node " << v << " (path "
                               << node_path(t, v) << ", depth " << node.depth << ")\n"
                               << describe_constraints(cs));
        REQUIRE(differences(scratch, ref) == "");
        REQUIRE(differences(incremental, ref) == "");
        ++cells;
        leaves += node.is_leaf();
        non_pointed += !ref.lineality.empty();
        degenerate += max_tight(scratch) > 5 - static_cast<int>(scratch.lineality.size());
      }
    }
  // The sample is what the name says: thousands of cells, leaves and inner
  // nodes, non-pointed ones near the roots (in the order of 2100 cells, 1000
  // leaves, 170 not pointed and 1000 degenerate).
  INFO("compared " << cells << " cells with cddlib (" << leaves << " leaves, " << non_pointed
                   << " not pointed, " << degenerate << " with a ray where more facets meet "
                   << "than the pointed dimension minus one)");
  CHECK(cells >= 2000);
  CHECK(leaves >= 500);
  CHECK(cells - leaves >= 500);
  CHECK(non_pointed >= 12 * 3);  // the root and its children, at least, in every tree
  CHECK(degenerate >= 100);      // degenerate cells are common in these trees
}

TEST_CASE("the cells of the shared test vectors agree with cddlib", "[exact][dd][cdd]") {
  const auto vectors = load_vectors();
  REQUIRE(vectors.size() == 4);
  long cells = 0, nodes = 0;
  for (const auto& vec : vectors) {
    RecordingEngine engine;
    const PspTree t = ray_tree(vec.scene, vec.window, engine);
    REQUIRE(static_cast<long>(t.nodes.size()) == vec.nodes);
    REQUIRE(engine.cells.size() == t.nodes.size());
    nodes += vec.nodes;
    for (const auto& [v, incremental] : engine.cells) {
      const std::vector<Vec6<Int>> cs = node_constraints(t, v);
      const ReferenceCone ref = cdd_cone(cs);
      INFO(vec.name << ", node " << v << " (path " << node_path(t, v) << ")\n"
                    << describe_constraints(cs));
      REQUIRE(differences(node_cone(t, v), ref) == "");
      REQUIRE(differences(incremental, ref) == "");
      ++cells;
    }
  }
  CHECK(cells == nodes);  // every node of every tree
}

TEST_CASE("the header cone of the unit square agrees with cddlib", "[exact][dd][cdd]") {
  const Window w{0, 0, 1, 1, 0};
  std::vector<Vec6<Int>> cs;
  for (const auto& h : header_normals(w)) cs.push_back(h);
  const ReferenceCone ref = cdd_cone(cs);
  // Lines in the plane z = 0 form a 3-dimensional subspace (the lineality);
  // modulo it the cone has one ray per window corner, in a 4-cycle.
  CHECK(ref.lineality.size() == 3);
  CHECK(ref.rays.size() == 4);
  CHECK(ref.edges.size() == 4);
  const OurCone ours = view_of(header_cone(w));
  CHECK(ours.lineality.size() == 3);
  CHECK(ours.rays.size() == 4);
  CHECK(ours.facets.size() == 4);
  REQUIRE(differences(ours, ref) == "");
}

TEST_CASE("a simplicial cone agrees with cddlib", "[exact][dd][cdd]") {
  // An integer basis of determinant > 1, so the rays are not unit vectors.
  const std::vector<Vec6<Int>> cs = {v6(2, 1, 0, 0, 0, 0),  v6(0, 3, 1, 0, 0, 0),
                                     v6(0, 0, 1, -1, 0, 0), v6(0, 0, 0, 1, 2, 0),
                                     v6(1, 0, 0, 0, 1, 1),  v6(0, -1, 0, 0, 0, 2)};
  REQUIRE(rank_of(cs) == 6);
  const ReferenceCone ref = cdd_cone(cs);
  CHECK(ref.lineality.empty());
  REQUIRE(ref.rays.size() == 6);
  CHECK(ref.edges.size() == 15);
  // Each ray is tight at exactly the five other constraints.
  for (const auto& r : ref.rays) {
    int zeros = 0;
    for (const auto& a : cs) {
      CHECK(sgn(dot(a, r)) >= 0);
      zeros += sgn(dot(a, r)) == 0;
    }
    CHECK(zeros == 5);
  }
  std::vector<Vec6<Int>> reversed(cs.rbegin(), cs.rend());
  REQUIRE(differences(cone_of(cs), ref) == "");
  REQUIRE(differences(cone_of(reversed), ref) == "");
}

TEST_CASE("a degenerate cone where eight facets meet at a ray agrees with cddlib",
          "[exact][dd][cdd]") {
  // The cone over a pyramid over a 4-cube: 9 facets, 16 base rays (tight at
  // 5 facets each) and the apex (tight at 8 > 5); edges: the 4-cube's 32 and
  // 16 from the apex.
  std::vector<Vec6<Int>> cs = pyramid_constraints(4);
  REQUIRE(cs.size() == 9);
  const ReferenceCone ref = cdd_cone(cs);
  CHECK(ref.lineality.empty());
  CHECK(ref.rays.size() == 17);
  CHECK(ref.edges.size() == 48);
  const Vec6<Int> apex = v6(0, 0, 0, 0, 1, 1);
  CHECK(std::count(ref.rays.begin(), ref.rays.end(), apex) == 1);

  // In several orders, and with a redundant constraint (t >= 0), a repeated
  // one and a positive multiple: the cone and its 9 facets stay the same.
  std::vector<Vec6<Int>> extended = cs;
  extended.push_back(v6(0, 0, 0, 0, 0, 1));
  extended.push_back(cs[3]);
  extended.push_back(v6(0, 0, 0, 0, 0, 0));
  for (int k = 0; k < 6; ++k) extended.back()[k] = 7 * cs[5][k];
  std::vector<std::vector<Vec6<Int>>> orders = {cs, std::vector<Vec6<Int>>(cs.rbegin(), cs.rend()),
                                                extended};
  std::vector<Vec6<Int>> interleaved;
  for (size_t i = 0; i < extended.size(); ++i)
    interleaved.push_back(extended[(i * 5) % extended.size()]);  // 5 is prime to 12
  orders.push_back(interleaved);
  for (const auto& order : orders) {
    const OurCone ours = view_of(cone_of(order));
    CHECK(ours.facets.size() == 9);
    CHECK(max_tight(ours) == 8);
    REQUIRE(differences(ours, ref) == "");
    REQUIRE(differences(ours, cdd_cone(order)) == "");
  }

  // Reached by split_cone too, from a cone the last facet cuts.
  std::vector<Vec6<Int>> head(cs.begin(), cs.end() - 1);
  Cone<Int> pos, neg;
  const Cone<Int> parent = cone_of(head);
  REQUIRE(cuts(view_of(parent), cs.back()));
  split_cone(parent, cs.back(), pos, neg);
  REQUIRE(differences(pos, ref) == "");
  std::vector<Vec6<Int>> other = head;
  other.push_back(negated(cs.back()));
  REQUIRE(differences(neg, cdd_cone(other)) == "");
}

TEST_CASE("a degenerate cone with a lineality space agrees with cddlib", "[exact][dd][cdd]") {
  // The cone over a square pyramid times R^2: lineality 2, 5 rays (the apex
  // tight at 4 > 3 facets), 8 edges.
  const std::vector<Vec6<Int>> cs = pyramid_constraints(2);
  const ReferenceCone ref = cdd_cone(cs);
  CHECK(ref.lineality.size() == 2);
  CHECK(ref.rays.size() == 5);
  CHECK(ref.edges.size() == 8);
  const Cone<Int> ours = cone_of(cs);
  CHECK(max_tight(ours) == 4);
  REQUIRE(differences(ours, ref) == "");
  REQUIRE(differences(cone_of({cs.rbegin(), cs.rend()}), ref) == "");
}

TEST_CASE("the comparison with cddlib notices wrong rays edges facets and lineality",
          "[exact][dd][cdd]") {
  const std::vector<Vec6<Int>> cs = pyramid_constraints(2);
  const ReferenceCone ref = cdd_cone(cs);
  const OurCone good = view_of(cone_of(cs));
  REQUIRE(differences(good, ref) == "");
  REQUIRE(good.lineality.size() == 2);

  SECTION("a ray moved along the lineality space is the same ray") {
    OurCone c = good;
    for (auto& r : c.rays)
      for (int k = 0; k < 6; ++k) r[k] += 3 * c.lineality[0][k] - 2 * c.lineality[1][k];
    CHECK(compare_cones(c, ref) == "");
  }
  SECTION("a missing ray") {
    OurCone c = good;
    c.rays.pop_back();
    c.tight.pop_back();
    c.edges.clear();
    CHECK(compare_cones(c, ref) != "");
  }
  SECTION("a wrong ray") {
    OurCone c = good;
    c.rays[0][2] += 1;
    CHECK(compare_cones(c, ref) != "");
  }
  SECTION("a ray in the lineality space") {
    OurCone c = good;
    c.rays[0] = c.lineality[0];
    CHECK(compare_cones(c, ref) != "");
  }
  SECTION("a missing edge") {
    OurCone c = good;
    c.edges.pop_back();
    CHECK(compare_cones(c, ref) != "");
    ReferenceCone r = ref;
    r.edges.erase(r.edges.begin());
    CHECK(compare_cones(good, r) != "");
  }
  SECTION("a wrong tight set") {
    OurCone c = good;
    FacetSet z;
    z.set(0);
    c.tight[0] = z;
    CHECK(compare_facets(c, ref) != "");
  }
  SECTION("a redundant facet") {
    OurCone c = good;
    c.facets.push_back(v6(0, 0, 0, 1, 0, 0));  // t >= 0, implied
    CHECK(compare_facets(c, ref) != "");
  }
  SECTION("a missing facet") {
    OurCone c = good;
    c.facets.pop_back();
    CHECK(compare_facets(c, ref) != "");
  }
  SECTION("a smaller lineality space") {
    OurCone c = good;
    c.lineality.pop_back();
    CHECK(compare_cones(c, ref) != "");
  }
  SECTION("another lineality space of the same dimension") {
    OurCone c = good;
    c.lineality[1] = v6(1, 0, 0, 0, 0, 0);
    CHECK(compare_cones(c, ref) != "");
  }
}
