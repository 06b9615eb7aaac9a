// Fixed-capacity exact integers on the stack: at most L 64-bit limbs, in
// sign-magnitude form like GMP's mpz (a signed limb count, no leading zero
// limb), so that conversion to and from mpz_class is a copy of limbs.
//
// Every operation that could exceed L limbs checks first and reports it
// (returns false); nothing ever wraps. The callers (exact/core/arith.hpp)
// then take the GMP path and count it. Products use unsigned __int128 (Limb2).
// The bounds that make L = 3 (rays) and L = 7 (combinations) enough for the
// scenes of the paper are proven in proofs-notes/bit-bounds.md.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <cstdlib>

namespace psp {

using Limb = std::uint64_t;
__extension__ typedef unsigned __int128 Limb2;  // a GCC/Clang extension (-Wpedantic)
static_assert(sizeof(mp_limb_t) == sizeof(Limb), "GMP limbs must be 64-bit");

template <int L>
struct WideInt {
  static constexpr int capacity = L;
  int size = 0;  // signed limb count: sign of the value, |size| limbs used
  Limb d[L];

  int sign() const { return (size > 0) - (size < 0); }
  int limbs() const { return size < 0 ? -size : size; }
  bool is_zero() const { return size == 0; }

  // Reads a GMP integer; false when it has more than L limbs.
  bool set(const mpz_t z) {
    const int n = z->_mp_size < 0 ? -z->_mp_size : z->_mp_size;
    if (n > L) return false;
    for (int i = 0; i < n; ++i) d[i] = z->_mp_d[i];
    size = z->_mp_size;
    return true;
  }
  // Writes into a GMP integer (reusing its limbs when it has room).
  void get(mpz_t z) const {
    const int n = limbs();
    if (n == 0) {
      mpz_set_ui(z, 0);
      return;
    }
    mp_limb_t* p = mpz_limbs_write(z, n);
    for (int i = 0; i < n; ++i) p[i] = d[i];
    mpz_limbs_finish(z, size);
  }
  void set_i64(std::int64_t v) {
    if (v == 0) {
      size = 0;
      return;
    }
    d[0] = v < 0 ? Limb(0) - static_cast<Limb>(v) : static_cast<Limb>(v);
    size = v < 0 ? -1 : 1;
  }
  void negate() { size = -size; }
};

namespace wide_detail {

// |a| vs |b|: -1, 0, +1.
inline int cmp_mag(const Limb* a, int na, const Limb* b, int nb) {
  if (na != nb) return na < nb ? -1 : 1;
  for (int i = na - 1; i >= 0; --i)
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  return 0;
}

// r = |a| + |b|, r has room for max(na, nb) + 1 limbs; returns the count.
inline int add_mag(Limb* r, const Limb* a, int na, const Limb* b, int nb) {
  if (na < nb) {
    const Limb* t = a;
    a = b;
    b = t;
    const int tn = na;
    na = nb;
    nb = tn;
  }
  Limb2 c = 0;
  for (int i = 0; i < na; ++i) {
    c += a[i];
    if (i < nb) c += b[i];
    r[i] = static_cast<Limb>(c);
    c >>= 64;
  }
  if (c) {
    r[na] = static_cast<Limb>(c);
    return na + 1;
  }
  return na;
}

// r = |a| - |b| for |a| >= |b|; returns the count (normalised).
inline int sub_mag(Limb* r, const Limb* a, int na, const Limb* b, int nb) {
  Limb borrow = 0;
  for (int i = 0; i < na; ++i) {
    const Limb bi = i < nb ? b[i] : 0;
    const Limb t = a[i] - bi;
    const Limb b1 = a[i] < bi;
    r[i] = t - borrow;
    borrow = b1 | (t < borrow);
  }
  int n = na;
  while (n > 0 && r[n - 1] == 0) --n;
  return n;
}

// r = |a| * |b| (r distinct from a, b; room for na + nb limbs); returns the count.
inline int mul_mag(Limb* r, const Limb* a, int na, const Limb* b, int nb) {
  if (na == 0 || nb == 0) return 0;
  {  // the first row writes r[0 .. nb] (no zeroing pass)
    Limb2 c = 0;
    const Limb2 a0 = a[0];
    for (int j = 0; j < nb; ++j) {
      c += a0 * b[j];
      r[j] = static_cast<Limb>(c);
      c >>= 64;
    }
    r[nb] = static_cast<Limb>(c);
  }
  for (int i = 1; i < na; ++i) {
    Limb2 c = 0;
    const Limb2 ai = a[i];
    for (int j = 0; j < nb; ++j) {
      c += ai * b[j] + r[i + j];
      r[i + j] = static_cast<Limb>(c);
      c >>= 64;
    }
    r[i + nb] = static_cast<Limb>(c);
  }
  int n = na + nb;
  while (n > 0 && r[n - 1] == 0) --n;
  return n;
}

}  // namespace wide_detail

// out = a * b; false (out unspecified) when the product might not fit.
template <int LO, int LA, int LB>
bool mul(WideInt<LO>& out, const WideInt<LA>& a, const WideInt<LB>& b) {
  const int na = a.limbs(), nb = b.limbs();
  if (na + nb > LO) return false;
  const int n = wide_detail::mul_mag(out.d, a.d, na, b.d, nb);
  out.size = (a.size < 0) != (b.size < 0) ? -n : n;
  return true;
}

// acc += s * x (s = +1 or -1); false when the sum might not fit.
template <int L, int LX>
bool add_signed(WideInt<L>& acc, const WideInt<LX>& x, int s = 1) {
  using namespace wide_detail;
  const int nx = x.limbs();
  if (nx == 0) return true;
  const int na = acc.limbs();
  const bool xneg = (x.size < 0) != (s < 0);
  const bool aneg = acc.size < 0;
  if (aneg == xneg || na == 0) {
    if ((na > nx ? na : nx) + 1 > L) {
      // Fits only if there is no carry out of the top limb; check exactly.
      if ((na > nx ? na : nx) > L) return false;
      Limb r[L + 1];
      const int n = add_mag(r, acc.d, na, x.d, nx);
      if (n > L) return false;
      for (int i = 0; i < n; ++i) acc.d[i] = r[i];
      acc.size = xneg ? -n : n;
      return true;
    }
    const int n = add_mag(acc.d, acc.d, na, x.d, nx);
    acc.size = xneg ? -n : n;
    return true;
  }
  // Opposite signs: subtract the smaller magnitude from the larger.
  if (nx > L) return false;
  const int c = cmp_mag(acc.d, na, x.d, nx);
  if (c == 0) {
    acc.size = 0;
  } else if (c > 0) {
    const int n = sub_mag(acc.d, acc.d, na, x.d, nx);
    acc.size = aneg ? -n : n;
  } else {
    Limb r[L];
    const int n = sub_mag(r, x.d, nx, acc.d, na);
    for (int i = 0; i < n; ++i) acc.d[i] = r[i];
    acc.size = xneg ? -n : n;
  }
  return true;
}

// acc += s * a * b; false when it might not fit.
template <int L, int LA, int LB>
bool add_product(WideInt<L>& acc, const WideInt<LA>& a, const WideInt<LB>& b, int s = 1) {
  WideInt<LA + LB> p;
  mul(p, a, b);
  if (p.limbs() > L) return false;
  return add_signed(acc, p, s);
}

// The gcd of the magnitudes of v[0..n-1], written into g (g = 0 when all
// are zero); stops early at 1. Uses GMP's allocation-free mpn_gcd.
template <int L>
void gcd_of(WideInt<L>& g, const WideInt<L>* v, int n) {
  g.size = 0;
  Limb a[L], b[L];
  // The shortest entries first (the gcd does not depend on the order): the
  // running gcd is then never longer than the shortest, and each further
  // step is a division by it and a gcd of that length.
  int order[16];
  const int m = n < 16 ? n : 16;
  for (int k = 0; k < m; ++k) order[k] = k;
  for (int k = 1; k < m; ++k)
    for (int i = k; i > 0 && v[order[i]].limbs() < v[order[i - 1]].limbs(); --i) {
      const int t = order[i];
      order[i] = order[i - 1];
      order[i - 1] = t;
    }
  for (int o = 0; o < n; ++o) {
    const int k = o < m ? order[o] : o;
    const int nk = v[k].limbs();
    if (nk == 0) continue;
    if (g.size == 0) {
      for (int i = 0; i < nk; ++i) g.d[i] = v[k].d[i];
      g.size = nk;
      continue;
    }
    // mpn_gcd needs the larger operand first and an odd second one: strip
    // the common power of two by hand.
    int ng = g.size;
    for (int i = 0; i < ng; ++i) a[i] = g.d[i];
    for (int i = 0; i < nk; ++i) b[i] = v[k].d[i];
    auto ctz = [](const Limb* x, int nx) {
      int z = 0;
      for (int i = 0; i < nx; ++i) {
        if (x[i]) return z + __builtin_ctzll(x[i]);
        z += 64;
      }
      return z;
    };
    auto shift_right = [](Limb* x, int& nx, int bits) {
      const int w = bits / 64, s = bits % 64;
      for (int i = 0; i + w < nx; ++i) {
        Limb lo = x[i + w] >> s;
        if (s && i + w + 1 < nx) lo |= x[i + w + 1] << (64 - s);
        x[i] = s ? lo : x[i + w];
      }
      nx -= w;
      while (nx > 0 && x[nx - 1] == 0) --nx;
    };
    const int za = ctz(a, ng), zb = ctz(b, nk);
    const int common = za < zb ? za : zb;
    shift_right(a, ng, za);
    int nb = nk;
    shift_right(b, nb, zb);
    Limb r[L];
    int nr;
    if (wide_detail::cmp_mag(a, ng, b, nb) >= 0)
      nr = static_cast<int>(mpn_gcd(r, a, ng, b, nb));
    else
      nr = static_cast<int>(mpn_gcd(r, b, nb, a, ng));
    // g = r * 2^common (fits: no larger than the operands' magnitudes).
    const int w = common / 64, s = common % 64;
    for (int i = 0; i < L; ++i) g.d[i] = 0;
    for (int i = 0; i < nr; ++i) {
      g.d[i + w] |= r[i] << s;
      if (s && i + w + 1 < L) g.d[i + w + 1] |= r[i] >> (64 - s);
    }
    int n2 = nr + w + 1 < L ? nr + w + 1 : L;
    while (n2 > 0 && g.d[n2 - 1] == 0) --n2;
    g.size = n2;
    if (g.size == 1 && g.d[0] == 1) return;
  }
}

// x /= g exactly (g > 0 divides x); q fits in x's limbs.
template <int L, int LG>
void divexact(WideInt<L>& x, const WideInt<LG>& g) {
  const int nx = x.limbs(), ng = g.limbs();
  if (nx == 0) return;
  const bool neg = x.size < 0;
  Limb q[L];
  int nq;
  if (ng == 1) {
    mpn_divexact_1(q, x.d, nx, g.d[0]);
    nq = nx;
  } else {
    // mpz_divexact on read-only views (its exact-division algorithm is
    // faster than a general division; mpn_divexact is not public).
    mpz_t xv, gv;
    thread_local mpz_class q_big;
    mpz_divexact(q_big.get_mpz_t(), mpz_roinit_n(xv, x.d, nx), mpz_roinit_n(gv, g.d, ng));
    nq = static_cast<int>(mpz_size(q_big.get_mpz_t()));
    for (int i = 0; i < nq; ++i) q[i] = mpz_getlimbn(q_big.get_mpz_t(), i);
  }
  while (nq > 0 && q[nq - 1] == 0) --nq;
  for (int i = 0; i < nq; ++i) x.d[i] = q[i];
  x.size = neg ? -nq : nq;
}

}  // namespace psp
