#include "exact/core/plucker.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/window.hpp"

#include <cstdint>
#include <cstdlib>

#include <catch2/catch.hpp>

using namespace psp;

namespace {
Point3 P(Rat x, Rat y, Rat z) { return Point3{x, y, z}; }

// det [[1,p_a],[1,q_a],[1,p_b],[1,q_b]] by cofactor expansion, independently of side().
Rat det4(const Point3& pa, const Point3& qa, const Point3& pb, const Point3& qb) {
  Rat m[4][4] = {{1, pa.x, pa.y, pa.z}, {1, qa.x, qa.y, qa.z}, {1, pb.x, pb.y, pb.z},
                 {1, qb.x, qb.y, qb.z}};
  auto det3 = [](Rat a[3][3]) -> Rat {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  Rat total = 0;
  for (int c = 0; c < 4; ++c) {
    Rat minor[3][3];
    for (int r = 1; r < 4; ++r)
      for (int k = 0, kk = 0; k < 4; ++k)
        if (k != c) minor[r - 1][kk++] = m[r][k];
    total += ((c % 2) ? -1 : 1) * m[0][c] * det3(minor);
  }
  return total;
}

Rat rnd(SplitMix64& g) {
  Rat r(g.uniform(-1000, 1000), g.uniform(1, 50));
  r.canonicalize();
  return r;
}
}  // namespace

TEST_CASE("SPEC §2's worked example: a line through the unit square has sides 1/2, 2/3, 1/2, 1/3",
          "[exact][plucker]") {
  Window w{0, 0, 1, 1, 0};
  const Vec6<Rat> l = plucker_rational(P(Rat(1, 3), Rat(1, 2), 0), P(Rat(2, 5), Rat(1, 3), 1));
  const Point3 c[4] = {P(0, 0, 0), P(1, 0, 0), P(1, 1, 0), P(0, 1, 0)};
  const Rat expected[4] = {Rat(1, 2), Rat(2, 3), Rat(1, 2), Rat(1, 3)};
  for (int i = 0; i < 4; ++i) CHECK(side(l, plucker_rational(c[i], c[(i + 1) % 4])) == expected[i]);
  // The integer header normals give the same signs.
  auto h = header_normals(w);
  const Vec6<Int> li = primitive_integer_multiple(l);
  for (int i = 0; i < 4; ++i) CHECK(sign(dot(h[i], li)) == 1);
}

TEST_CASE("side() equals the 4x4 determinant of the homogeneous points", "[exact][plucker]") {
  SplitMix64 g(7);
  for (int trial = 0; trial < 500; ++trial) {
    Point3 pa{rnd(g), rnd(g), rnd(g)}, qa{rnd(g), rnd(g), rnd(g)}, pb{rnd(g), rnd(g), rnd(g)},
        qb{rnd(g), rnd(g), rnd(g)};
    CAPTURE(trial);
    CHECK(side(plucker_rational(pa, qa), plucker_rational(pb, qb)) == det4(pa, qa, pb, qb));
  }
}

TEST_CASE("real lines lie on the Grassmann quadric and side(a,a) = 2Q(a)", "[exact][plucker]") {
  SplitMix64 g(11);
  for (int trial = 0; trial < 200; ++trial) {
    Point3 p{rnd(g), rnd(g), rnd(g)}, q{rnd(g), rnd(g), rnd(g)};
    const auto l = plucker_rational(p, q);
    CHECK(grassmann(l) == 0);
    Vec6<Rat> x;
    for (auto& c : x) c = rnd(g);
    CHECK(side(x, x) == 2 * grassmann(x));
  }
}

TEST_CASE("side() is zero exactly for meeting or parallel lines, antisymmetric in direction",
          "[exact][plucker][degenerate]") {
  const auto a = plucker_rational(P(0, 0, 0), P(1, 0, 0));
  CHECK(side(a, plucker_rational(P(1, 0, 0), P(0, 5, 2))) == 0);   // meet at (1,0,0)
  CHECK(side(a, plucker_rational(P(0, 1, 1), P(3, 1, 1))) == 0);   // parallel
  const auto b = plucker_rational(P(0, 1, 1), P(0, 2, 5));
  const auto b_rev = plucker_rational(P(0, 2, 5), P(0, 1, 1));
  CHECK(side(a, b) != 0);
  CHECK(side(a, b) == -side(a, b_rev));
  CHECK(side(a, b) == side(b, a));
}

TEST_CASE("plucker_integer equals the primitive multiple of the rational vector", "[exact][plucker]") {
  // The integer path (common denominators per point) against the rational
  // one, on mixed denominators, negatives, zeros and equal points.
  std::uint64_t s = 12345;
  auto next = [&] {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<long>((s >> 33) % 2001) - 1000;
  };
  auto coord = [&] {
    const long den = 1 + std::labs(next()) % 64;
    Rat r(next(), den);
    r.canonicalize();
    return r;
  };
  for (int t = 0; t < 500; ++t) {
    const Point3 p = P(coord(), coord(), coord());
    const Point3 q = t % 50 == 0 ? p : P(coord(), t % 7 == 0 ? p.y : coord(), coord());
    CHECK(plucker_integer(p, q) == primitive_integer_multiple(plucker_rational(p, q)));
  }
}

TEST_CASE("integer Plücker vectors are primitive positive multiples", "[exact][plucker]") {
  const Point3 p = P(Rat(1, 3), Rat(-2, 7), Rat(5, 2)), q = P(Rat(4), Rat(1, 6), Rat(-1, 9));
  const auto r = plucker_rational(p, q);
  const auto i = plucker_integer(p, q);
  Int g = 0;
  for (const auto& c : i) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
  CHECK(g == 1);
  // i = t * r for one t > 0.
  Rat t = Rat(i[0]) / r[0];
  CHECK(t > 0);
  for (int k = 0; k < 6; ++k) CHECK(Rat(i[k]) == t * r[k]);
  // hyperplane_normal: dot(h_e, x) = side(x, e).
  const Vec6<Int> x = {3, -1, 4, 1, -5, 9};
  CHECK(dot(hyperplane_normal(i), x) == side(x, i));
}
