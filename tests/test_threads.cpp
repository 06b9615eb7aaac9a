// Issue 13, item 4: subtrees built on several threads give the serial tree,
// node for node (the same ids, the same file bytes, the same counts), with
// every engine, trim and insertion order; certificates are the same bytes,
// and the independent checker verifies the parallel trees against the
// serial build's certificate (proofs-notes/parallel-subtrees.md).
#include "checker/checker.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/trims.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tree/builder.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/tree/tree_io.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using namespace psp;
using namespace psp::test;

namespace {

// Everything a build reports that must not depend on the threads.
std::string counts(const PipelineResult& r) {
  std::ostringstream s;
  s << "cut_tests " << r.cut_tests << " lp " << r.lp_calls << " dd " << r.dd_steps << " witnesses "
    << r.cuts_decided_by_witnesses << " skipped " << r.skipped_splits << " signs " << r.signs.filtered << '/'
    << r.signs.exact << '/' << r.signs.zeros << '/' << r.signs.fixed_width_fallbacks << " leaves " << r.leaves.emptiness_tests << '/'
    << r.leaves.empty_leaves << '/' << r.leaves.touching_leaves << '/' << r.leaves.copositivity_subsets << '/'
    << r.leaves.rays_on_quadric << '/' << r.leaves.skeleton_tests << '/' << r.leaves.skeleton_not_applicable
    << " disagreements";
  for (const auto& d : r.leaves.disagreements) s << ' ' << d.node << ':' << to_string(d.kind);
  return s.str();
}

// The tree file of every trim (the untrimmed one with its records).
std::vector<std::string> files(const PspTree& t) {
  std::vector<std::string> out;
  for (const auto& info : kTrims) {
    const TrimResult r = timed_trim(t, info.trim);
    out.push_back(tree_text(r.tree, info.trim, info.trim == Trim::None));
  }
  return out;
}

struct Built {
  PipelineResult r;
  std::vector<std::string> files;
};

Built build(const Scene& s, PipelineOptions o, int threads, bool all_trims = true) {
  o.threads = threads;
  Built b;
  b.r = build_tree(s, default_window(s), o);
  b.files = all_trims ? files(b.r.tree) : std::vector<std::string>{tree_text(b.r.tree, Trim::None, true)};
  return b;
}

// Builds with 1..4 threads and compares with the serial build; returns the
// subtrees handed over in all parallel builds (so that a test can require
// that the parallel path ran at all).
long same_for_all_threads(const Scene& s, const PipelineOptions& o, bool all_trims = true) {
  const Built serial = build(s, o, 1, all_trims);
  REQUIRE(serial.r.threads == 1);
  REQUIRE(serial.r.hand_overs == 0);
  long hand_overs = 0;
  for (int threads = 2; threads <= 4; ++threads) {
    CAPTURE(threads);
    const Built b = build(s, o, threads, all_trims);
    CHECK(b.r.threads == threads);
    hand_overs += b.r.hand_overs;
    CHECK(first_difference(serial.r.tree, b.r.tree) == "");
    REQUIRE(b.files.size() == serial.files.size());
    for (size_t i = 0; i < b.files.size(); ++i) {
      CAPTURE(i);
      CHECK(b.files[i] == serial.files[i]);  // node ids included: the files number the nodes
    }
    CHECK(counts(b.r) == counts(serial.r));
    for (size_t v = 0; v < b.r.tree.nodes.size(); ++v) {  // what the files do not say
      const Node &x = b.r.tree.nodes[v], &y = serial.r.tree.nodes[v];
      REQUIRE((x.parent == y.parent && x.depth == y.depth && x.prev_leaf == y.prev_leaf &&
               x.next_leaf == y.next_leaf && x.emptiness == y.emptiness));
    }
  }
  return hand_overs;
}

}  // namespace

TEST_CASE("threads: SPEC 7 scenes give the serial tree node for node, every trim, ray cut test",
          "[exact][tree][threads]") {
  long hand_overs = 0;
  for (int n : {3, 5, 7}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      CAPTURE(n, seed);
      hand_overs += same_for_all_threads(random_scene(n, seed), PipelineOptions{});
    }
  }
  CHECK(hand_overs > 0);  // the parallel path ran
}

