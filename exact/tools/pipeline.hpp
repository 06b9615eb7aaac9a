// One call that builds a scene's tree with the chosen cut test and leaf
// analysis, shared by the command line, the experiments and the benchmark.
#pragma once

#include "exact/tree/builder.hpp"
#include "exact/certify/certify.hpp"
#include "exact/tree/leaf_analysis.hpp"
#include "exact/tree/lp_engine.hpp"
#include "exact/tree/trim.hpp"
#include "exact/tree/visibility.hpp"

#include <string>

namespace psp {

enum class CutMethod { Rays, Lp };
CutMethod parse_cut_method(const std::string& name);  // rays | lp
std::string to_string(CutMethod m);

// exact: GMP only; filtered: exact, each sign first decided in floating point
// with a proven error bound (the default); double: the float build.
enum class ArithMode { Exact, Filtered, Double };
// THE table of arithmetic modes (psp tables, --arith, docs/tables.md). A new
// number type is a row here and an instantiation in pipeline.cpp.
struct ArithInfo {
  ArithMode mode;
  const char* name;
  bool exact;           // every sign decided exactly
  const char* summary;
};
inline constexpr ArithInfo kArithModes[] = {
    {ArithMode::Filtered, "filtered", true,
     "exact: each sign first decided in floating point with a proven error bound, GMP when undecided (default)"},
    {ArithMode::Exact, "exact", true, "exact: GMP integers and rationals for every operation"},
    {ArithMode::Double, "double", false, "the float build: doubles with a sign tolerance (--eps); may be wrong"},
};
ArithMode parse_arith(const std::string& name);  // a name of kArithModes
std::string to_string(ArithMode m);

struct PipelineOptions {
  CutMethod cut = CutMethod::Rays;
  ArithMode arith = ArithMode::Filtered;
  double tolerance = 1e-9;  // double only: sign tolerance on unit-scaled vectors
  bool lazy_leaves = true;  // skip the cells of unanalysed leaves
  LpBackend lp = LpBackend::Simplex;  // when cut == Lp
  bool witness_reuse = true;          // when cut == Lp
  LeafAnalysisOptions leaves;         // emptiness (needed by G) and skeleton test
  BuildProgress progress;
  BuildBudget budget;  // --max-nodes, --time-limit: BuildLimitExceeded when exceeded
  // Subtrees on this many threads (--threads; 1: serial). The same tree,
  // files and counts for every number; a certified build is serial.
  int threads = 1;
  CpuSlots* slots = nullptr;  // shared with other builds (psp experiment)
  std::ostream* certificate = nullptr;  // when set (cut == Rays): write the certificate
  bool certificate_open = false;  // leave out its "end": a visibility section follows (timed_trim)
};

struct PipelineResult {
  PspTree tree;  // untrimmed
  double build_seconds = 0;
  long cut_tests = 0, lp_calls = 0, dd_steps = 0, cuts_decided_by_witnesses = 0;
  long skipped_splits = 0;
  int threads = 1;      // the threads the build ran on
  long hand_overs = 0;  // subtrees it gave to another thread
  SignCounters signs;  // how the dot-product signs were decided
  LeafAnalysis leaves;
  CertificateStats certificate;
};

// The tree of the scene behind the source (SPEC §8's header; a window is
// its source_of(), the same tree and files).
PipelineResult build_tree(const Scene& scene, const Source& source, const PipelineOptions& o);
PipelineResult build_tree(const Scene& scene, const Window& window, const PipelineOptions& o);

struct TrimResult {
  PspTree tree;
  double seconds = 0;
  VisibilityStats visibility;  // V and CGV
};
// With `certificate` (V and CGV only, after a build with certificate_open):
// writes the visibility section and the certificate's "end".
TrimResult timed_trim(const PspTree& tree, Trim mode, std::ostream* certificate = nullptr,
                      CertificateStats* stats = nullptr);

}  // namespace psp
