// What every from-region query of one scene shares, whatever its source
// (issue 12's speed): per polygon its vertices and Newell normal in
// intervals and its outward box, made once; its exact plane and its edges'
// hyperplanes, made on first use (most polygons are never an occluder nor
// near a witness); a box hierarchy over every polygon; the closed,
// oriented meshes (back_faces.hpp), made on first use. A PVS makes it once
// for all its sources (a view cell's six faces), `psp visible` once per run.
//
// Building it is mostly touching memory (each new page costs; on the
// 10,000-box city that was most of it), so it keeps few arrays: a mesh's
// shared vertex table is converted to intervals once, entry by entry, and
// a polygon's vertices are a view through the polygon's own indices into
// it (no list per polygon); the other polygons' points go in one array.
//
// Intervals only ever filter: every sign they cannot decide is computed
// exactly (proofs-notes/interval-filter.md).
#pragma once

#include "exact/core/interval.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/vec3.hpp"
#include "exact/polyhedra/cone.hpp"
#include "exact/query/shaft.hpp"
#include "exact/query/vertex_intervals.hpp"

#include <array>
#include <memory>
#include <mutex>
#include <vector>

namespace psp {

// Intervals enclosing a point's coordinates (round-to-nearest is the caller's).
Interval3 to_intervals(const Point3& p);

// A polygon's plane: normal . x = offset on it (Newell's normal, so the
// polygon turns counter-clockwise about it).
struct ExactPlane {
  Vec3 normal;
  Rat offset;
};

ExactPlane plane_of(const Polygon& polygon);
// Does the closed segment [p, q] meet the closed convex polygon in that plane? Exact.
bool segment_meets_polygon(const Polygon& polygon, const ExactPlane& plane, const Point3& p, const Point3& q);
// The hyperplanes side(x, v_i v_{i+1}) = 0, i = 0..m-1: a line on strictly
// opposite sides of two of them misses the closed polygon.
std::vector<Hyperplane<Int>> edge_hyperplanes(const Polygon& polygon);

struct ClosedMeshes;  // back_faces.hpp

class SceneGeometry {
 public:
  explicit SceneGeometry(const Scene& scene);  // the scene must outlive it
  ~SceneGeometry();
  SceneGeometry(const SceneGeometry&) = delete;
  SceneGeometry& operator=(const SceneGeometry&) = delete;

  const Scene& scene() const { return scene_; }
  std::size_t size() const { return vertices_.size(); }
  const Box& box(int k) const { return boxes_.box(k); }
  // Polygon k's vertices in intervals (a view into this geometry).
  const VertexIntervals& vertices(int k) const { return vertices_[static_cast<size_t>(k)]; }
  const BoxTree& boxes() const { return boxes_; }  // every polygon, whole; indices are polygons

  // Made on first use; safe to call from several threads.
  const ExactPlane& plane(int k) const;
  const std::vector<Hyperplane<Int>>& edges(int k) const;  // edge_hyperplanes(polygon k)
  const ClosedMeshes& closed_meshes() const;

  // The sign of normal . x - offset for polygon k's plane: intervals first,
  // exactly when they straddle zero.
  int side(int k, const Point3& x, const Interval3& ix) const;
  // Does the closed segment [p, q] meet polygon k (closed)? Exact; the
  // plane's sides, then the sides of the line pq with the polygon's edge
  // lines, are read in intervals first.
  bool segment_meets(int k, const Point3& p, const Point3& q, const Interval3& ip, const Interval3& iq) const;

 private:
  const Scene& scene_;
  std::vector<std::vector<Interval3>> tables_;  // per shared vertex table: every entry's intervals
  std::vector<Interval3> owned_;                // the polygons with their own points, one after another
  std::vector<VertexIntervals> vertices_;       // per polygon, into tables_ or owned_
  std::vector<Interval3> normal_;               // Newell's, in intervals
  BoxTree boxes_;                               // holds the polygons' boxes
  mutable std::unique_ptr<std::once_flag[]> plane_once_, edges_once_;
  mutable std::vector<std::unique_ptr<const ExactPlane>> plane_;  // null until made: no rational is made for the rest
  mutable std::vector<std::vector<Hyperplane<Int>>> edges_;
  mutable std::once_flag closed_once_;
  mutable std::unique_ptr<ClosedMeshes> closed_;
};

}  // namespace psp
