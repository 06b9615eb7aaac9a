// Built with PSP_WITH_CGAL=OFF: CGAL's LP, an optional second opinion on
// our simplex, is not there.
#include "exact/polyhedra/lp_cut.hpp"

#include <stdexcept>

namespace psp {

bool cgal_nonpositive(const std::vector<Vec6<Int>>&, const Vec6<Int>&) {
  throw std::invalid_argument("the CGAL LP backend is not built (PSP_WITH_CGAL=OFF); use --lp simplex");
}

}  // namespace psp
