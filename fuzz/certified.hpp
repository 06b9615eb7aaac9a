// The solver's tree and certificate of a scene in one trim, as the files
// `psp build --certify` writes: what the checker campaigns attack.
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"
#include "exact/tree/trim.hpp"
#include "exact/core/window.hpp"

#include <string>

namespace psp::fuzz {

struct CertifiedTree {
  bool ok = false;
  std::string why;          // when !ok: the scene does not support the trim
  std::string tree, cert;   // PSPTREE and PSPCERT texts
  long uncertified = 0;
};

// Never throws for an unsupported scene (V/CGV need polygons above the
// window with separating planes): ok = false and why.
CertifiedTree certified_tree(const Scene& scene, const Window& window, Trim mode);
// The same for any source polygon's header (a window's: the same files).
CertifiedTree certified_tree(const Scene& scene, const Source& source, Trim mode);

}  // namespace psp::fuzz
