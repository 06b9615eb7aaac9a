// cddlib and PPL timings beside ours (see reference_dd_bench.hpp).
//
// Compiled with -DGMPRATIONAL (bench/CMakeLists.txt) because it calls
// cddlib's GMP build directly; PPL does not look at that macro.
#include "bench/reference_dd_bench.hpp"

#include "bench/bench_util.hpp"
#include "exact/tree/builder.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/core/window.hpp"
#include "reference/reference_dd.hpp"

#ifndef GMPRATIONAL
#error "reference_dd_bench.cpp needs -DGMPRATIONAL (cddlib's GMP rational build, libcddgmp)"
#endif

#include <setoper.h>
#include <cdd.h>

#include <ppl.hh>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace psp::bench {

namespace {

namespace PPL = Parma_Polyhedra_Library;

// Seconds per call of f: one call; if it took less than the target, the
// best of three batches of calls that fill the target each (the minimum is
// the least disturbed by other load).
constexpr double kTarget = 0.01;
constexpr int kBatches = 3;

int reps_for(double once) {
  return std::min(5000, static_cast<int>(std::ceil(kTarget / std::max(once, 1e-7))));
}

template <class F>
double seconds_per_call(F&& f) {
  Stopwatch first;
  f();
  const double once = first.seconds();
  if (once >= kTarget) return once;
  const int reps = reps_for(once);
  double best = once;
  for (int b = 0; b < kBatches; ++b) {
    Stopwatch w;
    for (int i = 0; i < reps; ++i) f();
    best = std::min(best, w.seconds() / reps);
  }
  return best;
}

// Our cones keep their vectors in a store that the engine reuses stack-wise;
// repeated steps roll it back when it can (SFINAE: nothing otherwise).
template <class C>
auto store_mark(const C& c, int) -> decltype(static_cast<size_t>(c.store->mark())) {
  return c.store->mark();
}
template <class C>
size_t store_mark(const C&, long) {
  return 0;
}
template <class C>
auto store_rollback(const C& c, size_t m, int) -> decltype(c.store->rollback(m)) {
  c.store->rollback(m);
}
template <class C>
void store_rollback(const C&, size_t, long) {}

PPL::Constraint_System ppl_system(const std::vector<Vec6<Int>>& constraints) {
  PPL::Constraint_System cs;
  cs.set_space_dimension(6);  // even if a coordinate appears in no constraint
  for (const auto& a : constraints) {
    PPL::Linear_Expression e;
    for (int k = 0; k < 6; ++k) PPL::add_mul_assign(e, a[k], PPL::Variable(k));
    cs.insert(e >= 0);
  }
  return cs;
}

PPL::Constraint ppl_constraint(const Vec6<Int>& a) {
  PPL::Linear_Expression e;
  for (int k = 0; k < 6; ++k) PPL::add_mul_assign(e, a[k], PPL::Variable(k));
  return e >= 0;
}

// PPL switches the FPU to rounding upwards when it initialises and needs that
// while it runs; everything else (the float build above all) needs the
// default. psp_bench restores round-to-nearest at start (found when the
// benchmark printed 1e-9 as "2e-09"), and each PPL call runs inside this guard.
struct PplRounding {
  PplRounding() { PPL::set_rounding_for_PPL(); }
  ~PplRounding() { PPL::restore_pre_PPL_rounding(); }
  PplRounding(const PplRounding&) = delete;
  PplRounding& operator=(const PplRounding&) = delete;
};

test::ReferenceCone ppl_cone(const std::vector<Vec6<Int>>& constraints, PplCounts* counts) {
  const PplRounding rounding;
  const PPL::C_Polyhedron p(ppl_system(constraints));
  test::ReferenceCone out;
  out.has_edges = false;
  PplCounts c;
  for (const PPL::Generator& g : p.minimized_generators()) {
    if (g.is_point() || g.is_closure_point()) {
      ++c.points;
      continue;
    }
    Vec6<Int> v;
    for (int k = 0; k < 6; ++k) v[k] = g.coefficient(PPL::Variable(k));
    make_primitive(v);
    if (g.is_line()) {
      ++c.lines;
      out.lineality.push_back(v);
    } else {
      ++c.rays;
      out.rays.push_back(v);
    }
  }
  if (counts) *counts = c;
  return out;
}

struct FreeMatrix {
  void operator()(dd_MatrixPtr m) const { dd_FreeMatrix(m); }
};

}  // namespace

