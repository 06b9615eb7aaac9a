// psp_bench: prints measured numbers (it never fails on a slow machine).
//
//   psp_bench [--sections lp,tree,cut,dd,...] [--min-n 1] [--max-n 10] [--seeds 3]
//             [--first-seed 1] [--backends simplex,cgal] [--out DIR]
//             [--meshes DIR] [--repeats K] [--budget S] [--max-triangles N] ...
//             (the visible/pvs flags: query_options_usage() in bench/query_bench.cpp)
//
//   lp    issue 2: median build time, leaves and LP solves per LP backend
//         (the LP cut test, no leaf analysis).
//   tree  issue 3: median build time with the ray cut test and the full leaf
//         analysis, all trims, DD steps, and peak resident memory per n.
//   cut   the exact cut test per (cell, line): interval filter + exact
//         fallback, exact only, our simplex, CGAL's LP.
//   dd    one incremental double-description step (ours, PPL) and a cell
//         from scratch (ours, cddlib, PPL), by depth.
//   certify  issue 4: build time without and with certificates, the time of
//         the independent checker, certificate size; every tree is checked
//         (all trims CG) and the run stops at the first rejection.
//   modes issue 5: exact, filtered and double side by side per n (SPEC §7)
//         and per scene family: median build time, their ratios, and the
//         float build's error (decisions and trees that differ, audit).
//   error issue 5: the float build's error against the size 2^-k of a
//         perturbation of degenerate scenes, for several tolerances.
//   visible  issue 12: from-region queries (SPEC §8) on real meshes
//         (--meshes DIR: libcgal-demo's; bench/query_bench.sh sets it up) and
//         on cities of 100, 1,000 and 10,000 boxes: answer, median time,
//         occluders after culling, cells, splits (bench/query_bench.hpp).
//   pvs   issue 12: the PVS of a city view cell (100, 1,000 boxes) and of
//         the 200-triangle terrain: time, peak memory, jobs=1 and jobs=2.
//   threads  issue 13, item 4: one n = 12 tree with 1 and 2 threads side
//         by side (A B A B, --repeats pairs, --first-seed), and the sweep
//         n <= --max-n x --seeds scenes with scene jobs and subtree threads
//         (bench/threads_bench.hpp); --no-sweep leaves the sweep out.
//   visible, pvs and threads run only when named; all print the issue's goals.
//   With --out DIR the modes and error tables go to CSV files there and are
//   plotted (scripts/plot_bench.py); so do the visible and pvs tables
//   (scripts/plot_query_bench.py).
#include <unistd.h>

#include "exact/core/atomic_file.hpp"
#include "bench/bench_util.hpp"
#include "bench/query_bench.hpp"
#include "bench/threads_bench.hpp"
#include "checker/checker.hpp"
#include "exact/tree/builder.hpp"
#include "exact/tools/audit.hpp"
#include "exact/tree/tree_io.hpp"
#include "fuzz/differential.hpp"
#include "exact/tree/lp_engine.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/ray_engine.hpp"

#include <cfenv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <vector>

#ifdef PSP_BENCH_REFERENCE_DD
#include "bench/reference_dd_bench.hpp"
#endif

using namespace psp;
using namespace psp::bench;

