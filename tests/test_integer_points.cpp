// Exact tests in integers at one scale (exact/core/integer_points.hpp):
// separating planes and shaft planes computed on scaled integer points,
// __int128 or GMP, must be exactly those of the rational computation they
// replaced. The rational versions are kept here as the reference.
#include "support.hpp"

#include "exact/core/integer_points.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/source.hpp"
#include "exact/core/vec3.hpp"
#include "exact/query/shaft.hpp"
#include "exact/tree/visibility.hpp"

#include <catch2/catch.hpp>

using namespace psp;

namespace {

Polygon poly(const std::vector<Point3>& v) { return test::polygon_of(v); }

// The rational separating plane, as exact/tree/visibility.cpp computed it
// before integer_points.hpp.
std::optional<Vec6<Int>> reference_separating_plane(const Polygon& p, const Polygon& q) {
  auto normal_of = [](const Polygon& a) {
    const Normal3 n = newell_normal(a);
    return Vec3{n.x, n.y, n.z};
  };
  std::vector<Vec3> axes = {normal_of(p), normal_of(q)};
  auto edges = [](const Polygon& a) {
    std::vector<Vec3> e;
    for (size_t i = 0; i < a.vertices.size(); ++i) e.push_back(a.vertices[(i + 1) % a.vertices.size()] - a.vertices[i]);
    return e;
  };
  for (const auto& e : edges(p))
    for (const auto& f : edges(q)) axes.push_back(cross(e, f));
  for (const auto& e : edges(p)) axes.push_back(cross(normal_of(p), e));
  for (const auto& f : edges(q)) axes.push_back(cross(normal_of(q), f));
  for (const auto& n : axes) {
    if (is_zero(n)) continue;
    Rat pmin = dot(n, p.vertices[0]), pmax = pmin, qmin = dot(n, q.vertices[0]), qmax = qmin;
    for (const auto& v : p.vertices) pmin = std::min(pmin, dot(n, v)), pmax = std::max(pmax, dot(n, v));
    for (const auto& v : q.vertices) qmin = std::min(qmin, dot(n, v)), qmax = std::max(qmax, dot(n, v));
    auto apart = [](const Rat& amin, const Rat& amax, const Rat& bmin, const Rat& bmax) {
      return amax <= bmin && (amax < bmin || amin < amax || bmin < bmax);
    };
    if (apart(pmin, pmax, qmin, qmax)) return primitive_integer_multiple(Vec6<Rat>{n.x, n.y, n.z, 0, 0, 0});
    if (apart(qmin, qmax, pmin, pmax)) return primitive_integer_multiple(Vec6<Rat>{-n.x, -n.y, -n.z, 0, 0, 0});
  }
  return std::nullopt;
}

// The shaft's supporting planes as Shaft computed them in rationals: the
// same candidates, in the same order, each kept once.
std::vector<std::pair<Vec3, Rat>> reference_shaft_planes(const Source& source, const Polygon& face) {
  std::vector<Point3> points = source.corners;
  points.insert(points.end(), face.vertices.begin(), face.vertices.end());
  std::vector<std::pair<Vec3, Rat>> planes;
  auto consider = [&](const Point3& a, const Point3& b, const Point3& c) {
    const Vec3 n = cross(b - a, c - a);
    if (is_zero(n)) return;
    bool pos = false, neg = false;
    for (const auto& p : points) {
      const Rat s = dot(n, p - a);
      pos = pos || s > 0;
      neg = neg || s < 0;
    }
    if (pos && neg) return;
    const Vec3 m = neg ? Vec3{-n.x, -n.y, -n.z} : n;
    for (const auto& h : planes)
      if (is_zero(cross(h.first, m)) && dot(h.first, m) > 0 && dot(h.first, a) == h.second) return;
    planes.emplace_back(m, dot(m, a));
  };
  const size_t ks = source.corners.size(), kf = face.vertices.size();
  const Point3* s0 = points.data();
  const Point3* f0 = points.data() + ks;
  for (size_t i = 0; i < ks; ++i)
    for (size_t j = 0; j < kf; ++j) consider(s0[i], s0[(i + 1) % ks], f0[j]);
  for (size_t i = 0; i < kf; ++i)
    for (size_t j = 0; j < ks; ++j) consider(f0[i], f0[(i + 1) % kf], s0[j]);
  consider(s0[0], s0[1], s0[2]);
  consider(f0[0], f0[1], f0[2]);
  return planes;
}

// Does the polygon lie strictly beyond one of the planes, or strictly
// outside the box of the points? (Shaft::misses' definition.)
bool reference_misses(const std::vector<std::pair<Vec3, Rat>>& planes, const std::vector<Point3>& hull,
                      const Polygon& polygon) {
  for (int a = 0; a < 3; ++a) {
    auto c = [&](const Point3& p) { return a == 0 ? p.x : a == 1 ? p.y : p.z; };
    Rat lo = c(hull[0]), hi = lo;
    for (const auto& p : hull) lo = std::min(lo, c(p)), hi = std::max(hi, c(p));
    bool below = true, above = true;
    for (const auto& v : polygon.vertices) below = below && c(v) < lo, above = above && c(v) > hi;
    if (below || above) return true;
  }
  for (const auto& [n, offset] : planes) {
    bool beyond = true;
    for (const auto& v : polygon.vertices) beyond = beyond && dot(n, v) < offset;
    if (beyond) return true;
  }
  return false;
}

// Coordinates of four kinds: small integers (the __int128 path), small
// rationals (__int128 after scaling), integers past 2^24 and doubles'
// dyadic rationals (GMP).
Rat coordinate(SplitMix64& g, int kind) {
  const long v = static_cast<long>(g.uniform(0, 40)) - 20;
  switch (kind) {
    case 0: return Rat(v);
    case 1: {
      Rat r(v, static_cast<long>(g.uniform(1, 6)));
      r.canonicalize();  // as every parsed coordinate is
      return r;
    }
    case 2: return Rat(Int(v) * (Int(1) << 30) + Int(static_cast<long>(g.uniform(0, 1000))));
    default: return Rat(static_cast<double>(v) + static_cast<double>(g.uniform(0, 1u << 20)) * 0x1p-30);
  }
}

Point3 point(SplitMix64& g, int kind) { return {coordinate(g, kind), coordinate(g, kind), coordinate(g, kind)}; }

// A random triangle, or (collinear) the same with the midpoint of its first
// edge as a fourth vertex: a convex polygon with three collinear vertices.
Polygon polygon(SplitMix64& g, int kind, bool collinear) {
  const Point3 a = point(g, kind), b = point(g, kind), c = point(g, kind);
  if (!collinear) return poly({a, b, c});
  const Point3 m{(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
  return poly({a, m, b, c});
}

}  // namespace

TEST_CASE("integer points: one common scale, and __int128 only when every coordinate is below 2^24",
          "[integer_points]") {
  ScaledPoints s;
  const std::vector<Point3> small = {{1, -2, 3}, {Rat((1 << 24) - 1), 0, Rat(-(1 << 24) + 1)}};
  scale_to_integers(s, small);
  CHECK(s.fits);
  REQUIRE(s.narrow.size() == 2);
  CHECK(s.narrow[1].x == (Int128(1) << 24) - 1);
  CHECK(s.narrow[1].z == -(Int128(1) << 24) + 1);
  // 2^24 itself does not fit: GMP only.
  const std::vector<Point3> edge = {{Rat(1 << 24), 0, 0}};
  scale_to_integers(s, edge);
  CHECK_FALSE(s.fits);
  CHECK(s.narrow.empty());
  CHECK(s.wide[0].x == Int(1 << 24));
  // Denominators 2 and 3 in two ranges: L = 6 for every point.
  const std::vector<Point3> a = {{Rat(1, 2), 1, 0}}, b = {{Rat(-2, 3), 0, Rat(5, 6)}};
  scale_to_integers(s, a, b);
  REQUIRE(s.wide.size() == 2);
  CHECK(s.wide[0].x == 3);
  CHECK(s.wide[0].y == 6);
  CHECK(s.wide[1].x == -4);
  CHECK(s.wide[1].z == 5);
  CHECK(s.fits);
  // A reused ScaledPoints with fewer points: only those.
  scale_to_integers(s, edge);
  CHECK(s.wide.size() == 1);
}

TEST_CASE("integer points: __int128 to GMP at the edges of its range", "[integer_points]") {
  const Int128 max = static_cast<Int128>(~static_cast<UInt128>(0) >> 1);
  CHECK(to_int(Int128(0)) == 0);
  CHECK(to_int(Int128(-1)) == -1);
  CHECK(to_int(Int128(1) << 64) == Int(1) << 64);
  CHECK(to_int(-(Int128(1) << 63)) == -(Int(1) << 63));
  CHECK(to_int(max) == (Int(1) << 127) - 1);
  CHECK(to_int(-max - 1) == -(Int(1) << 127));
  CHECK(to_int(Int128(-123456789012345678)) == Int("-123456789012345678"));
}

TEST_CASE("integer points: separating planes are the rational ones, on small, rational, large and double coordinates",
          "[integer_points][visibility]") {
  SplitMix64 g(41);
  int found[4] = {0, 0, 0, 0}, none = 0;
  for (int i = 0; i < 2000; ++i) {
    const int kind = i % 4;
    const Polygon p = polygon(g, kind, i % 3 == 0), q = polygon(g, kind, i % 5 == 0);
    if (newell_normal(p).zero() || newell_normal(q).zero()) continue;
    const auto expected = reference_separating_plane(p, q);
    const auto got = separating_plane(p, q);
    INFO("pair " << i << " kind " << kind);
    REQUIRE(expected.has_value() == got.has_value());
    if (expected) {
      CHECK(*expected == got->normal);
      ++found[kind];
    } else {
      ++none;
    }
  }
  // Every kind took the separated branch, and some pairs cross.
  for (const int f : found) CHECK(f > 100);
  CHECK(none > 20);
  // Touching along an edge, coplanar side by side, and one crossing the other.
  const Polygon base = poly({{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}});
  for (const Polygon& other : {poly({{4, 0, 0}, {8, 0, 1}, {4, 4, 0}}), poly({{5, 0, 0}, {9, 0, 0}, {9, 4, 0}}),
                               poly({{1, 1, -1}, {3, 1, 1}, {1, 3, 1}}), base}) {
    const auto expected = reference_separating_plane(base, other);
    const auto got = separating_plane(base, other);
    REQUIRE(expected.has_value() == got.has_value());
    if (expected) CHECK(*expected == got->normal);
  }
}

TEST_CASE("integer points: a shaft keeps the rational planes and culls exactly what they cull",
          "[integer_points][shaft]") {
  SplitMix64 g(43);
  for (int i = 0; i < 120; ++i) {
    const int kind = i % 4;
    // A source square and a face above it, in the coordinates' kind.
    const Rat x = coordinate(g, kind), y = coordinate(g, kind), w = 1 + coordinate(g, 0) * coordinate(g, 0);
    const Source s = make_source({{x, y, 0}, {x + w, y, 0}, {x + w, y + w, 0}, {x, y + w, 0}});
    const Point3 a = point(g, kind);
    const Point3 f0{a.x, a.y, 50 + a.z * a.z};
    const Polygon face = poly({f0, {f0.x + 3, f0.y, f0.z + 1}, {f0.x + 3, f0.y + 2, f0.z + 1}, {f0.x, f0.y + 2, f0.z}});
    const Shaft shaft(s, face);
    const auto planes = reference_shaft_planes(s, face);
    INFO("shaft " << i << " kind " << kind);
    CHECK(shaft.planes() == planes.size());
    std::vector<Point3> hull = s.corners;
    hull.insert(hull.end(), face.vertices.begin(), face.vertices.end());
    int culled = 0;
    for (int k = 0; k < 60; ++k) {
      const Polygon o = polygon(g, kind, k % 4 == 0);
      if (newell_normal(o).zero()) continue;
      const bool expected = reference_misses(planes, hull, o);
      CHECK(shaft.misses(o) == expected);
      culled += expected;
    }
    CHECK(culled > 0);
  }
}
