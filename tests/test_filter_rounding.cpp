// The floating-point filters protect themselves against the caller's
// rounding mode (issue 10): with the FPU rounding upwards, downwards or
// towards zero, every filtered sign equals the exact GMP sign, on inputs made
// to cancel almost exactly; the interval filters compute bit for bit what
// they compute in round-to-nearest (they switch to it), and the caller's
// mode is restored after every call.
#include "support.hpp"

#include "exact/polyhedra/gram.hpp"
#include "exact/polyhedra/grassmann.hpp"
#include "exact/core/interval.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/polyhedra/vector_store.hpp"

#include <catch2/catch.hpp>

#include <cfenv>
#include <cstring>

using namespace psp;
using psp::test::filtered_gram;

namespace {

const int kModes[] = {FE_TONEAREST, FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO};

const char* mode_name(int mode) {
  return mode == FE_TONEAREST ? "to nearest"
         : mode == FE_UPWARD  ? "upward"
         : mode == FE_DOWNWARD ? "downward"
                               : "toward zero";
}

// Sets the mode for its lifetime (the test's side of the contract).
class Mode {
 public:
  explicit Mode(int m) : saved_(std::fegetround()) { REQUIRE(std::fesetround(m) == 0); }
  ~Mode() { std::fesetround(saved_); }

 private:
  int saved_;
};

Int random_int(SplitMix64& g, int bits) {
  Int x = 0;
  for (int i = 0; i < bits; i += 32) x = (x << 32) + Int(static_cast<unsigned long>(g.next() >> 32));
  x >>= static_cast<unsigned long>((bits + 31) / 32 * 32 - bits);
  return g.uniform(0, 1) ? x : Int(-x);
}

// a, b with a . b = target exactly, and the terms of a . b about 2^(2 bits)
// in size: the dot product cancels to the target.
void cancelling_pair(SplitMix64& g, int bits, const Int& target, Vec6<Int>& a, Vec6<Int>& b) {
  for (;;) {
    for (int k = 0; k < 6; ++k) b[k] = random_int(g, bits);
    for (int k = 0; k < 5; ++k) a[k] = random_int(g, bits);
    if (b[5] == 0) continue;
    // a5 = (target - sum_{k<5} a_k b_k) / b5 must be an integer: adjust a0
    // (b0 is made +-1 when needed).
    Int rest = target;
    for (int k = 0; k < 5; ++k) rest -= a[k] * b[k];
    Int q, r;
    mpz_fdiv_qr(q.get_mpz_t(), r.get_mpz_t(), rest.get_mpz_t(), b[5].get_mpz_t());
    if (r != 0) {
      b[0] = 1;
      rest = target;
      for (int k = 1; k < 5; ++k) rest -= a[k] * b[k];
      // Choose a5 near the cancelling value and fix a0 = rest - a5 b5 (b0 = 1).
      mpz_fdiv_q(q.get_mpz_t(), rest.get_mpz_t(), b[5].get_mpz_t());
      a[5] = q;
      a[0] = rest - a[5] * b[5];
    } else {
      a[5] = q;
    }
    if (dot(a, b) != target) continue;
    return;
  }
}

}  // namespace

TEST_CASE("filter: the static dot filter gives the exact sign in every rounding mode",
          "[exact][filter][interval]") {
  for (int mode : kModes) {
    SplitMix64 g(4242);
    long decided_count = 0, uncertain = 0, checked = 0;
    for (int trial = 0; trial < 6000; ++trial) {
      const int bits = static_cast<int>(g.uniform(2, 300));
      // Targets from zero to well past the filter's bound (about 2^(2 bits
      // - 47)), both signs, so that both outcomes happen near the bound.
      const long j = g.uniform(-1, 2 * bits);
      Int target = j < 0 ? Int(0) : Int(1) << static_cast<unsigned long>(j);
      if (j >= 0) target += random_int(g, static_cast<int>(std::max<long>(1, j - 2)));
      if (g.uniform(0, 1)) target = -target;
      Vec6<Int> a, b;
      cancelling_pair(g, bits, target, a, b);
      // Sometimes a huge coordinate elsewhere makes the others subnormal or
      // clamped in the scaled approximation.
      if (g.uniform(0, 7) == 0) {
        a[3] = Int(1) << static_cast<unsigned long>(bits + g.uniform(1000, 1200));
        b[3] = 0;
      }
      const int exact = sgn(dot(a, b));
      FilterSign f;
      {
        const Mode m(mode);
        const auto fa = Filter<Int>::approx(a), fb = Filter<Int>::approx(b);
        f = Filter<Int>::certain_dot_sign(fa, fb);
        REQUIRE(std::fegetround() == mode);
      }
      CAPTURE(mode_name(mode), trial, bits, a, b, target);
      if (decided(f)) {
        REQUIRE(sign_of(f) == exact);
        ++decided_count;
      } else {
        ++uncertain;
      }
      ++checked;
    }
    INFO(mode_name(mode) << ": " << decided_count << " decided, " << uncertain << " uncertain");
    CHECK(decided_count > 1000);  // the filter is not vacuous
    CHECK(uncertain > 1000);      // and the inputs reached its bound
    CHECK(checked == 6000);
  }
}

