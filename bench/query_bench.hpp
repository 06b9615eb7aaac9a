// psp_bench's from-region sections (SPEC §8, issue 12 item 7):
//
//   visible  per query: real meshes (libcgal-demo's, --meshes DIR) between a
//            small source square and a target (a square added behind the
//            mesh, or a face of the mesh), and the street-level queries of
//            cities of 100, 1,000 and 10,000 boxes: answer, median time,
//            occluders after culling, occluders in play, cells, splits,
//            culling and search time.
//   pvs      the PVS of one street-level view cell of the 100- and
//            1,000-box cities and of the 200-triangle terrain's source
//            (every face): time, peak resident memory, VISIBLE/HIDDEN,
//            with jobs=1 and jobs=2 side by side.
//
// Both print the goals next to the measured medians (met or
// missed); they never fail. Each query runs in a child process (fork) so
// that a per-query time budget can stop it and its peak resident memory is
// its own (wait4); a query over the budget is reported as TIMEOUT.
// With --out DIR: visible.csv, pvs.csv, goals_visible.csv, goals_pvs.csv
// (a section run alone leaves the other's files), then
// scripts/plot_query_bench.py writes the plots and results.md there.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace psp::bench {

struct QueryBenchOptions {
  std::string meshes;  // a folder with the meshes' OFF files (empty: procedural scenes only)
  std::vector<std::string> mesh_names = {"elephant", "cow", "ChineseDragon-10kv", "armadillo", "bunny00"};
  long max_triangles = 100000;  // meshes with more triangles are skipped (said so)
  int repeats = 3;              // per query: the median of this many runs (fewer when slow)
  double budget = 10;           // seconds: a query (all its repeats) is stopped past this
  double pvs_budget = 300;      // seconds: one PVS run is stopped past this
  std::vector<int> city_sizes = {100, 1000, 10000};
  int city_cells = 3;                           // view cells (queries) per city in the visible section
  std::vector<int> pvs_cities = {100, 1000};    // cities whose view cell's PVS is measured
  std::vector<int> jobs = {1, 2};               // the PVS runs side by side
  bool mesh_faces = true;                       // mesh faces as targets too
  std::string out;                              // CSV and plots (empty: none)
};

// Takes a query-section flag of psp_bench's command line ("--meshes", ...):
// true when `flag` is one (its value read through `value`).
bool parse_query_option(const std::string& flag, const std::function<std::string()>& value,
                        QueryBenchOptions& options);
// The usage text of those flags.
const char* query_options_usage();

void visible_section(const QueryBenchOptions& options);
void pvs_section(const QueryBenchOptions& options);
// scripts/plot_query_bench.py on --out DIR (nothing without --out).
void query_bench_finish(const QueryBenchOptions& options);

}  // namespace psp::bench
