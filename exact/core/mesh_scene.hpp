// A scene from a mesh file: each face checked exactly (face_check.hpp),
// degenerate faces skipped when asked, non-convex and non-planar faces
// triangulated when asked (triangulate.hpp), and the objects of the faces
// (mesh_objects.hpp) carried to their polygons. With the default options it
// is read_scene: every defect is an error naming its face's place.
#pragma once

#include "exact/core/mesh.hpp"
#include "exact/core/mesh_objects.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace psp {

struct MeshOptions {
  ObjectsOption objects;         // default: each face its own object
  bool triangulate = false;      // split non-convex and non-planar faces
  bool skip_degenerate = false;  // drop degenerate faces (counted) instead of failing
};

struct MeshReport {
  std::size_t file_faces = 0, file_vertices = 0;
  std::size_t skipped_degenerate = 0;
  std::vector<std::string> skipped_places;  // the first kMaxReportedPlaces of them
  std::size_t ear_clipped = 0, fanned = 0;  // faces triangulated, either way
  std::size_t triangles = 0;                // the triangles they became
};
constexpr std::size_t kMaxReportedPlaces = 10;

// Faces become polygons in file order (a triangulated face's triangles in
// their order, in its place), as SPEC §3 inserts them.
Scene mesh_scene(Mesh mesh, const MeshOptions& options = {}, MeshReport* report = nullptr);
Scene read_mesh_scene(const std::string& path, const MeshOptions& options = {}, MeshReport* report = nullptr);

// One line for a person: "skipped 2 degenerate faces (a.off:7, a.off:9);
// triangulated 1 non-convex face into 4 triangles" (empty: nothing to say).
std::string describe(const MeshReport& report);

}  // namespace psp
