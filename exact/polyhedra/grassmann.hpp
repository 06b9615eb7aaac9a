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

#include "exact/polyhedra/cone.hpp"
#include "exact/polyhedra/connected_subsets.hpp"
#include "exact/polyhedra/gram.hpp"
#include "exact/polyhedra/small_linear.hpp"

#include <optional>
#include <type_traits>

namespace psp {

template <class T>
struct EmptinessResult {
  using F = typename Arith<T>::Field;
  Emptiness verdict = Emptiness::Unknown;
  int q_sign = 0;         // Empty: +1 when Q >= 0 on the cone, -1 when Q <= 0
  bool touches = false;   // Empty, and Q = 0 at a nonzero point of the cone
  std::optional<Vec6<F>> positive, negative, zero;  // points of the closed cone
  long subsets = 0;       // index sets examined by the copositivity search
  long exact_fallbacks = 0;  // of the interval filter (exact build)
};

namespace grassmann_detail {

template <class T>
Generators<T> generators(const Cone<T>& c) {
  Generators<T> g;
  for (size_t i = 0; i < c.ray_count(); ++i) g.add(c.ray(i));
  for (const auto& l : c.lineality) {
    g.add(l);
    g.add_owned(negated(l));
  }
  return g;
}

template <class Gram, class F>
Vec6<F> combination(const Gram& m, const std::vector<int>& index, const std::vector<F>& x) {
  Vec6<F> y;
  for (auto& c : y) c = 0;
  for (size_t j = 0; j < index.size(); ++j) {
    const Vec6<F> g = m.generator(index[j]);
    for (int k = 0; k < 6; ++k) y[k] += x[j] * g[k];
  }
  return y;
}

template <class Gram>
std::vector<std::vector<int>> negative_graph(Gram& m, int sigma) {
  const int n = m.size();
  std::vector<std::vector<int>> adj(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (m.sign(i, j, sigma) < 0) {
        adj[static_cast<size_t>(i)].push_back(j);
        adj[static_cast<size_t>(j)].push_back(i);
      }
  return adj;
}

// A point of the cone where x^T M x < 0, if any. A minimal witness set has
// at most 4 elements (the signature argument of proofs-notes/copositivity.md).
template <class Gram>
std::optional<Vec6<typename Gram::F>> find_negative(Gram& m, int sigma, long& subsets) {
  std::optional<Vec6<typename Gram::F>> found;
  for_each_connected_subset(negative_graph(m, sigma), 4, [&](const std::vector<int>& j) {
    if (j.size() < 2) return false;
    ++subsets;
    std::vector<typename Gram::F> x;
    if (!m.negative_point(j, sigma, x)) return false;
    // x empty: the witness exists, its coordinates were not asked for.
    found = x.empty() ? Vec6<typename Gram::F>{} : combination(m, j, x);
    return true;
  });
  return found;
}

// A nonzero point of the cone where x^T M x = 0, given that M is copositive
// on the generators and no generator is such a point. A minimal one has at
// most 3 generators.
template <class Gram>
std::optional<Vec6<typename Gram::F>> find_zero(Gram& m, int sigma, long& subsets) {
  std::optional<Vec6<typename Gram::F>> found;
  for_each_connected_subset(negative_graph(m, sigma), 3, [&](const std::vector<int>& j) {
    if (j.size() < 2) return false;
    ++subsets;
    std::vector<typename Gram::F> v;
    if (!m.zero_point(j, sigma, v)) return false;
    found = combination(m, j, v);
    return true;
  });
  return found;
}

template <class T>
PlainGram<T> make_plain_gram(const Cone<T>& c, const Generators<T>& g) {
  return PlainGram<T>(g, c.store->tolerance());
}

// The exact build's Gram reuses the store's enclosures of the rays.
inline FilteredGram make_filtered_gram(const Cone<Int>& c, const Generators<Int>& g) {
  std::vector<std::array<double, 6>> approx;
  std::vector<long> bits;
  approx.reserve(g.size());
  bits.reserve(g.size());
  auto bits_of = [](const Vec6<Int>& v) {
    long b = 0;
    for (const auto& x : v) b = std::max(b, bit_length(x));
    return b;
  };
  for (size_t i = 0; i < c.ray_count(); ++i) {
    approx.push_back(c.store->approx(c.ray_ids[i]).v);
    bits.push_back(bits_of(c.ray(i)));
  }
  for (size_t i = c.ray_count(); i < g.size(); ++i) {  // +-lineality
    approx.push_back(Filter<Int>::approx(g[i]).v);
    bits.push_back(bits_of(g[i]));
  }
  return FilteredGram(g, approx, bits);
}

}  // namespace grassmann_detail

namespace grassmann_detail {
// The search part of decide_emptiness, for either Gram.
template <class T, class Gram>
void finish_emptiness(Gram& gram, const Generators<T>& g, const std::vector<int>& q,
                      EmptinessResult<T>& out) {
  using F = typename Arith<T>::Field;
  auto to_field = [](const Vec6<T>& v) {
    Vec6<F> r;
    for (int k = 0; k < 6; ++k) r[k] = F(v[k]);
    return r;
  };
  if (!out.negative) out.negative = find_negative(gram, +1, out.subsets);
  if (!out.positive) out.positive = find_negative(gram, -1, out.subsets);
  out.exact_fallbacks = gram.fallbacks;
  if (out.positive && out.negative) {
    out.verdict = Emptiness::NonEmpty;
    return;
  }
  if (!out.positive && !out.negative)
    throw std::logic_error("Q vanishes on a full-dimensional cone");
  out.verdict = Emptiness::Empty;
  out.q_sign = out.positive ? 1 : -1;
  for (size_t i = 0; i < q.size() && !out.zero; ++i)
    if (q[i] == 0) out.zero = to_field(g[i]);
  if (!out.zero) out.zero = find_zero(gram, out.q_sign, out.subsets);
  out.exact_fallbacks = gram.fallbacks;
  out.touches = out.zero.has_value();
}
}  // namespace grassmann_detail

// points = false: only the verdict (and q_sign, touches) is read, so the
// witness points may be left as zero vectors where the filters proved that
// a witness exists (the exact build; the other builds compute them anyway).
template <class T>
EmptinessResult<T> decide_emptiness(const Cone<T>& c, bool points = true) {
  const double tol = c.store->tolerance();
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
    // Rays: through the store's filter; the +-lineality vectors directly.
    q[i] = i < c.ray_count()
               ? c.store->quadric_sign(c.ray_ids[i])
               : Arith<T>::quadric_sign(g[i], tol, c.store->fixed_width(),
                                        c.store->counters.fixed_width_fallbacks);
    if (q[i] > 0 && !out.positive) out.positive = points ? to_field(g[i]) : Vec6<F>{};
    if (q[i] < 0 && !out.negative) out.negative = points ? to_field(g[i]) : Vec6<F>{};
  }
  if (out.positive && out.negative) {
    out.verdict = Emptiness::NonEmpty;
    return out;
  }
  // M = sigma * Gram: copositive iff Q has no point of sign -sigma. The
  // exact build filters unless its store says not to (--arith exact).
  if constexpr (std::is_same_v<T, Int>) {
    if (c.store->filter()) {
      auto gram = make_filtered_gram(c, g);
      gram.points = points;
      finish_emptiness(gram, g, q, out);
      return out;
    }
  }
  auto gram = make_plain_gram(c, g);
  finish_emptiness(gram, g, q, out);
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

// Does Q(t u + (1-t) v) vanish for some t in [0, 1]? qu = Q(u), qv = Q(v).
// Exact sign logic on the quadratic's coefficients and discriminant, no
// square roots.
template <class T>
bool segment_meets_quadric(const Vec6<T>& u, const Vec6<T>& v, const T& qu, const T& qv,
                           double tol) {
  const int su = Arith<T>::sign(qu, tol), sv = Arith<T>::sign(qv, tol);
  if (su * sv <= 0) return true;  // an endpoint on it, or a sign change
  const T s = side(u, v);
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
bool segment_meets_quadric(const Vec6<T>& u, const Vec6<T>& v, double tol = 0) {
  return segment_meets_quadric(u, v, T(grassmann(u)), T(grassmann(v)), tol);
}

template <class T>
SkeletonResult skeleton_meets_quadric(const Cone<T>& c) {
  const double tol = c.store->tolerance();
  SkeletonResult r;
  if (!c.pointed()) return r;
  r.applicable = true;
  std::vector<T> q(c.ray_count());
  for (size_t i = 0; i < c.ray_count(); ++i) {
    q[i] = grassmann(c.ray(i));
    if (Arith<T>::sign(q[i], tol) == 0) {
      r.meets = true;
      r.ray = static_cast<int>(i);
      return r;
    }
  }
  for (const auto& [i, j] : ray_edges(c)) {
    const auto a = static_cast<size_t>(i), b = static_cast<size_t>(j);
    if (segment_meets_quadric(c.ray(a), c.ray(b), q[a], q[b], tol)) {
      r.meets = true;
      r.edge = {i, j};
      return r;
    }
  }
  return r;
}

}  // namespace psp