namespace {

struct Options {
  int min_n = 1;  // the per-n sections start here (to resume or split a long run)
  int max_n = 10;
  int seeds = 3;
  int first_seed = 1;  // the per-n sections use seeds first_seed .. last_seed()
  std::vector<std::string> backends = {"simplex", "cgal"};
  std::set<std::string> sections = {"lp", "tree", "cut", "dd", "certify", "modes", "error"};
  std::string out;  // CSV and plots of modes/error (and visible/pvs)
  QueryBenchOptions query;  // the visible and pvs sections' flags
  ThreadsBenchOptions threads;  // the threads section's (--threads-n, --repeats, --no-sweep)
  int last_seed() const { return first_seed + seeds - 1; }
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string b;
  while (std::getline(ss, b, ',')) out.push_back(b);
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "psp_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--min-n") o.min_n = std::atoi(value().c_str());
    else if (a == "--max-n") o.max_n = std::atoi(value().c_str());
    else if (a == "--first-seed") o.first_seed = std::atoi(value().c_str());
    else if (a == "--seeds") o.seeds = std::atoi(value().c_str());
    else if (a == "--backends") o.backends = split_list(value());
    else if (a == "--out") o.out = value();
    else if (a == "--threads-n") o.threads.n = std::atoi(value().c_str());
    else if (a == "--no-sweep") o.threads.sweep = false;
    else if (a == "--sections") {
      auto v = split_list(value());
      o.sections = std::set<std::string>(v.begin(), v.end());
    } else if (!parse_query_option(a, value, o.query)) {
      std::fprintf(stderr,
                   "usage: psp_bench [--sections lp,tree,cut,dd,certify,modes,error,visible,pvs,threads] [--min-n N] "
                   "[--max-n N] [--seeds K] [--first-seed K] [--backends simplex,cgal] [--out DIR] "
                   "[--threads-n N] [--no-sweep] %s\n",
                   query_options_usage());
      std::exit(2);
    }
  }
  o.query.out = o.out;
  o.threads.seed = o.first_seed;
  o.threads.repeats = o.query.repeats;
  o.threads.sweep_max_n = o.max_n;
  o.threads.sweep_scenes = o.seeds;
  return o;
}

Scene scene(int n, int seed) { return random_scene(n, static_cast<std::uint64_t>(seed)); }

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void lp_section(const Options& o) {
  std::printf("\n# LP cut test (issue 2): median over seeds %d..%d, no leaf analysis\n", o.first_seed, o.last_seed());
  std::printf("%-8s %3s %10s %9s %10s %12s %11s\n", "backend", "n", "build_s", "leaves",
              "lp_solves", "us_per_solve", "nodes");
  for (const auto& name : o.backends) {
    const LpBackend backend = parse_lp_backend(name);
    for (int n = o.min_n; n <= o.max_n; ++n) {
      std::vector<double> secs, per_solve;
      std::vector<long> leaves, solves, nodes;
      for (int seed = o.first_seed; seed <= o.last_seed(); ++seed) {
        const Scene s = scene(n, seed);
        PspTree t = empty_tree(s, default_window(s));
        LpEngine e(backend);
        const BuildTiming tm = build_depth_first(t, e);
        secs.push_back(tm.seconds);
        leaves.push_back(t.stats().leaves);
        nodes.push_back(t.stats().nodes);
        solves.push_back(e.lp_solves);
        per_solve.push_back(1e6 * tm.seconds / static_cast<double>(std::max(1L, e.lp_solves)));
      }
      std::printf("%-8s %3d %10.4f %9ld %10ld %12.1f %11ld\n", name.c_str(), n, median(secs),
                  median(leaves), median(solves), median(per_solve), median(nodes));
      std::fflush(stdout);
    }
  }
}

void tree_section(const Options& o) {
  std::printf("\n# Exact build (issue 3): ray cut test + double description + complete "
              "emptiness + 1-skeleton test,\n# all trims; median over seeds %d..%d; peak RSS "
              "of the process after that n\n", o.first_seed, o.last_seed());
  std::printf("%3s %10s %10s %9s %9s %9s %9s %10s %8s %9s\n", "n", "build_s", "leaf_s", "nodes",
              "cg_nodes", "dd_steps", "us/node", "trim_s", "empty%", "rss_MB");
  for (int n = o.min_n; n <= o.max_n; ++n) {
    std::vector<double> secs, leaf, per_node, trims, empty;
    std::vector<long> nodes, cg, dd;
    for (int seed = o.first_seed; seed <= o.last_seed(); ++seed) {
      const Scene s = scene(n, seed);
      const PipelineResult r = build_tree(s, default_window(s), PipelineOptions{});
      double trim_s = 0;
      long cg_nodes = 0;
      for (Trim m : {Trim::C, Trim::G, Trim::CG}) {
        const TrimResult t = timed_trim(r.tree, m);
        trim_s += t.seconds;
        if (m == Trim::CG) cg_nodes = t.tree.stats().nodes;
      }
      const TreeStats st = r.tree.stats();
      secs.push_back(r.build_seconds);
      leaf.push_back(r.leaves.seconds);
      nodes.push_back(st.nodes);
      cg.push_back(cg_nodes);
      dd.push_back(r.dd_steps);
      per_node.push_back(1e6 * r.build_seconds / static_cast<double>(st.nodes));
      trims.push_back(trim_s);
      empty.push_back(100.0 * static_cast<double>(r.leaves.empty_leaves) / static_cast<double>(st.leaves));
    }
    std::printf("%3d %10.4f %10.4f %9ld %9ld %9ld %9.1f %10.4f %8.1f %9.1f\n", n, median(secs),
                median(leaf), median(nodes), median(cg), median(dd), median(per_node),
                median(trims), median(empty), peak_rss_mb());
    std::fflush(stdout);
  }
}

