// The leaf facts of a from-region (HIDDEN) certificate, one function each
// (docs/visible-certificate-format.md, proofs-notes/visible-certificates.md).
// A leaf is an open cell {a . x > 0 : a in `a`} of Plücker space: the root
// constraints of its tree followed by the split halfspaces on its path.
// Each function checks its fact by exact integer arithmetic and fails
// through Lines (naming the certificate's line) when it does not hold.
#pragma once

#include "checker/linalg.hpp"
#include "checker/lines.hpp"
#include "exact/core/scene.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace psp::check::visible {

using Rows = std::vector<Vec6<Int>>;
using Tokens = std::vector<std::string>;

// The longest number a visible certificate may hold, in characters: it
// bounds the cost of every product (docs/trust-base.md).
constexpr size_t kMaxNumberChars = 10000;

// The next fact of the file, every token at most kMaxNumberChars long
// (malformed otherwise); false at the end of the file.
bool next_fact(Lines& in, Tokens& tok);

// h_i with h_i . x = side(x, v_i v_{i+1}), for the polygon's edges in order.
Rows edge_hyperplanes(const Polygon& polygon);

// "infeasible k (tag num)*": sum num a_tag = 0 with num >= 0, not all zero,
// so no x has a . x > 0 for every row: the open cell is empty.
void infeasible(const Lines& in, const Tokens& tok, const Rows& a);

// What a blocked leaf is checked against.
struct Blocking {
  const Scene* scene = nullptr;
  const std::vector<int>* target = nullptr;
  const Polygon* face = nullptr;              // F+, the tree's face beyond the source
  int face_index = -1;                        // F in the scene
  std::function<const Polygon*(int)> beyond;  // P+ of a polygon, nullptr when none
  int minor = 0;                              // PSPVCERT 1.minor: ties from 1.1
};

// "blocked O s n0 n1 n2 c", then "side i den k (tag num)*" for each edge i
// of O+ in order (den * s * h_i = sum num a_tag) and "before den k (tag
// num)*" ((n, 0, 0, 0) likewise): every line of the open cell crosses O+'s
// interior, and crosses it before F+'s (the plane n . x = c has O+ below,
// F+ above). Reads the facts after `tok` from `in`.
// Or (format 1.1) "blocked O s tie" and the side facts, no "before": O+
// lies in F+'s plane and is no face of the target, so every line of the
// open cell meets O+'s interior where it meets F+'s plane -- the same point
// as F+, a tie, never a first hit in the target (SPEC §8's witness meets no
// other closed polygon; proofs-notes/visible-certificates.md, "Ties").
void blocked(Lines& in, const Tokens& tok, const Rows& a, const Blocking& b);

// "empty k t1..tk s [zero x] tree": s Q >= 0 on the closed region of the
// listed constraints, which holds the cell (rules.hpp, Rules 6 and 7).
// The enumeration is charged to `budget`, weighted by the numbers' length.
void empty(const Lines& in, const Tokens& tok, const Rows& a, WorkBudget& budget, long& splits, long& regions);

}  // namespace psp::check::visible
