// The LP engine of the builder (the paper's method): cells kept as
// H-representations, cut decided by exact LP (exact/polyhedra/lp_cut.hpp).
#pragma once

#include "exact/polyhedra/lp_cut.hpp"
#include "exact/tree/leaf_analysis.hpp"
#include "exact/tree/tree.hpp"

#include <vector>

namespace psp {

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
  // The parallel build (exact/tree/parallel_builder.hpp): a cell is its own
  // data, so a fork only needs the options and zero counts.
  LpEngine fork() const;
  Cell adopt(const Cell& cell) const { return cell; }
  void absorb(const LpEngine& other);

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