// Cells from scratch at every k-th node of a tree, with their depth.
struct SampledCell {
  int node, depth;
  Cone<Int> cone;
};
std::vector<SampledCell> sample_cells(const PspTree& t, size_t count) {
  std::vector<SampledCell> out;
  const size_t step = std::max<size_t>(1, t.nodes.size() / count);
  for (size_t v = 0; v < t.nodes.size(); v += step)
    out.push_back({static_cast<int>(v), t.nodes[v].depth, node_cone(t, static_cast<int>(v))});
  return out;
}

void cut_section(const Options& o) {
  const int n = std::min(o.max_n, 8);
  std::printf("\n# Exact cut test per (cell, line), cells sampled from the tree of n=%d seed 1\n", n);
  const Scene s = scene(n, 1);
  PspTree t = empty_tree(s, default_window(s));
  RayEngine e(LeafAnalysisOptions{false, false});
  build_depth_first(t, e);
  const auto cells = sample_cells(t, 300);
  std::vector<Hyperplane<Int>> planes;
  for (const auto& h : t.normals) planes.emplace_back(h);
  auto time_rays = [&]() {
    long tests = 0;
    Stopwatch w;
    for (int rep = 0; rep < 20; ++rep)
      for (const auto& c : cells)
        for (const auto& p : planes) {
          classify(c.cone, p);
          ++tests;
        }
    return 1e6 * w.seconds() / static_cast<double>(tests);
  };
  // The filter is a property of the store: rebuild the cells with it off.
  const double filtered = time_rays();
  std::vector<SampledCell> unfiltered;
  for (const auto& c : cells) {
    Cone<Int> x = whole_space<Int>(std::make_shared<VectorStore<Int>>(false));
    for (const auto& a : node_constraints(t, c.node)) add_halfspace(x, a);
    unfiltered.push_back({c.node, c.depth, x});
  }
  long tests = 0;
  Stopwatch w;
  for (int rep = 0; rep < 20; ++rep)
    for (const auto& c : unfiltered)
      for (const auto& p : planes) {
        classify(c.cone, p);
        ++tests;
      }
  const double exact_only = 1e6 * w.seconds() / static_cast<double>(tests);
  // The LPs on the same (cell, line) pairs, fewer of them.
  auto time_lp = [&](LpBackend b, size_t limit) {
    long calls = 0;
    Stopwatch lw;
    for (size_t i = 0; i < cells.size() && i < limit; ++i) {
      const auto cons = node_constraints(t, cells[i].node);
      for (const auto& h : t.normals) {
        lp_cut_test(cons, h, b);
        ++calls;
      }
    }
    return 1e6 * lw.seconds() / static_cast<double>(calls);
  };
  const double simplex = time_lp(LpBackend::Simplex, 100);
  const double cgal = time_lp(LpBackend::Cgal, 15);
  double rays = 0;
  for (const auto& c : cells) rays += static_cast<double>(c.cone.ray_count());
  std::printf("cells %zu (mean %.1f rays), lines %zu\n", cells.size(), rays / cells.size(),
              planes.size());
  std::printf("%-34s %12s %12s\n", "method", "us/test", "vs filtered");
  std::printf("%-34s %12.3f %12.1f\n", "rays: interval filter + exact", filtered, 1.0);
  std::printf("%-34s %12.3f %12.1f\n", "rays: exact GMP only", exact_only, exact_only / filtered);
  std::printf("%-34s %12.3f %12.1f\n", "LP: our exact simplex (2 LPs)", simplex, simplex / filtered);
  std::printf("%-34s %12.3f %12.1f\n", "LP: CGAL exact, Bland (2 LPs)", cgal, cgal / filtered);
  std::fflush(stdout);
}

