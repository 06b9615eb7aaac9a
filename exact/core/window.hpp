// The window: the tree's header (SPEC §2).
#pragma once

#include "exact/core/plucker.hpp"

#include <array>
#include <string>

namespace psp {

struct Scene;

// Axis-aligned rectangle [x0,x1] x [y0,y1] in the plane z = z, x0 < x1, y0 < y1.
struct Window {
  Rat x0, y0, x1, y1, z;
};

// The four edge lines, counter-clockwise seen from +z:
// (x0,y0)->(x1,y0)->(x1,y1)->(x0,y1)->(x0,y0). A line crossing the window's
// interior towards +z has all four sides > 0.
std::array<Vec6<Int>, 4> window_edge_lines(const Window& w);

// The header halfspaces as normals h_i with dot(h_i, x) = side(x, w_i) >= 0.
std::array<Vec6<Int>, 4> header_normals(const Window& w);

// Parses "x0,y0,x1,y1,z" (each an exact rational); throws std::invalid_argument
// with a message naming the bad field.
Window parse_window(const std::string& text);
std::string to_string(const Window& w);

// The default window of a scene: the one its file names ("# psp-window:"),
// otherwise SPEC §7's window for its bounding box [bx0,bx1]x[by0,by1]x[bz0,bz1]:
// [bx0,bx1] x [by0,by1] at z = bz0 - (bz1 - bz0)/4. For a box [0,S]^3 this is
// SPEC §7's [0,S]^2 at z = -S/4. Throws std::invalid_argument when the box is
// flat in x or y (no rectangle to take).
Window default_window(const Scene& scene);

// The window SPEC §7 uses for random scenes in [0,S]^3.
Window spec_window(const Int& size);

}  // namespace psp
