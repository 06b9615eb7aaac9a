// Timings of established exact double descriptions beside ours, on the
// cells of real trees: cddlib (GMP rationals) and the Parma Polyhedra Library
// from scratch, PPL's incremental step, and ours (split_cone, node_cone).
//
// Built when PSP_WITH_CDD and PSP_WITH_PPL are on (bench/CMakeLists.txt
// defines PSP_BENCH_REFERENCE_DD then).
#pragma once

#include "exact/polyhedra/cone.hpp"
#include "exact/core/numbers.hpp"
#include "exact/core/plucker.hpp"

#include <string>
#include <vector>

namespace psp::bench {

// Wall seconds of one computation of the cone {x : a . x >= 0} (repeated
// internally when fast, for stable timings).
//   cddlib: dd_DDMatrix2Poly + dd_CopyGenerators (no adjacency).
double cdd_seconds(const std::vector<Vec6<Int>>& constraints);
//   PPL: C_Polyhedron from a Constraint_System, then minimized_generators().
double ppl_seconds(const std::vector<Vec6<Int>>& constraints);
//   PPL's incremental step: add_constraint(new_constraint) to a polyhedron
//   whose constraints and generators are already minimized, then
//   minimized_generators().
double ppl_incremental_seconds(const std::vector<Vec6<Int>>& parent_constraints,
                               const Vec6<Int>& new_constraint);

// PPL's lines and rays (the point skipped) for the constraints.
struct PplCounts {
  int lines = 0, rays = 0, points = 0;
};
PplCounts ppl_counts(const std::vector<Vec6<Int>>& constraints);

// "" when PPL's number of rays and lineality dimension equal ours and its
// rays are ours modulo the lineality space (tests/reference_dd.hpp's
// comparison); otherwise what differs.
std::string ppl_consistency(const std::vector<Vec6<Int>>& constraints, const Cone<Int>& ours);

// The table: for cells at depths 5, 10, ..., 30 of the trees of random scenes
// n = max(2, max_n - 4) .. max_n (seeds 1, 2), the median per cell of cddlib and
// PPL from scratch (ms), PPL's incremental step (ms), our incremental
// split_cone step (us) and our node_cone from scratch (ms); then how many
// cells PPL and cddlib agreed with ours on.
void reference_dd_section(int max_n);

}  // namespace psp::bench
