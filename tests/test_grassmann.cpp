// Emptiness of cells with respect to the Grassmann quadric: the complete
// test against brute force, hand-made cells, and the 1-skeleton test.
#include "support.hpp"

#include "exact/polyhedra/grassmann.hpp"
#include "exact/core/random_scene.hpp"

#include <catch2/catch.hpp>

#include <functional>
#include <set>

using namespace psp;

namespace {

Vec6<Int> pm(int p1, int m1, int m2, int m3) {
  // x with p = x_i + x_{i+3}, m = x_i - x_{i+3}: a normal a with
  // a . x = p1 + m1 x-part...: (p1 part) + sum m_i part.
  return {p1 + m1, m2, m3, p1 - m1, -m2, -m3};
}

Cone<Int> cone_of(const std::vector<Vec6<Int>>& a) {
  Cone<Int> c = whole_space<Int>();
  for (const auto& row : a) add_halfspace(c, row);
  return c;
}

// {p1 >= k (|m1| + |m2| + |m3|)} where Q = (|p|^2 - |m|^2) / 4.
Cone<Int> octahedral(int k) {
  std::vector<Vec6<Int>> a;
  for (int s = 0; s < 8; ++s)
    a.push_back(pm(1, (s & 1) ? k : -k, (s & 2) ? k : -k, (s & 4) ? k : -k));
  return cone_of(a);
}

// Brute force: every index set of size <= 6, no connectivity, no bound.
template <class Gram>
bool brute_negative(Gram& m, int sigma) {
  const int n = m.size();
  std::vector<int> j;
  std::function<bool(int)> rec = [&](int from) {
    if (j.size() >= 1) {
      std::vector<Rat> x;
      if (m.negative_point(j, sigma, x)) return true;
    }
    if (j.size() == 6) return false;
    for (int i = from; i < n; ++i) {
      j.push_back(i);
      if (rec(i + 1)) return true;
      j.pop_back();
    }
    return false;
  };
  return rec(0);
}

}  // namespace

TEST_CASE("ESU enumerates each connected subset exactly once", "[exact][grassmann]") {
  SplitMix64 g(3);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = static_cast<int>(g.uniform(1, 9));
    std::vector<std::vector<int>> adj(static_cast<size_t>(n));
    std::vector<std::vector<char>> edge(static_cast<size_t>(n), std::vector<char>(static_cast<size_t>(n), 0));
    for (int i = 0; i < n; ++i)
      for (int k = i + 1; k < n; ++k)
        if (g.uniform(0, 2) == 0) {
          adj[static_cast<size_t>(i)].push_back(k);
          adj[static_cast<size_t>(k)].push_back(i);
          edge[static_cast<size_t>(i)][static_cast<size_t>(k)] = edge[static_cast<size_t>(k)][static_cast<size_t>(i)] = 1;
        }
    std::set<unsigned> seen;
    long visits = 0;
    for_each_connected_subset(adj, 4, [&](const std::vector<int>& s) {
      unsigned mask = 0;
      for (int v : s) mask |= 1u << v;
      seen.insert(mask);
      ++visits;
      return false;
    });
    // Brute force: connected masks of size <= 4.
    long expected = 0;
    for (unsigned mask = 1; mask < (1u << n); ++mask) {
      if (__builtin_popcount(mask) > 4) continue;
      int start = __builtin_ctz(mask);
      unsigned reach = 1u << start, frontier = reach;
      while (frontier) {
        unsigned next = 0;
        for (int v = 0; v < n; ++v)
          if (frontier & (1u << v))
            for (int u : adj[static_cast<size_t>(v)])
              if ((mask & (1u << u)) && !(reach & (1u << u))) next |= 1u << u;
        reach |= next;
        frontier = next;
      }
      if (reach == mask) {
        ++expected;
        REQUIRE(seen.count(mask) == 1);
      }
    }
    REQUIRE(visits == expected);
    REQUIRE(static_cast<long>(seen.size()) == expected);
  }
}

TEST_CASE("the copositivity search agrees with brute force over all index sets up to 6",
          "[exact][grassmann]") {
  SplitMix64 g(11);
  int negative = 0, copositive = 0, deep = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    // Generators with Q >= 0 (so no single one is a witness), small entries.
    Generators<Int> gens;
    const int n = static_cast<int>(g.uniform(2, 9));
    while (static_cast<int>(gens.size()) < n) {
      Vec6<Int> v;
      for (auto& x : v) x = g.uniform(-3, 3);
      if (grassmann(v) < 0 || (grassmann(v) == 0 && g.uniform(0, 3) != 0)) continue;
      gens.add_owned(v);
    }
    PlainGram<Int> plain(gens, 0);
    FilteredGram filtered = test::filtered_gram(gens);
    long subsets = 0;
    const bool ours = grassmann_detail::find_negative(plain, +1, subsets).has_value();
    const bool ours_filtered = grassmann_detail::find_negative(filtered, +1, subsets).has_value();
    const bool brute = brute_negative(plain, +1);
    CAPTURE(trial, n);
    REQUIRE(ours == brute);
    REQUIRE(ours_filtered == brute);
    if (brute) {
      ++negative;
      // Is a pair enough? If not, the bound 4 was exercised.
      bool pair = false;
      for (int i = 0; i < n && !pair; ++i)
        for (int k = i + 1; k < n && !pair; ++k) {
          std::vector<Rat> x;
          pair = plain.negative_point({i, k}, +1, x);
        }
      deep += !pair;
    } else {
      ++copositive;
    }
  }
  CHECK(negative > 100);
  CHECK(copositive > 100);
  CHECK(deep > 0);
}

