// The engine of builder.hpp whose cells are double descriptions: cut tests
// are sign checks over a cell's generators (no LP), children come from one
// incremental double-description step, and each leaf's cone is analysed for
// real lines (the complete test and the paper's 1-skeleton test).
#pragma once

#include "exact/polyhedra/cone.hpp"
#include "exact/tree/leaf_analysis.hpp"
#include "exact/tree/tree.hpp"

#include <string>
#include <vector>

namespace psp {

// Written once for the number type T: Int is the exact build (with or
// without its filters), double the float build with a tolerance.
struct ArithOptions {
  bool filter = true;      // exact build: filters in front of exact signs
  double tolerance = 1e-9;  // float build: |x| <= tolerance counts as zero
};

template <class T>
class RayEngineT {
 public:
  using Cell = Cone<T>;
  explicit RayEngineT(LeafAnalysisOptions options = {}, ArithOptions arith = {}) : arith_(arith) {
    leaves.options = options;
  }

  Cell root(const PspTree& t);
  Side decide(Cell& cell, int line);
  void split(const Cell& parent, int line, Cell& positive, Cell& negative);
  // Only the verdict is kept: no witness points (the certifying engine asks for them).
  void at_leaf(Cell& cell, PspTree& tree, int node) { leaves.analyse(cell, tree, node, false); }
  void begin_node(int) {}
  void end_node(Cell&, PspTree&, int) {}
  bool leaf_cells_needed() const { return leaves.options.emptiness || leaves.options.skeleton; }
  // The store is reused stack-wise as the depth-first build backtracks.
  size_t mark() const { return store_->mark(); }
  void rollback(size_t m) { store_->rollback(m); }
  const SignCounters& sign_counters() const { return store_->counters; }
  // The parallel build (exact/tree/parallel_builder.hpp): an engine for
  // another subtree (same options and planes, its own store, zero counts),
  // a cell of this engine copied into the fork's store, and a finished
  // fork's counts added to this engine's.
  RayEngineT fork() const;
  Cell adopt(const Cell& cell) const { return copy_into(cell, store_); }
  void absorb(const RayEngineT& other);

  long cut_tests = 0;
  long dd_steps = 0;
  LeafAnalysis leaves;
  bool filter = true;  // kept for the tests; same as ArithOptions::filter

 private:
  ArithOptions arith_;
  const PspTree* tree_ = nullptr;
  std::shared_ptr<VectorStore<T>> store_;
  std::vector<Hyperplane<T>> planes_;  // the lines' normals with enclosures
};

using RayEngine = RayEngineT<Int>;
using FloatRayEngine = RayEngineT<double>;

// An integer normal as T: itself, or the nearest doubles scaled to size 1
// (a positive scaling: the same halfspace).
template <class T>
Vec6<T> convert_normal(const Vec6<Int>& v);

// The header cone of a source (a window: of its source_of()), by double
// description from R^6.
Cone<Int> header_cone(const Source& s);
Cone<Int> header_cone(const Window& w);

// The cone of a node from scratch: header and the halfspaces on its path.
Cone<Int> node_cone(const PspTree& t, std::int32_t node);

// The halfspace normals bounding a node: the header's and those on its path.
std::vector<Vec6<Int>> node_constraints(const PspTree& t, std::int32_t node);

// "+-+..." from the root to the node (positive child = '+').
std::string node_path(const PspTree& t, std::int32_t node);

}  // namespace psp
