// From-region visibility (SPEC §8, issue 12): is a target polygon (or an
// object: a set of polygons) VISIBLE from a source polygon -- does the set
// of lines crossing the source's interior along n_S whose first hit lies in
// the target have interior in line space? -- with a rational witness line
// when it is.
//
// Only the part of each polygon beyond the source's plane can be a first
// hit (source.hpp's beyond_source clips it). For each target face, the
// occluders that can meet a segment from the source to the face survive
// shaft culling (shaft.hpp); the search then partitions the lines that
// cross both the source and the face (a cone of Plücker space: the source's
// header halfspaces and the face's edge halfspaces, for either crossing
// direction) lazily: a cell is
//   blocked  when every line of it crosses one occluder before the target
//            (all of the occluder's edge sides have one strict sign on the
//            cell, and the separator of occluder and target puts the
//            occluder first);
//   free     when no occluder can be crossed by its lines before the target;
//            a free cell with a real line (the Grassmann test) proves
//            VISIBLE, and its real line is the witness;
//   empty    when it holds no real line;
// and is otherwise split by a hyperplane (an occluder edge, or a separator)
// that cuts it. Only occluders some line of the cell can cross are carried
// down (lazy insertion). proofs-notes/from-region.md proves the rules,
// proofs-notes/shaft.md the culling.
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"
#include "exact/query/scene_geometry.hpp"
#include "exact/query/shaft.hpp"

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace psp {

struct VisibleOptions {
  bool early_exit = true;          // stop at the first witness (off: count every cell)
  bool emptiness_on_split = true;  // close empty cells as soon as they appear
  bool simple_witness = true;      // round the witness to the coarsest dyadic grid that still passes
  bool shaft_culling = true;       // drop occluders outside the source-target hull before the search
  bool back_faces = true;          // drop back faces of closed meshes as occluders (back_faces.hpp)
  // Record the proof of a HIDDEN answer (VisibleAnswer::certificate;
  // visible_record.hpp). Off, the search records nothing.
  bool certify = false;
  // Stop a long query (the API's and Python's --time-limit): past the
  // deadline, or once *cancel is true (set from another thread), the search
  // throws VisibleStopped at the next cell it visits -- a cell's tests are
  // the unit of work, so it stops soon after. A PVS stops with it.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  const std::atomic<bool>* cancel = nullptr;
};

// Thrown when VisibleOptions::deadline or ::cancel stopped a query: no answer.
class VisibleStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VisibleStats {
  long occluders = 0;          // polygons of the scene outside the target
  long behind_source = 0;      // ... with no part beyond the source's plane
  long culled = 0;             // ... outside every face's shaft (summed over faces)
  long back_faces = 0;         // ... in the shaft but back faces of a closed mesh (summed over faces)
  long back_face_retries = 0;  // 1 when a dropped back face blocked the witness and the search ran again
  long target_pieces = 0;      // cuts of a target face by an occluder crossing it (each piece searched alone)
  long occluders_in_play = 0;  // ... that some line to the target can cross (at the root, summed over faces)
  long cells = 0, splits = 0, blocked = 0, empty = 0, free_cells = 0;
  long emptiness_tests = 0;
  double seconds = 0, seconds_cull = 0, seconds_search = 0;
  // The VisibilityQuery's set-up (clipping, boxes, back faces), once per
  // source: a single query costs seconds_setup + seconds; a PVS shares it.
  double seconds_setup = 0;
};

// Adds the counters and times of one answer to another's (several
// queries answering one question: a view cell's six faces); `occluders`
// is the larger of the two.
void accumulate(VisibleStats& into, const VisibleStats& s);

struct VisibleAnswer {
  bool visible = false;
  // VISIBLE: p strictly inside the source, q strictly inside a target face,
  // the segment [p, q] meeting no other closed polygon (checked exactly).
  std::optional<std::pair<Point3, Point3>> witness;
  int witness_face = -1;
  VisibleStats stats;
  // With VisibleOptions::certify and a HIDDEN answer: the partition trees
  // (docs/visible-certificate-format.md), and how many of their facts could
  // not be made (then the certificate is not complete). Empty otherwise.
  std::string certificate;
  long uncertified = 0;
};

class VisibleRecorder;  // visible_record.hpp: the proof of a HIDDEN answer, while it is searched

// Queries against one scene and one source: the clipping is made once, for
// a PVS's many targets, and what does not depend on the source
// (SceneGeometry) can be shared by several sources. The scene must outlive it.
class VisibilityQuery {
 public:
  VisibilityQuery(const Scene& scene, const Source& source, const VisibleOptions& options = {});
  VisibilityQuery(std::shared_ptr<const SceneGeometry> geometry, const Source& source,
                  const VisibleOptions& options = {});
  // Throws std::invalid_argument for a target outside the scene or an empty
  // target. An occluder crossing a target face cuts it into pieces, each
  // searched alone (VisibleStats::target_pieces).
  VisibleAnswer answer(const std::vector<int>& target) const;
  const Source& source() const { return source_; }
  // is_witness, with the polygons the segment's box can meet found by a
  // box hierarchy first (the same answer, without testing every polygon).
  bool is_witness(const std::vector<int>& target, const Point3& p, const Point3& q) const;
  // simpler_witness (below), with is_witness above.
  std::pair<Point3, Point3> simpler(int face, const std::vector<int>& target,
                                    const std::pair<Point3, Point3>& witness) const;

 private:
  VisibleAnswer search(const std::vector<int>& target, bool drop_back_faces) const;
  // One target face, or a piece of it, searched with its shaft's occluders.
  void search_piece(const std::vector<int>& target, int face, const Polygon& piece, bool drop_back_faces,
                    std::vector<int>& candidates, VisibleAnswer& answer, VisibleRecorder* recorder) const;
  // A polygon crossing the source's plane: its part beyond, as the search
  // and the culling see it. Made on first use (a source's plane may cut
  // many polygons that no shaft holds); safe from several threads.
  struct Clipped {
    std::unique_ptr<std::once_flag> part_once = std::make_unique<std::once_flag>();
    std::unique_ptr<std::once_flag> edges_once = std::make_unique<std::once_flag>();
    mutable Polygon part;
    mutable std::vector<Interval3> vertices;
    mutable Box box;
    mutable std::vector<Hyperplane<Int>> edges;
  };
  const Clipped& clipped(int k) const;                    // beyond_[k] == 2: part, vertices, box
  const std::vector<Hyperplane<Int>>& clipped_edges(int k) const;
  std::shared_ptr<const SceneGeometry> geometry_;
  const Scene& scene_;
  Source source_;
  VisibleOptions options_;
  std::vector<signed char> beyond_;  // per polygon: 1 wholly beyond the source's plane, 2 crossing it, 0 neither
  std::unordered_map<int, Clipped> clipped_;  // the polygons with beyond_ == 2
  long beyond_count_ = 0;                     // polygons with a part beyond
  std::vector<bool> in_plane_;  // polygons in the source's plane (never occluders)
  const Polygon& beyond(int k) const;                     // the part beyond (beyond_[k] != 0)
  VertexIntervals beyond_vertices(int k) const;
  // Does polygon k's part beyond the source lie in face `face`'s plane? (Exact, filtered.)
  bool in_face_plane(int face, int k) const;
  std::vector<bool> back_face_;  // back faces of closed meshes (options_.back_faces)
  long behind_ = 0;
  double setup_seconds_ = 0;
};

VisibleAnswer visible_from(const Scene& scene, const Source& source, const std::vector<int>& target,
                           const VisibleOptions& options = {});
// SPEC §2's window as the source (source_of(window)).
VisibleAnswer visible_from_window(const Scene& scene, const Window& window, const std::vector<int>& target,
                                  const VisibleOptions& options = {});

// A witness with small numbers: p (in the source's affine coordinates) and
// q (in the face's) rounded to the grid 2^-k for the least k at which p
// stays strictly inside the source, q strictly inside the face and the
// segment misses every other closed polygon -- all checked exactly; the
// witness itself when no k <= 64 does. (The free set is open, so near the
// search's witness such points exist.)
std::pair<Point3, Point3> simpler_witness(const Scene& scene, const Source& source, int face,
                                          const std::vector<int>& target, const std::pair<Point3, Point3>& witness);

// Is [p, q] a witness for the target: p strictly inside the source, q
// strictly inside a face F of the target beyond the source's plane, and the
// segment meets no closed polygon but F -- not even another face of the
// target, so F is its first hit, unless that face lies in F's plane (then
// it meets the segment at q only: a tie within the target) -- except those
// in the source's plane (the source face itself), which a line from the
// source meets only at p, never beyond it? (Exact.)
bool is_witness(const Scene& scene, const Source& source, const std::vector<int>& target, const Point3& p,
                const Point3& q);

// Does the segment [p, q] meet a closed polygon of the scene other than
// those of `except`? (Exact; the witness check.)
bool segment_meets_other(const Scene& scene, const Point3& p, const Point3& q, const std::vector<int>& except);

}  // namespace psp