TEST_CASE("threads: a larger scene (n = 9), many hand-overs, the same tree and counts",
          "[exact][tree][threads]") {
  PipelineOptions o;
  const long hand_overs = same_for_all_threads(random_scene(9, 4), o, false);
  CHECK(hand_overs >= 3);
}

TEST_CASE("threads: large coordinates (fixed-width fallbacks) give the same tree and the same counts",
          "[exact][tree][threads]") {
  // S = 2^40: the fixed-width integers overflow and fall back to GMP; the
  // fallbacks of every task add up to the serial build's.
  const Scene s = random_scene(6, 2, std::int64_t(1) << 40);
  PipelineOptions o;
  const Built serial = build(s, o, 1, false);
  REQUIRE(serial.r.signs.fixed_width_fallbacks > 0);
  CHECK(same_for_all_threads(s, o, false) > 0);
}

TEST_CASE("threads: the float build and the unfiltered exact build are the same for every thread count",
          "[exact][tree][threads]") {
  for (const ArithMode m : {ArithMode::Double, ArithMode::Exact}) {
    PipelineOptions o;
    o.arith = m;
    CAPTURE(to_string(m));
    same_for_all_threads(random_scene(6, 5), o, false);
  }
}

TEST_CASE("threads: without the lazy skip and without leaf analysis (lazy cells skipped)",
          "[exact][tree][threads]") {
  PipelineOptions eager;
  eager.lazy_leaves = false;
  same_for_all_threads(random_scene(6, 7), eager, false);
  PipelineOptions lazy;
  lazy.leaves.emptiness = false;  // nobody looks at leaf cells: the skip applies
  const Built a = build(random_scene(6, 7), lazy, 1, false), b = build(random_scene(6, 7), lazy, 3, false);
  CHECK(a.r.skipped_splits > 0);
  CHECK(counts(a.r) == counts(b.r));
  CHECK(a.files == b.files);
}

TEST_CASE("threads: the LP cut test (with and without witness reuse) gives the serial tree",
          "[exact][tree][threads][lp]") {
  for (bool reuse : {true, false}) {
    PipelineOptions o;
    o.cut = CutMethod::Lp;
    o.witness_reuse = reuse;
    CAPTURE(reuse);
    for (std::uint64_t seed : {1, 2}) {
      CAPTURE(seed);
      same_for_all_threads(random_scene(4, seed), o, seed == 1);
    }
  }
}

TEST_CASE("threads: the skeleton census names the same leaves", "[exact][tree][threads]") {
  PipelineOptions o;
  o.leaves.skeleton = true;
  bool some = false;
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6}) {
    CAPTURE(seed);
    const Scene s = random_scene(6, seed);
    const Built a = build(s, o, 1, false), b = build(s, o, 4, false);
    CHECK(counts(a.r) == counts(b.r));
    some = some || !a.r.leaves.disagreements.empty();
  }
  CHECK(some);  // the comparison saw disagreements to number
}

TEST_CASE("threads: shuffled insertion orders give the serial tree of that order",
          "[exact][tree][threads][order]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    const Scene s = random_scene(6, seed);
    SplitMix64 g(seed * 7919);
    std::vector<int> order(s.polygons.size() * 3);
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    for (size_t i = order.size(); i > 1; --i)
      std::swap(order[i - 1], order[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(i) - 1))]);
    PspTree serial = empty_tree(s, default_window(s));
    RayEngine e1;
    build_in_order(serial, e1, order);
    for (int threads : {2, 3, 4}) {
      CAPTURE(seed, threads);
      PspTree t = empty_tree(s, default_window(s));
      RayEngine e;
      build_in_order(t, e, order, threads);
      CHECK(first_difference(serial, t) == "");
      CHECK(tree_text(t, Trim::None, true) == tree_text(serial, Trim::None, true));
      CHECK(e.cut_tests == e1.cut_tests);
      CHECK(e.dd_steps == e1.dd_steps);
    }
  }
}

