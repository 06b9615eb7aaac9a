// The colours of the pictures (display only: nothing here is an answer).
#pragma once

#include "exact/tools/pictures/image_io.hpp"

namespace psp {

// Polygon k's colour: a fixed list for the first twelve, then hues stepped by
// the golden angle; all at moderate saturation, so that no polygon gets the
// pure marker colour below. The same id has the same colour in every picture.
Rgb polygon_colour(int id);

inline constexpr Rgb kBackground{245, 245, 245};  // lines that see no polygon
inline constexpr Rgb kBoundaryMarker{255, 0, 255};  // lines on a leaf boundary
inline constexpr Rgb kHiddenGrey{170, 170, 170};    // polygons no pixel of the view sees
inline constexpr double kLeafEdgeDarkening = 0.45;

}  // namespace psp
