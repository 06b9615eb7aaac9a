#include "bench/threads_bench.hpp"

#include "bench/bench_util.hpp"
#include "exact/core/cpus.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tools/experiment.hpp"
#include "exact/tools/pipeline.hpp"

#include <algorithm>
#include <ctime>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace psp::bench {

namespace {

// The 1-, 5- and 15-minute load averages: the machine is shared, and the
// ratios mean little when other work runs.
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// The CPU seconds of the whole process (every thread) so far.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A control for the machine: two units of a perfectly parallel busy loop,
// on one thread one after the other, then on two threads at once. The ratio
// of the times is the best speed-up two threads can get right now (2 on
// two idle CPUs; near 1 when other work saturates them).
double control_ratio() {
  auto unit = [] {
    volatile unsigned long x = 0;
    for (unsigned long i = 0; i < 400000000UL; ++i) x = x + i;
  };
  const Stopwatch serial;
  unit();
  unit();
  const double one = serial.seconds();
  const Stopwatch parallel;
  std::thread other(unit);
  unit();
  other.join();
  return one / std::max(parallel.seconds(), 1e-9);
}

// The experiment's sweep as psp experiment runs it: `jobs` scene workers,
// every build with up to `threads` threads, all sharing `cpus` slots.
double sweep_seconds(int max_n, int scenes, int jobs, int threads, int cpus) {
  std::vector<std::pair<int, int>> todo;
  for (int n = 1; n <= max_n; ++n)
    for (int s = 1; s <= scenes; ++s) todo.emplace_back(n, s);
  std::reverse(todo.begin(), todo.end());  // the largest first: the tail is the small ones
  CpuSlots slots(cpus);
  std::atomic<size_t> next{0};
  const Stopwatch clock;
  auto worker = [&] {
    for (size_t i; (i = next++) < todo.size();) {
      slots.take();
      run_scene(todo[i].first, static_cast<std::uint64_t>(todo[i].second), 65536, nullptr, nullptr, threads,
                &slots);
      slots.give();
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return clock.seconds();
}

}  // namespace

void threads_section(const ThreadsBenchOptions& o) {
  const int cpus = available_cpus();
  std::printf("\n# Parallel subtrees (issue 13, item 4): %d CPUs for this process; load average %s at the start\n",
              cpus, load_average().c_str());
  std::printf("# one SPEC §7 tree n = %d, seed %d, full leaf analysis, built %d times with 1 and 2 threads\n"
              "# alternately (A B A B ...); medians, and the median of the pairwise ratios. Goal: >= 1.8.\n",
              o.n, o.seed, o.repeats);
  const Scene s = random_scene(o.n, static_cast<std::uint64_t>(o.seed));
  const Window w = default_window(s);
  std::vector<double> one, two, ratio, cpu_one, cpu_two, control;
  long nodes = 0, hand_overs = 0;
  for (int r = 0; r < o.repeats; ++r) {
    PipelineOptions p;
    p.threads = 1;
    const double c0 = cpu_seconds();
    const PipelineResult a = build_tree(s, w, p);
    const double c1 = cpu_seconds();
    p.threads = 2;
    const PipelineResult b = build_tree(s, w, p);
    const double c2 = cpu_seconds();
    control.push_back(control_ratio());
    cpu_one.push_back(c1 - c0);
    cpu_two.push_back(c2 - c1);
    if (first_difference(a.tree, b.tree) != "") std::printf("# ERROR: the trees differ\n");
    one.push_back(a.build_seconds);
    two.push_back(b.build_seconds);
    ratio.push_back(a.build_seconds / std::max(b.build_seconds, 1e-9));
    nodes = a.tree.stats().nodes;
    hand_overs = b.hand_overs;
    std::printf("#   pair %d: %.3f s, %.3f s wall; %.3f s, %.3f s CPU (%ld subtrees handed over); "
                "control %.2f\n",
                r + 1, a.build_seconds, b.build_seconds, c1 - c0, c2 - c1, b.hand_overs, control.back());
  }
  // cpu_2/cpu_1: the parallel build's overhead in CPU time (copies of
  // cells, forks, waiting), which the load of other work does not change
  // much; 2 / that ratio bounds the speed-up on two idle CPUs.
  // control: control_ratio(), measured beside each pair (the machine's
  // best two-thread speed-up at that moment).
  std::printf("%3s %9s %12s %12s %10s %11s %10s %10s\n", "n", "nodes", "1_thread_s", "2_threads_s", "ratio",
              "hand_overs", "cpu2/cpu1", "control");
  std::printf("%3d %9ld %12.3f %12.3f %10.2f %11ld %10.3f %10.2f\n", o.n, nodes, median(one), median(two),
              median(ratio), hand_overs, median(cpu_two) / std::max(median(cpu_one), 1e-9), median(control));
  if (o.sweep) {
    std::printf("\n# the sweep of psp experiment, n = 1..%d x %d scenes (build and every trim, as a row of\n"
                "# scenes.csv), largest first: seconds with jobs x threads; with threads > 1 a build takes\n"
                "# the CPUs no scene uses (psp experiment's rule, docs/parallel.md)\n",
                o.sweep_max_n, o.sweep_scenes);
    std::printf("%-24s %10s %14s\n", "configuration", "seconds", "x100/K_min");
    struct Config {
      const char* name;
      int jobs, threads;
    };
    const Config configs[] = {{"jobs 1, threads 1", 1, 1},
                              {"jobs CPUs, threads 1", cpus, 1},
                              {"jobs CPUs, threads CPUs", cpus, cpus}};
    for (const auto& c : configs) {
      const double sec = sweep_seconds(o.sweep_max_n, o.sweep_scenes, c.jobs, c.threads, cpus);
      std::printf("%-24s %10.2f %14.2f\n", c.name, sec, sec * 100.0 / o.sweep_scenes / 60.0);
    }
  }
  std::printf("# load average %s at the end\n", load_average().c_str());
}

}  // namespace psp::bench
