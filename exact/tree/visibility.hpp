// Beyond the paper: a true visibility map (issue 6). The paper keeps leaves
// that stab several polygons apart, because which one a line sees first is
// "view-dependent". For two disjoint convex polygons P, P' there is a
// separating plane n . x = c, and a directed line crossing both meets P
// first iff d . n > 0: a hyperplane of Plücker space. So a leaf either sees
// one polygon throughout, or is split by such hyperplanes until it does
// (proofs-notes/visibility-map.md).
#pragma once

#include "exact/polyhedra/grassmann.hpp"
#include "exact/tree/tree.hpp"

#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace psp {

// The facts of a certificate's visibility section (docs/certificate-format.md),
// written as the trim decides. The tree layer decides; the certify layer
// proves (exact/certify/certify.hpp's CellCertifier implements this), so the
// tree never depends on the certificates. `key` names the current cell (a
// cache key: a new cell, a new key).
class VisibilityFacts {
 public:
  virtual ~VisibilityFacts() = default;
  // "cut id x+ x-" or "side id s farkas..." for separator `id` on `cell`.
  virtual void separator_fact(std::ostream& out, const Cone<Int>& cell, int id, const Vec6<Int>& normal, Side side,
                    long key) = 0;
  // "piece-nonempty|piece-empty|piece-unknown ..." for a new piece.
  virtual void piece_fact(std::ostream& out, const Cone<Int>& half, const EmptinessResult<Int>& r, long key) = 0;
};

// A plane n . x = c with P in n . x <= c and P' in n . x >= c, neither
// polygon inside the plane (so their relative interiors are strictly
// separated); nullopt when there is none (the polygons intersect, or are
// coplanar and overlap).
struct SeparatingPlane {
  Vec6<Int> normal;  // (n, 0, 0, 0)
};
std::optional<SeparatingPlane> separating_plane(const Polygon& p, const Polygon& q);

// Do the polygons lie in one plane?
bool coplanar(const Polygon& p, const Polygon& q);

// Why a scene is not supported by the visibility trim, or nullopt: a polygon
// that reaches the source's plane or lies behind it (height_above <= 0 at a
// vertex; for a window: not strictly above it). Every real line of the
// header cone then travels along n_S and meets the polygons beyond the
// source, so the first polygon it meets is the first along its d
// (proofs-notes/visibility-map.md §1).
std::optional<std::string> visibility_unsupported(const Scene& scene, const Source& source);
std::optional<std::string> visibility_unsupported(const Scene& scene, const Window& w);

struct VisibilityStats {
  long leaves_split = 0, separator_splits = 0, empty_pieces = 0, merges = 0, cyclic_pieces = 0;
  long real_splits = 0;  // with emptiness: splits both of whose pieces hold a real line
};

// V: every leaf of `tree` (untrimmed, or G-trimmed when with_emptiness) that
// stabs two or more polygons is split by separator hyperplanes until the
// first polygon hit is the same for all lines of each piece; with
// with_emptiness, pieces holding no real line are removed as in G; then
// sibling leaves with the same visible polygon (or none) merge, upwards.
// Every leaf's `visible` is set; `stabs` keeps only the visible polygon.
// Throws std::invalid_argument for an unsupported scene.
//
// With `certificate`, writes the visibility section of the certificate
// (docs/certificate-format.md): for each leaf that is split, in pre-order
// of the input tree's leaves, the side or cut of every separator it tests
// and, with emptiness, each new piece's emptiness.
PspTree trim_visibility(const PspTree& tree, const Scene& scene, bool with_emptiness,
                        VisibilityStats* stats = nullptr, std::ostream* certificate = nullptr,
                        VisibilityFacts* facts = nullptr);

}  // namespace psp
