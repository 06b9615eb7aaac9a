// Certificates for every decision of a build (issue 4), written as the tree
// is built, in the format of docs/certificate-format.md ("PSPCERT 1.0").
//
// For each node, in the order the depth-first builder visits it:
//   node v                      the node begins
//   drop t den k (tag num)*     the child dropped facet t: it is implied by
//                               the child's other facets (Farkas)
//   cut e x+ x-                 line e cuts the cell: two strictly interior
//                               points on opposite strict sides
//   side e s den k (tag num)*   line e does not cut: s * h_e is a
//                               non-negative combination of the cell's facets
//   nonempty v p q              a rational real line p->q strictly inside leaf v
//   empty v t zero? tree        the closed cell of v has t*Q >= 0: its rays
//                               (which the checker enumerates from the facets)
//                               have a non-negative Gram matrix, after the
//                               given polar splits
// proofs-notes/certificates.md proves each rule.
#pragma once

#include "exact/polyhedra/cone.hpp"
#include "exact/polyhedra/grassmann.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/tree/visibility.hpp"
#include "exact/polyhedra/simplex.hpp"

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace psp {

// A 6-vector as every certificate writes it: six integers, spaces between.
std::string ints(const Vec6<Int>& v);

struct CertificateStats {
  long cut = 0, side = 0, drop = 0, nonempty = 0, empty = 0, empty_splits = 0, zero = 0;
  long uncertified = 0;  // decisions no certificate could be produced for
  long uncertified_lines = 0, uncertified_farkas = 0, uncertified_empty = 0;
  double seconds = 0;    // time spent producing certificates
};

// A rational real line strictly inside the cone {a . x > 0 : a in constraints},
// from two points of the closed cone with Q > 0 and Q < 0, an interior
// point and the cone's rays (interior points near the rays usually give
// better-conditioned witnesses). Returns p, q with plucker(p, q) strictly
// inside.
std::optional<std::pair<Point3, Point3>> real_line_inside(const std::vector<Vec6<Int>>& constraints,
                                                          const Vec6<Rat>& positive,
                                                          const Vec6<Rat>& negative,
                                                          const Vec6<Int>& interior,
                                                          const std::vector<Vec6<Int>>& rays);

// The sum of a cone's rays: a strictly interior point of a pointed cone.
Vec6<Int> ray_sum(const Cone<Int>& cell);

// real_line_inside for a cell whose emptiness test found points with Q > 0
// and Q < 0 (r.positive, r.negative), from its facets and rays.
std::optional<std::pair<Point3, Point3>> real_line_in_cell(const Cone<Int>& cell, const EmptinessResult<Int>& r,
                                                           const Vec6<Int>& interior);

// Certificates about single cells, shared by the build's engine and the
// visibility trim (exact/tree/visibility.hpp). Each returns the text of a fact's
// arguments in docs/certificate-format.md; failures count as uncertified
// (and the checker then rejects the certificate).
class CellCertifier : public VisibilityFacts {
 public:
  using Cell = Cone<Int>;
  // A strictly interior point (the sum of the rays), cached per key.
  const Vec6<Int>& interior(const Cell& cell, long key);
  // "x+ x-": two strictly interior points on opposite strict sides of h.
  std::string cut_points(const Cell& cell, const Vec6<Int>& h, long key);
  // "den k tag num ...": target = (1/den) sum num_i a_{tag_i} over the
  // cell's facets, num_i >= 0.
  std::string farkas(const Cell& cell, const Vec6<Int>& target);
  // "tau [zero x] tree" of an empty cell (Q of sign tau on it).
  std::string empty(const Cell& cell, int tau, const std::optional<Vec6<Int>>& zero, long& splits);
  // "px py pz qx qy qz": a real line strictly inside a non-empty cell.
  std::optional<std::string> real_line(const Cell& cell, const EmptinessResult<Int>& r, long key);
  bool nonnegative_gram(const Cell& cell, int tau);
  // The visibility section's facts (exact/tree/visibility.hpp).
  void separator_fact(std::ostream& out, const Cell& cell, int id, const Vec6<Int>& normal, Side side, long key) override;
  void piece_fact(std::ostream& out, const Cell& half, const EmptinessResult<Int>& r, long key) override;

  CertificateStats stats;
  GuidedStats guided;

 private:
  std::string polar_split_tree(const Cell& cell, int tau, int depth, long& splits);
  Vec6<Int> interior_;
  long interior_key_ = -1;
};

// The engine wrapper that writes the certificate of a RayEngine build.
class CertifyingEngine {
 public:
  using Cell = Cone<Int>;
  CertifyingEngine(std::ostream& out, LeafAnalysisOptions options = {});

  Cell root(const PspTree& t);
  void begin_node(int node);
  Side decide(Cell& cell, int line);
  void split(const Cell& parent, int line, Cell& positive, Cell& negative);
  void at_leaf(Cell& cell, PspTree& tree, int node);
  void end_node(Cell& cell, PspTree& tree, int node);
  bool leaf_cells_needed() const { return true; }
  size_t mark() const { return inner.mark(); }
  void rollback(size_t m) { inner.rollback(m); }
  // After the build: the last emptiness facts, then "end" unless a
  // visibility section (exact/tree/visibility.hpp) is still to come.
  void finish(bool write_end = true);

  RayEngine inner;
  CellCertifier cells;
  CertificateStats& stats = cells.stats;
  const GuidedStats& lp_stats() const { return cells.guided; }

 private:
  struct Emptiness {  // a finished subtree all of whose leaves are empty
    int tau = 0;                     // the sign of Q on its cell; 0: certified below
    std::string facts;               // its certificates, not yet written
    std::optional<Vec6<Int>> zero;   // a nonzero point of its closed cell with Q = 0
    long empties = 0, zeros = 0, splits = 0;  // what the facts hold
  };
  Emptiness certify_empty(int node, const Cell& cell, int tau, const std::optional<Vec6<Int>>& zero);
  void write(const Emptiness& e);

  std::ostream& out_;
  const PspTree* tree_ = nullptr;
  int current_ = -1;
  std::vector<std::string> pending_drops_;  // stack: the next child's drop facts on top
  std::map<int, Emptiness> finished_;       // all-empty subtrees whose parent has not ended
};

}  // namespace psp