double cdd_seconds(const std::vector<Vec6<Int>>& constraints) {
  test::cdd_initialise();
  std::unique_ptr<dd_MatrixType, FreeMatrix> m(
      dd_CreateMatrix(static_cast<dd_rowrange>(constraints.size()), 7));
  for (size_t i = 0; i < constraints.size(); ++i) {
    mpq_set_si(m->matrix[i][0], 0, 1);
    for (int j = 0; j < 6; ++j) mpq_set_z(m->matrix[i][j + 1], constraints[i][j].get_mpz_t());
  }
  m->representation = dd_Inequality;
  m->numbtype = dd_Rational;
  return seconds_per_call([&] {
    dd_ErrorType err = dd_NoError;
    dd_PolyhedraPtr p = dd_DDMatrix2Poly(m.get(), &err);
    if (err != dd_NoError) {
      if (p) dd_FreePolyhedra(p);
      throw std::runtime_error("cddlib: dd_DDMatrix2Poly failed");
    }
    dd_MatrixPtr g = dd_CopyGenerators(p);
    dd_FreeMatrix(g);
    dd_FreePolyhedra(p);
  });
}

double ppl_seconds(const std::vector<Vec6<Int>>& constraints) {
  const PplRounding rounding;
  const PPL::Constraint_System cs = ppl_system(constraints);
  return seconds_per_call([&] {
    PPL::C_Polyhedron p(cs);
    p.minimized_generators();
  });
}

double ppl_incremental_seconds(const std::vector<Vec6<Int>>& parent_constraints,
                               const Vec6<Int>& new_constraint) {
  const PplRounding rounding;
  PPL::C_Polyhedron base(ppl_system(parent_constraints));
  // Both systems minimized: PPL then queues the new constraint as pending
  // and processes it by one incremental conversion.
  base.minimized_constraints();
  base.minimized_generators();
  const PPL::Constraint c = ppl_constraint(new_constraint);
  // Each step needs a fresh copy of the parent; copies are made untimed.
  double once;
  {
    PPL::C_Polyhedron p(base);
    Stopwatch w;
    p.add_constraint(c);
    p.minimized_generators();
    once = w.seconds();
  }
  if (once >= kTarget) return once;
  const int reps = reps_for(once);
  double best = once;
  for (int b = 0; b < kBatches; ++b) {
    std::vector<PPL::C_Polyhedron> copies(static_cast<size_t>(reps), base);
    Stopwatch w;
    for (auto& p : copies) {
      p.add_constraint(c);
      p.minimized_generators();
    }
    best = std::min(best, w.seconds() / reps);
  }
  return best;
}

PplCounts ppl_counts(const std::vector<Vec6<Int>>& constraints) {
  PplCounts c;
  ppl_cone(constraints, &c);
  return c;
}

std::string ppl_consistency(const std::vector<Vec6<Int>>& constraints, const Cone<Int>& ours) {
  PplCounts c;
  const test::ReferenceCone ref = ppl_cone(constraints, &c);
  const test::OurCone view = test::view_of(ours);
  std::string out;
  if (c.lines != static_cast<int>(view.lineality.size()) ||
      c.rays != static_cast<int>(view.rays.size()))
    out += "PPL has " + std::to_string(c.lines) + " lines and " + std::to_string(c.rays) +
           " rays, ours " + std::to_string(view.lineality.size()) + " and " +
           std::to_string(view.rays.size()) + "\n";
  if (c.points != 1) out += "PPL has " + std::to_string(c.points) + " points (expected 1)\n";
  return out + test::compare_cones(view, ref);
}

