// The checker's extreme_rays, filtered in doubles (checker/extreme_rays.cpp,
// checker/sign_filter.hpp), against the plain exact enumeration it
// replaced (for_each_kernel_of_five with GMP signs, kept here as the
// reference): the same rays, the same budget left, and Spent at the same
// budgets -- on random, degenerate (coplanar lines, repeated and zero rows),
// nearly cancelling and huge inputs, where the filter must fall back.
#include "checker/linalg.hpp"
#include "checker/sign_filter.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <set>

using namespace psp;
using namespace psp::check;

namespace {

using Rows = std::vector<Vec6<Int>>;

std::vector<Vec6<Int>> reference_rays(const Rows& a, WorkBudget& budget) {
  std::set<Vec6<Int>> rays;
  const std::int64_t per_candidate = 1 + static_cast<std::int64_t>(a.size()) / 8;
  for_each_kernel_of_five(
      a,
      [&](const Vec6<Int>& r) {
        budget.charge(per_candidate);
        int s = 0;
        for (const auto& c : a) {
          const int t = sign_of_product(c, r);
          if (t == 0) continue;
          if (s == 0) s = t;
          else if (t != s) return;
        }
        Vec6<Int> ray = r;
        if (s < 0)
          for (auto& x : ray) x = -x;
        make_primitive(ray);
        rays.insert(ray);
      },
      budget);
  return {rays.begin(), rays.end()};
}

struct Outcome {
  bool spent = false;
  std::int64_t left = 0;
  std::vector<Vec6<Int>> rays;
};

template <class F>
Outcome outcome(F f, const Rows& a, std::int64_t budget) {
  Outcome o;
  WorkBudget b;
  b.left = budget;
  try {
    o.rays = f(a, b);
  } catch (const WorkBudget::Spent&) {
    o.spent = true;
  }
  o.left = b.left;
  return o;
}

void same(const Rows& a) {
  const Outcome want = outcome(reference_rays, a, INT64_MAX / 2);
  const Outcome got = outcome(extreme_rays, a, INT64_MAX / 2);
  REQUIRE(!want.spent);
  CHECK(!got.spent);
  CHECK(got.rays == want.rays);
  CHECK(got.left == want.left);
  // Spent at the same point: just short of the whole, and at a few budgets.
  const std::int64_t whole = INT64_MAX / 2 - want.left;
  for (const std::int64_t budget : {whole, whole - 1, whole / 2, std::int64_t{7}, std::int64_t{0}}) {
    const Outcome w = outcome(reference_rays, a, budget), g = outcome(extreme_rays, a, budget);
    CAPTURE(budget);
    CHECK(g.spent == w.spent);
    CHECK(g.left == w.left);
    CHECK(g.rays == w.rays);
  }
}

Int random_int(std::mt19937_64& rng, int bits) {
  Int x = 0;
  for (int b = 0; b < bits; b += 32) x = (x << 32) + static_cast<unsigned long>(rng() & 0xffffffffu);
  x >>= (bits + 31) / 32 * 32 - bits;
  return rng() % 2 ? x : Int(-x);
}

// The hyperplane of the line through integer points p, q (side(., pq)).
Vec6<Int> hyperplane(const std::array<long, 3>& p, const std::array<long, 3>& q) {
  const Vec6<Int> l = plucker_integer(Point3{Rat(p[0]), Rat(p[1]), Rat(p[2])}, Point3{Rat(q[0]), Rat(q[1]), Rat(q[2])});
  return hyperplane_normal(l);
}

}  // namespace

TEST_CASE("extreme_rays: the exact enumeration's rays and charges on random rows", "[checker][extreme_rays]") {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 60; ++trial) {
    const int bits = trial % 3 == 0 ? 3 : trial % 3 == 1 ? 60 : 300;
    const int n = 6 + trial % 6;
    Rows a;
    for (int i = 0; i < n; ++i) {
      Vec6<Int> r;
      for (auto& x : r) x = random_int(rng, bits);
      a.push_back(r);
    }
    CAPTURE(trial, bits, n);
    same(a);
  }
}

