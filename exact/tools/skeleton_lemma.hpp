// The paper's 1-skeleton lemma (Section 3.2): "a Plücker polyhedron does not
// meet the Grassmann manifold iff its 1-skeleton does not". It is false; this
// module searches for counterexamples among cones cut out by halfspaces of
// real lines and writes them as cone files the checker verifies
// (docs/cone-format.md, proofs-notes/skeleton-lemma.md).
#pragma once

#include "exact/core/plucker.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace psp {

struct ConeCounterexample {
  std::vector<std::pair<Point3, Point3>> lines;  // the facets' real lines
  std::vector<int> sides;                        // +1: side(x, line) >= 0
  std::pair<Point3, Point3> inside;              // a real line strictly inside
  std::vector<Vec6<Int>> rays;
  std::vector<std::string> edge_reasons;         // why each edge misses the quadric
  long trials = 0;                               // cones tried before this one
};

// Random simplicial cones from six real lines through integer points of
// [-20,20]^3 with random orientations, until one has every ray and edge off
// the quadric and Q of both signs inside. nullopt after max_trials.
std::optional<ConeCounterexample> search_cone_counterexample(std::uint64_t seed, long max_trials);

// The cone file (PSPCONE 1.0), with the reasons as comments.
std::string to_pspcone(const ConeCounterexample& c);

// Why Q(t u + (1-t) v) has no zero on [0, 1], or "" if it has one.
std::string edge_miss_reason(const Vec6<Int>& u, const Vec6<Int>& v);

}  // namespace psp
