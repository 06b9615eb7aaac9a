// Back faces of closed meshes (issue 12's "silhouette" skip,
// proofs-notes/back-faces.md): for a connected component of the scene that
// is a closed, consistently oriented surface -- every edge used by exactly
// two of its faces, once in each direction -- bounding a solid K, and a
// source strictly outside K's bounding box, a face whose plane has the whole
// source on its inner side (weakly) is never the first hit of a line from
// the source (but for a null set of lines): such a line, to meet it, must
// first enter K through a face that looks towards the source. So it need
// not be an occluder for any target. Faces are still targets, and every
// witness is still checked against every polygon.
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"

#include <vector>

namespace psp {

struct BackFaceStats {
  long components = 0, closed = 0;  // connected components; closed, oriented ones
  long dropped = 0;                 // faces dropped as occluders
};

// The scene's closed, consistently oriented components of non-zero volume,
// whatever the source. Vertices are one when their exact coordinates are
// equal, whatever table or index holds them (vertex_ids.hpp's identity: a
// mesh written face by face is closed all the same).
struct ClosedMeshes {
  struct Component {
    int sign;       // of the signed volume: +1 when the faces' normals point outward
    Point3 lo, hi;  // the exact bounding box
  };
  std::vector<int> component;  // per polygon: its closed component, or -1
  std::vector<Component> components;
  long connected = 0;  // connected components of any kind
};
class SceneGeometry;  // scene_geometry.hpp
ClosedMeshes closed_meshes_of(const SceneGeometry& geometry);

// Per polygon: true when it may be dropped as an occluder (above).
std::vector<bool> droppable_back_faces(const SceneGeometry& geometry, const Source& source,
                                       BackFaceStats* stats = nullptr);
std::vector<bool> droppable_back_faces(const Scene& scene, const Source& source, BackFaceStats* stats = nullptr);

}  // namespace psp