TEST_CASE("the witness points of the search are exact points where Q has the sign claimed",
          "[exact][grassmann]") {
  const Cone<Int> c = octahedral(1);
  const auto r = decide_emptiness(c);
  REQUIRE(r.verdict == Emptiness::Empty);
  CHECK(r.q_sign == 1);
  REQUIRE(r.positive);
  CHECK(grassmann(*r.positive) > 0);
  REQUIRE(r.zero);
  CHECK(grassmann(*r.zero) == 0);
  bool nonzero = false;
  for (const auto& x : *r.zero) nonzero = nonzero || x != 0;
  CHECK(nonzero);
  for (size_t f = 0; f < c.facet_count(); ++f) {
    Rat s = 0;
    for (int k = 0; k < 6; ++k) s += Rat(c.facet(f)[k]) * (*r.zero)[k];
    CHECK(s >= 0);
  }
}

TEST_CASE("hand-made cells: touching, strictly empty, and non-empty with one-signed rays",
          "[exact][grassmann]") {
  // p1 >= |m1|+|m2|+|m3| implies |p|^2 >= |m|^2: Q >= 0, zero at p1 = m1 (boundary).
  const auto touching = decide_emptiness(octahedral(1));
  CHECK(touching.verdict == Emptiness::Empty);
  CHECK(touching.touches);
  // p1 >= 2(|m1|+|m2|+|m3|): Q > 0 on the cone minus 0, no zero at all.
  const auto strict = decide_emptiness(octahedral(2));
  CHECK(strict.verdict == Emptiness::Empty);
  CHECK(strict.q_sign == 1);
  CHECK_FALSE(strict.touches);
  // m1 >= |p1|+|p2|+|p3|: the mirror image, Q <= 0.
  std::vector<Vec6<Int>> a;
  for (int s = 0; s < 8; ++s) {
    const int p1 = (s & 1) ? 1 : -1, p2 = (s & 2) ? 1 : -1, p3 = (s & 4) ? 1 : -1;
    a.push_back({p1 + 1, p2, p3, p1 - 1, p2, p3});
  }
  const auto negative = decide_emptiness(cone_of(a));
  CHECK(negative.verdict == Emptiness::Empty);
  CHECK(negative.q_sign == -1);
  // Every ray has Q > 0 but the cone holds negative points: the rays
  // u = (19,0,0,1,0,0) and v = (-1,0,0,-19,0,0) have Q = 19 and Q(u+v) < 0.
  // The cone {p1 >= 0 ... } built around them: x1..x5 bounded by x0 - x3 style
  // constraints; we only need that the search finds the negative point.
  Generators<Int> gens;
  gens.add_owned({19, 0, 0, 1, 0, 0});
  gens.add_owned({-1, 0, 0, -19, 0, 0});
  PlainGram<Int> gram(gens, 0);
  long subsets = 0;
  const auto neg = grassmann_detail::find_negative(gram, +1, subsets);
  REQUIRE(neg);
  CHECK(grassmann(*neg) < 0);
}

TEST_CASE("the segment test finds roots inside [0,1] exactly", "[exact][grassmann]") {
  // Q(t u + (1-t) v) for u, v on one side of the quadric.
  const Vec6<Int> u{19, 0, 0, 1, 0, 0}, v{-1, 0, 0, -19, 0, 0};
  CHECK(segment_meets_quadric(u, v));            // dips below zero between
  const Vec6<Int> w{1, 0, 0, 1, 0, 0}, z{0, 1, 0, 0, 1, 0};
  CHECK_FALSE(segment_meets_quadric(w, z));      // positive definite span
  const Vec6<Int> real{1, 0, 0, 0, 0, 0};        // Q = 0: a real line
  CHECK(segment_meets_quadric(real, z));
  // Tangent: Q(a) = 1, Q(b) = 4, side(a,b) = -4, so
  // Q(t a + (1-t) b) = (3t - 2)^2: a double root at t = 2/3.
  const Vec6<Int> a{1, 0, 0, 1, 0, 0}, b{-1, 1, 0, -3, 1, 0};
  REQUIRE(grassmann(b) == 4);
  REQUIRE(side(a, b) == -4);
  CHECK(segment_meets_quadric(a, b));
  // Nudged off the tangency it misses: side(a,b') = -3.
  const Vec6<Int> b2{-1, 1, 0, -2, 2, 0};  // Q = 2 + 2 = 4, side = -1 - 2 = -3
  REQUIRE(grassmann(b2) == 4);
  REQUIRE(side(a, b2) == -3);
  CHECK_FALSE(segment_meets_quadric(a, b2));
  // A sign change between the ends always meets.
  CHECK(segment_meets_quadric(a, Vec6<Int>{-1, 0, 0, 1, 0, 0}));
}