void reference_dd_section(int max_n) {
  const int n_lo = std::max(2, max_n - 4);
  const int depths[] = {5, 10, 15, 20, 25, 30};
  const size_t per_tree = 4;  // cells per depth and tree
  constexpr std::uint64_t kSeeds = 2;
  std::printf("\n# Reference double descriptions: median per cell, up to %zu cells per depth from "
              "each tree of\n# random scenes n=%d..%d, seeds 1..%d. cons = constraints (4 header "
              "+ depth), rays = extreme rays mod lineality.\n",
              per_tree, n_lo, max_n, static_cast<int>(kSeeds));
  std::printf("#   cdd_ms    cddlib %s, GMP rationals: dd_DDMatrix2Poly + dd_CopyGenerators, "
              "from scratch\n", dd_DDVERSION);
  std::printf("#   ppl_ms    PPL %s: C_Polyhedron(Constraint_System) + minimized_generators(), "
              "from scratch\n", PPL_VERSION);
  std::printf("#   ppl+1_ms  PPL: add_constraint on the minimized parent (depth-1) + "
              "minimized_generators() (one half)\n");
  std::printf("#   split_us  ours: split_cone of the parent cone into the cell and its "
              "sibling (one DD step, both halves)\n");
  std::printf("#   add_us    ours: add_halfspace on a copy of the parent cone (one half)\n");
  std::printf("#   ours_ms   ours: node_cone from scratch (one add_halfspace per constraint)\n");

  struct Sample {
    const PspTree* tree;
    std::int32_t node;
  };
  std::vector<PspTree> trees;
  trees.reserve(static_cast<size_t>(max_n - n_lo + 1) * kSeeds);  // samples point into it
  std::map<int, std::vector<Sample>> at_depth;
  for (int n = n_lo; n <= max_n; ++n)
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      const Scene s = random_scene(n, seed);
      trees.push_back(empty_tree(s, default_window(s)));
      RayEngine e(LeafAnalysisOptions{false, false});
      build_depth_first(trees.back(), e);
      const PspTree& t = trees.back();
      for (int d : depths) {
        std::vector<std::int32_t> nodes;
        for (size_t v = 0; v < t.nodes.size(); ++v)
          if (t.nodes[v].depth == d) nodes.push_back(static_cast<std::int32_t>(v));
        // Evenly spread over the tree (nodes are numbered depth-first).
        const size_t take = std::min(per_tree, nodes.size());
        for (size_t k = 0; k < take; ++k)
          at_depth[d].push_back({&t, nodes[k * nodes.size() / take]});
      }
    }

  std::printf("%5s %5s %5s %6s %9s %9s %9s %9s %9s %9s\n", "depth", "cells", "cons", "rays",
              "cdd_ms", "ppl_ms", "ppl+1_ms", "split_us", "add_us", "ours_ms");
  long checked = 0, ppl_agree = 0, cdd_agree = 0;
  std::vector<std::string> problems;
  for (int d : depths) {
    const auto& samples = at_depth[d];
    if (samples.empty()) {
      std::printf("%5d %5d %5s   (no node at this depth in these trees)\n", d, 0, "-");
      continue;
    }
    std::vector<double> cdd, ppl, ppl1, split, add, scratch, rays;
    for (const Sample& smp : samples) {
      const PspTree& t = *smp.tree;
      const Node& node = t.nodes[static_cast<size_t>(smp.node)];
      const std::int32_t parent = node.parent;
      const std::vector<Vec6<Int>> cs = node_constraints(t, smp.node);
      const std::vector<Vec6<Int>> parent_cs = node_constraints(t, parent);
      const Node& parent_node = t.nodes[static_cast<size_t>(parent)];
      const Vec6<Int>& normal = t.normals[static_cast<size_t>(parent_node.split)];

      cdd.push_back(1e3 * cdd_seconds(cs));
      ppl.push_back(1e3 * ppl_seconds(cs));
      ppl1.push_back(1e3 * ppl_incremental_seconds(parent_cs, cs.back()));
      const Cone<Int> parent_cone = node_cone(t, parent);
      split.push_back(1e6 * seconds_per_call([&] {
        const size_t m = store_mark(parent_cone, 0);
        Cone<Int> a, b;
        split_cone(parent_cone, normal, a, b);
        store_rollback(parent_cone, m, 0);
      }));
      add.push_back(1e6 * seconds_per_call([&] {
        const size_t m = store_mark(parent_cone, 0);
        Cone<Int> c = parent_cone;
        add_halfspace(c, cs.back());
        store_rollback(parent_cone, m, 0);
      }));
      scratch.push_back(1e3 * seconds_per_call([&] { node_cone(t, smp.node); }));

      // The same cone, three ways.
      const Cone<Int> ours = node_cone(t, smp.node);
      rays.push_back(static_cast<double>(test::view_of(ours).rays.size()));
      ++checked;
      const std::string p = ppl_consistency(cs, ours);
      const test::ReferenceCone ref = test::cdd_cone(cs);
      const std::string c = test::compare_cones(ours, ref) + test::compare_facets(ours, ref);
      ppl_agree += p.empty();
      cdd_agree += c.empty();
      if ((!p.empty() || !c.empty()) && problems.size() < 3)
        problems.push_back("node " + std::to_string(smp.node) + " path " +
                           node_path(t, smp.node) + ":\n" + p + c +
                           test::describe_constraints(cs));
    }
    std::printf("%5d %5zu %5d %6.0f %9.3f %9.3f %9.3f %9.1f %9.1f %9.3f\n", d, samples.size(),
                d + 4, median(rays), median(cdd), median(ppl), median(ppl1), median(split),
                median(add), median(scratch));
    std::fflush(stdout);
  }
  std::printf("agreement with ours: PPL %ld/%ld cells (lines, rays mod lineality), cddlib %ld/%ld "
              "(also edges, facets)\n", ppl_agree, checked, cdd_agree, checked);
  for (const auto& p : problems) std::printf("DISAGREEMENT %s", p.c_str());
  std::fflush(stdout);
}

}  // namespace psp::bench
