// The double-description step's arithmetic (two dot products a.r, the
// combination (a.r_i) r_j - (a.r_j) r_i and its gcd) in three number types,
// to choose the fixed-width one (docs/fixed-width.md): GMP's mpz_class (the
// reference), the hand-written WideInt (exact/core/wide_int.hpp) and
// Boost.Multiprecision's fixed checked_int256_t / checked_int512_t (checked:
// overflow throws, the same guarantee WideInt gives by refusing).
// Inputs sized as at S = 2^16 (proofs-notes/bit-bounds.md): normals of
// 34 bits, rays of 134 bits. Prints ns per step for each type.
#include "exact/core/arith.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

using namespace psp;
namespace bmp = boost::multiprecision;

namespace {

Int random_bits(std::mt19937_64& g, int bits) {
  Int x = 0;
  for (int b = 0; b < bits; b += 32) {
    mpz_mul_2exp(x.get_mpz_t(), x.get_mpz_t(), 32);
    x += Int(static_cast<unsigned long>(g() & 0xffffffffu));
  }
  mpz_fdiv_r_2exp(x.get_mpz_t(), x.get_mpz_t(), static_cast<mp_bitcnt_t>(bits));
  return (g() & 1) ? Int(-x) : x;
}

template <class B>
B to_boost(const Int& x) {
  return B(x.get_str());
}

struct Case {
  Vec6<Int> a, ri, rj;
  Vec6<Int> x;  // a combination as a split makes it: 150-bit content times a 134-bit ray
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main() {
  std::mt19937_64 g(5);
  const int n = 20000, reps = 20;
  std::vector<Case> cases(n);
  for (auto& c : cases)
    for (int k = 0; k < 6; ++k) {
      c.a[k] = random_bits(g, 34);
      // Random rays for the products; the gcd runs on c.x (below), which
      // has the large content of a real split's combination.
      c.ri[k] = random_bits(g, 134);
      c.rj[k] = random_bits(g, 134);
    }
  for (auto& c : cases) {
    const Int content = abs(random_bits(g, 150)) + 1;
    for (int k = 0; k < 6; ++k) c.x[k] = content * random_bits(g, 134);
  }
  long sink = 0;
  // GMP
  {
    const auto t = std::chrono::steady_clock::now();
    Int vi, vj;
    Vec6<Int> out;
    for (int r = 0; r < reps; ++r)
      for (const auto& c : cases) {
        Arith<Int>::dot_into(vi, c.a, c.ri);
        Arith<Int>::dot_into(vj, c.a, c.rj);
        Arith<Int>::combine(out, abs(vi), c.rj, abs(vj), c.ri);
        sink += mpz_odd_p(out[0].get_mpz_t());
        out = c.x;
        Arith<Int>::normalize(out);
        sink += mpz_odd_p(out[0].get_mpz_t());
      }
    std::printf("gmp_mpz        %8.1f ns/step\n", 1e9 * seconds_since(t) / (n * reps));
  }
  // WideInt
  {
    const auto t = std::chrono::steady_clock::now();
    Arith<Int>::Dot vi, vj;
    Vec6<Int> out;
    long fallbacks = 0;  // none: every value fits
    for (int r = 0; r < reps; ++r)
      for (const auto& c : cases) {
        Arith<Int>::dot_into(vi, c.a, c.ri, true, fallbacks);
        Arith<Int>::dot_into(vj, c.a, c.rj, true, fallbacks);
        Arith<Int>::WideVec wi[6], wj[6];
        Arith<Int>::read(wi, c.ri);
        Arith<Int>::read(wj, c.rj);
        WideInt<Arith<Int>::kCombLimbs> x[6], gg;
        for (int k = 0; k < 6; ++k) {
          mul(x[k], vi.w, wj[k]);
          add_product(x[k], vj.w, wi[k], -1);
        }
        sink += x[0].size;
        for (int k = 0; k < 6; ++k) x[k].set(c.x[k].get_mpz_t());
        gcd_of(gg, x, 6);
        for (auto& y : x) divexact(y, gg);
        for (int k = 0; k < 6; ++k) x[k].get(out[k].get_mpz_t());
        sink += mpz_odd_p(out[0].get_mpz_t());
      }
    std::printf("wide_int       %8.1f ns/step (fallbacks %ld)\n", 1e9 * seconds_since(t) / (n * reps), fallbacks);
  }
  // The gcd part alone (make_primitive of c.x), both ways.
  {
    const auto t = std::chrono::steady_clock::now();
    Vec6<Int> out;
    for (int r = 0; r < reps; ++r)
      for (const auto& c : cases) {
        out = c.x;
        Arith<Int>::normalize(out);
        sink += mpz_odd_p(out[0].get_mpz_t());
      }
    std::printf("  gcd only, gmp  %8.1f ns/step\n", 1e9 * seconds_since(t) / (n * reps));
  }
  {
    const auto t = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r)
      for (const auto& c : cases) {
        WideInt<Arith<Int>::kCombLimbs> x[6], gg;
        for (int k = 0; k < 6; ++k) x[k].set(c.x[k].get_mpz_t());
        gcd_of(gg, x, 6);
        for (auto& y : x) divexact(y, gg);
        sink += x[0].size;
      }
    std::printf("  gcd only, wide %8.1f ns/step\n", 1e9 * seconds_since(t) / (n * reps));
  }
  // Boost checked fixed width, converted once up front (as if stored so).
  {
    using I256 = bmp::checked_int256_t;
    using I512 = bmp::checked_int512_t;
    struct BCase {
      I256 a[6], ri[6], rj[6];
      I512 x[6];
    };
    std::vector<BCase> bc(n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 6; ++k) {
        bc[static_cast<size_t>(i)].a[k] = to_boost<I256>(cases[static_cast<size_t>(i)].a[k]);
        bc[static_cast<size_t>(i)].ri[k] = to_boost<I256>(cases[static_cast<size_t>(i)].ri[k]);
        bc[static_cast<size_t>(i)].rj[k] = to_boost<I256>(cases[static_cast<size_t>(i)].rj[k]);
        bc[static_cast<size_t>(i)].x[k] = to_boost<I512>(cases[static_cast<size_t>(i)].x[k]);
      }
    const auto t = std::chrono::steady_clock::now();
    for (int r = 0; r < reps; ++r)
      for (const auto& c : bc) {
        I256 vi = 0, vj = 0;
        for (int k = 0; k < 6; ++k) {
          vi += c.a[k] * c.ri[k];
          vj += c.a[k] * c.rj[k];
        }
        I512 x[6], gg = 0;
        for (int k = 0; k < 6; ++k) x[k] = I512(abs(vi)) * I512(c.rj[k]) - I512(abs(vj)) * I512(c.ri[k]);
        sink += static_cast<long>(x[0].sign());
        for (int k = 0; k < 6; ++k) {
          x[k] = c.x[k];
          gg = gcd(gg, x[k]);
        }
        if (gg > 1)
          for (auto& y : x) y /= gg;
        sink += static_cast<long>(x[0].sign());
      }
    std::printf("boost_checked  %8.1f ns/step (int256 dots, int512 combination)\n",
                1e9 * seconds_since(t) / (n * reps));
  }
  return sink == 42 ? 1 : 0;
}