TEST_CASE("threads: the shared test vectors, their expected counts, for 1..4 threads",
          "[exact][tree][threads][vectors]") {
  for (const auto& v : load_vectors()) {
    CAPTURE(v.name);
    PipelineOptions o;
    same_for_all_threads(v.scene, o);
    o.threads = 3;
    const PipelineResult r = build_tree(v.scene, v.window, o);
    const TreeStats s = r.tree.stats();
    CHECK(s.nodes == v.nodes);
    CHECK(s.leaves == v.leaves);
    CHECK(s.height == v.height);
    CHECK(trim(r.tree, Trim::CG).stats().nodes == v.cg_nodes);
  }
}

TEST_CASE("threads: certificates are the same bytes for every thread count, and the checker verifies "
          "the parallel trees against the serial certificate",
          "[exact][tree][threads][certify]") {
  for (std::uint64_t seed : {1, 2}) {
    const Scene s = random_scene(4 + static_cast<int>(seed), seed);
    CAPTURE(seed);
    auto certified = [&](int threads) {
      std::ostringstream out;
      PipelineOptions o;
      o.threads = threads;
      o.certificate = &out;
      const PipelineResult r = build_tree(s, default_window(s), o);
      CHECK(r.threads == 1);  // a certified build is serial (docs/parallel.md)
      CHECK(r.certificate.uncertified == 0);
      return out.str();
    };
    const std::string cert = certified(1);
    for (int threads : {2, 4}) CHECK(certified(threads) == cert);
    PipelineOptions o;
    o.threads = 4;
    const PipelineResult parallel = build_tree(s, default_window(s), o);
    for (const Trim m : {Trim::None, Trim::C, Trim::G, Trim::CG}) {
      std::istringstream tree(tree_text(trim(parallel.tree, m), m, m == Trim::None)), k(cert);
      const check::Verdict v = check::check(s, tree, "tree", &k, "cert");
      CHECK(v.verified);
      CHECK(v.message.rfind("VERIFIED", 0) == 0);
    }
  }
}

TEST_CASE("threads: the node budget stops a parallel build, and so does a deadline", "[exact][tree][threads][limits]") {
  const Scene s = random_scene(7, 1);
  PipelineOptions o;
  o.threads = 2;
  o.budget.max_nodes = 50;
  CHECK_THROWS_AS(build_tree(s, default_window(s), o), BuildLimitExceeded);
  o.budget.max_nodes = 0;
  o.budget.deadline = std::chrono::steady_clock::now();
  CHECK_THROWS_AS(build_tree(s, default_window(s), o), BuildLimitExceeded);
  // A budget the tree fits in: built, the same as without one.
  o.budget = {};
  const PipelineResult free = build_tree(s, default_window(s), o);
  o.budget.max_nodes = free.tree.stats().nodes;
  const PipelineResult fits = build_tree(s, default_window(s), o);
  CHECK(first_difference(free.tree, fits.tree) == "");
  o.budget.max_nodes = free.tree.stats().nodes - 1;
  CHECK_THROWS_AS(build_tree(s, default_window(s), o), BuildLimitExceeded);
}

TEST_CASE("threads: shared CPU slots: with none free nothing is handed over, the tree is the same",
          "[exact][tree][threads]") {
  const Scene s = random_scene(7, 2);
  PipelineOptions o;
  o.threads = 4;
  CpuSlots none(0);
  o.slots = &none;
  const PipelineResult a = build_tree(s, default_window(s), o);
  CHECK(a.hand_overs == 0);
  CpuSlots some(3);
  o.slots = &some;
  const PipelineResult b = build_tree(s, default_window(s), o);
  CHECK(b.hand_overs > 0);
  CHECK(first_difference(a.tree, b.tree) == "");
  CHECK(some.try_take());  // every slot given back: 3 free again
  CHECK(some.try_take());
  CHECK(some.try_take());
  CHECK(!some.try_take());
}
