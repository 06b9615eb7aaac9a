#include "exact/polyhedra/gram.hpp"
#include "exact/core/interval.hpp"
#include "exact/core/random_scene.hpp"

#include <catch2/catch.hpp>

using namespace psp;

namespace {
Int random_int(SplitMix64& g, int bits) {
  Int x = 0;
  for (int i = 0; i < bits; i += 32) x = (x << 32) + Int(static_cast<unsigned long>(g.next() >> 32));
  x >>= static_cast<unsigned long>((bits + 31) / 32 * 32 - bits);
  return g.uniform(0, 1) ? x : Int(-x);
}
bool encloses(const Interval& i, const Rat& x, long shift) {
  Rat scaled = x;
  if (shift > 0) mpq_div_2exp(scaled.get_mpq_t(), scaled.get_mpq_t(), static_cast<mp_bitcnt_t>(shift));
  return Rat(i.lo) <= scaled && scaled <= Rat(i.hi);
}
}  // namespace

TEST_CASE("interval operations enclose the exact results of big integers", "[exact][filter]") {
  SplitMix64 g(2024);
  for (int trial = 0; trial < 3000; ++trial) {
    const int bits = static_cast<int>(g.uniform(1, 300));
    const Int a = random_int(g, bits), b = random_int(g, bits);
    const long shift = bits;
    const Interval ia = to_interval(a, shift), ib = to_interval(b, shift);
    CAPTURE(trial, a, b);
    REQUIRE(encloses(ia, Rat(a), shift));
    REQUIRE(encloses(ia + ib, Rat(a + b), shift));
    REQUIRE(encloses(ia - ib, Rat(a - b), shift));
    REQUIRE(encloses(ia * ib, Rat(a * b), 2 * shift));
    if (a * b != 0) {
      const FilterSign s = (ia * ib).certain_sign();
      REQUIRE((!decided(s) || sign_of(s) == sgn(a * b)));
    }
  }
}

TEST_CASE("interval determinants enclose exact ones and small_det is right", "[exact][filter]") {
  SplitMix64 g(77);
  for (int trial = 0; trial < 500; ++trial) {
    const int k = static_cast<int>(g.uniform(1, 4));
    std::vector<Int> m(static_cast<size_t>(k * k));
    Matrix<Rat> q(static_cast<size_t>(k), std::vector<Rat>(static_cast<size_t>(k)));
    std::vector<Interval> mi(static_cast<size_t>(k * k));
    for (int r = 0; r < k; ++r)
      for (int c = 0; c < k; ++c) {
        // Small entries make singular matrices common.
        const Int v = trial % 2 ? random_int(g, 150) : Int(static_cast<long>(g.uniform(-2, 2)));
        m[static_cast<size_t>(r * k + c)] = v;
        q[static_cast<size_t>(r)][static_cast<size_t>(c)] = Rat(v);
        mi[static_cast<size_t>(r * k + c)] = to_interval(v, 150);
      }
    const Int d = small_det(m.data(), k);
    // Independent determinant: elimination over Q.
    Matrix<Rat> e = q;
    Rat det = 1;
    for (int c = 0; c < k; ++c) {
      int p = c;
      while (p < k && e[static_cast<size_t>(p)][static_cast<size_t>(c)] == 0) ++p;
      if (p == k) {
        det = 0;
        break;
      }
      if (p != c) {
        std::swap(e[static_cast<size_t>(p)], e[static_cast<size_t>(c)]);
        det = -det;
      }
      det *= e[static_cast<size_t>(c)][static_cast<size_t>(c)];
      for (int r = c + 1; r < k; ++r) {
        const Rat f = e[static_cast<size_t>(r)][static_cast<size_t>(c)] / e[static_cast<size_t>(c)][static_cast<size_t>(c)];
        for (int cc = c; cc < k; ++cc)
          e[static_cast<size_t>(r)][static_cast<size_t>(cc)] -= f * e[static_cast<size_t>(c)][static_cast<size_t>(cc)];
      }
    }
    CAPTURE(trial, k);
    REQUIRE(Rat(d) == det);
    REQUIRE(encloses(small_det(mi.data(), k), Rat(d), 150L * k));
  }
}

TEST_CASE("interval: a rational is enclosed, and an integer a double holds is its point", "[interval]") {
  const RoundToNearestScope nearest;
  // Exact zero stays zero (no subnormal bounds), as do integers below 2^53.
  const Int big = (Int(1) << 53) - 1;
  for (const Int& x : std::vector<Int>{Int(0), Int(1), Int(-7), big, Int(-big), Int(Int(1) << 52)}) {
    const Interval i = to_interval(Rat(x));
    CHECK(i.lo == i.hi);
    CHECK(Rat(i.lo) == Rat(x));
  }
  // Past 53 bits, and non-integers: a proper enclosure.
  for (const Rat& x : std::vector<Rat>{Rat(Int((Int(1) << 53) + 1)), Rat(Int(-((Int(1) << 60) + 3))), Rat(1, 3), Rat(-5, 7),
                                       Rat(Int(Int(1) << 1100))}) {
    const Interval i = to_interval(x);
    CHECK(i.lo < i.hi);
    if (std::isfinite(i.lo)) CHECK(Rat(i.lo) < x);
    if (std::isfinite(i.hi)) CHECK(x < Rat(i.hi));
  }
  CHECK(to_interval(Rat(0)).certain_sign() == FilterSign::Uncertain);
  CHECK(to_interval(Rat(1)).certain_sign() == FilterSign::Positive);
}
