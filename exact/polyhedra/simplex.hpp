// A small exact simplex: "is the vector b a non-negative combination of the
// columns c_1..c_m?" (cone membership), in any dimension d.
//
// The cut test (SPEC §4) asks it with d = 6: h <= 0 on the cone
// C = { x : a_i . x >= 0 } iff -h is a non-negative combination of the a_i
// (Farkas), whatever the number of constraints. The emptiness certificates
// (issue 4) ask it with d = 21 (symmetric 6x6 matrices).
//
// Phase 1 with d artificials on  sum_j lambda_j c_j = b, lambda >= 0: either
// the artificials reach zero (lambda is the certificate) or the phase-1
// optimum is positive, and its dual solution y has c_j . y <= 0 for every j
// and b . y > 0 (a separating witness). Working on this form rather than on
// C avoids the normalisation trouble of the root cone, which is not pointed.
//
// Pivoting is fraction-free (Edmonds / Bareiss): the tableau holds integers
// D * B^-1 [A | I | b] where D is the last pivot, so every division is
// exact. Bland's rule (smallest entering index, smallest leaving basis
// index among ratio ties) prevents cycling on these very degenerate
// problems. proofs-notes/lp-decides-cut.md has the argument.
#pragma once

#include "exact/core/arith.hpp"
#include "exact/core/plucker.hpp"

#include <optional>
#include <stdexcept>
#include <vector>

