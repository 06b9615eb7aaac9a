// `psp audit`: a tree that comes without certificates -- typically from a
// faster, floating-point implementation -- against the exact tree.
#pragma once

#include "checker/checker.hpp"
#include "exact/tree/tree.hpp"

#include <string>
#include <vector>

namespace psp {

struct AuditIssue {
  long node;           // the file's node id
  std::string path;    // '+'/'-' from the root
  std::string kind;    // split-does-not-cut | missing-split | split-differs | wrong-label | wrong-emptiness
  std::string detail;  // what differs
  std::string proof;   // the exact reason: Farkas multipliers or witness points
};

struct AuditReport {
  std::vector<AuditIssue> issues;
  long nodes_compared = 0;
  double seconds = 0;
};

// Builds the exact tree of the scene in the file's header, trims it as the
// file says, and compares node by node, top down (below a wrong split the
// subtrees are not compared further).
AuditReport audit_tree(const Scene& scene, const check::TreeFile& file);

}  // namespace psp
