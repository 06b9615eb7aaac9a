// Exact 3-D vector arithmetic on rationals: differences of points, cross and
// dot products. One definition for the geometric tests of every layer
// (triangle contact, separating planes, from-region queries).
#pragma once

#include "exact/core/plucker.hpp"

namespace psp {

struct Vec3 {
  Rat x, y, z;
};

inline Vec3 operator-(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Rat dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Rat dot(const Vec3& a, const Point3& p) { return a.x * p.x + a.y * p.y + a.z * p.z; }
inline bool is_zero(const Vec3& a) { return a.x == 0 && a.y == 0 && a.z == 0; }

}  // namespace psp
