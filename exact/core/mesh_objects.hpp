// Objects of a mesh file: which faces make one target of a from-region
// query (SPEC §8), per face of the file.
//   faces       each face its own object (the default);
//   groups      the OBJ 'g'/'o' names (OFF and PLY files: one group);
//   components  connected through shared vertices: the same vertex index,
//               or equal exact coordinates;
//   ranges      face ranges "A-B,C-D" (0-based file face numbers, inclusive;
//               "A" alone is one face); faces in no range make one more
//               object, "rest".
// Objects are numbered in order of their first face (ranges: in the order
// given); an object all of whose faces were skipped is dropped.
#pragma once

#include "exact/core/mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace psp {

enum class ObjectsBy { Faces, Groups, Components, Ranges };

struct ObjectsOption {
  ObjectsBy by = ObjectsBy::Faces;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // by == Ranges: [first, last]
};

// "faces", "groups", "components" or "ranges:A-B,C-D"; throws
// std::invalid_argument saying what is wrong (ranges must be increasing
// within and not overlap; they are checked against the file in mesh_objects).
ObjectsOption parse_objects_option(const std::string& text);

struct MeshObjects {
  std::vector<int> of_polygon;  // per polygon of the scene
  std::vector<std::string> names;
};

// The objects of a scene made from the mesh: polygon k came from face
// face_of_polygon[k] of the file (a triangulated face gives several
// polygons, all in its object). Components use the polygons' vertices
// (shared table indices, or equal coordinates). Throws
// std::invalid_argument when a range names a face past the end of the file.
MeshObjects mesh_objects(const Mesh& mesh, const Scene& scene, const std::vector<std::uint32_t>& face_of_polygon,
                         const ObjectsOption& option);

}  // namespace psp
