// psp_bench: prints measured numbers (it never fails on a slow machine).
//
//   psp_bench [--max-n 10] [--seeds 3] [--backends simplex,cgal]
//
// Section "lp": for random scenes of n = 1..max-n triangles, the median build
// time, leaves and exact LP solves per backend.
#include "bench/bench_util.hpp"
#include "exact/builder.hpp"
#include "exact/lp_cut.hpp"
#include "exact/random_scene.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace psp;
using namespace psp::bench;

namespace {

struct Options {
  int max_n = 10;
  int seeds = 3;
  std::vector<std::string> backends = {"simplex", "cgal"};
};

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
    if (a == "--max-n") o.max_n = std::atoi(value().c_str());
    else if (a == "--seeds") o.seeds = std::atoi(value().c_str());
    else if (a == "--backends") {
      o.backends.clear();
      std::stringstream ss(value());
      std::string b;
      while (std::getline(ss, b, ',')) o.backends.push_back(b);
    } else {
      std::fprintf(stderr, "usage: psp_bench [--max-n N] [--seeds K] [--backends simplex,cgal]\n");
      std::exit(2);
    }
  }
  return o;
}

void lp_section(const Options& o) {
  std::printf("# LP cut test: median over seeds 1..%d of SPEC §7 scenes\n", o.seeds);
  std::printf("%-8s %3s %10s %9s %10s %12s %11s\n", "backend", "n", "build_s", "leaves",
              "lp_solves", "us_per_solve", "nodes");
  for (const auto& name : o.backends) {
    const LpBackend backend = parse_lp_backend(name);
    for (int n = 1; n <= o.max_n; ++n) {
      std::vector<double> secs, per_solve;
      std::vector<long> leaves, solves, nodes;
      for (int seed = 1; seed <= o.seeds; ++seed) {
        RandomSceneOptions ro;
        ro.triangles = n;
        ro.seed = static_cast<std::uint64_t>(seed);
        const Scene s = random_scene(ro);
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

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  lp_section(o);
  return 0;
}