TEST_CASE("filter: the vector store's filtered sign equals the exact sign in every mode",
          "[exact][filter][interval]") {
  for (int mode : kModes) {
    SplitMix64 g(7);
    const Mode m(mode);
    VectorStore<Int> store;  // filtered
    for (int trial = 0; trial < 2000; ++trial) {
      Vec6<Int> a, b;
      cancelling_pair(g, static_cast<int>(g.uniform(10, 200)), Int(g.uniform(-3, 3)), a, b);
      const int id = store.add(a);
      const auto ba = Filter<Int>::approx(b);
      CAPTURE(mode_name(mode), trial);
      REQUIRE(store.dot_sign(id, b, ba) == sgn(dot(store.vec(id), b)));
    }
    CHECK(store.counters.exact > 0);
    CHECK(std::fegetround() == mode);
  }
}

namespace {

// Generators whose Gram entries side(g_i, g_j) nearly cancel: lines through
// nearly common points, scaled to big integers, plus random ones.
Generators<Int> adversarial_generators(SplitMix64& g, int n) {
  Generators<Int> gens;
  const int bits = static_cast<int>(g.uniform(20, 120));
  Vec6<Int> base;
  for (auto& x : base) x = random_int(g, bits);
  while (static_cast<int>(gens.size()) < n) {
    Vec6<Int> v;
    const int kind = static_cast<int>(g.uniform(0, 2));
    for (int k = 0; k < 6; ++k) {
      if (kind == 0)
        v[k] = base[k] + g.uniform(-2, 2);  // near the base: side(v, base) ~ small
      else if (kind == 1)
        v[k] = base[(k + 3) % 6] * (k < 3 ? 1 : -1) + g.uniform(-1, 1);  // near its side-dual
      else
        v[k] = random_int(g, bits);
    }
    bool zero = true;
    for (const auto& x : v) zero = zero && x == 0;
    if (!zero) gens.add_owned(v);
  }
  return gens;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("filter: the interval Gram filter decides as exact integers do, in every mode",
          "[exact][filter][interval][grassmann]") {
  // The mode must matter to the raw arithmetic in this test, or it would
  // prove nothing about the guard.
  {
    const Mode m(FE_UPWARD);
    volatile double one = 1, tiny = 0x1p-60;
    REQUIRE(one + tiny > 1);
  }
  long fallbacks = 0, decisions = 0, different_raw = 0, compared_raw = 0;
  const int trials = 100;
  for (int trial = 0; trial < trials; ++trial) {
    SplitMix64 g(static_cast<std::uint64_t>(1000 + trial));
    const int n = static_cast<int>(g.uniform(2, 6));
    const Generators<Int> gens = adversarial_generators(g, n);
    // FilteredGram answers for the generators scaled by 2^(S - s_i) (s_i
    // the bit length of g_i, S the largest): the exact reference is the
    // plain Gram of those.
    long top = 0;
    for (size_t i = 0; i < gens.size(); ++i)
      for (const auto& x : gens[i]) top = std::max(top, bit_length(x));
    Generators<Int> scaled;
    for (size_t i = 0; i < gens.size(); ++i) {
      long b = 0;
      for (const auto& x : gens[i]) b = std::max(b, bit_length(x));
      Vec6<Int> v = gens[i];
      for (auto& x : v) mpz_mul_2exp(x.get_mpz_t(), x.get_mpz_t(), static_cast<mp_bitcnt_t>(top - b));
      scaled.add_owned(v);
    }
    PlainGram<Int> plain(scaled, 0), unscaled(gens, 0);
    // The reference: the enclosures computed in round-to-nearest.
    FilteredGram nearest = filtered_gram(gens);
    // Unguarded, the same arithmetic in upward mode would differ.
    {
      const Mode m(FE_UPWARD);
      for (size_t i = 0; i < gens.size(); ++i) {
        const auto a = Filter<Int>::approx(gens[i]);
        const auto guarded = Filter<Int>::enclosure(a);
        for (int k = 0; k < 6; ++k) {
          const double r = std::fabs(a.v[k]) * 0x1p-51 + 0x1p-1074;
          volatile double lo = a.v[k], hi = a.v[k];
          lo -= r;
          hi += r;
          different_raw += !same_bits(lo, guarded[k].lo) || !same_bits(hi, guarded[k].hi);
          ++compared_raw;
        }
      }
    }
    for (int mode : kModes) {
      const Mode m(mode);
      FilteredGram fg = filtered_gram(gens);
      REQUIRE(std::fegetround() == mode);
      CAPTURE(trial, n, mode_name(mode));
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          REQUIRE(same_bits(fg.enclosure(i, j).lo, nearest.enclosure(i, j).lo));
          REQUIRE(same_bits(fg.enclosure(i, j).hi, nearest.enclosure(i, j).hi));
          for (int sigma : {1, -1}) REQUIRE(fg.sign(i, j, sigma) == plain.sign(i, j, sigma));
        }
      // Every index set of size 2..4: negative_point and zero_point as the
      // exact Gram says.
      for (int mask = 1; mask < (1 << n); ++mask) {
        std::vector<int> j;
        for (int i = 0; i < n; ++i)
          if (mask >> i & 1) j.push_back(i);
        if (j.size() < 2 || j.size() > 4) continue;
        for (int sigma : {1, -1}) {
          std::vector<Rat> x, y;
          REQUIRE(fg.negative_point(j, sigma, x) == plain.negative_point(j, sigma, y));
          REQUIRE(std::fegetround() == mode);
          if (j.size() <= 3) REQUIRE(fg.zero_point(j, sigma, x) == plain.zero_point(j, sigma, y));
          REQUIRE(std::fegetround() == mode);
          decisions += 2;
        }
      }
      // The whole search as the unscaled exact Gram finds it (its premise:
      // no single generator is a witness, M_ii >= 0).
      for (int sigma : {1, -1}) {
        bool premise = true;
        for (int i = 0; i < n; ++i) premise = premise && unscaled.sign(i, i, sigma) >= 0;
        if (!premise) continue;
        long subsets = 0;
        REQUIRE(grassmann_detail::find_negative(fg, sigma, subsets).has_value() ==
                grassmann_detail::find_negative(unscaled, sigma, subsets).has_value());
      }
      fallbacks += fg.fallbacks;
    }
  }
  INFO(decisions << " index-set decisions, " << fallbacks << " exact fallbacks, "
                 << different_raw << " of " << compared_raw
                 << " coordinate enclosures differ unguarded");
  CHECK(fallbacks > 100);                     // near-cancellation reached the exact path
  CHECK(different_raw > compared_raw / 4);  // the guard is what makes the enclosures equal
}

TEST_CASE("filter: RoundToNearestScope switches only when needed and restores the mode",
          "[exact][filter][interval]") {
  for (int mode : kModes) {
    const Mode m(mode);
    {
      const RoundToNearestScope guard;
      CHECK(guard.switched() == (mode != FE_TONEAREST));
      CHECK(rounding_mode() == FE_TONEAREST);
      CHECK(std::fegetround() == FE_TONEAREST);
      {
        const RoundToNearestScope inner;  // nested: already nearest
        CHECK_FALSE(inner.switched());
      }
      CHECK(std::fegetround() == FE_TONEAREST);
    }
    CHECK(rounding_mode() == mode);
    CHECK(std::fegetround() == mode);
  }
  // The three-valued answer.
  CHECK(Interval{1, 2}.certain_sign() == FilterSign::Positive);
  CHECK(Interval{-2, -1}.certain_sign() == FilterSign::Negative);
  CHECK(Interval{-1, 1}.certain_sign() == FilterSign::Uncertain);
  CHECK(Interval{0, 0}.certain_sign() == FilterSign::Uncertain);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(Interval{nan, 1}.certain_sign() == FilterSign::Uncertain);
  CHECK(negate(FilterSign::Positive) == FilterSign::Negative);
  CHECK(negate(FilterSign::Uncertain) == FilterSign::Uncertain);
}
