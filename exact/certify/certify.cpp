#include "exact/certify/certify.hpp"

#include "exact/core/header_line.hpp"
#include "exact/core/version.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <sstream>

namespace psp {

namespace {

// Appends the decimal digits of x, as mpz_get_str writes them: numbers of
// up to two limbs (most of a certificate's) in 19-digit chunks by machine
// division, larger ones by mpz_get_str into a reused buffer.
void append(std::string& s, const Int& x) {
  const mpz_srcptr z = x.get_mpz_t();
  const int limbs = z->_mp_size < 0 ? -z->_mp_size : z->_mp_size;
  if (limbs <= 2) {
    Limb2 v = limbs == 0 ? 0 : z->_mp_d[0];
    if (limbs == 2) v |= static_cast<Limb2>(z->_mp_d[1]) << 64;
    constexpr std::uint64_t kChunk = 10000000000000000000ULL;  // 10^19
    std::uint64_t chunks[3];
    int n = 0;
    while (v >= kChunk) {
      chunks[n++] = static_cast<std::uint64_t>(v % kChunk);
      v /= kChunk;
    }
    char buf[24];
    if (z->_mp_size < 0) s += '-';
    s.append(buf, std::to_chars(buf, buf + sizeof buf, static_cast<std::uint64_t>(v)).ptr);
    while (n > 0) {
      char* end = std::to_chars(buf, buf + sizeof buf, chunks[--n]).ptr;
      s.append(static_cast<size_t>(19 - (end - buf)), '0');
      s.append(buf, end);
    }
    return;
  }
  thread_local std::vector<char> buf;
  const size_t need = mpz_sizeinbase(x.get_mpz_t(), 10) + 2;
  if (buf.size() < need) buf.resize(need);
  mpz_get_str(buf.data(), 10, x.get_mpz_t());
  s += buf.data();
}

void append_ints(std::string& s, const Vec6<Int>& v) {
  for (int k = 0; k < 6; ++k) {
    if (k) s += ' ';
    append(s, v[k]);
  }
}

void dot_into(Int& out, const Vec6<Int>& a, const Vec6<Int>& b) { Arith<Int>::dot_into(out, a, b); }

}  // namespace

std::string ints(const Vec6<Int>& v) {
  std::string s;
  append_ints(s, v);
  return s;
}

namespace {

// A positive integer multiple of a rational vector (not made primitive).
Vec6<Int> scaled(const Vec6<Rat>& v) { return primitive_integer_multiple(v); }

}  // namespace

namespace {

// real_line_inside over vectors held elsewhere (a cell's store), with its
// integers in reused buffers: the certified build asks it at every
// non-empty leaf. The same candidates in the same order, the same exact
// signs (fixed width where they fit), so the same line.
std::optional<std::pair<Point3, Point3>> real_line_at(const std::vector<const Vec6<Int>*>& constraints,
                                                      const Vec6<Rat>& positive, const Vec6<Rat>& negative,
                                                      const Vec6<Int>& interior,
                                                      const std::vector<const Vec6<Int>*>& rays) {
  // All in integers: points of the projective segment are positive
  // combinations, and lines and signs do not change under positive scaling.
  // a . x > 0 for every constraint: the vector store's static filter
  // (proofs-notes/interval-filter.md) on the enclosures, exact when it
  // cannot tell.
  thread_local Int acc;
  thread_local std::vector<Filter<Int>::Approx> approx;
  approx.clear();
  for (const Vec6<Int>* a : constraints) approx.push_back(Filter<Int>::approx(*a));
  auto inside = [&](const Vec6<Int>& x) {
    const Filter<Int>::Approx xa = Filter<Int>::approx(x);
    for (size_t i = 0; i < constraints.size(); ++i) {
      const FilterSign f = Filter<Int>::certain_dot_sign(approx[i], xa);
      if (decided(f)) {
        if (sign_of(f) <= 0) return false;
        continue;
      }
      const Vec6<Int>& a = *constraints[i];
      mpz_mul(acc.get_mpz_t(), a[0].get_mpz_t(), x[0].get_mpz_t());
      for (int k = 1; k < 6; ++k) mpz_addmul(acc.get_mpz_t(), a[k].get_mpz_t(), x[k].get_mpz_t());
      if (sgn(acc) <= 0) return false;
    }
    return true;
  };
  // Q of the candidates from scalars: Q(u + v) = Q(u) + side(u, v) + Q(v)
  // exactly, so Q(c + k r) = Q(c) + k side(c, r) + k^2 Q(r) and
  // Q(2^k p + c) = 4^k Q(p) + 2^k side(p, c) + Q(c): the same signs as the
  // vectors' own, without forming each vector.
  auto quadric = [](Int& out, const Vec6<Int>& u) {
    mpz_mul(out.get_mpz_t(), u[0].get_mpz_t(), u[3].get_mpz_t());
    mpz_addmul(out.get_mpz_t(), u[1].get_mpz_t(), u[4].get_mpz_t());
    mpz_addmul(out.get_mpz_t(), u[2].get_mpz_t(), u[5].get_mpz_t());
  };
  auto side_into = [](Int& out, const Vec6<Int>& u, const Vec6<Int>& v) {
    mpz_mul(out.get_mpz_t(), u[0].get_mpz_t(), v[3].get_mpz_t());
    for (int i = 1; i < 6; ++i) mpz_addmul(out.get_mpz_t(), u[i].get_mpz_t(), v[(i + 3) % 6].get_mpz_t());
  };
  thread_local Vec6<Int> a, b, x, l;
  thread_local std::vector<Int> side_cr, q_r;  // per ray, computed on first use
  thread_local std::vector<char> known;
  thread_local Int qc, v;
  const size_t nr = rays.size();
  if (side_cr.size() < nr) side_cr.resize(nr), q_r.resize(nr);
  known.assign(nr, 0);
  quadric(qc, interior);
  auto set_candidate = [&](Vec6<Int>& out, const Vec6<Int>& r, long k) {
    for (int i = 0; i < 6; ++i) {
      mpz_set(out[i].get_mpz_t(), interior[i].get_mpz_t());
      mpz_addmul_ui(out[i].get_mpz_t(), r[i].get_mpz_t(), static_cast<unsigned long>(k));
    }
  };
  bool have_a = false, have_b = false;
  // Interior points c + k r near each ray: the first of each sign of Q.
  for (long k : {1L, static_cast<long>(nr), static_cast<long>(nr * nr)})
    for (size_t j = 0; j < nr; ++j) {
      if (have_a && have_b) break;
      if (!known[j]) {
        side_into(side_cr[j], interior, *rays[j]);
        quadric(q_r[j], *rays[j]);
        known[j] = 1;
      }
      // Q(c) + k (side(c, r) + k Q(r))
      mpz_mul_si(v.get_mpz_t(), q_r[j].get_mpz_t(), k);
      mpz_add(v.get_mpz_t(), v.get_mpz_t(), side_cr[j].get_mpz_t());
      mpz_mul_si(v.get_mpz_t(), v.get_mpz_t(), k);
      mpz_add(v.get_mpz_t(), v.get_mpz_t(), qc.get_mpz_t());
      const int s = sgn(v);
      if (s > 0 && !have_a) set_candidate(a, *rays[j], k), have_a = true;
      if (s < 0 && !have_b) set_candidate(b, *rays[j], k), have_b = true;
    }
  const int si = sgn(qc);
  if (si > 0 && !have_a) a = interior, have_a = true;
  if (si < 0 && !have_b) b = interior, have_b = true;
  // Otherwise push the given closed points into the interior: x + eps c
  // with eps = 2^-k, i.e. 2^k x + c scaled to integers.
  if (!(have_a && have_b)) {
    const Vec6<Int> p = primitive_integer_multiple(positive), n = primitive_integer_multiple(negative);
    Int qp, qn, sp, sn;
    quadric(qp, p);
    quadric(qn, n);
    side_into(sp, p, interior);
    side_into(sn, n, interior);
    // sign(Q(2^k u + c)) = sign(4^k Q(u) + 2^k side(u, c) + Q(c))
    auto sign_at = [&](const Int& qu, const Int& su, int k) {
      mpz_mul_2exp(v.get_mpz_t(), qu.get_mpz_t(), static_cast<mp_bitcnt_t>(k));
      mpz_add(v.get_mpz_t(), v.get_mpz_t(), su.get_mpz_t());
      mpz_mul_2exp(v.get_mpz_t(), v.get_mpz_t(), static_cast<mp_bitcnt_t>(k));
      mpz_add(v.get_mpz_t(), v.get_mpz_t(), qc.get_mpz_t());
      return sgn(v);
    };
    auto pushed = [&](Vec6<Int>& out, const Vec6<Int>& u, int k) {
      for (int i = 0; i < 6; ++i) out[i] = (u[i] << k) + interior[i];
    };
    for (int k = 0; k < 4000 && !(have_a && have_b); ++k) {
      if (!have_a && sign_at(qp, sp, k) > 0) pushed(a, p, k), have_a = true;
      if (!have_b && sign_at(qn, sn, k) < 0) pushed(b, n, k), have_b = true;
    }
    if (!(have_a && have_b)) return std::nullopt;
  }
  // Bisect the segment on the sign of Q; at each step try the nearest real
  // line, (d, |d|^2 m - (d.m) d), which tends to an interior one as Q -> 0.
  auto bits = [](const Vec6<Int>& v) {
    long m = 0;
    for (const auto& c : v) m = std::max(m, static_cast<long>(mpz_sizeinbase(c.get_mpz_t(), 2)));
    return m;
  };
  thread_local Int dd, dm, t;
  for (int step = 0; step < 4000; ++step) {
    // A projective midpoint: both ends scaled to about the same size first.
    const long ba = bits(a), bb = bits(b);
    for (int i = 0; i < 6; ++i) {
      if (ba < bb) {
        mpz_mul_2exp(x[i].get_mpz_t(), a[i].get_mpz_t(), static_cast<mp_bitcnt_t>(bb - ba));
        mpz_add(x[i].get_mpz_t(), x[i].get_mpz_t(), b[i].get_mpz_t());
      } else if (bb < ba) {
        mpz_mul_2exp(x[i].get_mpz_t(), b[i].get_mpz_t(), static_cast<mp_bitcnt_t>(ba - bb));
        mpz_add(x[i].get_mpz_t(), x[i].get_mpz_t(), a[i].get_mpz_t());
      } else {
        mpz_add(x[i].get_mpz_t(), a[i].get_mpz_t(), b[i].get_mpz_t());
      }
    }
    make_primitive(x);
    mpz_mul(dd.get_mpz_t(), x[0].get_mpz_t(), x[0].get_mpz_t());
    mpz_mul(dm.get_mpz_t(), x[0].get_mpz_t(), x[3].get_mpz_t());
    for (int i = 1; i < 3; ++i) {
      mpz_addmul(dd.get_mpz_t(), x[i].get_mpz_t(), x[i].get_mpz_t());
      mpz_addmul(dm.get_mpz_t(), x[i].get_mpz_t(), x[i + 3].get_mpz_t());
    }
    if (sgn(dd) != 0) {
      for (int i = 0; i < 3; ++i) {
        mpz_mul(l[i].get_mpz_t(), x[i].get_mpz_t(), dd.get_mpz_t());  // the same line, scaled by dd > 0
        mpz_mul(l[i + 3].get_mpz_t(), dd.get_mpz_t(), x[i + 3].get_mpz_t());
        mpz_submul(l[i + 3].get_mpz_t(), dm.get_mpz_t(), x[i].get_mpz_t());
      }
      if (inside(l)) {
        const Rat ll = Rat(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
        // p = (d x m) / |d|^2 lies on the line; q = p + d.
        Point3 p{Rat(l[1] * l[5] - l[2] * l[4]) / ll, Rat(l[2] * l[3] - l[0] * l[5]) / ll,
                 Rat(l[0] * l[4] - l[1] * l[3]) / ll};
        Point3 q{p.x + Rat(l[0]), p.y + Rat(l[1]), p.z + Rat(l[2])};
        return std::make_pair(p, q);
      }
    }
    const int s = sgn(dm);  // Q(x) = d . m
    if (s > 0) std::swap(a, x);
    else if (s < 0) std::swap(b, x);
    else return std::nullopt;  // x is a real line, yet not strictly inside: cannot happen
  }
  return std::nullopt;
}

template <class V>
std::vector<const Vec6<Int>*> pointers(const std::vector<V>& v) {
  std::vector<const Vec6<Int>*> out;
  out.reserve(v.size());
  for (const auto& x : v) out.push_back(&x);
  return out;
}

}  // namespace

std::optional<std::pair<Point3, Point3>> real_line_inside(const std::vector<Vec6<Int>>& constraints,
                                                          const Vec6<Rat>& positive,
                                                          const Vec6<Rat>& negative,
                                                          const Vec6<Int>& interior,
                                                          const std::vector<Vec6<Int>>& rays) {
  return real_line_at(pointers(constraints), positive, negative, interior, pointers(rays));
}

// ------------------------------------------------------ single cells ---

Vec6<Int> ray_sum(const Cone<Int>& cell) {
  Vec6<Int> sum{};
  for (size_t i = 0; i < cell.ray_count(); ++i)
    for (int k = 0; k < 6; ++k) sum[k] += cell.ray(i)[k];
  return sum;
}

std::optional<std::pair<Point3, Point3>> real_line_in_cell(const Cone<Int>& cell, const EmptinessResult<Int>& r,
                                                           const Vec6<Int>& interior) {
  thread_local std::vector<const Vec6<Int>*> constraints, rays;  // the cell's own, no copies
  constraints.clear();
  rays.clear();
  for (size_t f = 0; f < cell.facet_count(); ++f) constraints.push_back(&cell.facet(f));
  for (size_t i = 0; i < cell.ray_count(); ++i) rays.push_back(&cell.ray(i));
  return real_line_at(constraints, *r.positive, *r.negative, interior, rays);
}

const Vec6<Int>& CellCertifier::interior(const Cell& cell, long key) {
  if (interior_key_ != key) {
    interior_ = ray_sum(cell);
    interior_key_ = key;
  }
  return interior_;
}

std::string CellCertifier::cut_points(const Cell& cell, const Vec6<Int>& h, long key) {
  // Generators on both strict sides (a lineality vector off H gives both),
  // pushed into the interior along c, far enough to keep their signs. The
  // rays' signs from the store's enclosures when they decide (exact past them).
  thread_local Int hx, hc, K;
  thread_local Vec6<Int> x;
  const Vec6<Int>* pos = nullptr;
  const Vec6<Int>* neg = nullptr;
  bool negate_pos = false, negate_neg = false;  // a lineality vector used as -l
  for (const auto& l : cell.lineality) {
    dot_into(hx, h, l);
    const int sl = sgn(hx);
    if (sl == 0) continue;
    pos = neg = &l;
    negate_pos = sl < 0;
    negate_neg = sl > 0;
    break;
  }
  if (!(pos && neg)) {
    const auto ha = Filter<Int>::approx(h);
    for (size_t i = 0; i < cell.ray_count() && !(pos && neg); ++i) {
      const FilterSign f = Filter<Int>::certain_dot_sign(cell.store->approx(cell.ray_ids[i]), ha);
      int sr;
      if (decided(f)) {
        sr = sign_of(f);
      } else {
        dot_into(hx, h, cell.ray(i));
        sr = sgn(hx);
      }
      if (sr > 0 && !pos) pos = &cell.ray(i);
      if (sr < 0 && !neg) neg = &cell.ray(i);
    }
  }
  const Vec6<Int>& c = interior(cell, key);
  dot_into(hc, h, c);
  std::string out;
  // K r + c for r = sign * (*g) with h . r > 0, K the least with h . (K r + c) > 0.
  auto push = [&](const Vec6<Int>& g, bool flip, int sign) {
    dot_into(hx, h, g);
    if (flip != (sign < 0)) mpz_neg(hx.get_mpz_t(), hx.get_mpz_t());  // h . (sign r) > 0 ... as hr
    // hx = sign * h . r > 0 with r = (flip ? -g : g); bad = sign * hc.
    const int bad_sign = sign * sgn(hc);
    if (bad_sign <= 0) {
      mpz_abs(K.get_mpz_t(), hc.get_mpz_t());  // -bad >= 0
      mpz_tdiv_q(K.get_mpz_t(), K.get_mpz_t(), hx.get_mpz_t());
      mpz_add_ui(K.get_mpz_t(), K.get_mpz_t(), 1);
    } else {
      K = 1;
    }
    if (flip) mpz_neg(K.get_mpz_t(), K.get_mpz_t());  // K (-g) = (-K) g
    for (int k = 0; k < 6; ++k) {
      mpz_set(x[k].get_mpz_t(), c[k].get_mpz_t());
      mpz_addmul(x[k].get_mpz_t(), K.get_mpz_t(), g[k].get_mpz_t());
    }
    append_ints(out, x);
  };
  ++stats.cut;
  push(*pos, negate_pos, 1);
  out += ' ';
  push(*neg, negate_neg, -1);
  return out;
}

std::string CellCertifier::farkas(const Cell& cell, const Vec6<Int>& target) {
  thread_local std::vector<const Vec6<Int>*> a;  // the facets in place, no copies
  a.clear();
  for (size_t f = 0; f < cell.facet_count(); ++f) a.push_back(&cell.facet(f));
  const auto r = farkas_combination(a, target, &guided);
  if (!r) {
    ++stats.uncertified;
    ++stats.uncertified_farkas;
    return "0 0";  // the checker rejects a zero denominator
  }
  int k = 0;
  for (const auto& x : r->lambda) k += sgn(x) != 0;
  std::string out;
  append(out, r->denominator);
  out += ' ';
  out += std::to_string(k);
  for (size_t f = 0; f < r->lambda.size(); ++f)
    if (sgn(r->lambda[f]) != 0) {
      out += ' ';
      out += std::to_string(cell.facet_tags[f]);
      out += ' ';
      append(out, r->lambda[f]);
    }
  return out;
}

bool CellCertifier::nonnegative_gram(const Cell& cell, int tau) {
  // side(r_i, r_j) = swap(r_i) . r_j: the store's enclosures decide most signs.
  const size_t n = cell.ray_count();
  for (size_t i = 0; i < n; ++i) {
    auto swapped = cell.store->approx(cell.ray_ids[i]);
    std::rotate(swapped.v.begin(), swapped.v.begin() + 3, swapped.v.end());
    for (size_t j = i; j < n; ++j) {
      const FilterSign f = Filter<Int>::certain_dot_sign(swapped, cell.store->approx(cell.ray_ids[j]));
      const int s = decided(f) ? sign_of(f) : sgn(side(cell.ray(i), cell.ray(j)));
      if (tau * s < 0) return false;
    }
  }
  return true;
}

// Splits by the polar hyperplane side(., r) = 0 of a ray r in a negative
// pair until every piece has a non-negative Gram matrix ("leaf").
std::string CellCertifier::polar_split_tree(const Cell& cell, int tau, int depth, long& splits) {
  if (nonnegative_gram(cell, tau)) return "leaf";
  if (depth > 30) {
    ++stats.uncertified;
    ++stats.uncertified_empty;
    return "leaf";  // the checker will reject it
  }
  int best = -1;
  double worst = 0;
  for (size_t i = 0; i < cell.ray_count(); ++i)
    for (size_t j = i + 1; j < cell.ray_count(); ++j) {
      const Int s = side(cell.ray(i), cell.ray(j));
      if (tau * sgn(s) >= 0) continue;
      const double qi = std::fabs(grassmann(cell.ray(i)).get_d()),
                   qj = std::fabs(grassmann(cell.ray(j)).get_d());
      const double v = -std::fabs(s.get_d()) / std::sqrt(std::max(qi * qj, 1e-300));
      if (best < 0 || v < worst) {
        worst = v;
        best = static_cast<int>(i);
      }
    }
  Vec6<Int> g = hyperplane_normal(cell.ray(static_cast<size_t>(best)));
  if (sgn(dot(g, cell.ray(static_cast<size_t>(best)))) < 0) g = negated(g);
  const size_t m = cell.store->mark();
  Cell a, b;
  split_cone(cell, Hyperplane<Int>(g), a, b);
  std::string s = "split " + ints(g) + " " + polar_split_tree(a, tau, depth + 1, splits) + " " +
                  polar_split_tree(b, tau, depth + 1, splits);
  cell.store->rollback(m);
  ++splits;
  return s;
}

std::string CellCertifier::empty(const Cell& cell, int tau, const std::optional<Vec6<Int>>& zero,
                                 long& splits) {
  std::string s = tau > 0 ? "+" : "-";
  if (zero) s += " zero " + ints(*zero);
  return s + " " + polar_split_tree(cell, tau, 0, splits);
}

std::optional<std::string> CellCertifier::real_line(const Cell& cell, const EmptinessResult<Int>& r,
                                                    long key) {
  const auto line = real_line_in_cell(cell, r, interior(cell, key));
  if (!line) {
    ++stats.uncertified;
    ++stats.uncertified_lines;
    return std::nullopt;
  }
  std::ostringstream out;
  out << line->first.x << ' ' << line->first.y << ' ' << line->first.z << ' ' << line->second.x << ' '
      << line->second.y << ' ' << line->second.z;
  return out.str();
}

// ------------------------------------------------------- the build ---

CertifyingEngine::CertifyingEngine(std::ostream& out, LeafAnalysisOptions options)
    : inner(options), out_(out) {}

CertifyingEngine::Cell CertifyingEngine::root(const PspTree& t) {
  tree_ = &t;
  // 1.1 only for a source line (docs/certificate-format.md).
  out_ << "PSPCERT 1." << certificate_minor_version(t.source) << '\n'
       << kProducerComment;  // a comment: the checker never reads it
  out_ << header_line(t.source);
  out_ << "lines " << t.lines.size() << '\n';
  return inner.root(t);
}

void CertifyingEngine::begin_node(int node) {
  current_ = node;
  out_ << "node " << node << '\n';
  if (node != 0) {
    out_ << pending_drops_.back();
    pending_drops_.pop_back();
  }
}

Side CertifyingEngine::decide(Cell& cell, int line) {
  const Side s = inner.decide(cell, line);
  const auto start = std::chrono::steady_clock::now();
  const Vec6<Int>& h = tree_->normals[static_cast<size_t>(line)];
  if (s == Side::Cut) {
    out_ << "cut " << line << ' ' << cells.cut_points(cell, h, current_) << '\n';
  } else {
    const Vec6<Int> target = s == Side::Positive ? h : negated(h);
    out_ << "side " << line << ' ' << (s == Side::Positive ? '+' : '-') << ' '
         << cells.farkas(cell, target) << '\n';
    ++stats.side;
  }
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

void CertifyingEngine::split(const Cell& parent, int line, Cell& positive, Cell& negative) {
  inner.split(parent, line, positive, negative);
  const auto start = std::chrono::steady_clock::now();
  // The facets each half dropped, each implied by that half's facets.
  auto drops = [&](const Cell& child) {
    std::string facts;
    for (size_t f = 0; f < parent.facet_count(); ++f) {
      const int tag = parent.facet_tags[f];
      bool kept = false;
      for (int t : child.facet_tags) kept = kept || t == tag;
      if (kept) continue;
      facts += "drop " + std::to_string(tag) + " " + cells.farkas(child, parent.facet(f)) + "\n";
      ++stats.drop;
    }
    return facts;
  };
  pending_drops_.push_back(drops(negative));
  pending_drops_.push_back(drops(positive));
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

CertifyingEngine::Emptiness CertifyingEngine::certify_empty(int node, const Cell& cell, int tau,
                                                            const std::optional<Vec6<Int>>& zero) {
  Emptiness e;
  e.tau = tau;
  e.zero = zero;
  e.facts = "empty " + std::to_string(node) + " " + cells.empty(cell, tau, zero, e.splits) + "\n";
  e.zeros = zero ? 1 : 0;
  e.empties = 1;
  return e;
}

void CertifyingEngine::write(const Emptiness& e) {
  out_ << e.facts;
  stats.empty += e.empties;
  stats.zero += e.zeros;
  stats.empty_splits += e.splits;
}

void CertifyingEngine::at_leaf(Cell& cell, PspTree& tree, int node) {
  current_ = node;
  const EmptinessResult<Int> r = inner.leaves.analyse(cell, tree, node);
  const auto start = std::chrono::steady_clock::now();
  if (r.verdict == psp::Emptiness::NonEmpty) {
    if (const auto line = cells.real_line(cell, r, node)) {
      out_ << "nonempty " << node << ' ' << *line << '\n';
      ++stats.nonempty;
    }
  } else if (r.verdict == psp::Emptiness::Empty) {
    std::optional<Vec6<Int>> zero;
    if (r.zero) zero = scaled(*r.zero);
    finished_[node] = certify_empty(node, cell, r.q_sign, zero);
  }
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void CertifyingEngine::end_node(Cell& cell, PspTree& tree, int node) {
  const auto start = std::chrono::steady_clock::now();
  const Node& n = tree.nodes[static_cast<size_t>(node)];
  auto a = finished_.find(n.child[0]), b = finished_.find(n.child[1]);
  if (a != finished_.end() && b != finished_.end()) {
    // All leaves below are empty: one certificate for this cell if Q has one
    // sign on both halves and the cell's Gram matrix is non-negative (the
    // children's certificates are then superseded), else keep theirs.
    Emptiness e;
    const int tau = a->second.tau;
    if (tau != 0 && tau == b->second.tau && cells.nonnegative_gram(cell, tau)) {
      e = certify_empty(node, cell, tau, a->second.zero ? a->second.zero : b->second.zero);
    } else {
      e.tau = 0;
      e.facts = a->second.facts + b->second.facts;
      e.empties = a->second.empties + b->second.empties;
      e.zeros = a->second.zeros + b->second.zeros;
      e.splits = a->second.splits + b->second.splits;
    }
    finished_.erase(a);
    finished_.erase(b);
    finished_[node] = std::move(e);
  } else {
    for (auto it : {a, b})
      if (it != finished_.end()) {
        write(it->second);
        finished_.erase(it);
      }
  }
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void CertifyingEngine::finish(bool write_end) {
  for (auto& [node, e] : finished_) write(e);  // the root, when everything is empty
  finished_.clear();
  if (write_end) out_ << "end\n";
}

void CellCertifier::separator_fact(std::ostream& out, const Cell& cell, int id, const Vec6<Int>& normal,
                                   Side side,
                         long key) {
  if (side == Side::Cut) {
    out << "cut " << id << ' ' << cut_points(cell, normal, key) << '\n';
  } else {
    out << "side " << id << ' ' << (side == Side::Positive ? '+' : '-') << ' '
        << farkas(cell, side == Side::Positive ? normal : negated(normal)) << '\n';
    ++stats.side;
  }
}

void CellCertifier::piece_fact(std::ostream& out, const Cell& half, const EmptinessResult<Int>& r, long key) {
  if (r.verdict == Emptiness::NonEmpty) {
    if (const auto line = real_line(half, r, key)) {
      out << "piece-nonempty " << *line << '\n';
      ++stats.nonempty;
    } else {
      out << "piece-unknown\n";  // rejected by the checker; counted as uncertified
    }
  } else if (r.verdict == Emptiness::Empty) {
    std::optional<Vec6<Int>> zero;
    if (r.zero) zero = primitive_integer_multiple(*r.zero);
    long splits = 0;
    out << "piece-empty " << half.facet_count();
    for (const int tag : half.facet_tags) out << ' ' << tag;
    out << ' ' << empty(half, r.q_sign, zero, splits) << '\n';
    ++stats.empty;
    stats.empty_splits += splits;
    stats.zero += zero ? 1 : 0;
  } else {
    out << "piece-unknown\n";
    ++stats.uncertified;
  }
}

}  // namespace psp
