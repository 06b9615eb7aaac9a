// make_primitive_wide (exact/core/wide_primitive.hpp), the one-gcd primitive
// part of a split's new ray, against GMP's mpz_gcd and exact division, and
// against the per-coordinate gcd_of + divexact it replaced: the same vector
// on random contents and on the edge cases (zero coordinates, one nonzero
// coordinate, +-1, equal values, powers of two, the 64- and 128-bit limb
// boundaries, all-ones limbs, a candidate gcd that is a proper multiple of
// the content so that the further gcd and restart run, the full capacity).
#include "exact/core/numbers.hpp"
#include "exact/core/wide_primitive.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <random>
#include <vector>

using namespace psp;

namespace {

using W = WideInt<10>;

Int to_int(const W& w) {
  Int x;
  w.get(x.get_mpz_t());
  return x;
}

W to_wide(const Int& x) {
  W w;
  REQUIRE(w.set(x.get_mpz_t()));
  return w;
}

Int random_bits(std::mt19937_64& g, int bits) {
  Int x = 0;
  for (int b = 0; b < bits; b += 64) {
    mpz_mul_2exp(x.get_mpz_t(), x.get_mpz_t(), 64);
    x += Int(static_cast<unsigned long>(g()));
  }
  mpz_fdiv_r_2exp(x.get_mpz_t(), x.get_mpz_t(), static_cast<unsigned long>(bits));
  return x;
}

// A value near an edge: 0, +-1, 2^k, 2^k +- 1 at the limb boundaries,
// all-ones limbs, or random of a random length.
Int edge_value(std::mt19937_64& g) {
  static const int kBits[] = {1, 2, 63, 64, 65, 127, 128, 129, 191, 192, 255, 256, 300};
  const int kb = kBits[g() % (sizeof kBits / sizeof kBits[0])];
  Int x;
  switch (g() % 7) {
    case 0: x = 0; break;
    case 1: x = 1; break;
    case 2: x = Int(1) << static_cast<unsigned>(kb); break;
    case 3: x = (Int(1) << static_cast<unsigned>(kb)) - 1; break;
    case 4: x = (Int(1) << static_cast<unsigned>(kb)) + 1; break;
    default: x = random_bits(g, 1 + static_cast<int>(g() % 300)); break;
  }
  return (g() & 1) ? Int(-x) : x;
}

// The reference: GMP's gcd of the six, and exact division by it.
void check_against_gmp(const Int (&x)[6]) {
  Int content = 0;
  for (const Int& c : x) mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), c.get_mpz_t());
  W v[6], old[6];
  for (int k = 0; k < 6; ++k) v[k] = old[k] = to_wide(x[k]);
  make_primitive_wide(v);
  // The routine it replaced, for the identical-vector claim.
  W g;
  gcd_of(g, old, 6);
  if (!(g.size == 1 && g.d[0] == 1) && g.size != 0)
    for (auto& c : old) divexact(c, g);
  for (int k = 0; k < 6; ++k) {
    CAPTURE(k, x[0], x[1], x[2], x[3], x[4], x[5]);
    const Int want = content == 0 ? x[k] : Int(x[k] / content);
    REQUIRE(to_int(v[k]) == want);
    REQUIRE(v[k].size == old[k].size);  // same sign and normalised length
    REQUIRE(to_int(old[k]) == want);
  }
}

}  // namespace

