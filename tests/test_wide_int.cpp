// The fixed-width integers (exact/core/wide_int.hpp) against GMP on random
// and extreme values (zero, negative, all-ones limbs, at the capacity), that
// every overflow is reported rather than wrapped, that the double-description
// arithmetic of Arith<Int> gives GMP's answers whether or not it falls back
// (and counts the fallbacks), and that trees are identical to the GMP-only
// build, including scenes whose coordinates force fallbacks.
#include "exact/core/arith.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/window.hpp"
#include "exact/tools/pipeline.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace psp;

namespace {

// A random integer of up to `limbs` limbs, biased to the extremes: zero,
// all-ones limbs, single high bits, and either sign.
Int random_int(std::mt19937_64& g, int limbs) {
  const int kind = static_cast<int>(g() % 8);
  const int n = static_cast<int>(g() % static_cast<unsigned>(limbs + 1));
  Int x = 0;
  for (int i = 0; i < n; ++i) {
    Limb l = g();
    if (kind == 1) l = ~Limb(0);           // 2^(64n) - 1
    if (kind == 2) l = i + 1 == n ? Limb(1) << 63 : 0;  // 2^(64n - 1)
    if (kind == 3) l = i + 1 == n ? 1 : 0;  // 2^(64(n-1))
    mpz_mul_2exp(x.get_mpz_t(), x.get_mpz_t(), 64);
    x += Int(static_cast<unsigned long>(l));
  }
  if (kind == 4) x = 0;
  if (g() & 1) x = -x;
  return x;
}

template <int L>
WideInt<L> wide(const Int& x) {
  WideInt<L> w;
  REQUIRE(w.set(x.get_mpz_t()));
  return w;
}

template <int L>
Int value(const WideInt<L>& w) {
  Int x;
  w.get(x.get_mpz_t());
  return x;
}

long limbs_of(const Int& x) { return static_cast<long>(mpz_size(x.get_mpz_t())); }

}  // namespace

TEST_CASE("WideInt: conversions, products and sums agree with GMP or report overflow",
          "[exact][arith][wide]") {
  std::mt19937_64 g(20261217);
  long overflows = 0, exact = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Int a = random_int(g, 3), b = random_int(g, 3), c = random_int(g, 4);
    CAPTURE(a.get_str(16), b.get_str(16), c.get_str(16));
    REQUIRE(value(wide<4>(a)) == a);
    WideInt<2> too_small;
    REQUIRE(too_small.set(c.get_mpz_t()) == (limbs_of(c) <= 2));
    // Products: into a width that always fits, and into one that may not.
    WideInt<6> p;
    REQUIRE(mul(p, wide<3>(a), wide<3>(b)));
    REQUIRE(value(p) == a * b);
    WideInt<4> q;
    const bool fits = mul(q, wide<3>(a), wide<3>(b));
    if (fits) REQUIRE(value(q) == a * b);
    // mul may refuse only when the limb counts could overflow.
    REQUIRE(fits == (limbs_of(a) + limbs_of(b) <= 4 || a == 0 || b == 0));
    // acc += s * a * b at capacity 4: right, or refused because it is too wide.
    for (int s : {1, -1}) {
      WideInt<4> acc = wide<4>(c);
      const Int want = c + s * a * b;
      if (add_product(acc, wide<3>(a), wide<3>(b), s)) {
        REQUIRE(value(acc) == want);
        ++exact;
      } else {
        // Refused: the product alone or the sum did not fit 4 limbs.
        REQUIRE((limbs_of(a * b) > 4 || limbs_of(want) > 4));
        ++overflows;
      }
    }
  }
  CHECK(overflows > 100);  // the overflow paths ran
  CHECK(exact > 10000);
}

TEST_CASE("WideInt: a sum carrying out of the top limb is refused, not wrapped",
          "[exact][arith][wide]") {
  const Int top = (Int(1) << 256) - 1;  // four all-ones limbs
  WideInt<4> acc = wide<4>(top);
  REQUIRE_FALSE(add_signed(acc, wide<4>(Int(1))));
  WideInt<4> neg = wide<4>(Int(-top));
  REQUIRE_FALSE(add_signed(neg, wide<4>(Int(1)), -1));
  // The opposite sign cancels: fits.
  WideInt<4> back = wide<4>(top);
  REQUIRE(add_signed(back, wide<4>(top), -1));
  REQUIRE(back.is_zero());
  WideInt<4> near = wide<4>(Int(top - 1));
  REQUIRE(add_signed(near, wide<4>(Int(1))));
  REQUIRE(value(near) == top);
}