void dd_section(const Options& o) {
  std::printf("\n# One incremental double-description step (a split: both halves), ours\n");
  std::printf("%6s %8s %12s %12s\n", "depth", "cells", "us/split", "rays/cell");
  std::map<int, std::vector<double>> per_depth;
  std::map<int, std::vector<double>> rays_at;
  for (int n = std::max(1, o.max_n - 4); n <= o.max_n; ++n) {
    const Scene s = scene(n, 1);
    PspTree t = empty_tree(s, default_window(s));
    RayEngine e(LeafAnalysisOptions{false, false});
    build_depth_first(t, e);
    for (const auto& c : sample_cells(t, 200)) {
      const Node& node = t.nodes[static_cast<size_t>(c.node)];
      if (node.is_leaf()) continue;
      const Hyperplane<Int> h(t.normals[static_cast<size_t>(node.split)]);
      const int reps = 50;
      Stopwatch w;
      for (int r = 0; r < reps; ++r) {
        const size_t m = c.cone.store->mark();
        Cone<Int> a, b;
        split_cone(c.cone, h, a, b);
        c.cone.store->rollback(m);
      }
      const int bucket = std::min(30, (c.depth / 5) * 5);
      per_depth[bucket].push_back(1e6 * w.seconds() / reps);
      rays_at[bucket].push_back(static_cast<double>(c.cone.ray_count()));
    }
  }
  for (const auto& [d, v] : per_depth)
    std::printf("%6d %8zu %12.2f %12.1f\n", d, v.size(), median(v), median(rays_at[d]));
#ifdef PSP_BENCH_REFERENCE_DD
  reference_dd_section(o.max_n);
#else
  std::printf("(cddlib/PPL timings: build with PSP_WITH_CDD and PSP_WITH_PPL)\n");
#endif
}

void certify_section(const Options& o) {
  std::printf("\n# Certificates (issue 4): median over seeds %d..%d; every tree checked in trim CG\n", o.first_seed,
              o.last_seed());
  std::printf("%3s %10s %10s %7s %10s %7s %10s %9s %8s\n", "n", "build_s", "certify_s", "ratio",
              "check_s", "ratio", "cert_MB", "empty%", "checked");
  // One file per process, so two shards of a long run can share /tmp.
  const std::string file = "/tmp/psp_bench_certificate." + std::to_string(getpid()) + ".pspcert";
  for (int n = o.min_n; n <= o.max_n; ++n) {
    std::vector<double> plain, certified, checked, mb, ratio_b, ratio_c, empty_share;
    int verified = 0;
    for (int seed = o.first_seed; seed <= o.last_seed(); ++seed) {
      const Scene s = scene(n, seed);
      const Window w = default_window(s);
      PipelineOptions po;
      po.leaves.skeleton = false;
      const PipelineResult a = build_tree(s, w, po);
      std::ofstream out(file, std::ios::trunc);
      po.certificate = &out;
      Stopwatch cw;
      const PipelineResult b = build_tree(s, w, po);
      out.close();
      const double cert_s = cw.seconds();
      std::ifstream cert(file);
      std::istringstream tree(tree_text(trim(b.tree, Trim::CG), Trim::CG, false));
      const check::Verdict v = check::check(s, tree, "tree", &cert, file);
      if (!v.verified) {
        std::printf("n=%d seed=%d: %s\n", n, seed, v.message.c_str());
        std::exit(1);
      }
      ++verified;
      plain.push_back(a.build_seconds);
      certified.push_back(cert_s);
      checked.push_back(v.seconds);
      ratio_b.push_back(cert_s / std::max(1e-9, a.build_seconds));
      ratio_c.push_back(v.seconds / std::max(1e-9, a.build_seconds));
      std::ifstream sz(file, std::ios::ate | std::ios::binary);
      mb.push_back(static_cast<double>(sz.tellg()) / 1e6);
      // One row per verified tree on stderr, so split runs can be pooled.
      std::fprintf(stderr, "certified n=%d seed=%d build_s=%.4f certify_s=%.4f check_s=%.4f cert_MB=%.2f\n", n, seed,
                   a.build_seconds, cert_s, v.seconds, mb.back());
      empty_share.push_back(100.0 * static_cast<double>(v.certified_empty_leaves) / static_cast<double>(v.leaves));
    }
    std::printf("%3d %10.4f %10.4f %7.2f %10.4f %7.2f %10.2f %9.1f %8d\n", n, median(plain), median(certified),
                median(ratio_b), median(checked), median(ratio_c), median(mb), median(empty_share), verified);
    std::fflush(stdout);
  }
  std::remove(file.c_str());
}

