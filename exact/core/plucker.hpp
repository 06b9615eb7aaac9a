// Plücker coordinates, the side operator and the Grassmann form (SPEC §1).
//
// A directed line through p then q has pi = (d, m) with d = q - p and
// m = p x q, i.e. the paper's [pi01, pi02, pi03, pi23, pi31, pi12].
// side(a, b) = d_a . m_b + m_a . d_b is the paper's "cross product" (eq. 4);
// side(a, a) = 2 Q(a) and Q(x) = x0 x3 + x1 x4 + x2 x5 is the Klein quadric.
//
// Everything here is a template on the number type T so that the exact
// build (Int, Rat) and the float build (double) share one copy.
#pragma once

#include "exact/core/numbers.hpp"

#include <array>
#include <ostream>

namespace psp {

template <class T>
using Vec6 = std::array<T, 6>;

struct Point3 {
  Rat x, y, z;
};

inline bool operator==(const Point3& a, const Point3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

template <class T>
T dot(const Vec6<T>& a, const Vec6<T>& b) {
  T s = a[0] * b[0];
  for (int i = 1; i < 6; ++i) s += a[i] * b[i];
  return s;
}

// side(a, b): zero iff the lines meet or are parallel; its sign tells on which
// side of b the directed line a passes.
template <class T>
T side(const Vec6<T>& a, const Vec6<T>& b) {
  T s = a[0] * b[3];
  s += a[1] * b[4];
  s += a[2] * b[5];
  s += a[3] * b[0];
  s += a[4] * b[1];
  s += a[5] * b[2];
  return s;
}

// The Grassmann (Klein) form: Q(x) = 0 iff x is a real line.
template <class T>
T grassmann(const Vec6<T>& x) {
  T s = x[0] * x[3];
  s += x[1] * x[4];
  s += x[2] * x[5];
  return s;
}

// The polar (symmetric bilinear) form of Q: B(x, y) = side(x, y) / 2.
// We work with side() itself to stay in integers: side(x, y) = 2 B(x, y).

// The normal h of the hyperplane H_e, so that dot(h, x) = side(x, e).
template <class T>
Vec6<T> hyperplane_normal(const Vec6<T>& e) {
  return {e[3], e[4], e[5], e[0], e[1], e[2]};
}

template <class T>
Vec6<T> negated(Vec6<T> v) {
  for (auto& c : v) c = -c;
  return v;
}

// Exact rational Plücker coordinates of the directed line p -> q.
Vec6<Rat> plucker_rational(const Point3& p, const Point3& q);

// The same line as a primitive integer vector: a positive multiple of
// plucker_rational(p, q) (positive scaling keeps the direction, SPEC §1).
Vec6<Int> plucker_integer(const Point3& p, const Point3& q);

// Divides by the gcd of the entries (leaves the zero vector alone).
void make_primitive(Vec6<Int>& v);

// A positive integer multiple of a rational vector, made primitive.
Vec6<Int> primitive_integer_multiple(const Vec6<Rat>& v);

bool is_zero(const Vec6<Int>& v);

std::ostream& operator<<(std::ostream& os, const Point3& p);

}  // namespace psp
