// The proof of a HIDDEN answer, recorded while the search runs
// (VisibleOptions::certify; docs/visible-certificate-format.md): for each
// target face and crossing direction, the search's partition tree in
// pre-order, each leaf with the facts that `psp check --visible` verifies
// by exact integer arithmetic alone.
//
// A cell's constraints are numbered as the checker numbers them: the
// source's header halfspaces, then sigma times the face's edge halfspaces
// (the root, in the order run() adds them), then one per split on the path.
// The search's cones tag their facets exactly so (cone.hpp's facet_tags),
// so a Farkas combination over a cell's facets is one over its constraints.
//
// A target face an occluder crosses is cut into pieces (format 1.1): each
// piece's trees are held back until the piece is done, and dropped when an
// occluder crossing the piece cuts it instead (a `cut` line then stands in
// their place, and the two pieces' records follow it).
#pragma once

#include "exact/certify/certify.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/vec3.hpp"
#include "exact/polyhedra/cone.hpp"
#include "exact/polyhedra/grassmann.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace psp {

// The deepest nesting of cuts a certificate may hold (the checker's bound,
// docs/visible-certificate-format.md); at most kMaxVisibleCuts cuts in all.
constexpr int kMaxVisibleCutDepth = 1000;
constexpr long kMaxVisibleCuts = 100000;

class VisibleRecorder {
 public:
  // A piece of a target face (the face itself, or a piece a cut made)
  // begins: what follows is the piece's trees, until the next begin_piece.
  void begin_piece();
  // The piece's search met an occluder crossing it: what was recorded
  // since begin_piece is dropped (with its counts).
  void discard_piece();
  // The piece is cut by the plane n . x = c of `polygon` (the occluder
  // crossing it): the piece n . x >= c follows first, then n . x <= c.
  void cut(int face, int polygon, const Vec3& n, const Rat& c);

  // A tree begins: the lines from the source across face `face` (its part
  // beyond the source) with sign sigma on the face's edges.
  void begin_tree(int face, int sigma);
  // The root cone has no interior: multipliers >= 0, not all zero, of its
  // constraints (`rows`) that sum to zero.
  void root_infeasible(const std::vector<Vec6<Int>>& rows);
  // The cell is split by g . x = 0; the positive child's facts follow first.
  void split(const Vec6<Int>& g);
  // Every line of the cell crosses `polygon` (its part beyond the source,
  // `shape`, with edge hyperplanes `edges`) before the face: the edges' one
  // strict sign and the separator (n, 0, 0, 0) > 0 (occluder first), each
  // by a Farkas combination of the cell's facets.
  void blocked(const Cone<Int>& cell, int polygon, const Polygon& shape, const std::vector<Vec6<Int>>& edges,
               const Vec6<Int>& separator);
  // Every line of the cell crosses the interior of `polygon`, which lies in
  // the target face's plane (a tie: "blocked O s tie", format 1.1).
  void blocked_tie(const Cone<Int>& cell, int polygon, const std::vector<Vec6<Int>>& edges);
  // The open cell holds no real line (decide_emptiness said Empty).
  void empty(const Cone<Int>& cell, const EmptinessResult<Int>& r);

  // The trees so far (the certificate's body for a HIDDEN answer).
  std::string text() const { return done_ + out_.str(); }
  // Facts that could not be made (the checker would reject them).
  long uncertified() const { return cells_.stats.uncertified; }
  const CertificateStats& stats() const { return cells_.stats; }

 private:
  std::string farkas(const Cone<Int>& cell, const Vec6<Int>& target);
  CellCertifier cells_;
  std::string done_;         // the finished pieces' records (and the cuts)
  std::ostringstream out_;   // the current piece's
  CertificateStats at_piece_;  // the counts when the current piece began
};

}  // namespace psp