// The float tree against the exact one: decisions lost, tree differs, audit.
struct FloatError {
  long decisions = 0, wrong = 0;
  bool differs = false, audit_passes = true, threw = false;
};
FloatError float_error(const Scene& s, const Window& w, const PipelineResult& exact, double tol,
                       double* seconds) {
  FloatError e;
  PipelineOptions po;
  po.arith = ArithMode::Double;
  po.tolerance = tol;
  po.leaves.skeleton = false;
  try {
    const PipelineResult f = build_tree(s, w, po);
    if (seconds) *seconds = f.build_seconds;
    e.differs = !first_difference(exact.tree, f.tree).empty();
    // decisions: reuse the fuzzer's comparison through run-free helpers
    std::istringstream in(tree_text(f.tree, Trim::None));
    const AuditReport a = audit_tree(s, check::read_tree_file(in, "float"));
    e.audit_passes = a.issues.empty();
    std::function<long(int)> below = [&](int v) -> long {
      const Node& n = exact.tree.nodes[static_cast<size_t>(v)];
      return static_cast<long>(n.records.size()) + (n.is_leaf() ? 0 : 1 + below(n.child[0]) + below(n.child[1]));
    };
    std::function<void(int, int)> walk = [&](int x, int y) {
      const Node& a1 = exact.tree.nodes[static_cast<size_t>(x)];
      const Node& b1 = f.tree.nodes[static_cast<size_t>(y)];
      std::map<int, Side> theirs;
      for (const auto& r : b1.records) theirs[r.line] = r.side;
      for (const auto& r : a1.records) {
        ++e.decisions;
        auto it = theirs.find(r.line);
        e.wrong += it == theirs.end() || it->second != r.side;
      }
      if (a1.is_leaf()) return;
      ++e.decisions;
      if (b1.is_leaf() || b1.split != a1.split) {
        const long lost = below(a1.child[0]) + below(a1.child[1]);
        e.decisions += lost;
        e.wrong += lost + 1;
        return;
      }
      walk(a1.child[0], b1.child[0]);
      walk(a1.child[1], b1.child[1]);
    };
    walk(0, 0);
  } catch (const std::exception&) {
    e.threw = e.differs = true;
    e.audit_passes = false;
    e.decisions = e.wrong = 1;
  }
  return e;
}

PipelineResult build_mode(const Scene& s, const Window& w, ArithMode m) {
  PipelineOptions po;
  po.arith = m;
  po.leaves.skeleton = false;
  return build_tree(s, w, po);
}

std::FILE* open_csv(const Options& o, const std::string& name, const char* header) {
  if (o.out.empty()) return nullptr;
  make_directories(o.out);
  std::FILE* f = std::fopen((o.out + "/" + name).c_str(), "w");
  if (f) std::fprintf(f, "%s\n", header);
  return f;
}

