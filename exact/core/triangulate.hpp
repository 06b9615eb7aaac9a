// Triangulation of the faces a scene cannot take as they are (psp
// --triangulate), in exact arithmetic:
//  - a planar face that is not convex: by ear clipping, if it is a simple
//    polygon (its boundary does not touch or cross itself); the triangles
//    keep the face's orientation and cover it exactly (their areas add up
//    to the face's area, which is checked);
//  - a face that is not planar: by the fan from its vertex 0, if every
//    triangle (v0, vi, vi+1) is non-degenerate.
// Anything else is an error saying why. Convex faces are never split.
#pragma once

#include "exact/core/face_check.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace psp {

// Ear clipping is O(m^2) in the m vertices of a face (and so is the
// simplicity test before it); a larger non-convex face is an error.
constexpr std::size_t kMaxTriangulatedVertices = 1000;

// A triangle as three positions in the face's vertex list.
using FaceTriangle = std::array<std::size_t, 3>;

struct FaceTriangulation {
  std::vector<FaceTriangle> triangles;
  bool fan = false;   // true: the non-planar fan, false: ear clipping
  std::string error;  // non-empty: the face cannot be triangulated, and why
};

// `problem` is check_face(vertices).problem: NotConvex or NotPlanar.
FaceTriangulation triangulate_face(const PolygonVertices& vertices, FaceProblem problem);

// Twice the area vector of a triangle (for the tests: the areas add up).
struct Area3 {
  Rat x, y, z;
};
Area3 twice_area(const Point3& a, const Point3& b, const Point3& c);

}  // namespace psp
