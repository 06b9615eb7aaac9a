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

namespace {

// x = X / d: d the lcm of the coordinates' denominators (> 0), X integers.
void integer_point(const Point3& x, Int X[3], Int& d) {
  d = x.x.get_den();
  mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), x.y.get_den_mpz_t());
  mpz_lcm(d.get_mpz_t(), d.get_mpz_t(), x.z.get_den_mpz_t());
  const Rat* c[3] = {&x.x, &x.y, &x.z};
  for (int a = 0; a < 3; ++a) {
    mpz_divexact(X[a].get_mpz_t(), d.get_mpz_t(), c[a]->get_den_mpz_t());
    X[a] *= c[a]->get_num();
  }
}

}  // namespace

// With p = P / dp and q = Q / dq, dp dq plucker_rational(p, q) is the
// integer vector (dp Q - dq P, P x Q): a positive multiple, so its primitive
// form is the one primitive_integer_multiple makes, without rationals
// (the hot part of SceneGeometry::edges on a mesh).
Vec6<Int> plucker_integer(const Point3& p, const Point3& q) {
  thread_local Int P[3], Q[3], dp, dq;
  integer_point(p, P, dp);
  integer_point(q, Q, dq);
  Vec6<Int> out;
  for (int a = 0; a < 3; ++a) {
    mpz_mul(out[a].get_mpz_t(), dp.get_mpz_t(), Q[a].get_mpz_t());
    mpz_submul(out[a].get_mpz_t(), dq.get_mpz_t(), P[a].get_mpz_t());
  }
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    mpz_mul(out[3 + a].get_mpz_t(), P[b].get_mpz_t(), Q[c].get_mpz_t());
    mpz_submul(out[3 + a].get_mpz_t(), P[c].get_mpz_t(), Q[b].get_mpz_t());
  }
  make_primitive(out);
  return out;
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
