// The adversarial campaign against the checker (issue 10): the solver
// builds a tree and certificate of a scene in one trim, which the checker
// must VERIFY; then structured mutations of both files -- every field of
// every record, child rewiring, node duplication, orphans, record
// reordering, separator swaps, deleted and repeated facts -- are checked
// one by one. The oracle: a VERIFIED mutation must mean what the original
// meant (fuzz/canonical.hpp); one that changes the meaning and is still
// VERIFIED is a failure, written to `out` with its scene, tree and
// certificate. The checker's time per mutation is measured too.
#pragma once

#include "exact/tree/trim.hpp"

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace psp::fuzz {

struct AttackOptions {
  std::uint64_t seed = 1;
  long max_mutations = 10000;
  double seconds = 60;
  int size = 3;                        // polygons per scene (at most)
  long per_tree = 3000;                // mutations of one tree before the next
  double per_tree_seconds = 20;        // ... or this long on it (big trees check slowly)
  std::vector<std::string> families;   // empty: every family (families.hpp)
  std::vector<Trim> trims;             // empty: none, C, G, CG, V, CGV
  std::string out;                     // where failures go (empty: nowhere)
};

struct AttackReport {
  long scenes = 0, trees = 0, unsupported = 0, mutations = 0, rejected = 0;
  long source_headers = 0;  // scenes whose header is a general source (a `source` line), not a window
  long verified_same = 0;  // meaning-preserving mutations (comments, order, ...)
  long failures = 0;       // VERIFIED with another meaning, or an original not VERIFIED
  std::map<std::string, long> by_operator, by_family, by_trim;
  double max_check_seconds = 0;
  std::string slowest;  // family/seed/trim/operator of the slowest check
  double seconds = 0;
  std::vector<std::string> failure_notes;
};

// Stops early (with the report so far) once *stop becomes nonzero, e.g. set
// by a SIGINT handler.
AttackReport run_attack(const AttackOptions& options, std::ostream* progress,
                        const volatile int* stop = nullptr);

// The report as a few lines of text.
void print_report(std::ostream& out, const AttackReport& r);

}  // namespace psp::fuzz
