#include "fuzz/certified.hpp"

#include "exact/tree/builder.hpp"
#include "exact/certify/certify.hpp"
#include "exact/tree/tree_io.hpp"
#include "exact/tree/visibility.hpp"

#include <sstream>
#include <stdexcept>

namespace psp::fuzz {

CertifiedTree certified_tree(const Scene& scene, const Window& window, Trim mode) {
  return certified_tree(scene, source_of(window), mode);
}

CertifiedTree certified_tree(const Scene& scene, const Source& window, Trim mode) {
  CertifiedTree c;
  const bool visibility = mode == Trim::V || mode == Trim::CGV;
  if (visibility)
    if (auto why = visibility_unsupported(scene, window)) {
      c.why = *why;
      return c;
    }
  PspTree t = empty_tree(scene, window);
  std::ostringstream out;
  CertifyingEngine e(out, LeafAnalysisOptions{true, false});
  build_depth_first(t, e);
  e.finish(!visibility);
  c.uncertified = e.stats.uncertified;
  if (!visibility) {
    c.tree = tree_text(trim(t, mode), mode, mode == Trim::None);
  } else {
    CellCertifier cells;
    try {
      const PspTree v = mode == Trim::V ? trim_visibility(t, scene, false, nullptr, &out, &cells)
                                        : trim_visibility(trim_empty(t), scene, true, nullptr, &out, &cells);
      c.tree = tree_text(v, mode, false);
    } catch (const std::invalid_argument& x) {
      c.why = x.what();
      return c;
    }
    out << "end\n";
    c.uncertified += cells.stats.uncertified;
  }
  c.cert = out.str();
  c.ok = true;
  return c;
}

}  // namespace psp::fuzz
