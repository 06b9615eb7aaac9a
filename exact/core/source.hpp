// The source polygon of a from-region query (SPEC §8): any planar convex
// polygon in any orientation. Its corners are its vertices less repeated
// ones and those collinear with their neighbours; its normal n_S follows the
// vertex order (Newell's, so it cannot vanish); the query's lines leave it
// along n_S. The header is the edge lines s_i -> s_{i+1}: a line crossing
// the interior along n_S has every header side > 0 (SPEC §2's window is the
// case of four corners counter-clockwise from +z).
#pragma once

#include "exact/core/plucker.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/vec3.hpp"
#include "exact/core/window.hpp"

#include <optional>
#include <string>
#include <vector>

namespace psp {


struct Source {
  std::vector<Point3> corners;  // k >= 3, strictly convex, counter-clockwise about normal
  Vec3 normal;                  // n_S, Newell's (twice the vector area)
};

// Throws std::invalid_argument naming what is wrong: fewer than three
// corners once repeated and collinear vertices go, not planar, not convex.
Source make_source(const std::vector<Point3>& vertices);
Source source_of(const Window& window);  // the window's four corners
// The window whose source_of() this source is (the same corners in the same
// order, from (x0,y0) counter-clockwise seen from +z), or nullopt: a tree
// with such a header writes SPEC §2's window line (exact/core/header_line.hpp).
std::optional<Window> window_of(const Source& source);
// The same corners in the same order: the same header, constraint for constraint.
bool same_corners(const Source& a, const Source& b);
// The average of the corners: strictly inside a convex source.
Point3 corner_centroid(const Source& source);

// "x,y,z;x,y,z;..." (exact rationals), as make_source takes it.
Source parse_source(const std::string& text);
std::string to_string(const Source& source);

// The header halfspaces: normals h_i with dot(h_i, x) = side(x, s_i s_{i+1}).
std::vector<Vec6<Int>> source_header_normals(const Source& source);

// n_S . (x - s_1): > 0 beyond the source's plane, where its lines go.
Rat height_above(const Source& source, const Point3& x);

// Is x in the source's plane and strictly inside it?
bool strictly_inside(const Source& source, const Point3& x);
// The same for any convex planar polygon (a target face: the witness's q).
bool strictly_inside(const Polygon& polygon, const Point3& x);

// The part of a polygon at height >= 0 above the source's plane, when some
// of it is at height > 0 (a line from the source meets a polygon beyond it
// only there); nullopt otherwise. The polygon itself when wholly above.
std::optional<Polygon> beyond_source(const Source& source, const Polygon& polygon);

// The scene as OFF with its header as a comment: `# psp-window:` when the
// source is a window's four corners, else `# psp-source:`.
std::string to_off(const Scene& scene, const Source& source);

// The part of a convex polygon where n . x >= offset, when some of it has
// n . x > offset (exact Sutherland-Hodgman against one plane); nullopt
// otherwise; the polygon itself when it is wholly there.
std::optional<Polygon> clip_to_halfspace(const Polygon& polygon, const Vec3& n, const Rat& offset);

}  // namespace psp