void modes_section(const Options& o) {
  std::printf("\n# Arithmetic modes side by side (issue 5), SPEC §7 scenes, median over seeds %d..%d\n"
              "# (build with the complete emptiness test, no 1-skeleton test; float tolerance 1e-9)\n",
              o.first_seed, o.last_seed());
  std::printf("# fallbk: operations of the filtered builds that overflowed the fixed-width integers\n"
              "# and ran in GMP, summed over the seeds (proofs-notes/bit-bounds.md)\n");
  std::printf("%3s %10s %11s %10s %9s %9s %10s %9s %9s %8s %8s\n", "n", "exact_s", "filtered_s", "double_s",
              "filt/dbl", "exact/dbl", "exact/filt", "dec_err%", "trees%", "audit%", "fallbk");
  std::FILE* csv = open_csv(o, "modes.csv",
                            "n,exact_s,filtered_s,double_s,filtered_over_double,exact_over_double,"
                            "exact_over_filtered,decision_error,tree_error,audit_pass,fixed_width_fallbacks");
  for (int n = o.min_n; n <= o.max_n; ++n) {
    std::vector<double> te, tf, td, r1, r2, r3, dec;
    double trees = 0, audits = 0;
    long fallbacks = 0;
    for (int seed = o.first_seed; seed <= o.last_seed(); ++seed) {
      const Scene s = scene(n, seed);
      const Window w = default_window(s);
      const PipelineResult e = build_mode(s, w, ArithMode::Exact);
      const PipelineResult f = build_mode(s, w, ArithMode::Filtered);
      fallbacks += f.signs.fixed_width_fallbacks;
      double dsec = 0;
      const FloatError fe = float_error(s, w, f, 1e-9, &dsec);
      te.push_back(e.build_seconds);
      tf.push_back(f.build_seconds);
      td.push_back(dsec);
      r1.push_back(f.build_seconds / std::max(dsec, 1e-9));
      r2.push_back(e.build_seconds / std::max(dsec, 1e-9));
      r3.push_back(e.build_seconds / std::max(f.build_seconds, 1e-9));
      dec.push_back(100.0 * static_cast<double>(fe.wrong) / static_cast<double>(std::max(1L, fe.decisions)));
      trees += fe.differs;
      audits += fe.audit_passes;
    }
    const double k = o.seeds;
    std::printf("%3d %10.4f %11.4f %10.4f %9.2f %9.2f %10.2f %9.4f %9.1f %8.1f %8ld\n", n, median(te),
                median(tf), median(td), median(r1), median(r2), median(r3), median(dec), 100 * trees / k,
                100 * audits / k, fallbacks);
    if (csv)
      std::fprintf(csv, "%d,%g,%g,%g,%g,%g,%g,%g,%g,%g,%ld\n", n, median(te), median(tf), median(td), median(r1),
                   median(r2), median(r3), median(dec) / 100, trees / k, audits / k, fallbacks);
    std::fflush(stdout);
  }
  if (csv) std::fclose(csv);
  std::printf("\n# Per scene family (3 triangles, seeds 1..%d)\n", std::max(o.seeds, 5));
  std::printf("%-10s %10s %11s %10s %9s %9s %9s %8s\n", "family", "exact_s", "filtered_s", "double_s",
              "filt/dbl", "dec_err%", "trees%", "audit%");
  std::FILE* fam = open_csv(o, "families.csv",
                            "family,exact_s,filtered_s,double_s,filtered_over_double,decision_error,tree_error,audit_pass");
  for (const auto& family : fuzz::family_names()) {
    std::vector<double> te, tf, td, r1, dec;
    double trees = 0, audits = 0, count = 0;
    for (int seed = 1; seed <= std::max(o.seeds, 5); ++seed) {
      const fuzz::FuzzScene fs = fuzz::make_scene(family, static_cast<std::uint64_t>(seed), 3);
      if (fs.scene.polygons.empty()) continue;
      const PipelineResult e = build_mode(fs.scene, fs.window, ArithMode::Exact);
      const PipelineResult f = build_mode(fs.scene, fs.window, ArithMode::Filtered);
      double dsec = 0;
      const FloatError fe = float_error(fs.scene, fs.window, f, 1e-9, &dsec);
      te.push_back(e.build_seconds);
      tf.push_back(f.build_seconds);
      td.push_back(dsec);
      r1.push_back(f.build_seconds / std::max(dsec, 1e-9));
      dec.push_back(100.0 * static_cast<double>(fe.wrong) / static_cast<double>(std::max(1L, fe.decisions)));
      trees += fe.differs;
      audits += fe.audit_passes;
      ++count;
    }
    if (count == 0) continue;
    std::printf("%-10s %10.5f %11.5f %10.5f %9.2f %9.3f %9.1f %8.1f\n", family.c_str(), median(te), median(tf),
                median(td), median(r1), median(dec), 100 * trees / count, 100 * audits / count);
    if (fam)
      std::fprintf(fam, "%s,%g,%g,%g,%g,%g,%g,%g\n", family.c_str(), median(te), median(tf), median(td),
                   median(r1), median(dec) / 100, trees / count, audits / count);
    std::fflush(stdout);
  }
  if (fam) std::fclose(fam);
}