TEST_CASE("WideInt: gcd and exact division agree with GMP", "[exact][arith][wide]") {
  std::mt19937_64 g(7);
  for (int trial = 0; trial < 5000; ++trial) {
    // Six values with a common factor (a power of two times a random part).
    const Int f = Int(random_int(g, 2) == 0 ? 1 : 3) * (Int(1) << static_cast<unsigned>(g() % 70)) *
                  (1 + abs(random_int(g, 1)));
    WideInt<10> v[6];
    Int want = 0;
    Int x[6];
    for (int k = 0; k < 6; ++k) {
      x[k] = random_int(g, 2) * f;
      if (g() % 5 == 0) x[k] = 0;
      v[k] = wide<10>(x[k]);
      mpz_gcd(want.get_mpz_t(), want.get_mpz_t(), x[k].get_mpz_t());
    }
    WideInt<10> d;
    gcd_of(d, v, 6);
    CAPTURE(trial);
    REQUIRE(value(d) == want);
    if (want != 0)
      for (int k = 0; k < 6; ++k) {
        WideInt<10> q = v[k];
        divexact(q, d);
        REQUIRE(value(q) == x[k] / want);
      }
  }
}

TEST_CASE("Arith<Int>: the fixed-width DD arithmetic equals GMP's, fallbacks counted",
          "[exact][arith][wide]") {
  std::mt19937_64 g(99);
  long fallbacks = 0, gmp_only = 0;
  long expected_fallbacks = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    // Sizes from small up to past the fixed widths (5 limbs > kVecLimbs).
    const int limbs = 1 + static_cast<int>(g() % 5);
    Vec6<Int> a, v, u;
    for (int k = 0; k < 6; ++k) {
      a[k] = random_int(g, 1);
      v[k] = random_int(g, limbs);
      u[k] = random_int(g, limbs);
    }
    Arith<Int>::Dot cu, cv;
    const long before = fallbacks;
    Arith<Int>::dot_into(cu, a, v, true, fallbacks);
    Arith<Int>::dot_into(cv, a, u, true, fallbacks);
    Int du, dv;
    Arith<Int>::to_int(du, cu);
    Arith<Int>::to_int(dv, cv);
    REQUIRE(du == dot(a, v));
    REQUIRE(dv == dot(a, u));
    // Positive coefficients, as in a split (the sign is the caller's).
    if (du == 0 || dv == 0) continue;
    Arith<Int>::Dot pu = cu, pv = cv;
    if (du < 0) pu.w.negate(), pu.big = -pu.big;
    if (dv < 0) pv.w.negate(), pv.big = -pv.big;
    Vec6<Int> fast, slow;
    Arith<Int>::combine_primitive(fast, pu, v, pv, u, true, fallbacks);
    Arith<Int>::combine(slow, abs(du), v, abs(dv), u);
    Arith<Int>::normalize(slow);
    REQUIRE(fast == slow);
    long gmp = 0;
    Vec6<Int> ref;
    Arith<Int>::combine_primitive(ref, pu, v, pv, u, false, gmp);
    REQUIRE(ref == slow);
    REQUIRE(gmp == 0);  // GMP by choice is not a fallback
    gmp_only += gmp;
    long widest = 0;
    for (int k = 0; k < 6; ++k) widest = std::max({widest, limbs_of(v[k]), limbs_of(u[k])});
    const bool too_wide = widest > Arith<Int>::kVecLimbs;
    if (too_wide) ++expected_fallbacks;
    if (too_wide) REQUIRE(fallbacks > before);  // overflow detected, counted
    // Q's sign, fixed width or not.
    long f = 0;
    REQUIRE(Arith<Int>::quadric_sign(v, 0, true, f) == sgn(grassmann(v)));
    long v_widest = 0;
    for (int k = 0; k < 6; ++k) v_widest = std::max(v_widest, limbs_of(v[k]));
    REQUIRE(f == (v_widest > Arith<Int>::kVecLimbs ? 1 : 0));
  }
  CHECK(expected_fallbacks > 100);
  CHECK(fallbacks >= expected_fallbacks);
  CHECK(gmp_only == 0);
}

TEST_CASE("the fixed-width build gives the GMP-only build's trees, with and without fallbacks",
          "[exact][arith][wide][slow]") {
  long fallbacks_small = 0, fallbacks_large = 0;
  for (std::int64_t size : {std::int64_t(65536), std::int64_t(1) << 40})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Scene s = random_scene(5, seed, size);
      const Window w = default_window(s);
      PipelineOptions o;
      o.leaves.skeleton = false;
      o.arith = ArithMode::Filtered;
      const PipelineResult a = build_tree(s, w, o);
      o.arith = ArithMode::Exact;
      const PipelineResult b = build_tree(s, w, o);
      CAPTURE(size, seed);
      REQUIRE(first_difference(a.tree, b.tree) == "");
      for (size_t i = 0; i < a.tree.nodes.size(); ++i)
        REQUIRE(a.tree.nodes[i].emptiness == b.tree.nodes[i].emptiness);
      REQUIRE(b.signs.fixed_width_fallbacks == 0);  // GMP only: nothing to fall back from
      (size == 65536 ? fallbacks_small : fallbacks_large) += a.signs.fixed_width_fallbacks;
    }
  // proofs-notes/bit-bounds.md: at S = 2^16 every value fits; at S = 2^40
  // the rays outgrow 4 limbs and the GMP path runs (and gives the same tree).
  CHECK(fallbacks_small == 0);
  CHECK(fallbacks_large > 0);
}
