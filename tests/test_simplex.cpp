#include "exact/tree/builder.hpp"
#include "exact/tree/lp_engine.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/polyhedra/simplex.hpp"

#include <catch2/catch.hpp>

using namespace psp;

namespace {

// The answer must carry a valid certificate either way.
void check_certificate(const std::vector<Vec6<Int>>& a, const Vec6<Int>& h,
                       const FarkasAnswer<Int>& r) {
  if (r.nonpositive) {
    REQUIRE(r.denominator > 0);
    REQUIRE(r.lambda.size() == a.size());
    Vec6<Int> sum{};
    for (size_t i = 0; i < a.size(); ++i) {
      REQUIRE(r.lambda[i] >= 0);
      for (int k = 0; k < 6; ++k) sum[k] += r.lambda[i] * a[i][k];
    }
    for (int k = 0; k < 6; ++k) REQUIRE(sum[k] == -r.denominator * h[k]);
  } else {
    for (const auto& row : a) REQUIRE(dot(row, r.witness) >= 0);
    REQUIRE(dot(h, r.witness) > 0);
  }
}

// Records every cut query an LpEngine build makes.
struct RecordingEngine : LpEngine {
  std::vector<std::pair<std::vector<Vec6<Int>>, Vec6<Int>>>* log;
  const PspTree* tree;
  RecordingEngine(decltype(log) l) : LpEngine(LpBackend::Simplex), log(l) {}
  Cell root(const PspTree& t) {
    tree = &t;
    return LpEngine::root(t);
  }
  Side decide(Cell& c, int line) {
    log->push_back({c.constraints, tree->normals[static_cast<size_t>(line)]});
    return LpEngine::decide(c, line);
  }
};

}  // namespace

TEST_CASE("the header cone lies on the positive side of its own edges", "[exact][lp]") {
  const Window w{0, 0, 1, 1, 0};
  const auto h = header_normals(w);
  std::vector<Vec6<Int>> a(h.begin(), h.end());
  for (const auto& e : h) {
    CHECK(lp_cut_test(a, e, LpBackend::Simplex).side == Side::Positive);
    CHECK(lp_cut_test(a, e, LpBackend::Cgal).side == Side::Positive);
    auto r = farkas_nonpositive(a, negated(e));
    CHECK(r.nonpositive);
    check_certificate(a, negated(e), r);
  }
  // A line far above the window, crossing it: cuts the header cone.
  const Vec6<Int> e = plucker_integer({Rat(1, 2), -5, 3}, {Rat(1, 2), 5, 3});
  CHECK(lp_cut_test(a, hyperplane_normal(e), LpBackend::Simplex).side == Side::Cut);
  // The empty constraint set: every nonzero h cuts R^6.
  CHECK(lp_cut_test({}, hyperplane_normal(e), LpBackend::Simplex).side == Side::Cut);
}

TEST_CASE("the exact simplex and CGAL agree on random degenerate cones", "[exact][lp]") {
  SplitMix64 g(99);
  int agree = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const int m = static_cast<int>(g.uniform(0, 12));
    const int range = static_cast<int>(g.uniform(1, 4));  // small entries: many ties
    std::vector<Vec6<Int>> a(static_cast<size_t>(m));
    for (auto& row : a)
      for (auto& c : row) c = g.uniform(-range, range);
    if (m > 2 && g.uniform(0, 1)) a[1] = a[0];  // duplicated constraint
    if (m > 3 && g.uniform(0, 1)) a[2] = negated(a[0]);  // a hyperplane pair
    Vec6<Int> h;
    for (auto& c : h) c = g.uniform(-range, range);
    CAPTURE(trial);
    const auto r = farkas_nonpositive(a, h);
    check_certificate(a, h, r);
    REQUIRE(r.nonpositive == cgal_nonpositive(a, h));
    ++agree;
  }
  CHECK(agree == 1500);
}

TEST_CASE("the exact simplex and CGAL agree on thousands of tree cells", "[exact][lp][.slow-ish]") {
  std::vector<std::pair<std::vector<Vec6<Int>>, Vec6<Int>>> log;
  for (int n = 2; n <= 4; ++n)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Scene s = random_scene(n, seed);
      PspTree t = empty_tree(s, default_window(s));
      RecordingEngine e(&log);
      build_depth_first(t, e);
    }
  REQUIRE(log.size() > 2000);
  size_t step = log.size() / 2500 + 1, checked = 0, cuts = 0;
  for (size_t i = 0; i < log.size(); i += step) {
    const auto& [a, h] = log[i];
    const auto q1 = lp_cut_test(a, h, LpBackend::Simplex);
    const auto q2 = lp_cut_test(a, h, LpBackend::Cgal);
    CAPTURE(i);
    REQUIRE(q1.side == q2.side);
    check_certificate(a, h, farkas_nonpositive(a, h));
    check_certificate(a, negated(h), farkas_nonpositive(a, negated(h)));
    ++checked;
    cuts += q1.side == Side::Cut;
  }
  CHECK(checked >= 2000);
  CHECK(cuts > 0);
  CHECK(cuts < checked);
}
