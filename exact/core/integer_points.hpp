// Rational points as integer points at one common scale, for exact tests
// whose signs do not change when every point is multiplied by the same
// L > 0 (issue 12's speed: separating planes and shaft planes, once in
// GMP rationals, each operation normalised by a gcd).
//
// The tests built on these (a normal from differences of points, its
// sides at points) are homogeneous in the coordinates: scaling every point
// by L multiplies each value of one kind by the same positive power of L,
// so every sign, every order between two values of one kind and every
// direction is unchanged (proofs-notes/shaft.md, "Integer scale").
//
// Two instantiations of each algorithm: __int128 when every scaled
// coordinate is below 2^kNarrowBits in magnitude (the cities' and SPEC §7's
// integer scenes; the bound is checked, never assumed) and GMP integers
// otherwise (a mesh's doubles scale by a large power of two).
#pragma once

#include "exact/core/plucker.hpp"

#include <cstdint>
#include <iterator>
#include <vector>

namespace psp {

template <class T>
struct IVec3 {
  T x, y, z;
};

template <class T>
IVec3<T> operator-(const IVec3<T>& a, const IVec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
IVec3<T> operator-(const IVec3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
IVec3<T> cross(const IVec3<T>& a, const IVec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T dot(const IVec3<T>& a, const IVec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
bool is_zero(const IVec3<T>& a) {
  return a.x == 0 && a.y == 0 && a.z == 0;
}
// Newell's normal of the polygon v[0..n-1] (exact/core/polygon_normal.hpp's formula).
template <class T>
IVec3<T> newell_normal(const IVec3<T>* v, std::size_t n) {
  IVec3<T> r{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const IVec3<T>& a = v[i];
    const IVec3<T>& b = v[(i + 1) % n];
    r.x += (a.y - b.y) * (a.z + b.z);
    r.y += (a.z - b.z) * (a.x + b.x);
    r.z += (a.x - b.x) * (a.y + b.y);
  }
  return r;
}

__extension__ typedef __int128 Int128;  // a GCC/Clang extension (-Wpedantic)
__extension__ typedef unsigned __int128 UInt128;

// |scaled coordinate| < 2^24 and at most 4096 vertices a polygon keep every
// value of the separating-plane and shaft tests below 2^114 (each bound is
// worked in proofs-notes/shaft.md, "Integer scale"), inside __int128.
constexpr int kNarrowBits = 24;
constexpr std::size_t kNarrowMaxVertices = 4096;

// The points scaled by L = the lcm of every coordinate's denominator.
struct ScaledPoints {
  std::vector<IVec3<Int>> wide;
  std::vector<IVec3<Int128>> narrow;  // filled only when `fits`
  bool fits = false;                  // every coordinate below 2^kNarrowBits
};

// The points of every range in turn (ranges of Point3: PolygonVertices,
// vectors), scaled by L = the lcm of every coordinate's denominator.
template <class... Ranges>
void scale_to_integers(ScaledPoints& out, const Ranges&... ranges) {
  Int l = 1;
  bool integral = true;
  auto lcm_of = [&](const auto& points) {
    for (const Point3& p : points)
      for (const Rat* c : {&p.x, &p.y, &p.z})
        if (mpz_cmp_ui(c->get_den_mpz_t(), 1) != 0) {
          integral = false;
          mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c->get_den_mpz_t());
        }
  };
  (lcm_of(ranges), ...);
  std::size_t total = 0;
  ((total += static_cast<std::size_t>(std::distance(ranges.begin(), ranges.end()))), ...);
  out.wide.resize(total);  // a reused ScaledPoints keeps its integers' limbs
  out.narrow.clear();
  out.fits = true;
  Int q;
  auto scaled = [&](const Rat& c, Int& into) {
    if (integral) {
      into = c.get_num();
    } else {
      mpz_divexact(q.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
      mpz_mul(into.get_mpz_t(), q.get_mpz_t(), c.get_num_mpz_t());
    }
    out.fits = out.fits && mpz_sizeinbase(into.get_mpz_t(), 2) <= static_cast<std::size_t>(kNarrowBits);
  };
  std::size_t i = 0;
  auto scale = [&](const auto& points) {
    for (const Point3& p : points) {
      IVec3<Int>& w = out.wide[i++];
      scaled(p.x, w.x), scaled(p.y, w.y), scaled(p.z, w.z);
    }
  };
  (scale(ranges), ...);
  if (!out.fits) return;
  // mpz_sizeinbase <= 24 bits: the value fits a long on every platform GMP supports.
  for (const auto& w : out.wide)
    out.narrow.push_back({Int128(mpz_get_si(w.x.get_mpz_t())), Int128(mpz_get_si(w.y.get_mpz_t())),
                          Int128(mpz_get_si(w.z.get_mpz_t()))});
}

inline Int to_int(const Int& x) { return x; }
inline Int to_int(Int128 x) {
  const bool negative = x < 0;
  const UInt128 m = negative ? -static_cast<UInt128>(x) : static_cast<UInt128>(x);
  Int r(static_cast<unsigned long>(static_cast<std::uint64_t>(m >> 64)));
  r <<= 64;
  r += Int(static_cast<unsigned long>(static_cast<std::uint64_t>(m)));
  return negative ? Int(-r) : r;
}

// (n, 0, 0, 0): a plane's normal as the hyperplane vector the trees and
// certificates use, in GMP integers.
template <class T>
Vec6<Int> plane_normal(const IVec3<T>& n) {
  return {to_int(n.x), to_int(n.y), to_int(n.z), Int(0), Int(0), Int(0)};
}

inline int sign_of_value(const Int& x) { return sgn(x); }
inline int sign_of_value(Int128 x) { return (x > 0) - (x < 0); }

}  // namespace psp
