// Making a fixed-width integer vector primitive (dividing out the gcd of its
// coordinates) in one gcd and one pass of exact divisions.
//
// The vector's content is found as gcd(x_a, x_b) of its two shortest
// coordinates; every coordinate is then divided by it with Hensel (2-adic)
// division, which also proves divisibility. Only when some coordinate is not
// divisible (the candidate is a multiple of the content) does a further gcd
// run, and the pass restarts. The result is the unique primitive positive
// multiple, the same vector the old per-coordinate gcd and mpz_divexact gave
// (proofs-notes/bit-bounds.md, "The primitive part in one pass").
#pragma once

#include "exact/core/wide_int.hpp"

namespace psp {

namespace wide_detail {

// 1/g mod 2^64 for odd g (Newton: each step doubles the correct low bits;
// (3g) xor 2 is right to 5 bits).
inline Limb inverse_limb(Limb g) {
  Limb x = (3 * g) ^ 2;
  for (int i = 0; i < 4; ++i) x *= 2 - g * x;
  return x;
}

inline int ctz_limbs(const Limb* x, int n) {
  int z = 0;
  for (int i = 0; i < n; ++i) {
    if (x[i]) return z + __builtin_ctzll(x[i]);
    z += 64;
  }
  return z;
}

// x >>= bits in place (bits < 64 * n); returns the new, normalised count.
inline int shift_right_limbs(Limb* x, int n, int bits) {
  const int w = bits / 64, s = bits % 64;
  for (int i = 0; i + w < n; ++i) {
    Limb lo = x[i + w] >> s;
    if (s && i + w + 1 < n) lo |= x[i + w + 1] << (64 - s);
    x[i] = lo;
  }
  n -= w;
  while (n > 0 && x[n - 1] == 0) --n;
  return n;
}

// q = x / g when odd g (ng limbs, top limb nonzero, ng <= nx) divides x
// (nx limbs): returns the quotient's count; -1 when g does not divide x.
// Hensel division: q_i = r_i / g mod 2^64 clears the low limb of r; after
// nx - ng + 1 steps r = x - q g is 0 iff g | x, because then q is x / g
// (both < 2^(64 (nx - ng + 1)) and congruent mod that power).
template <int L>
int divexact_or_fail(Limb* q, const Limb* x, int nx, const Limb* g, int ng, Limb ginv) {
  Limb r[L + 1];
  for (int i = 0; i < nx; ++i) r[i] = x[i];
  r[nx] = 0;
  const int nq = nx - ng + 1;
  for (int i = 0; i < nq; ++i) {
    const Limb qi = r[i] * ginv;
    q[i] = qi;
    // r -= qi * g * 2^(64 i), over limbs i .. nx (borrow out of nx ignored:
    // |x - q g| < 2^(64 (nx + 1)), so 0 mod 2^(64 (nx + 1)) means 0).
    Limb carry = 0;  // the high limb of the running product, plus borrows
    int j = 0;
    for (; j < ng; ++j) {
      const Limb2 p = static_cast<Limb2>(qi) * g[j] + carry;
      const Limb lo = static_cast<Limb>(p);
      carry = static_cast<Limb>(p >> 64);
      const Limb t = r[i + j];
      r[i + j] = t - lo;
      carry += t < lo;  // no overflow: a high limb of 2^64 - 1 has lo = 0
    }
    for (int k = i + j; k <= nx && carry; ++k) {
      const Limb t = r[k];
      r[k] = t - carry;
      carry = t < carry;
    }
  }
  for (int i = nq; i <= nx; ++i)
    if (r[i]) return -1;
  int n = nq;
  while (n > 0 && q[n - 1] == 0) --n;
  return n;
}

// gcd of odd-or-even magnitudes a (na limbs) and b (nb limbs), both nonzero,
// whose gcd is known to be odd: gcd(odd part of a, odd part of b), by GMP's
// allocation-free mpn_gcd (it needs an odd operand and the larger first).
// Destroys a and b; returns the count written to r.
inline int odd_gcd(Limb* r, Limb* a, int na, Limb* b, int nb) {
  na = shift_right_limbs(a, na, ctz_limbs(a, na));
  nb = shift_right_limbs(b, nb, ctz_limbs(b, nb));
  if (cmp_mag(a, na, b, nb) >= 0) return static_cast<int>(mpn_gcd(r, a, na, b, nb));
  return static_cast<int>(mpn_gcd(r, b, nb, a, na));
}

}  // namespace wide_detail

// x[0..5] /= gcd(|x[0]|, ..., |x[5]|), signs kept (all zero: unchanged).
template <int L>
void make_primitive_wide(WideInt<L>* x) {
  using namespace wide_detail;
  constexpr int n = 6;
  // The common power of two first: afterwards the content is odd.
  int shift = -1;
  for (int k = 0; k < n; ++k)
    if (x[k].size != 0) {
      const int z = ctz_limbs(x[k].d, x[k].limbs());
      if (shift < 0 || z < shift) shift = z;
    }
  if (shift < 0) return;  // the zero vector
  if (shift > 0)
    for (int k = 0; k < n; ++k)
      if (x[k].size != 0) {
        const int m = shift_right_limbs(x[k].d, x[k].limbs(), shift);
        x[k].size = x[k].size < 0 ? -m : m;
      }
  // The candidate: gcd of the two shortest nonzero coordinates (in bits:
  // the gcd's work grows with its operands' lengths).
  int a = -1, b = -1;
  int bits[n];
  for (int k = 0; k < n; ++k) {
    const int m = x[k].limbs();
    bits[k] = m == 0 ? 0 : 64 * m - __builtin_clzll(x[k].d[m - 1]);
    if (m == 0) continue;
    if (a < 0 || bits[k] < bits[a]) {
      b = a;
      a = k;
    } else if (b < 0 || bits[k] < bits[b]) {
      b = k;
    }
  }
  Limb g[L], s[L], t[L];
  g[0] = 0;  // written by mpn_gcd, which the compiler cannot see
  int ng;
  if (b < 0) {  // one nonzero coordinate, odd now: its magnitude is the content
    ng = x[a].limbs();
    for (int i = 0; i < ng; ++i) g[i] = x[a].d[i];
  } else {
    const int na = x[a].limbs(), nb = x[b].limbs();
    for (int i = 0; i < na; ++i) s[i] = x[a].d[i];
    for (int i = 0; i < nb; ++i) t[i] = x[b].d[i];
    ng = odd_gcd(g, s, na, t, nb);
  }
  if (ng == 1 && g[0] == 1) return;
  // Each further coordinate: divided by g, which proves g divides it; if it
  // does not, g = gcd(g, x_k) (g shrinks, the quotients so far go stale).
  Limb q[n][L];
  int nq[n], made_with[n];  // made_with: the g (by its count of changes) of q[k]
  int changes = 0;
  Limb ginv = inverse_limb(g[0]);
  for (int k = 0; k < n; ++k) {
    made_with[k] = -1;
    nq[k] = 0;
    const int m = x[k].limbs();
    if (m == 0 || k == a || k == b) continue;
    if (m >= ng && (nq[k] = divexact_or_fail<L>(q[k], x[k].d, m, g, ng, ginv)) >= 0) {
      made_with[k] = changes;
      continue;
    }
    for (int i = 0; i < m; ++i) t[i] = x[k].d[i];
    for (int i = 0; i < ng; ++i) s[i] = g[i];
    ng = odd_gcd(g, s, ng, t, m);
    if (ng == 1 && g[0] == 1) return;
    ginv = inverse_limb(g[0]);
    ++changes;
  }
  for (int k = 0; k < n; ++k) {
    const int m = x[k].limbs();
    if (m == 0) continue;
    if (made_with[k] != changes) nq[k] = divexact_or_fail<L>(q[k], x[k].d, m, g, ng, ginv);
    for (int i = 0; i < nq[k]; ++i) x[k].d[i] = q[k][i];
    x[k].size = x[k].size < 0 ? -nq[k] : nq[k];
  }
}

}  // namespace psp
