#include "exact/certify/certify.hpp"

#include "exact/core/header_line.hpp"
#include "exact/core/version.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

namespace psp {

std::string ints(const Vec6<Int>& v) {
  std::string s;
  for (int k = 0; k < 6; ++k) s += (k ? " " : "") + v[k].get_str();
  return s;
}

namespace {

// A positive integer multiple of a rational vector (not made primitive).
Vec6<Int> scaled(const Vec6<Rat>& v) { return primitive_integer_multiple(v); }

}  // namespace

std::optional<std::pair<Point3, Point3>> real_line_inside(const std::vector<Vec6<Int>>& constraints,
                                                          const Vec6<Rat>& positive,
                                                          const Vec6<Rat>& negative,
                                                          const Vec6<Int>& interior,
                                                          const std::vector<Vec6<Int>>& rays) {
  // All in integers: points of the projective segment are positive
  // combinations, and lines and signs do not change under positive scaling.
  auto inside = [&](const Vec6<Int>& x) {
    for (const auto& a : constraints)
      if (dot(a, x) <= 0) return false;
    return true;
  };
  Vec6<Int> a, b;
  bool have_a = false, have_b = false;
  // Interior points c + k r near each ray: the first of each sign of Q.
  for (long k : {1L, static_cast<long>(rays.size()), static_cast<long>(rays.size() * rays.size())})
    for (const auto& r : rays) {
      if (have_a && have_b) break;
      Vec6<Int> x;
      for (int i = 0; i < 6; ++i) x[i] = interior[i] + k * r[i];
      const int s = sgn(grassmann(x));
      if (s > 0 && !have_a) a = x, have_a = true;
      if (s < 0 && !have_b) b = x, have_b = true;
    }
  if (sgn(grassmann(interior)) > 0 && !have_a) a = interior, have_a = true;
  if (sgn(grassmann(interior)) < 0 && !have_b) b = interior, have_b = true;
  // Otherwise push the given closed points into the interior: x + eps c
  // with eps = 2^-k, i.e. 2^k x + c scaled to integers.
  if (!(have_a && have_b)) {
    const Vec6<Int> p = primitive_integer_multiple(positive), n = primitive_integer_multiple(negative);
    for (int k = 0; k < 4000 && !(have_a && have_b); ++k) {
      Vec6<Int> x, y;
      for (int i = 0; i < 6; ++i) {
        x[i] = (p[i] << k) + interior[i];
        y[i] = (n[i] << k) + interior[i];
      }
      if (!have_a && grassmann(x) > 0) a = x, have_a = true;
      if (!have_b && grassmann(y) < 0) b = y, have_b = true;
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
  for (int step = 0; step < 4000; ++step) {
    // A projective midpoint: both ends scaled to about the same size first.
    const long ba = bits(a), bb = bits(b);
    Vec6<Int> x;
    for (int i = 0; i < 6; ++i)
      x[i] = (ba < bb ? Int(a[i] << static_cast<mp_bitcnt_t>(bb - ba)) : a[i]) +
             (bb < ba ? Int(b[i] << static_cast<mp_bitcnt_t>(ba - bb)) : b[i]);
    make_primitive(x);
    const Int dd = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const Int dm = x[0] * x[3] + x[1] * x[4] + x[2] * x[5];
    if (dd != 0) {
      Vec6<Int> l;
      for (int i = 0; i < 3; ++i) {
        l[i] = x[i];
        l[i + 3] = dd * x[i + 3] - dm * x[i];
      }
      for (int i = 0; i < 3; ++i) l[i] *= dd;  // the same line, scaled by dd > 0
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
    if (s > 0) a = x;
    else if (s < 0) b = x;
    else return std::nullopt;  // x is a real line, yet not strictly inside: cannot happen
  }
  return std::nullopt;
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
  std::vector<Vec6<Int>> constraints;
  for (size_t f = 0; f < cell.facet_count(); ++f) constraints.push_back(cell.facet(f));
  return real_line_inside(constraints, *r.positive, *r.negative, interior, cell.rays());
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
  // pushed into the interior along c, far enough to keep their signs.
  std::optional<Vec6<Int>> pos, neg;
  for (const auto& l : cell.lineality) {
    const int sl = sgn(dot(h, l));
    if (sl == 0) continue;
    pos = sl > 0 ? l : negated(l);
    neg = sl > 0 ? negated(l) : l;
    break;
  }
  for (size_t i = 0; i < cell.ray_count() && !(pos && neg); ++i) {
    const int sr = sgn(dot(h, cell.ray(i)));
    if (sr > 0 && !pos) pos = cell.ray(i);
    if (sr < 0 && !neg) neg = cell.ray(i);
  }
  const Vec6<Int>& c = interior(cell, key);
  const Int hc = dot(h, c);
  auto push = [&](const Vec6<Int>& r, int sign) {
    const Int hr = sign * dot(h, r);  // > 0
    const Int bad = sign * hc;        // want K hr + bad > 0
    Int K = 1;
    if (bad <= 0) K = Int(-bad) / hr + 1;
    Vec6<Int> x;
    for (int k = 0; k < 6; ++k) x[k] = K * r[k] + c[k];
    return x;
  };
  ++stats.cut;
  return ints(push(*pos, 1)) + ' ' + ints(push(*neg, -1));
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
  std::string terms;
  int k = 0;
  for (size_t f = 0; f < r->lambda.size(); ++f)
    if (r->lambda[f] != 0) {
      terms += " " + std::to_string(cell.facet_tags[f]) + " " + r->lambda[f].get_str();
      ++k;
    }
  return r->denominator.get_str() + " " + std::to_string(k) + terms;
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
