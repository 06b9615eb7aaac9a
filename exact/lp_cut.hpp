// The cut test of SPEC §4 by linear programming (the paper's method).
//
// "H_e cuts R" iff h_e takes both strict signs on R. We ask two Farkas
// questions: is h <= 0 on R? is h >= 0 on R? Each is answered either by
// multipliers (a certificate that R lies on one side) or by a point of R on
// the other strict side (a witness). Two witnesses of opposite signs prove
// the cut.
#pragma once

#include "exact/leaf_analysis.hpp"
#include "exact/simplex.hpp"
#include "exact/tree.hpp"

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

// The engine of builder.hpp whose cells are H-representations: the four
// header halfspaces and the halfspaces on the path, every one kept.
//
// With witness reuse on, a cell also keeps the points of it that earlier LPs
// returned (a child inherits those of its parent that lie on its side). When
// the known points already show both strict signs of h, the cut is proven
// without an LP; when they show one sign, only the other LP is solved.
// The decision is the same either way (proofs-notes/witness-reuse.md).
class LpEngine {
 public:
  struct Cell {
    std::vector<Vec6<Int>> constraints;
    std::vector<Vec6<Int>> points;  // known points of the cell
  };
  explicit LpEngine(LpBackend backend, bool reuse_witnesses = true,
                    LeafAnalysisOptions leaf_options = {false, false})
      : backend_(backend), reuse_(reuse_witnesses) {
    leaves.options = leaf_options;
  }

  Cell root(const PspTree& t);
  Side decide(Cell& cell, int line);
  void split(const Cell& parent, int line, Cell& positive, Cell& negative) const;
  // The leaf's cone by double description from its constraints, when the
  // leaf analysis needs it (the paper's way: LP while building, cdd at leaves).
  void at_leaf(Cell& cell, PspTree& tree, int node);
  void begin_node(int) {}
  void end_node(Cell&, PspTree&, int) {}
  bool leaf_cells_needed() const { return leaves.options.emptiness || leaves.options.skeleton; }
  size_t mark() const { return 0; }  // nothing to reuse
  void rollback(size_t) {}

  long cut_tests = 0;
  long lp_solves = 0;
  long decided_by_witnesses = 0;  // cut tests that needed no LP at all
  long dd_from_scratch = 0;
  LeafAnalysis leaves;

 private:
  LpBackend backend_;
  bool reuse_;
  const PspTree* tree_ = nullptr;
};

}  // namespace psp
