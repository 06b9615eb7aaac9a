// A small exact simplex specialised to the cut test (SPEC §4).
//
// Question: is the linear functional h non-positive on the closed cone
// C = { x in R^6 : a_i . x >= 0 for all i }?  By Farkas' lemma this holds iff
// -h is a non-negative combination of the a_i, i.e. iff the system
//     sum_i lambda_i a_i = -h,   lambda >= 0                        (P)
// is feasible. (P) has only six equality rows whatever the number of
// constraints, so we solve it by phase-1 simplex with six artificials:
// either the artificials reach zero (then lambda is a Farkas certificate) or
// the phase-1 optimum is positive, and its dual solution is a point x in C
// with h . x > 0 (a witness). Working on (P) rather than on C avoids the
// normalisation trouble of the root cone, which is not pointed.
//
// Pivoting is fraction-free (Edmonds / Bareiss): the tableau holds integers
// D * B^-1 [A | I | b] where D is the last pivot, so every division is
// exact. Bland's rule (smallest entering index, smallest leaving basis
// index among ratio ties) prevents cycling on these very degenerate
// homogeneous problems. proofs-notes/lp-decides-cut.md has the argument.
#pragma once

#include "exact/arith.hpp"
#include "exact/plucker.hpp"

#include <stdexcept>
#include <vector>

namespace psp {

template <class T>
struct FarkasAnswer {
  bool nonpositive = false;  // h <= 0 on C: lambda is a certificate
  std::vector<T> lambda;     // sum_i lambda_i a_i = -denominator * h, lambda >= 0
  T denominator = 1;         // > 0
  Vec6<T> witness{};         // when !nonpositive: a_i . witness >= 0, h . witness > 0
  int pivots = 0;
};

struct SimplexOptions {
  double tolerance = 0;   // float build only; the exact build ignores it
  int max_pivots = 100000;
};

template <class T>
FarkasAnswer<T> farkas_nonpositive(const std::vector<Vec6<T>>& a, const Vec6<T>& h,
                                   const SimplexOptions& options = {}) {
  using A = Arith<T>;
  const int m = static_cast<int>(a.size());
  const int cols = m + 7;  // lambda | artificials | rhs
  const int rhs = m + 6;
  std::vector<T> M(static_cast<size_t>(7 * cols), T(0));
  auto at = [&](int row, int col) -> T& { return M[static_cast<size_t>(row * cols + col)]; };
  int flip[6];
  for (int k = 0; k < 6; ++k) {
    const T b = -h[k];
    flip[k] = A::sign(b) < 0 ? -1 : 1;
    for (int j = 0; j < m; ++j) at(k, j) = flip[k] < 0 ? T(-a[j][k]) : a[j][k];
    at(k, m + k) = 1;
    at(k, rhs) = flip[k] < 0 ? T(-b) : b;
  }
  for (int j = 0; j < m; ++j) {
    T s = 0;
    for (int k = 0; k < 6; ++k) s -= at(k, j);
    at(6, j) = s;
  }
  {
    T s = 0;
    for (int k = 0; k < 6; ++k) s -= at(k, rhs);
    at(6, rhs) = s;
  }
  int basis[6];
  for (int k = 0; k < 6; ++k) basis[k] = m + k;
  T D = 1, scratch = 0, ratio_l = 0, ratio_r = 0;
  FarkasAnswer<T> out;
  const double tol = options.tolerance;

  for (;;) {
    int enter = -1;
    for (int j = 0; j < m + 6; ++j)
      if (A::sign(at(6, j), tol) < 0) {
        enter = j;
        break;
      }
    if (enter < 0) break;  // optimal
    int leave = -1;
    for (int k = 0; k < 6; ++k) {
      if (A::sign(at(k, enter), tol) <= 0) continue;
      if (leave < 0) {
        leave = k;
        continue;
      }
      // ratio_k < ratio_leave  <=>  rhs_k * piv_leave < rhs_leave * piv_k
      ratio_l = at(k, rhs) * at(leave, enter);
      ratio_r = at(leave, rhs) * at(k, enter);
      const int cmp = A::sign(T(ratio_l - ratio_r), tol);
      if (cmp < 0 || (cmp == 0 && basis[k] < basis[leave])) leave = k;
    }
    if (leave < 0) throw std::logic_error("phase-1 simplex unbounded (impossible)");
    if (++out.pivots > options.max_pivots)
      throw std::runtime_error("simplex exceeded its pivot limit");
    const T p = at(leave, enter);
    for (int i = 0; i < 7; ++i) {
      if (i == leave) continue;
      const T q = at(i, enter);  // copied: the loop below overwrites it
      for (int j = 0; j < cols; ++j)
        A::pivot(at(i, j), at(i, j), p, q, at(leave, j), D, scratch);
    }
    D = p;
    basis[leave] = enter;
  }

  out.denominator = D;
  if (A::sign(at(6, rhs), tol) == 0) {
    out.nonpositive = true;
    out.lambda.assign(static_cast<size_t>(m), T(0));
    for (int k = 0; k < 6; ++k)
      if (basis[k] < m) out.lambda[static_cast<size_t>(basis[k])] = at(k, rhs);
  } else {
    // Dual of phase 1: y_k = 1 - (reduced cost of artificial k) / D; the
    // point is x = -flip * y, scaled by D to stay integral.
    for (int k = 0; k < 6; ++k) {
      T v = D - at(6, m + k);
      out.witness[k] = flip[k] < 0 ? v : T(-v);
    }
  }
  return out;
}

}  // namespace psp
