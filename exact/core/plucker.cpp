#include "exact/core/plucker.hpp"

namespace psp {

Vec6<Rat> plucker_rational(const Point3& p, const Point3& q) {
  return {q.x - p.x,
          q.y - p.y,
          q.z - p.z,
          p.y * q.z - p.z * q.y,
          p.z * q.x - p.x * q.z,
          p.x * q.y - p.y * q.x};
}

void make_primitive(Vec6<Int>& v) {
  thread_local Int g;  // reused: no allocation per call
  g = 0;
  for (const auto& c : v) {
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
    if (mpz_cmp_ui(g.get_mpz_t(), 1) == 0) return;  // already primitive
  }
  if (g == 0) return;
  for (auto& c : v) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
}

Vec6<Int> primitive_integer_multiple(const Vec6<Rat>& v) {
  Int l = 1;
  for (const auto& c : v) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  Vec6<Int> out;
  for (int i = 0; i < 6; ++i) out[i] = v[i].get_num() * (l / v[i].get_den());
  make_primitive(out);
  return out;
}

Vec6<Int> plucker_integer(const Point3& p, const Point3& q) {
  return primitive_integer_multiple(plucker_rational(p, q));
}

bool is_zero(const Vec6<Int>& v) {
  for (const auto& c : v)
    if (c != 0) return false;
  return true;
}

std::ostream& operator<<(std::ostream& os, const Point3& p) {
  return os << '(' << to_string(p.x) << ',' << to_string(p.y) << ','
            << to_string(p.z) << ')';
}

}  // namespace psp
