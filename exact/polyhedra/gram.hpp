// The Gram matrix of a cone's generators under the side form, with the two
// predicates the copositivity search asks of an index set J (grassmann.hpp):
//   negative_point(J): is M_J nonsingular with M_J x = -1 solved by x > 0?
//   zero_point(J):     is M_J singular with a unique, strictly positive null
//                      vector, the generators of J independent?
// where M = sigma [side(g_i, g_j)].
//
// PlainGram computes in T's own arithmetic (exact for Int, toleranced for
// double). FilteredGram (Int only) first decides each sign with intervals
// (exact/core/interval.hpp) and falls back to exact integers only when an
// interval contains zero; it gives the same answers as PlainGram<Int>. Its
// constructor, negative_point and zero_point compute in round-to-nearest
// whatever mode the caller is in (RoundToNearestScope), which the intervals'
// error bound assumes.
#pragma once

#include "exact/core/arith.hpp"
#include "exact/core/interval.hpp"
#include "exact/core/plucker.hpp"
#include "exact/polyhedra/small_linear.hpp"

#include <deque>
#include <stdexcept>
#include <vector>

namespace psp {

// Determinant of a k x k row-major matrix, k <= 4, by cofactor expansion
// (no division: usable with Int and Interval alike; no allocation).
template <class X>
X small_det(const X* m, int k) {
  auto d2 = [&](int r, int a, int b) -> X { return X(m[r * k + a] * m[(r + 1) * k + b]) - X(m[r * k + b] * m[(r + 1) * k + a]); };
  if (k == 1) return m[0];
  if (k == 2) return d2(0, 0, 1);
  if (k == 3)
    return X(m[0] * d2(1, 1, 2)) - X(m[1] * d2(1, 0, 2)) + X(m[2] * d2(1, 0, 1));
  // k == 4: expand along the first two rows (Laplace), six 2x2 products.
  return X(d2(0, 0, 1) * d2(2, 2, 3)) - X(d2(0, 0, 2) * d2(2, 1, 3)) +
         X(d2(0, 0, 3) * d2(2, 1, 2)) + X(d2(0, 1, 2) * d2(2, 0, 3)) -
         X(d2(0, 1, 3) * d2(2, 0, 2)) + X(d2(0, 2, 3) * d2(2, 0, 1));
}

// A cone's generators without copying its rays: pointers into its store,
// plus owned vectors (the negated lineality basis).
template <class T>
struct Generators {
  std::vector<const Vec6<T>*> ptr;
  std::deque<Vec6<T>> owned;
  size_t size() const { return ptr.size(); }
  const Vec6<T>& operator[](size_t i) const { return *ptr[i]; }
  void add(const Vec6<T>& v) { ptr.push_back(&v); }
  void add_owned(const Vec6<T>& v) {
    owned.push_back(v);
    ptr.push_back(&owned.back());
  }
};

namespace gram_detail {
// The Cramer data of M_J x = -1: det and the numerators, in X.
template <class X, class Entry>
void cramer(const std::vector<int>& j, const Entry& entry, X minus_one, X& det,
            std::vector<X>& num) {
  const int k = static_cast<int>(j.size());
  if (k > 4) throw std::logic_error("cramer: index sets have at most 4 elements");
  X a[16], b[16];
  for (int r = 0; r < k; ++r)
    for (int c = 0; c < k; ++c) a[r * k + c] = entry(j[static_cast<size_t>(r)], j[static_cast<size_t>(c)]);
  det = small_det(a, k);
  num.resize(static_cast<size_t>(k));
  for (int i = 0; i < k; ++i) {
    for (int t = 0; t < k * k; ++t) b[t] = a[t];
    for (int r = 0; r < k; ++r) b[r * k + i] = minus_one;
    num[static_cast<size_t>(i)] = small_det(b, k);
  }
}

// True when the generators j are linearly independent and M_J has a unique,
// strictly positive null vector v (returned), in the field F.
template <class T, class F>
bool unique_positive_null(const Generators<T>& g, const std::vector<int>& j,
                          const Matrix<F>& mj, std::vector<F>& v, double tol) {
  Matrix<F> gens(j.size(), std::vector<F>(6));
  for (size_t r = 0; r < j.size(); ++r)
    for (int k = 0; k < 6; ++k) gens[r][static_cast<size_t>(k)] = F(g[static_cast<size_t>(j[r])][k]);
  if (rank_of(gens, tol) != static_cast<int>(j.size())) return false;
  v = unique_null_vector(mj, tol);
  if (v.empty()) return false;
  const int s = Arith<F>::sign(v[0], tol);
  if (s == 0) return false;
  for (const auto& c : v)
    if (Arith<F>::sign(c, tol) != s) return false;
  if (s < 0)
    for (auto& c : v) c = -c;
  return true;
}
}  // namespace gram_detail

// Both Gram classes answer for M = sigma * G, sigma = +1 or -1, where G is
// the Gram matrix of the generators, possibly each scaled by a positive
// factor (which changes neither the signs of G nor which index sets admit a
// positive solution in the minimal case; see proofs-notes/copositivity.md).
// Points are returned as coefficients of generators(i) below.
template <class T>
class PlainGram {
 public:
  using F = typename Arith<T>::Field;
  PlainGram(const Generators<T>& g, double tol) : g_(g), tol_(tol) {
    const size_t n = g.size();
    m_.assign(n, std::vector<T>(n));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i; j < n; ++j) m_[i][j] = m_[j][i] = side(g[i], g[j]);
  }
  int size() const { return static_cast<int>(m_.size()); }
  // The generator point x_j multiplies (the unscaled one here).
  Vec6<F> generator(int i) const {
    Vec6<F> v;
    for (int k = 0; k < 6; ++k) v[k] = F(g_[static_cast<size_t>(i)][k]);
    return v;
  }
  int sign(int i, int j, int sigma) const {
    return sigma * Arith<T>::sign(m_[static_cast<size_t>(i)][static_cast<size_t>(j)], tol_);
  }
  bool negative_point(const std::vector<int>& j, int sigma, std::vector<F>& x) const {
    Matrix<F> a = sub(j, sigma);
    if (!solve_square(a, std::vector<F>(j.size(), F(-1)), x, tol_)) return false;
    for (const auto& v : x)
      if (Arith<F>::sign(v, tol_) <= 0) return false;
    return true;
  }
  bool zero_point(const std::vector<int>& j, int sigma, std::vector<F>& v) const {
    return gram_detail::unique_positive_null(g_, j, sub(j, sigma), v, tol_);
  }
  long fallbacks = 0;  // none: every answer is computed in T

