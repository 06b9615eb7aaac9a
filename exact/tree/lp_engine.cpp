#include "exact/tree/lp_engine.hpp"

#include "exact/polyhedra/cone.hpp"

namespace psp {

LpEngine::Cell LpEngine::root(const PspTree& t) {
  tree_ = &t;
  Cell c;
  c.constraints = t.header;
  return c;
}

Side LpEngine::decide(Cell& cell, int line) {
  ++cut_tests;
  const Vec6<Int>& h = tree_->normals[static_cast<size_t>(line)];
  int known = 0;
  if (reuse_) {
    bool pos = false, neg = false;
    for (const auto& p : cell.points) {
      const int s = sign(dot(h, p));
      pos = pos || s > 0;
      neg = neg || s < 0;
    }
    if (pos && neg) {
      ++decided_by_witnesses;
      return Side::Cut;
    }
    known = pos ? 1 : neg ? -1 : 0;
  }
  CutQuery q = lp_cut_test(cell.constraints, h, backend_, known, reuse_ ? &cell.points : nullptr);
  lp_solves += q.lp_solves;
  return q.side;
}

void LpEngine::at_leaf(Cell& cell, PspTree& tree, int node) {
  if (!leaves.options.emptiness && !leaves.options.skeleton) return;
  Cone<Int> cone = whole_space<Int>();
  for (const auto& a : cell.constraints) add_halfspace(cone, a);
  ++dd_from_scratch;
  leaves.analyse(cone, tree, node);
}

LpEngine LpEngine::fork() const {
  LpEngine e(backend_, reuse_, leaves.options);
  e.tree_ = tree_;
  return e;
}

void LpEngine::absorb(const LpEngine& other) {
  cut_tests += other.cut_tests;
  lp_solves += other.lp_solves;
  decided_by_witnesses += other.decided_by_witnesses;
  dd_from_scratch += other.dd_from_scratch;
  leaves.absorb(other.leaves);
}

void LpEngine::split(const Cell& parent, int line, Cell& positive, Cell& negative) const {
  const Vec6<Int>& h = tree_->normals[static_cast<size_t>(line)];
  positive.constraints = parent.constraints;
  positive.constraints.push_back(h);
  negative.constraints = parent.constraints;
  negative.constraints.push_back(negated(h));
  positive.points.clear();
  negative.points.clear();
  for (const auto& p : parent.points) {
    const int s = sign(dot(h, p));
    if (s >= 0) positive.points.push_back(p);
    if (s <= 0) negative.points.push_back(p);
  }
}
}  // namespace psp
