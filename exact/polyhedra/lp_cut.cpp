#include "exact/polyhedra/lp_cut.hpp"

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

}  // namespace psp