void error_section(const Options& o) {
  const int scenes = std::max(o.seeds, 8);
  std::printf("\n# Float error against perturbation size 2^-k of degenerate scenes (%d scenes each)\n", scenes);
  std::printf("%4s %10s %12s %10s %8s\n", "k", "tolerance", "dec_err%", "trees%", "audit%");
  std::FILE* csv = open_csv(o, "perturbation.csv", "k,tolerance,decision_error,tree_error,audit_pass");
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    for (int k = 4; k <= 52; k += 6) {
      double dec = 0, trees = 0, audits = 0, count = 0;
      for (int seed = 1; seed <= scenes; ++seed) {
        const fuzz::FuzzScene fs = fuzz::near_degenerate(static_cast<std::uint64_t>(seed), k, 3);
        if (fs.scene.polygons.empty()) continue;
        const PipelineResult f = build_mode(fs.scene, fs.window, ArithMode::Filtered);
        const FloatError fe = float_error(fs.scene, fs.window, f, tol, nullptr);
        dec += static_cast<double>(fe.wrong) / static_cast<double>(std::max(1L, fe.decisions));
        trees += fe.differs;
        audits += fe.audit_passes;
        ++count;
      }
      std::printf("%4d %10.0e %12.4f %10.1f %8.1f\n", k, tol, 100 * dec / count, 100 * trees / count,
                  100 * audits / count);
      if (csv) std::fprintf(csv, "%d,%g,%g,%g,%g\n", k, tol, dec / count, trees / count, audits / count);
      std::fflush(stdout);
    }
  }
  if (csv) std::fclose(csv);
}

}  // namespace

int main(int argc, char** argv) {
  // The PPL library (linked for the dd section's reference timings) leaves
  // the FPU rounding upwards after its static initialisation; the float
  // build must run with IEEE's default. PPL calls set their own mode.
  std::fesetround(FE_TONEAREST);
  const Options o = parse(argc, argv);
  if (o.sections.count("lp")) lp_section(o);
  if (o.sections.count("tree")) tree_section(o);
  if (o.sections.count("cut")) cut_section(o);
  if (o.sections.count("dd")) dd_section(o);
  if (o.sections.count("certify")) certify_section(o);
  if (o.sections.count("modes")) modes_section(o);
  if (o.sections.count("error")) error_section(o);
  if (o.sections.count("visible")) visible_section(o.query);
  if (o.sections.count("pvs")) pvs_section(o.query);
  if (o.sections.count("threads")) threads_section(o.threads);
  if (o.sections.count("visible") || o.sections.count("pvs")) query_bench_finish(o.query);
  if (!o.out.empty() && (o.sections.count("modes") || o.sections.count("error"))) {
    const std::string cmd = "/usr/bin/python3 '" PSP_SOURCE_DIR "/scripts/plot_bench.py' '" + o.out + "'";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "psp_bench: plotting failed: %s\n", cmd.c_str());
  }
  return 0;
}
