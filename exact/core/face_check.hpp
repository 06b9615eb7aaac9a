// The exact, O(m) test of a face (scene.hpp's polygon_defect), with the
// kind of its defect, so that a mesh reader can skip degenerate faces and
// triangulate non-convex or non-planar ones when asked (mesh_scene.hpp).
#pragma once

#include "exact/core/scene.hpp"

#include <string>

namespace psp {

enum class FaceProblem {
  None,
  Degenerate,      // fewer than 3 vertices, fewer than 3 distinct ones, or all collinear
  RepeatedVertex,  // a zero-length edge (a vertex repeated consecutively), >= 3 distinct
  NotPlanar,       // a vertex off the plane of the others (nonzero Newell normal)
  NotConvex,       // planar, but not convex: a reflex turn, a spike, a crossing, wound twice
};

struct FaceCheck {
  FaceProblem problem = FaceProblem::None;
  std::string why;  // the message, as polygon_defect gives it
  explicit operator bool() const { return problem != FaceProblem::None; }
};

FaceCheck check_face(const PolygonVertices& vertices);

}  // namespace psp
