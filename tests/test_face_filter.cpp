// check_face's floating-point filter for triangles (exact/core/face_check.cpp,
// issue 12): it may only accept a triangle whose exact normal is nonzero;
// collinear ones, however close their doubles make them look to a proper
// triangle, and coordinates out of the filter's range, get the exact test's
// verdict and message.
#include "exact/core/face_check.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace psp;

namespace {

Rat random_rat(std::mt19937_64& rng, int scale_bits) {
  Int num = static_cast<long>(rng() % 2000001) - 1000000;
  Int den = 1 + static_cast<long>(rng() % 1000);
  Rat r(num, den);
  r.canonicalize();
  if (scale_bits >= 0) r *= Rat(Int(1) << scale_bits);
  else r /= Rat(Int(1) << -scale_bits);
  return r;
}

Point3 random_point(std::mt19937_64& rng, int scale_bits) {
  return Point3{random_rat(rng, scale_bits), random_rat(rng, scale_bits), random_rat(rng, scale_bits)};
}

// What the exact test says of a triangle with distinct consecutive vertices.
FaceProblem expected(const Point3& a, const Point3& b, const Point3& c) {
  const Rat ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const bool flat = uy * vz == uz * vy && uz * vx == ux * vz && ux * vy == uy * vx;
  return flat ? FaceProblem::Degenerate : FaceProblem::None;
}

void check_triangle(const Point3& a, const Point3& b, const Point3& c) {
  if (a == b || b == c || c == a) return;
  Polygon p;
  p.vertices = {a, b, c};
  const FaceCheck got = check_face(p.vertices);
  CAPTURE(to_string(a.x), to_string(b.x), to_string(c.x));
  CHECK(got.problem == expected(a, b, c));
  if (got.problem == FaceProblem::Degenerate) CHECK(got.why == "the face is degenerate: its vertices are collinear");
}

}  // namespace

TEST_CASE("check_face: the triangle filter accepts exactly the proper triangles", "[scene][face_filter]") {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 3000; ++trial) {
    // Scales inside the filter's range and past it (2^+-300).
    const int scale = trial % 5 == 0 ? 400 : trial % 5 == 1 ? -400 : static_cast<int>(rng() % 120) - 60;
    const Point3 a = random_point(rng, scale), b = random_point(rng, scale);
    check_triangle(a, b, random_point(rng, scale));
    // Collinear: c = a + t (b - a), t rational, some t tiny or huge.
    Rat t = random_rat(rng, trial % 3 == 0 ? -70 : trial % 3 == 1 ? 70 : 0);
    const Point3 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
    check_triangle(a, b, c);
    // Nearly collinear: c moved off the line by 2^-80 of the coordinates'
    // size, below what doubles resolve.
    const Rat eps = Rat(Int(1), Int(1) << 80) * (a.x == 0 ? Rat(1) : a.x);
    check_triangle(a, b, Point3{c.x, c.y + eps, c.z});
    check_triangle(a, b, Point3{c.x + eps, c.y, c.z - eps});
  }
}

TEST_CASE("check_face: integer triangles, zero coordinates and long numerators", "[scene][face_filter]") {
  const Int big = (Int(1) << 70) + 1;
  check_triangle({Rat(0), Rat(0), Rat(0)}, {Rat(1), Rat(0), Rat(0)}, {Rat(0), Rat(1), Rat(0)});
  check_triangle({Rat(0), Rat(0), Rat(0)}, {Rat(1), Rat(1), Rat(1)}, {Rat(2), Rat(2), Rat(2)});
  // 2^70 + 1 and 2^70 are one double: exactly collinear and one step off.
  check_triangle({Rat(0), Rat(0), Rat(0)}, {Rat(big), Rat(big), Rat(0)}, {Rat(big + 1), Rat(big + 1), Rat(0)});
  check_triangle({Rat(0), Rat(0), Rat(0)}, {Rat(big), Rat(big), Rat(0)}, {Rat(big + 1), Rat(big), Rat(0)});
  check_triangle({Rat(big), Rat(0), Rat(0)}, {Rat(big + 1), Rat(1), Rat(0)}, {Rat(big + 2), Rat(2), Rat(0)});
  check_triangle({Rat(big), Rat(0), Rat(0)}, {Rat(big + 1), Rat(1), Rat(0)}, {Rat(big + 2), Rat(3), Rat(0)});
}
