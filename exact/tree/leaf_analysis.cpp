#include "exact/tree/leaf_analysis.hpp"

#include <chrono>

namespace psp {

const char* to_string(SkeletonDisagreement::Kind k) {
  return k == SkeletonDisagreement::Kind::MissedRealLine ? "real-line-missed-by-skeleton"
                                                         : "boundary-only-incidence";
}

void LeafAnalysis::absorb(const LeafAnalysis& o) {
  emptiness_tests += o.emptiness_tests;
  empty_leaves += o.empty_leaves;
  touching_leaves += o.touching_leaves;
  copositivity_subsets += o.copositivity_subsets;
  rays_on_quadric += o.rays_on_quadric;
  skeleton_tests += o.skeleton_tests;
  skeleton_not_applicable += o.skeleton_not_applicable;
  seconds += o.seconds;
}

template <class T>
EmptinessResult<T> LeafAnalysis::analyse(const Cone<T>& cone, PspTree& tree, std::int32_t node,
                                         bool points) {
  const auto start = std::chrono::steady_clock::now();
  Node& n = tree.nodes[static_cast<size_t>(node)];
  EmptinessResult<T> r;
  if (options.emptiness) {
    for (size_t i = 0; i < cone.ray_count(); ++i)
      if (cone.store->quadric_sign(cone.ray_ids[i]) == 0) {
        ++rays_on_quadric;
        break;
      }
    r = decide_emptiness(cone, points);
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

template EmptinessResult<Int> LeafAnalysis::analyse(const Cone<Int>&, PspTree&, std::int32_t, bool);
template EmptinessResult<double> LeafAnalysis::analyse(const Cone<double>&, PspTree&, std::int32_t, bool);

}  // namespace psp