namespace psp {

struct SimplexOptions {
  double tolerance = 0;   // float build only; the exact build ignores it
  int max_pivots = 100000;
};

template <class T>
struct MembershipAnswer {
  bool member = false;     // b = sum lambda_j c_j / denominator with lambda >= 0
  std::vector<T> lambda;   // size m
  T denominator = 1;       // > 0
  std::vector<T> witness;  // when !member: c_j . w <= 0 for all j, b . w > 0
  int pivots = 0;
  std::vector<int> basis;  // the final basis: columns < m are lambdas, m + k artificial k
};

template <class T>
MembershipAnswer<T> cone_membership(const std::vector<std::vector<T>>& columns,
                                    const std::vector<T>& b, const SimplexOptions& options = {}) {
  using A = Arith<T>;
  const int d = static_cast<int>(b.size());
  const int m = static_cast<int>(columns.size());
  const int cols = m + d + 1;  // lambda | artificials | rhs
  const int rhs = m + d;
  const int obj = d;           // the objective row
  std::vector<T> M(static_cast<size_t>((d + 1) * cols), T(0));
  auto at = [&](int row, int col) -> T& { return M[static_cast<size_t>(row * cols + col)]; };
  std::vector<int> flip(static_cast<size_t>(d));
  for (int k = 0; k < d; ++k) {
    flip[static_cast<size_t>(k)] = A::sign(b[static_cast<size_t>(k)]) < 0 ? -1 : 1;
    const bool neg = flip[static_cast<size_t>(k)] < 0;
    for (int j = 0; j < m; ++j) {
      const T& c = columns[static_cast<size_t>(j)][static_cast<size_t>(k)];
      at(k, j) = neg ? T(-c) : c;
    }
    at(k, m + k) = 1;
    at(k, rhs) = neg ? T(-b[static_cast<size_t>(k)]) : b[static_cast<size_t>(k)];
  }
  for (int j = 0; j < m; ++j) {
    T s = 0;
    for (int k = 0; k < d; ++k) s -= at(k, j);
    at(obj, j) = s;
  }
  {
    T s = 0;
    for (int k = 0; k < d; ++k) s -= at(k, rhs);
    at(obj, rhs) = s;
  }
  std::vector<int> basis(static_cast<size_t>(d));
  for (int k = 0; k < d; ++k) basis[static_cast<size_t>(k)] = m + k;
  T D = 1, scratch = 0, ratio_l = 0, ratio_r = 0;
  MembershipAnswer<T> out;
  // The tableau holds D times the true values: a float tolerance scales with D.
  double tol = options.tolerance;

  for (;;) {
    if (!A::exact) tol = options.tolerance * A::magnitude(D);
    int enter = -1;
    for (int j = 0; j < m + d; ++j)
      if (A::sign(at(obj, j), tol) < 0) {
        enter = j;
        break;
      }
    if (enter < 0) break;  // optimal
    int leave = -1;
    for (int k = 0; k < d; ++k) {
      if (A::sign(at(k, enter), tol) <= 0) continue;
      if (leave < 0) {
        leave = k;
        continue;
      }
      // ratio_k < ratio_leave  <=>  rhs_k * piv_leave < rhs_leave * piv_k
      ratio_l = at(k, rhs) * at(leave, enter);
      ratio_r = at(leave, rhs) * at(k, enter);
      const int cmp = A::sign(T(ratio_l - ratio_r), tol);
      if (cmp < 0 || (cmp == 0 && basis[static_cast<size_t>(k)] < basis[static_cast<size_t>(leave)]))
        leave = k;
    }
    if (leave < 0) throw std::logic_error("phase-1 simplex unbounded (impossible)");
    if (++out.pivots > options.max_pivots)
      throw std::runtime_error("simplex exceeded its pivot limit");
    const T p = at(leave, enter);
    for (int i = 0; i <= d; ++i) {
      if (i == leave) continue;
      const T q = at(i, enter);  // copied: the loop below overwrites it
      for (int j = 0; j < cols; ++j)
        A::pivot(at(i, j), at(i, j), p, q, at(leave, j), D, scratch);
    }
    D = p;
    basis[static_cast<size_t>(leave)] = enter;
  }

  out.denominator = D;
  out.basis = basis;
  if (A::sign(at(obj, rhs), tol) == 0) {
    out.member = true;
    out.lambda.assign(static_cast<size_t>(m), T(0));
    for (int k = 0; k < d; ++k)
      if (basis[static_cast<size_t>(k)] < m)
        out.lambda[static_cast<size_t>(basis[static_cast<size_t>(k)])] = at(k, rhs);
  } else {
    // Dual of phase 1: y_k = 1 - (reduced cost of artificial k) / D; undo the
    // row flips, scaled by D to stay integral.
    out.witness.resize(static_cast<size_t>(d));
    for (int k = 0; k < d; ++k) {
      const T v = D - at(obj, m + k);
      out.witness[static_cast<size_t>(k)] = flip[static_cast<size_t>(k)] < 0 ? T(-v) : v;
    }
  }
  return out;
}

// The cut test's question in R^6: is h <= 0 on C = {a_i . x >= 0}?
template <class T>
struct FarkasAnswer {
  bool nonpositive = false;  // h <= 0 on C: lambda is a certificate
  std::vector<T> lambda;     // sum_i lambda_i a_i = -denominator * h, lambda >= 0
  T denominator = 1;         // > 0
  Vec6<T> witness{};         // when !nonpositive: a_i . witness >= 0, h . witness > 0
  int pivots = 0;
};

template <class T>
FarkasAnswer<T> farkas_nonpositive(const std::vector<Vec6<T>>& a, const Vec6<T>& h,
                                   const SimplexOptions& options = {}) {
  std::vector<std::vector<T>> columns;
  columns.reserve(a.size());
  for (const auto& row : a) columns.emplace_back(row.begin(), row.end());
  std::vector<T> target(6);
  for (int k = 0; k < 6; ++k) target[static_cast<size_t>(k)] = -h[k];
  MembershipAnswer<T> r = cone_membership(columns, target, options);
  FarkasAnswer<T> out;
  out.nonpositive = r.member;
  out.lambda = std::move(r.lambda);
  out.denominator = r.denominator;
  out.pivots = r.pivots;
  // The membership witness w has a_i . w <= 0 and -h . w > 0: x = -w is a
  // point of C with h . x > 0.
  if (!r.member)
    for (int k = 0; k < 6; ++k) out.witness[k] = -r.witness[static_cast<size_t>(k)];
  return out;
}

// Cone membership for integer data, guided by floating point: the double
// simplex (the same template) proposes a basis, the exact solution on that
// basis is computed by fraction-free elimination and checked (lambda >= 0,
// artificials 0); only when that fails does the exact simplex run. The
// answer is always exact and checked (proofs-notes/lp-decides-cut.md).
struct GuidedStats {
  long guided = 0, fallbacks = 0;
};
MembershipAnswer<Int> cone_membership_guided(const std::vector<std::vector<Int>>& columns,
                                             const std::vector<Int>& b, GuidedStats* stats = nullptr);

// The cut test's Farkas question, guided: lambda with sum lambda_i a_i = D t, or nullopt
// when t is not in the cone of the a_i.
struct FarkasCombination {
  std::vector<Int> lambda;  // >= 0
  Int denominator;          // > 0
};
std::optional<FarkasCombination> farkas_combination(const std::vector<Vec6<Int>>& a,
                                                    const Vec6<Int>& t, GuidedStats* stats = nullptr);
// The same over rows held elsewhere (a cone's store): no copies of them.
std::optional<FarkasCombination> farkas_combination(const std::vector<const Vec6<Int>*>& a,
                                                    const Vec6<Int>& t, GuidedStats* stats = nullptr);

}  // namespace psp
