// The independent checker of PSP trees and their certificates (issue 4).
//
// It shares with the solver only what the rules allow: the number types,
// the Plücker primitives (exact/core/plucker.hpp, exact/core/window.hpp) and the scene
// parser (exact/core/scene.hpp). Everything else here -- the tree and
// certificate readers, the re-derivation of the tree from SPEC's insertion
// order, the small exact linear algebra, the trims -- is its own code, so
// that a bug of the solver's LP or double description cannot hide.
//
// Formats: docs/tree-format.md, docs/certificate-format.md.
// Rules and their proofs: proofs-notes/certificates.md.
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"

#include <cstdint>
#include <istream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace psp::check {

struct Verdict {
  bool verified = false;
  bool malformed = false;              // an input is not in its format (exit 2)
  std::string message;                 // the verdict line
  std::string answer;                  // check --visible: VISIBLE or HIDDEN, once verified
  std::map<std::string, long> facts;   // facts checked, per kind
  long nodes = 0, leaves = 0, certified_empty_leaves = 0, certified_nonempty_leaves = 0;
  long degenerate_incidences = 0;      // certified empty cells touching the quadric
  bool limit_exceeded = false;         // stopped at --time-limit or out of memory (exit 3)
  bool internal_error = false;         // an unexpected exception: no verdict (exit 4)
  std::int64_t work = 0;               // enumeration steps spent (docs/trust-base.md)
  std::int64_t certificate_bytes = 0;
  double seconds = 0;
  int threads = 1;                     // the threads the check's arithmetic ran on
};

// A tree as read from a PSPTREE file (docs/tree-format.md).
struct TreeFile {
  // The header line: a window, or (format 1.2) a source polygon (header.hpp).
  Source source;
  std::optional<Window> window;
  long lines = 0;
  std::string trim;
  struct Node {
    long split = -1, pos = -1, neg = -1;         // split < 0: a leaf
    std::vector<std::pair<int, int>> stabs;      // (polygon, direction)
    char emptiness = 'u';                        // e, n or u
    bool seen = false;
  };
  std::vector<Node> nodes;
  std::map<long, std::map<long, int>> records;  // node -> line -> side
  bool has_records = false;
  // V and CGV trees (format 1.1): split ids lines..lines+K-1 are separators.
  struct Separator {
    long first = 0, second = 0;
    Rat n[3];  // the plane's normal; its hyperplane is (n, 0, 0, 0) . x = 0
  };
  std::vector<Separator> separators;
  bool visibility() const { return trim == "V" || trim == "CGV"; }
};

// Reads a tree file; throws MalformedFile("NAME:LINE: what") when malformed.
struct MalformedFile : std::runtime_error {
  using std::runtime_error::runtime_error;
};
TreeFile read_tree_file(std::istream& in, const std::string& name);

// Checks the tree (and, when given, the certificate) against the scene.
// Without a certificate only the tree file's own consistency is checked.
// Never throws on bad input: a malformed file is a rejection with a message.
// With time_limit > 0 (seconds) the check stops there, not verified.
// threads > 1 checks the facts' arithmetic on that many threads: the same
// verdict and message as one (checker/fact_pool.hpp).
Verdict check(const Scene& scene, std::istream& tree, const std::string& tree_name,
              std::istream* certificate, const std::string& certificate_name, double time_limit = 0,
              int threads = 1);

}  // namespace psp::check
