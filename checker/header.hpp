// The checker's reader of the header line of tree and certificate files
// (docs/tree-format.md): `window x0 y0 x1 y1 z` (SPEC §2) or
// `source K x,y,z ...` (format 1.2: any convex planar polygon, SPEC §8).
// The line is hostile: at most kMaxCorners corners, exact rationals, and a
// polygon that core's make_source accepts (repeated and collinear vertices
// dropped; not planar, not convex or fewer than three corners rejected with
// the reason). The header's normals are the checker's own to compute from
// the corners (core's source_header_normals: Plücker primitives only).
#pragma once

#include "checker/lines.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"

#include <optional>
#include <string>

namespace psp::check {

struct Header {
  Source source;                 // the corners, counter-clockwise about n_S
  std::optional<Window> window;  // when the source is a window's (either line)
};

constexpr long kMaxCorners = 1024;

// Reads the next line as the header; Reject (malformed or refuted) otherwise.
Header read_header(Lines& in);

// Do two headers give the same constraints, in the same order?
bool same_header(const Header& a, const Header& b);

// "window x0,y0,x1,y1,z" or "source x,y,z;...", for messages.
std::string describe(const Header& h);

}  // namespace psp::check