 private:
  Matrix<F> sub(const std::vector<int>& j, int sigma) const {
    Matrix<F> a(j.size(), std::vector<F>(j.size()));
    for (size_t r = 0; r < j.size(); ++r)
      for (size_t c = 0; c < j.size(); ++c) {
        a[r][c] = F(m_[static_cast<size_t>(j[r])][static_cast<size_t>(j[c])]);
        if (sigma < 0) a[r][c] = -a[r][c];
      }
    return a;
  }
  const Generators<T>& g_;
  double tol_;
  std::vector<std::vector<T>> m_;
};

// The exact build's Gram: generator i is scaled by 2^(S - s_i), s_i its bit
// length and S the largest, so that the enclosures (each generator's own,
// from the vector store) describe one uniformly scaled integer matrix.
class FilteredGram {
 public:
  using F = Rat;
  // approx[i]: generator i scaled by 2^-s_i and rounded to doubles, each
  // coordinate within a relative 2^-52 (plus 2^-1073) of the exact one (the
  // vector store's Filter<Int>::approx); bits[i] = s_i.
  FilteredGram(const Generators<Int>& g, const std::vector<std::array<double, 6>>& approx,
               const std::vector<long>& bits);
  int size() const { return n_; }
  Vec6<Rat> generator(int i) const;  // the scaled generator
  int sign(int i, int j, int sigma);
  bool negative_point(const std::vector<int>& j, int sigma, std::vector<Rat>& x);
  bool zero_point(const std::vector<int>& j, int sigma, std::vector<Rat>& v);
  long fallbacks = 0;  // decisions that needed exact integers
  // false: negative_point may answer true from the intervals alone, leaving
  // x empty (the caller needs only whether a witness exists).
  bool points = true;
  // The enclosure of G_ij of the scaled generators, times 2^-2S (computed in
  // round-to-nearest whatever the caller's mode: a RoundToNearestScope).
  const Interval& enclosure(int i, int j) const { return approx_[static_cast<size_t>(i * n_ + j)]; }

 private:
  const Int& exact(int i, int j);  // the scaled G_ij
  const Generators<Int>& g_;
  int n_;
  long top_;                      // S
  std::vector<long> bits_;
  std::vector<Interval> approx_;  // G_ij of the scaled generators, times 2^-2S
  std::vector<Int> exact_;        // allocated at the first fallback
  std::vector<char> have_exact_;
};

}  // namespace psp
