// The three arithmetic modes: filtered = exact on every input, including the
// fuzzer's degenerate families; the float build is the same algorithm and
// agrees on easy scenes; the differential fuzzer finds real disagreements.
#include "exact/tools/pipeline.hpp"
#include "fuzz/differential.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

using namespace psp;

namespace {
PipelineResult build(const Scene& s, const Window& w, ArithMode m, double tol = 1e-9) {
  PipelineOptions o;
  o.arith = m;
  o.tolerance = tol;
  o.leaves.skeleton = false;
  return build_tree(s, w, o);
}
}  // namespace

TEST_CASE("the filtered build is identical to the exact build on degenerate families",
          "[exact][arith][filter][degenerate]") {
  int compared = 0;
  for (const auto& family : fuzz::family_names())
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const fuzz::FuzzScene f = fuzz::make_scene(family, seed, 3);
      if (f.scene.polygons.empty()) continue;
      const PipelineResult a = build(f.scene, f.window, ArithMode::Filtered);
      const PipelineResult b = build(f.scene, f.window, ArithMode::Exact);
      CAPTURE(family, seed);
      REQUIRE(first_difference(a.tree, b.tree) == "");
      for (size_t i = 0; i < a.tree.nodes.size(); ++i) REQUIRE(a.tree.nodes[i].emptiness == b.tree.nodes[i].emptiness);
      CHECK(b.signs.filtered == 0);  // the exact mode never used a filter
      ++compared;
    }
  CHECK(compared >= 20);
}

TEST_CASE("the float build is the same algorithm: it agrees on the shared vectors",
          "[arith][double]") {
  for (const auto& v : test::load_vectors()) {
    const PipelineResult a = build(v.scene, v.window, ArithMode::Filtered);
    const PipelineResult d = build(v.scene, v.window, ArithMode::Double);
    CAPTURE(v.name);
    CHECK(first_difference(a.tree, d.tree) == "");
    CHECK(trim(d.tree, Trim::CG).stats().nodes == v.cg_nodes);
  }
}

TEST_CASE("the differential fuzzer finds float disagreements on near-degenerate scenes and no exact bug",
          "[arith][fuzz]") {
  fuzz::DiffOptions o;
  o.oracle_lines = 50;
  int differs = 0, scenes = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const fuzz::FuzzScene f = fuzz::near_degenerate(seed, 20, 3);
    if (f.scene.polygons.empty()) continue;
    const fuzz::Outcome r = fuzz::run_scene(f, o);
    CAPTURE(seed, r.exact_failure);
    REQUIRE(r.exact_failure.empty());
    differs += r.float_tree_differs || r.float_error;
    ++scenes;
  }
  CHECK(scenes >= 10);
  CHECK(differs > 0);
  // A minimised reproducer still shows the disagreement.
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const fuzz::FuzzScene f = fuzz::near_degenerate(seed, 20, 3);
    if (f.scene.polygons.empty()) continue;
    auto differ = [&](const Scene& s) {
      fuzz::FuzzScene t = f;
      t.scene = s;
      const auto r = fuzz::run_scene(t, o);
      return r.float_tree_differs || r.float_error;
    };
    if (!differ(f.scene)) continue;
    const Scene m = fuzz::minimise(f.scene, f.window, differ);
    CHECK(m.polygons.size() <= f.scene.polygons.size());
    CHECK(differ(m));
    break;
  }
}
