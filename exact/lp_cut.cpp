#include "exact/lp_cut.hpp"

#include "exact/cone.hpp"

#include <stdexcept>

namespace psp {

LpBackend parse_lp_backend(const std::string& name) {
  if (name == "simplex") return LpBackend::Simplex;
  if (name == "cgal") return LpBackend::Cgal;
  throw std::invalid_argument("unknown LP backend '" + name + "' (simplex or cgal)");
}

std::string to_string(LpBackend b) { return b == LpBackend::Simplex ? "simplex" : "cgal"; }

namespace {
// Is h <= 0 on the cone? If not, and a witness list is given, the simplex's
// witness (a point with h > 0) is appended to it.
bool nonpositive(const std::vector<Vec6<Int>>& a, const Vec6<Int>& h, LpBackend backend,
                 std::vector<Vec6<Int>>* witnesses) {
  if (backend == LpBackend::Cgal) return cgal_nonpositive(a, h);
  FarkasAnswer<Int> r = farkas_nonpositive(a, h);
  if (!r.nonpositive && witnesses) {
    make_primitive(r.witness);
    witnesses->push_back(r.witness);
  }
  return r.nonpositive;
}
}  // namespace

CutQuery lp_cut_test(const std::vector<Vec6<Int>>& constraints, const Vec6<Int>& h,
                     LpBackend backend, int known_sign, std::vector<Vec6<Int>>* witnesses) {
  CutQuery q;
  if (known_sign <= 0) {
    ++q.lp_solves;
    if (nonpositive(constraints, h, backend, witnesses)) {
      q.side = Side::Negative;
      return q;
    }
  }
  if (known_sign >= 0) {
    ++q.lp_solves;
    if (nonpositive(constraints, negated(h), backend, witnesses)) {
      q.side = Side::Positive;
      return q;
    }
  }
  q.side = Side::Cut;
  return q;
}

LpEngine::Cell LpEngine::root(const PspTree& t) {
  tree_ = &t;
  Cell c;
  for (const auto& h : header_normals(t.window)) c.constraints.push_back(h);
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
