// The potentially visible set (SPEC §8, issue 12): every object of a scene
// answered VISIBLE (with its witness) or HIDDEN from one source polygon, or
// from a view cell (a box: the union of the PVS of its six faces, each a
// source facing out of the cell -- a line from the cell's interior leaves
// it through one of them).
#pragma once

#include "exact/core/query_scenes.hpp"
#include "exact/query/visible.hpp"

#include <functional>
#include <vector>

namespace psp {

struct PvsEntry;

struct PvsOptions {
  VisibleOptions visible;
  int shard = 0, shards = 1;  // answer the objects k with k % shards == shard
  int jobs = 1;               // threads (each object's query is independent)
  // Called right after each entry is answered, on the thread that answered
  // it (so concurrently when jobs > 1), before the progress callback. It may
  // take what it needs and release the rest -- `psp pvs --certify` writes
  // the proof and clears answer.certificate, so a big PVS never holds every
  // proof at once. An exception from it stops the run and is rethrown.
  std::function<void(PvsEntry&)> answered;
};

struct PvsEntry {
  int object = -1;
  std::vector<int> faces;  // the object's polygons
  VisibleAnswer answer;    // answer.witness: from the source (or the cell's face `source_face`)
  int source_face = -1;    // view cells: which of the six faces saw it (-1: a single source)
  // View cells with options.visible.certify, a HIDDEN answer: each face's
  // answer in face order (-x, +x, -y, +y, -z, +z), its proof in
  // .certificate (answer.uncertified is their sum); empty otherwise. The
  // answered hook may release them.
  std::vector<VisibleAnswer> face_answers;
};

struct PvsResult {
  std::vector<PvsEntry> entries;  // in object order (this shard's objects only)
  long visible = 0, hidden = 0;
  double seconds = 0;
};

// The faces of each object, objects in order (scene.hpp's objects).
std::vector<std::vector<int>> scene_objects(const Scene& scene);

// `progress(done, total)` is called after each object (from one thread at a
// time). Throws std::invalid_argument for a bad shard or an object the
// search does not support (visible.hpp).
using PvsProgress = std::function<void(std::size_t done, std::size_t total)>;
PvsResult pvs(const Scene& scene, const Source& source, const std::vector<std::vector<int>>& objects,
              const PvsOptions& options = {}, const PvsProgress& progress = {});
// The cell's faces are tried in order -x, +x, -y, +y, -z, +z; an object is
// VISIBLE from the cell iff it is from one of them.
PvsResult pvs(const Scene& scene, const ViewCell& cell, const std::vector<std::vector<int>>& objects,
              const PvsOptions& options = {}, const PvsProgress& progress = {});
// The same with the scene's source-independent geometry made once by the
// caller (a grid of view cells: one SceneGeometry for every cell).
PvsResult pvs(std::shared_ptr<const SceneGeometry> geometry, const Source& source,
              const std::vector<std::vector<int>>& objects, const PvsOptions& options = {},
              const PvsProgress& progress = {});
PvsResult pvs(std::shared_ptr<const SceneGeometry> geometry, const ViewCell& cell,
              const std::vector<std::vector<int>>& objects, const PvsOptions& options = {},
              const PvsProgress& progress = {});

}  // namespace psp
