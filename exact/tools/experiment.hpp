// The paper's experiments (Section 4): per-scene rows, their CSV file with
// resume, per-n means, and the power-law fits s(n) = a n^c.
#pragma once

#include "exact/tools/pipeline.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace psp {

// One scene of the experiment: every column of scenes.csv, by name.
struct SceneRow {
  int n = 0;
  std::uint64_t seed = 0;
  std::map<std::string, double> values;
};

// The columns of scenes.csv after n and seed, in order.
const std::vector<std::string>& scene_columns();

// Builds SPEC §7's scene (n, seed, S), trims it every way, and measures.
// When the 1-skeleton test disagrees somewhere, *scene_off gets the scene and
// *disagreements one JSON line per such leaf (path and reason). threads,
// slots: the build's subtree threads (PipelineOptions); the row is the same.
SceneRow run_scene(int n, std::uint64_t seed, std::int64_t size,
                   std::string* scene_off = nullptr, std::string* disagreements = nullptr,
                   int threads = 1, CpuSlots* slots = nullptr);

// Everything that changes a row of scenes.csv (issue 10). The rows of an
// output directory are only valid for the parameters they were built with, so
// they are written to DIR/params.txt ("key value" lines) and a resume or a
// merge with other values is refused. run_scene's fixed choices (window,
// arithmetic, cut test, leaf analysis, trims) are listed too, so that a
// future option changing one of them changes the text. The psp version is a
// line too: rows of two versions are never mixed (resumed or merged).
struct ExperimentParams {
  std::int64_t size = 65536;
};
std::string params_text(const ExperimentParams& p);
// The first key whose value differs between two params texts (comments
// ignored; a missing key has the value "(none)"); key is "" when they agree.
struct ParamsDifference {
  std::string key, first, second;
};
ParamsDifference params_difference(const std::string& first, const std::string& second);

// scenes.csv: a header, then one line per scene. read_rows drops a torn last
// line (an interrupted run) and throws std::runtime_error on a header from
// another version, naming the file.
std::string csv_header();
std::string csv_line(const SceneRow& row);
std::vector<SceneRow> read_rows(const std::string& path);

// Which scenes (n, seed) a shard i of N runs: every N-th of the full list
// n = min_n..max_n, seed = 1..scenes, starting at index i-1.
std::vector<std::pair<int, std::uint64_t>> shard_scenes(int min_n, int max_n, int scenes,
                                                        int shard, int shards);

struct FitResult {
  std::string trim;
  double a = 0, c = 0;
  int n_from = 0, n_to = 0;
  std::string paper_a, paper_c;  // the paper's values, or ""
};

// Least squares of ln(size) on ln(n) over n_from..n_to (points with size > 0).
bool fit_power_law(const std::vector<std::pair<double, double>>& n_size, int n_from, int n_to,
                   double& a, double& c);

// Writes summary.csv (means and standard deviations per n), fits.csv and
// fits.md into dir. Returns the Markdown table.
std::string write_summary(const std::string& dir, const std::vector<SceneRow>& rows);

}  // namespace psp
