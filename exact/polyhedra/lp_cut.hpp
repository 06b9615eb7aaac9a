// The cut test of SPEC §4 by linear programming (the paper's method).
//
// "H_e cuts R" iff h_e takes both strict signs on R. We ask two Farkas
// questions: is h <= 0 on R? is h >= 0 on R? Each is answered either by
// multipliers (a certificate that R lies on one side) or by a point of R on
// the other strict side (a witness). Two witnesses of opposite signs prove
// the cut.
#pragma once

#include "exact/core/side.hpp"
#include "exact/polyhedra/simplex.hpp"

#include <string>
#include <vector>

namespace psp {

enum class LpBackend { Simplex, Cgal };

LpBackend parse_lp_backend(const std::string& name);  // "simplex" | "cgal"
std::string to_string(LpBackend b);

// Is h <= 0 on {a_i . x >= 0}? (CGAL's exact LP with Bland pricing.)
// Defined in lp_cgal.cpp; returns a witness point when not.
bool cgal_nonpositive(const std::vector<Vec6<Int>>& a, const Vec6<Int>& h);

struct CutQuery {
  Side side = Side::Cut;
  int lp_solves = 0;
};

// known_sign: +1 if a point of the cone with h > 0 is already known (so
// "h <= 0 on the cone" is false without asking), -1 for h < 0, 0 if none.
// New witnesses found on the way are appended to *witnesses when given.
CutQuery lp_cut_test(const std::vector<Vec6<Int>>& constraints, const Vec6<Int>& h,
                     LpBackend backend, int known_sign = 0,
                     std::vector<Vec6<Int>>* witnesses = nullptr);

}  // namespace psp
