// psp_bench's "threads" section (issue 13, item 4): a single tree built
// with 1 and with 2 threads, measured side by side (A B A B ...), and the
// sweep of psp experiment (n <= max_n, K scenes each) with scene-level
// jobs alone and with scenes and subtrees sharing the CPUs.
#pragma once

namespace psp::bench {

struct ThreadsBenchOptions {
  int n = 12;          // the single tree's triangles (SPEC §7 scene)
  int seed = 1;
  int repeats = 3;     // pairs of (1 thread, 2 threads) builds
  int sweep_max_n = 10;
  int sweep_scenes = 3;  // K: seeds 1..K per n
  bool sweep = true;
};

void threads_section(const ThreadsBenchOptions& o);

}  // namespace psp::bench
