// What the engines compute at each leaf: the complete emptiness test (for G
// trimming) and the paper's 1-skeleton test, and where the two disagree.
#pragma once

#include "exact/polyhedra/cone.hpp"
#include "exact/polyhedra/grassmann.hpp"
#include "exact/tree/tree.hpp"

#include <vector>

namespace psp {

// A leaf where the paper's 1-skeleton test and the complete test disagree.
struct SkeletonDisagreement {
  std::int32_t node;
  enum class Kind {
    MissedRealLine,  // a real line inside that no ray or edge touches
    BoundaryOnly,    // the skeleton touches the quadric, the open cell has no real line
  } kind;
};

const char* to_string(SkeletonDisagreement::Kind k);

// What to compute at each leaf.
struct LeafAnalysisOptions {
  bool emptiness = true;  // the complete test (needed by G trimming)
  // The paper's 1-skeleton test, for comparison only (a census of its
  // claim, never part of an answer): off unless asked (issue 13).
  bool skeleton = false;
};

// Counts and findings of the leaf analysis, shared by the engines.
struct LeafAnalysis {
  LeafAnalysisOptions options;
  long emptiness_tests = 0, empty_leaves = 0, touching_leaves = 0, copositivity_subsets = 0;
  long rays_on_quadric = 0;  // leaves with a ray on the quadric (a degenerate incidence)
  long skeleton_tests = 0, skeleton_not_applicable = 0;
  std::vector<SkeletonDisagreement> disagreements;
  double seconds = 0;

  // Adds another analysis's counts and seconds (a task of the parallel
  // build); its disagreements, numbered by its own nodes, are the caller's.
  void absorb(const LeafAnalysis& other);

  // Returns the complete test's answer (verdict Unknown when not run).
  // points = false: the caller reads only the verdicts, so the witness
  // points may be left unset (decide_emptiness). Instantiated for Int
  // (exact) and double (the float build).
  template <class T>
  EmptinessResult<T> analyse(const Cone<T>& cone, PspTree& tree, std::int32_t node, bool points = true);
};

}  // namespace psp
