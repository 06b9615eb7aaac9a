// The checker's own 3-D tests for from-region certificates (issue 12),
// written without the solver's code (exact/query, exact/tree): a point
// strictly inside a convex polygon, a closed segment meeting a closed
// convex polygon (the witness of a VISIBLE answer), and a plane with one
// polygon below and the other above (the separator of a blocked leaf).
#pragma once

#include "exact/core/scene.hpp"

#include <optional>
#include <string>

namespace psp::check {

// Is x in the convex polygon's plane and strictly inside it?
bool strictly_inside_polygon(const Polygon& polygon, const Point3& x);

// Does the closed segment [p, q] meet the closed convex polygon?
bool segment_meets_polygon(const Polygon& polygon, const Point3& p, const Point3& q);

// Why the plane n . x = c does not have `first` below it (n . v <= c at
// every vertex) and `second` above it (n . w >= c) with their relative
// interiors strictly apart (not both inside the plane), or nullopt.
std::optional<std::string> plane_defect(const Polygon& first, const Polygon& second, const Rat n[3], const Rat& c);

// The part of the convex polygon where n . x >= c, when some vertex has
// n . x > c; nullopt otherwise. Its vertices, in this order (the format's:
// docs/visible-certificate-format.md, "Cut target faces"): each vertex v_i
// with n . v_i >= c, followed, when v_i and v_{i+1} lie strictly on
// opposite sides, by the point where that edge crosses the plane.
std::optional<Polygon> part_above_plane(const Polygon& polygon, const Rat n[3], const Rat& c);

}  // namespace psp::check
