// The checker's own 3-D facts for the visibility trim (issue 6), written
// without the solver's code: that a plane separates two polygons so that a
// directed line crossing both meets `first` first exactly when d . n > 0,
// and which polygons lie in one plane (proofs-notes/visibility-map.md).
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"

#include <optional>
#include <string>

namespace psp::check {

// Why n does not separate `first` (below, n . x <= c) from `second` (above,
// n . x >= c) with their relative interiors strictly apart, or nullopt if it
// does.
std::optional<std::string> separation_defect(const Polygon& first, const Polygon& second, const Rat n[3]);

// Do all vertices of both polygons lie in one plane?
bool in_one_plane(const Polygon& a, const Polygon& b);

// Why the scene and header do not fit the visibility trim (a polygon not
// strictly beyond the source's plane -- for a window: above it --, or the
// header cone not holding the lines along n_S), or nullopt.
std::optional<std::string> visibility_precondition(const Scene& scene, const Source& source);

}  // namespace psp::check