TEST_CASE("extreme_rays: degenerate rows fall back to exact minors", "[checker][extreme_rays]") {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    Rows a;
    // Edge lines of two coplanar squares (their hyperplanes span 3 dimensions
    // each: zero 4 x 4 minors), then lines between random points.
    const long s = 1 + trial;
    const std::array<long, 3> sq[4] = {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0}};
    for (int i = 0; i < 4; ++i) a.push_back(hyperplane(sq[i], sq[(i + 1) % 4]));
    const std::array<long, 3> up[4] = {{0, 0, 9}, {0, s, 9}, {s, s, 9}, {s, 0, 9}};
    for (int i = 0; i < 4; ++i) a.push_back(hyperplane(up[i], up[(i + 1) % 4]));
    for (int i = 0; i < trial % 4; ++i) {
      std::array<long, 3> p, q;
      for (auto& x : p) x = static_cast<long>(rng() % 21) - 10;
      for (auto& x : q) x = static_cast<long>(rng() % 21) - 10;
      if (p != q) a.push_back(hyperplane(p, q));
    }
    if (trial % 5 == 0) a.push_back(a[2]);             // a repeated row
    if (trial % 7 == 0) a.push_back({0, 0, 0, 0, 0, 0});  // a zero row
    CAPTURE(trial);
    same(a);
  }
}

TEST_CASE("extreme_rays: cancelling and huge entries", "[checker][extreme_rays]") {
  std::mt19937_64 rng(8);
  const Int big = Int(1) << 200, huge = Int(1) << 1000;
  for (int trial = 0; trial < 30; ++trial) {
    Rows a;
    for (int i = 0; i < 6; ++i) {
      Vec6<Int> r{0, 0, 0, 0, 0, 0};
      r[i] = 1;
      a.push_back(r);
    }
    // Nearly parallel rows: minors far below the products' size (the
    // filter cannot decide them), and a row past what doubles hold.
    for (int i = 0; i < 3; ++i) {
      Vec6<Int> r;
      for (auto& x : r) x = big + random_int(rng, 3);
      a.push_back(r);
    }
    Vec6<Int> h;
    for (auto& x : h) x = (trial % 2 ? huge : big * big) + random_int(rng, 8);
    a.push_back(h);
    CAPTURE(trial);
    same(a);
  }
}

TEST_CASE("sign filter: decides only what it can prove", "[checker][extreme_rays]") {
  // 2^60 + 1 and 2^60 round to the same double: their difference's sign
  // (1 * a - 1 * b = 1) must come from the exact fallback.
  const Int a = (Int(1) << 60) + 1, b = Int(1) << 60;
  const Vec6<Int> x{a, b, 0, 0, 0, 0}, y{1, -1, 0, 0, 0, 0};
  CHECK(SignFilter::sign(0, 0) == 0);      // every term exactly zero
  CHECK(SignFilter::sign(1, 1e14) == 2);   // within the error bound (10)
  CHECK(SignFilter::sign(11, 1e14) == 1);
  CHECK(SignFilter::sign(-11, 1e14) == -1);
  CHECK(SignFilter::sign(1e200, 1e300) == 2);  // past kMaxBound
  CHECK(filtered_sign_of_product(x, Approx6(x), y, Approx6(y), sign_of_product) == 1);
  CHECK(filtered_sign_of_product(y, Approx6(y), x, Approx6(x), sign_of_product) == 1);
  const Vec6<Int> z{b, a, 0, 0, 0, 0};
  CHECK(filtered_sign_of_product(z, Approx6(z), y, Approx6(y), sign_of_product) == -1);
  CHECK(filtered_sign_of_product(z, Approx6(z), Vec6<Int>{0, 0, 1, 1, 1, 1}, Approx6(Vec6<Int>{0, 0, 1, 1, 1, 1}),
                                 sign_of_product) == 0);
  CHECK(!Approx6(Vec6<Int>{Int(1) << 1000, 0, 0, 0, 0, 0}).ok);
}