TEST_CASE("wide_detail: the limb inverse and Hensel division agree with GMP", "[exact][arith][wide]") {
  std::mt19937_64 g(31);
  for (int trial = 0; trial < 3000; ++trial) {
    Limb odd = g() | 1;
    if (trial == 0) odd = 1;
    if (trial == 1) odd = ~Limb(0);
    REQUIRE(odd * wide_detail::inverse_limb(odd) == 1);
    // d odd of 1..4 limbs, q of 1..5 limbs; x = q d (+ r: not divisible).
    Int d = random_bits(g, 1 + static_cast<int>(g() % 256)) * 2 + 1;
    Int q = 1 + random_bits(g, 1 + static_cast<int>(g() % 320));
    const bool divisible = g() % 3 != 0;
    Int x = q * d;
    if (!divisible) x += 1 + random_bits(g, 1 + static_cast<int>(g() % 200));  // mostly not
    const W wx = to_wide(x), wd = to_wide(d);
    Limb out[10];
    const int n = wide_detail::divexact_or_fail<10>(out, wx.d, wx.limbs(), wd.d, wd.limbs(),
                                                     wide_detail::inverse_limb(wd.d[0]));
    CAPTURE(trial, x, d);
    const bool really = mpz_divisible_p(x.get_mpz_t(), d.get_mpz_t()) != 0;
    REQUIRE((n >= 0) == really);
    if (really) {
      W wq;
      for (int i = 0; i < n; ++i) wq.d[i] = out[i];
      wq.size = n;
      REQUIRE(to_int(wq) == x / d);
    }
  }
}

TEST_CASE("make_primitive_wide: GMP's primitive vector on random contents", "[exact][arith][wide]") {
  std::mt19937_64 g(20261217);
  for (int trial = 0; trial < 20000; ++trial) {
    // A random content (possibly 1, a power of two, or up to 4 limbs) times
    // six random cofactors: the split's shape (content ~ 150 bits, rays ~ 134).
    Int content = 1 + random_bits(g, 1 + static_cast<int>(g() % 250));
    if (g() % 4 == 0) content = 1;
    content <<= static_cast<unsigned>(g() % 3 == 0 ? g() % 130 : 0);
    Int x[6];
    for (int k = 0; k < 6; ++k) {
      x[k] = random_bits(g, 1 + static_cast<int>(g() % 200));
      if (g() % 6 == 0) x[k] = 0;
      if (g() & 1) x[k] = -x[k];
      x[k] *= content;
      if (mpz_size(x[k].get_mpz_t()) > 10) x[k] = 0;
    }
    check_against_gmp(x);
  }
}

TEST_CASE("make_primitive_wide: edge values, candidates that are multiples, the capacity",
          "[exact][arith][wide]") {
  std::mt19937_64 g(5);
  for (int trial = 0; trial < 20000; ++trial) {
    Int x[6];
    for (auto& c : x) c = edge_value(g);
    check_against_gmp(x);
  }
  // Named cases.
  const Int two64 = Int(1) << 64, two128 = Int(1) << 128;
  const Int p = (Int(1) << 127) - 1;  // a Mersenne prime
  const std::vector<std::array<Int, 6>> named = {
      {0, 0, 0, 0, 0, 0},                         // stays zero
      {0, 0, -7, 0, 0, 0},                        // one nonzero: -1
      {0, 0, 0, two128, 0, 0},                    // one power of two
      {5, 5, 5, 5, 5, -5},                        // equal values
      {two64, -two64, two128, 0, two64 * 3, 0},   // content 2^64
      {1, two128 - 1, two64 + 1, 0, 0, 3},        // content 1 at once
      {p * 3, p * 5, p * 7, p * 11, p * 13, p * 2},  // content p: the pair's gcd is p
      // The two shortest share 15 (= 3 * 5), the content is 3: a further
      // gcd and a restart of the divisions.
      {15, 30, Int(3) * two128, Int(9) * two64 + 3, 0, -45},
      // The candidate (odd part of the pair's gcd) is a multiple of the
      // content three times over, the failures found one at a time.
      {Int(105) * p, Int(105) * p * 2, Int(35) * p * two64, Int(21) * p * 7, Int(15) * p, 0},
  };
  for (const auto& v : named) {
    Int x[6];
    for (int k = 0; k < 6; ++k) x[k] = v[static_cast<size_t>(k)];
    check_against_gmp(x);
  }
  // At the capacity: 10-limb coordinates.
  for (int trial = 0; trial < 500; ++trial) {
    const Int c = 1 + random_bits(g, 1 + static_cast<int>(g() % 320));
    Int x[6];
    for (auto& e : x) {
      e = random_bits(g, 640);
      e -= e % c;
      if (g() & 1) e = -e;
    }
    check_against_gmp(x);
  }
}
