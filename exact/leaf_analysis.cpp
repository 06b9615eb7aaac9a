#include "exact/leaf_analysis.hpp"

#include <chrono>

namespace psp {

const char* to_string(SkeletonDisagreement::Kind k) {
  return k == SkeletonDisagreement::Kind::MissedRealLine ? "real-line-missed-by-skeleton"
                                                         : "boundary-only-incidence";
}

EmptinessResult<Int> LeafAnalysis::analyse(const Cone<Int>& cone, PspTree& tree,
                                           std::int32_t node) {
  const auto start = std::chrono::steady_clock::now();
  Node& n = tree.nodes[static_cast<size_t>(node)];
  EmptinessResult<Int> r;
  if (options.emptiness) {
    r = decide_emptiness(cone);
    ++emptiness_tests;
    n.emptiness = r.verdict;
    copositivity_subsets += r.subsets;
    if (r.verdict == Emptiness::Empty) {
      ++empty_leaves;
      touching_leaves += r.touches;
    }
  }
  if (options.skeleton) {
    const SkeletonResult s = skeleton_meets_quadric(cone);
    ++skeleton_tests;
    if (!s.applicable) {
      ++skeleton_not_applicable;
    } else if (n.emptiness == Emptiness::NonEmpty && !s.meets) {
      disagreements.push_back({node, SkeletonDisagreement::Kind::MissedRealLine});
    } else if (n.emptiness == Emptiness::Empty && s.meets) {
      disagreements.push_back({node, SkeletonDisagreement::Kind::BoundaryOnly});
    }
  }
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace psp
