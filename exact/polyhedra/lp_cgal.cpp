// CGAL's exact LP solver as an independent second opinion on the cut test.
// The only translation unit of the library that includes CGAL's QP solver.
#include "exact/polyhedra/lp_cut.hpp"

#include <CGAL/Gmpz.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

namespace psp {

bool cgal_nonpositive(const std::vector<Vec6<Int>>& a, const Vec6<Int>& h) {
  using ET = CGAL::Gmpz;
  // Free variables (the default bounds would be x >= 0): LARGER, no bounds.
  CGAL::Quadratic_program<ET> lp(CGAL::LARGER, false, 0, false, 0);
  const int m = static_cast<int>(a.size());
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < 6; ++j) lp.set_a(j, i, ET(a[static_cast<size_t>(i)][j].get_mpz_t()));
  // h . x >= 1: feasible iff h is positive somewhere on the cone.
  for (int j = 0; j < 6; ++j) lp.set_a(j, m, ET(h[j].get_mpz_t()));
  lp.set_b(m, ET(1));
  CGAL::Quadratic_program_options options;
  // Default and Dantzig pricing were seen never to return on these degenerate
  // homogeneous programs; Bland's rule terminates.
  options.set_pricing_strategy(CGAL::QP_BLAND);
  CGAL::Quadratic_program_solution<ET> s = CGAL::solve_linear_program(lp, ET(), options);
  return s.is_infeasible();
}

}  // namespace psp
