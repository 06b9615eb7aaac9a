// Does a cell contain a real line? (SPEC §6, the paper's Section 3.2)
//
// The complete test: the open cone meets the Klein quadric iff Q takes both
// strict signs on the closed cone (proofs-notes/emptiness.md). A generator
// of each sign decides at once. Otherwise we decide whether Q (or -Q) is
// copositive on the cone: with the generators g_1..g_N (rays, and +-l for the
// lineality basis) and M = sigma [side(g_i, g_j)], Q takes the sign -sigma
// somewhere iff some index set J, connected in the graph of negative entries
// of M and of size <= 4 (Q has signature (3,3)), has M_J x = -1 with a
// solution x > 0 (proofs-notes/copositivity.md). Every answer comes with
// exact points.
//
// The paper's 1-skeleton test is here too, for comparison only.
#pragma once

#include "exact/cone.hpp"
#include "exact/connected_subsets.hpp"
#include "exact/small_linear.hpp"

#include <optional>

namespace psp {

template <class T>
struct EmptinessResult {
  using F = typename Arith<T>::Field;
  Emptiness verdict = Emptiness::Unknown;
  int q_sign = 0;         // Empty: +1 when Q >= 0 on the cone, -1 when Q <= 0
  bool touches = false;   // Empty, and Q = 0 at a nonzero point of the cone
  std::optional<Vec6<F>> positive, negative, zero;  // points of the closed cone
  long subsets = 0;       // index sets examined by the copositivity search
};

namespace grassmann_detail {

template <class T>
std::vector<Vec6<T>> generators(const Cone<T>& c) {
  std::vector<Vec6<T>> g = c.rays;
  for (const auto& l : c.lineality) {
    g.push_back(l);
    g.push_back(negated(l));
  }
  return g;
}

template <class T>
Vec6<typename Arith<T>::Field> combination(const std::vector<Vec6<T>>& g,
                                            const std::vector<int>& index,
                                            const std::vector<typename Arith<T>::Field>& x) {
  using F = typename Arith<T>::Field;
  Vec6<F> y;
  for (auto& c : y) c = 0;
  for (size_t j = 0; j < index.size(); ++j)
    for (int k = 0; k < 6; ++k) y[k] += x[j] * F(g[static_cast<size_t>(index[j])][k]);
  return y;
}

template <class T>
std::vector<std::vector<int>> negative_graph(const Matrix<T>& m, double tol) {
  const size_t n = m.size();
  std::vector<std::vector<int>> adj(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (i != j && Arith<T>::sign(m[i][j], tol) < 0) adj[i].push_back(static_cast<int>(j));
  return adj;
}

// A point of the cone where x^T M x < 0 (M = sigma * Gram), if any.
template <class T>
std::optional<Vec6<typename Arith<T>::Field>> find_negative(const std::vector<Vec6<T>>& g,
                                                            const Matrix<T>& m, long& subsets,
                                                            double tol) {
  using F = typename Arith<T>::Field;
  std::optional<Vec6<F>> found;
  // A minimal witness set has at most 4 elements (signature argument).
  for_each_connected_subset(negative_graph(m, tol), 4, [&](const std::vector<int>& j) {
    if (j.size() < 2) return false;
    ++subsets;
    Matrix<F> a(j.size(), std::vector<F>(j.size()));
    for (size_t r = 0; r < j.size(); ++r)
      for (size_t c = 0; c < j.size(); ++c)
        a[r][c] = F(m[static_cast<size_t>(j[r])][static_cast<size_t>(j[c])]);
    std::vector<F> x;
    if (!solve_square(a, std::vector<F>(j.size(), F(-1)), x, tol)) return false;
    for (const auto& v : x)
      if (Arith<F>::sign(v, tol) <= 0) return false;
    found = combination(g, j, x);
    return true;
  });
  return found;
}

// A nonzero point of the cone where x^T M x = 0, given that M is copositive
// on the generators and no generator is a zero.
template <class T>
std::optional<Vec6<typename Arith<T>::Field>> find_zero(const std::vector<Vec6<T>>& g,
                                                        const Matrix<T>& m, long& subsets,
                                                        double tol) {
  using F = typename Arith<T>::Field;
  std::optional<Vec6<F>> found;
  // A minimal zero has at most 3 generators (signature argument).
  for_each_connected_subset(negative_graph(m, tol), 3, [&](const std::vector<int>& j) {
    if (j.size() < 2) return false;
    ++subsets;
    Matrix<F> gens(j.size(), std::vector<F>(6));
    for (size_t r = 0; r < j.size(); ++r)
      for (int k = 0; k < 6; ++k) gens[r][static_cast<size_t>(k)] = F(g[static_cast<size_t>(j[r])][k]);
    if (rank_of(gens, tol) != static_cast<int>(j.size())) return false;  // dependent
    Matrix<F> a(j.size(), std::vector<F>(j.size()));
    for (size_t r = 0; r < j.size(); ++r)
      for (size_t c = 0; c < j.size(); ++c)
        a[r][c] = F(m[static_cast<size_t>(j[r])][static_cast<size_t>(j[c])]);
    std::vector<F> v = unique_null_vector(a, tol);
    if (v.empty()) return false;
    const int s = Arith<F>::sign(v[0], tol);
    for (const auto& c : v)
      if (Arith<F>::sign(c, tol) != s || s == 0) return false;
    if (s < 0)
      for (auto& c : v) c = -c;
    found = combination(g, j, v);
    return true;
  });
  return found;
}

}  // namespace grassmann_detail

template <class T>
EmptinessResult<T> decide_emptiness(const Cone<T>& c, double tol = 0) {
  using namespace grassmann_detail;
  using F = typename Arith<T>::Field;
  EmptinessResult<T> out;
  const auto g = generators(c);
  const size_t n = g.size();
  auto to_field = [](const Vec6<T>& v) {
    Vec6<F> r;
    for (int k = 0; k < 6; ++k) r[k] = F(v[k]);
    return r;
  };
  std::vector<int> q(n);
  for (size_t i = 0; i < n; ++i) {
    q[i] = Arith<T>::sign(grassmann(g[i]), tol);
    if (q[i] > 0 && !out.positive) out.positive = to_field(g[i]);
    if (q[i] < 0 && !out.negative) out.negative = to_field(g[i]);
  }
  if (out.positive && out.negative) {
    out.verdict = Emptiness::NonEmpty;
    return out;
  }
  Matrix<T> m(n, std::vector<T>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) m[i][j] = m[j][i] = side(g[i], g[j]);
  auto flipped = [&]() {
    Matrix<T> r = m;
    for (auto& row : r)
      for (auto& v : row) v = -v;
    return r;
  };
  if (!out.negative) out.negative = find_negative(g, m, out.subsets, tol);
  if (!out.positive) out.positive = find_negative(g, flipped(), out.subsets, tol);
  if (out.positive && out.negative) {
    out.verdict = Emptiness::NonEmpty;
    return out;
  }
  if (!out.positive && !out.negative)
    throw std::logic_error("Q vanishes on a full-dimensional cone");
  out.verdict = Emptiness::Empty;
  out.q_sign = out.positive ? 1 : -1;
  for (size_t i = 0; i < n && !out.zero; ++i)
    if (q[i] == 0) out.zero = to_field(g[i]);
  if (!out.zero) out.zero = find_zero(g, out.q_sign > 0 ? m : flipped(), out.subsets, tol);
  out.touches = out.zero.has_value();
  return out;
}

// The paper's test: does the quadric meet a ray, or an edge [u, v] of the
// 1-skeleton? Only defined for pointed cones.
struct SkeletonResult {
  bool applicable = false;
  bool meets = false;
  int ray = -1;                    // a ray on the quadric, or
  std::pair<int, int> edge{-1, -1};  // an edge that crosses or touches it
};

// Does Q(t u + (1-t) v) vanish for some t in [0, 1]? Exact sign logic on the
// quadratic's coefficients and discriminant, no square roots.
template <class T>
bool segment_meets_quadric(const Vec6<T>& u, const Vec6<T>& v, double tol = 0) {
  const T qu = grassmann(u), qv = grassmann(v), s = side(u, v);
  const int su = Arith<T>::sign(qu, tol), sv = Arith<T>::sign(qv, tol);
  if (su * sv <= 0) return true;  // an endpoint on it, or a sign change
  // f(t) = qv + t (s - 2 qv) + t^2 (qu + qv - s); make both ends positive.
  T alpha = qu + qv - s, beta = s - 2 * qv, gamma = qv;
  if (su < 0) {
    alpha = -alpha;
    beta = -beta;
    gamma = -gamma;
  }
  if (Arith<T>::sign(alpha, tol) <= 0) return false;  // concave: min at an end
  if (Arith<T>::sign(beta, tol) >= 0) return false;   // vertex at t <= 0
  if (Arith<T>::sign(T(2 * alpha + beta), tol) <= 0) return false;  // vertex at t >= 1
  return Arith<T>::sign(T(beta * beta - 4 * alpha * gamma), tol) >= 0;
}

template <class T>
SkeletonResult skeleton_meets_quadric(const Cone<T>& c, double tol = 0) {
  SkeletonResult r;
  if (!c.pointed()) return r;
  r.applicable = true;
  for (size_t i = 0; i < c.rays.size(); ++i)
    if (Arith<T>::sign(grassmann(c.rays[i]), tol) == 0) {
      r.meets = true;
      r.ray = static_cast<int>(i);
      return r;
    }
  for (const auto& [i, j] : ray_edges(c))
    if (segment_meets_quadric(c.rays[static_cast<size_t>(i)], c.rays[static_cast<size_t>(j)], tol)) {
      r.meets = true;
      r.edge = {i, j};
      return r;
    }
  return r;
}

}  // namespace psp
