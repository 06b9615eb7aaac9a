#include "exact/query/shaft.hpp"

#include "exact/core/integer_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <type_traits>
#include <utility>

namespace psp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// mpq_get_d truncates towards zero: a lower bound of a positive value and an
// upper bound of a negative one; one step away from zero bounds the other
// side (the truncation error is below one ulp).
double down(const Rat& x) {
  const double d = mpq_get_d(x.get_mpq_t());
  if (!std::isfinite(d)) return -kInf;
  return sgn(x) >= 0 ? d : std::nextafter(d, -kInf);
}

double up(const Rat& x) {
  const double d = mpq_get_d(x.get_mpq_t());
  if (!std::isfinite(d)) return kInf;
  return sgn(x) <= 0 ? d : std::nextafter(d, kInf);
}

template <class Points>
Box box_of(const Points& points) {
  Box b{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
  for (const Point3& p : points) {
    const Rat* c[3] = {&p.x, &p.y, &p.z};
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::min(b.lo[a], down(*c[a]));
      b.hi[a] = std::max(b.hi[a], up(*c[a]));
    }
  }
  return b;
}

// The normal of the plane through points a, b, c of `p` when every point
// lies on one closed side of it, signed to hold them on its >= side; none
// when the points are collinear, the plane separates some, or it is a plane
// already kept (a facet with four or more of the points is found from
// several triples: same direction, and a on it).
template <class T>
std::optional<Vec3> supporting_normal(const std::vector<IVec3<T>>& p, size_t a, size_t b, size_t c,
                                      std::vector<std::pair<IVec3<T>, T>>& kept) {
  const IVec3<T> n = cross(p[b] - p[a], p[c] - p[a]);
  if (is_zero(n)) return std::nullopt;
  bool pos = false, neg = false;
  for (const auto& x : p) {
    const int s = sign_of_value(dot(n, x - p[a]));
    pos = pos || s > 0;
    neg = neg || s < 0;
  }
  if (pos && neg) return std::nullopt;
  const IVec3<T> m = neg ? -n : n;
  for (const auto& [hn, hc] : kept)
    if (is_zero(cross(hn, m)) && dot(hn, m) > 0 && dot(hn, p[a]) == hc) return std::nullopt;
  kept.emplace_back(m, dot(m, p[a]));
  Vec6<Int> r = plane_normal(m);
  // A large scale (a mesh's doubles) would make large normals: the
  // primitive one is the same plane, and its intervals stay finite.
  if constexpr (std::is_same_v<T, Int>) make_primitive(r);
  return Vec3{Rat(r[0]), Rat(r[1]), Rat(r[2])};
}

Box merged(const Box& a, const Box& b) {
  Box m;
  for (int k = 0; k < 3; ++k) m.lo[k] = std::min(a.lo[k], b.lo[k]), m.hi[k] = std::max(a.hi[k], b.hi[k]);
  return m;
}

}  // namespace

Box outward_box(const PolygonVertices& points) { return box_of(points); }
Box outward_box(const std::vector<Point3>& points) { return box_of(points); }

bool overlap(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

BoxTree::BoxTree(std::vector<Box> boxes) : boxes_(std::move(boxes)), order_(boxes_.size()) {
  std::iota(order_.begin(), order_.end(), 0);
  if (boxes_.empty()) return;
  // The split keys, lo + hi per axis, made once (the same doubles the
  // comparisons always saw, so the same tree), and every node in one go.
  const size_t n = boxes_.size();
  std::vector<double> centres(3 * n);
  for (size_t i = 0; i < n; ++i)
    for (size_t a = 0; a < 3; ++a) centres[a * n + i] = boxes_[i].lo[a] + boxes_[i].hi[a];
  nodes_.reserve(2 * (n / 2 + 1));
  build(0, static_cast<int>(n), centres);
}

int BoxTree::build(int first, int count, const std::vector<double>& centres) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Box b = boxes_[static_cast<size_t>(order_[static_cast<size_t>(first)])];
  for (int i = 1; i < count; ++i) b = merged(b, boxes_[static_cast<size_t>(order_[static_cast<size_t>(first + i)])]);
  nodes_[static_cast<size_t>(id)].box = b;
  if (count <= 4) {
    nodes_[static_cast<size_t>(id)].first = first;
    nodes_[static_cast<size_t>(id)].count = count;
    return id;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (b.hi[k] - b.lo[k] > b.hi[axis] - b.lo[axis]) axis = k;
  const double* centre = centres.data() + static_cast<size_t>(axis) * boxes_.size();
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int a, int c) { return centre[a] < centre[c]; });
  const int left = build(first, half, centres);
  const int right = build(first + half, count - half, centres);
  nodes_[static_cast<size_t>(id)].left = left;
  nodes_[static_cast<size_t>(id)].right = right;
  return id;
}

void BoxTree::overlapping(const Box& query, std::vector<int>& out) const {
  overlapping(query, out, 0, [](const Box&, int&) { return true; });
}

void BoxTree::overlapping(const Box& query, std::vector<int>& out, const std::function<bool(const Box&)>& skip) const {
  overlapping(query, out, 0, [&](const Box& b, int&) { return !skip(b); });
}

Shaft::Shaft(const Source& source, const Polygon& face) {
  const RoundToNearestScope nearest;
  std::vector<Point3> points = source.corners;
  const std::vector<Point3> f = face.vertices;
  points.insert(points.end(), f.begin(), f.end());
  lo_ = hi_ = points[0];
  for (const auto& p : points) {
    lo_ = {std::min(lo_.x, p.x), std::min(lo_.y, p.y), std::min(lo_.z, p.z)};
    hi_ = {std::max(hi_.x, p.x), std::max(hi_.y, p.y), std::max(hi_.z, p.z)};
  }
  box_ = outward_box(points);
  // Planes through an edge of one polygon and a vertex of the other (and
  // the two polygons' own planes) that hold every point on one side: the
  // hull's facets among them. Each is exact; any subset would be sound.
  ilo_ = {to_interval(lo_.x), to_interval(lo_.y), to_interval(lo_.z)};
  ihi_ = {to_interval(hi_.x), to_interval(hi_.y), to_interval(hi_.z)};
  std::vector<std::array<Interval, 3>> ip;
  for (const auto& p : points) ip.push_back({to_interval(p.x), to_interval(p.y), to_interval(p.z)});
  auto index_of = [&](const Point3* p) { return static_cast<size_t>(p - points.data()); };
  ScaledPoints scaled;
  scale_to_integers(scaled, points);
  std::vector<std::pair<IVec3<Int128>, Int128>> kept_narrow;
  std::vector<std::pair<IVec3<Int>, Int>> kept_wide;
  auto consider = [&](const Point3& a, const Point3& b, const Point3& c) {
    const size_t ia = index_of(&a), ib = index_of(&b), ic = index_of(&c);
    // Most candidates have points strictly on both sides, which intervals
    // show without the exact normal.
    {
      const auto& xa = ip[ia];
      const auto& xb = ip[ib];
      const auto& xc = ip[ic];
      const Interval u[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
      const Interval w[3] = {xc[0] - xa[0], xc[1] - xa[1], xc[2] - xa[2]};
      const Interval m[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      bool pos = false, neg = false;
      for (const auto& x : ip) {
        const FilterSign f = (m[0] * (x[0] - xa[0]) + m[1] * (x[1] - xa[1]) + m[2] * (x[2] - xa[2])).certain_sign();
        pos = pos || f == FilterSign::Positive;
        neg = neg || f == FilterSign::Negative;
      }
      if (pos && neg) return;
    }
    // Exactly, in integers at one scale (integer_points.hpp): a scaled
    // normal is the rational one times L^2 > 0, the same plane.
    const std::optional<Vec3> m = scaled.fits ? supporting_normal(scaled.narrow, ia, ib, ic, kept_narrow)
                                              : supporting_normal(scaled.wide, ia, ib, ic, kept_wide);
    if (!m) return;
    const Rat offset = dot(*m, a);
    planes_.push_back({*m, offset, to_interval(m->x), to_interval(m->y), to_interval(m->z), to_interval(offset)});
  };
  // points = the source's corners, then the face's vertices.
  const size_t ks = source.corners.size(), kf = f.size();
  const Point3* s0 = points.data();
  const Point3* f0 = points.data() + ks;
  auto edges_with = [&](const Point3* e, size_t ke, const Point3* v, size_t kv) {
    for (size_t i = 0; i < ke; ++i)
      for (size_t j = 0; j < kv; ++j) consider(e[i], e[(i + 1) % ke], v[j]);
  };
  edges_with(s0, ks, f0, kf);
  edges_with(f0, kf, s0, ks);
  consider(s0[0], s0[1], s0[2]);
  consider(f0[0], f0[1], f0[2]);
}

bool Shaft::box_beyond(const Box& b) const {
  std::uint64_t active = all_planes();
  return box_beyond(b, active);
}

bool Shaft::box_beyond(const Box& b, std::uint64_t& active) const {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(b.lo[a]) || !std::isfinite(b.hi[a])) return false;
  const RoundToNearestScope nearest;
  for (size_t i = 0; i < planes_.size(); ++i) {
    const std::uint64_t bit = i < 64 ? std::uint64_t{1} << i : 0;
    if (bit && !(active & bit)) continue;
    const Plane& h = planes_[i];
    // Upper and lower bounds of n . x - c over the box, n_a in its interval
    // [l, u] and x_a in [lo_a, hi_a] (n . x is linear in each x_a): per axis
    // the largest (smallest) of the products at the ends, which are only
    // l lo_a and u hi_a (l hi_a and u lo_a) when l < 0 < u, and the
    // products at hi_a (lo_a) when l >= 0, at lo_a (hi_a) when u <= 0; of
    // those two the sign of the end picks one. Each product is rounded up
    // (down) from its round-to-nearest value, and so is each sum.
    const Interval* n[3] = {&h.nx, &h.ny, &h.nz};
    double top[3], bottom[3];
    bool sure = true;
    for (int a = 0; a < 3 && sure; ++a) {
      const Interval& na = *n[a];
      const double lo = b.lo[static_cast<size_t>(a)], hi = b.hi[static_cast<size_t>(a)];
      if (na.lo >= 0) {
        top[a] = Interval::up(hi >= 0 ? na.hi * hi : na.lo * hi);
        bottom[a] = Interval::down(lo >= 0 ? na.lo * lo : na.hi * lo);
      } else if (na.hi <= 0) {
        top[a] = Interval::up(lo >= 0 ? na.hi * lo : na.lo * lo);
        bottom[a] = Interval::down(hi >= 0 ? na.lo * hi : na.hi * hi);
      } else {
        const double u = Interval::up(na.lo * lo), v = Interval::up(na.hi * hi);
        const double w = Interval::down(na.lo * hi), x = Interval::down(na.hi * lo);
        // A NaN is kept, not dropped by max or min.
        top[a] = std::isnan(u) || std::isnan(v) ? u + v : std::max(u, v);
        bottom[a] = std::isnan(w) || std::isnan(x) ? w + x : std::min(w, x);
      }
      sure = !std::isnan(top[a]) && !std::isnan(bottom[a]);
    }
    // An overflow gives an infinity or NaN (0 times an infinite bound of an
    // overflowed plane): unsure, or an infinite bound, which decides
    // nothing (inf < 0 and -inf >= 0 are false).
    if (!sure) continue;
    const double upper = Interval::up(Interval::up(Interval::up(top[0] + top[1]) + top[2]) - h.ic.lo);
    if (upper < 0) return true;  // n . x < c on the whole box: strictly beyond (NaN < 0 is false)
    const double lower = Interval::down(Interval::down(Interval::down(bottom[0] + bottom[1]) + bottom[2]) - h.ic.hi);
    if (lower >= 0) active &= ~bit;  // n . x >= c on the whole box: nothing inside it is beyond
  }
  return false;
}

bool Shaft::misses(const Polygon& polygon) const {
  const RoundToNearestScope nearest;
  std::vector<Interval3> iv;
  iv.reserve(polygon.vertices.size());
  for (const Point3& p : polygon.vertices) iv.push_back({to_interval(p.x), to_interval(p.y), to_interval(p.z)});
  return misses(polygon, iv);
}

bool Shaft::misses(const Polygon& polygon, const VertexIntervals& iv) const {
  const auto& v = polygon.vertices;
  auto all = [&](auto&& pred) { return std::all_of(v.begin(), v.end(), pred); };
  // Strictly outside the hull's exact box (measured: first is fastest, as
  // the box hierarchy's candidates are many on the cities' streets).
  // Each of the six tests "every vertex is below lo (above hi) on axis a":
  // a vertex certainly not below (above) decides it false, all certainly
  // below (above) true, and only the rest are compared exactly.
  const RoundToNearestScope nearest;
  for (size_t a = 0; a < 3; ++a) {
    const Rat Point3::*coord = a == 0 ? &Point3::x : a == 1 ? &Point3::y : &Point3::z;
    for (const int dir : {-1, +1}) {
      const Interval& bound = dir < 0 ? ilo_[a] : ihi_[a];
      const Rat& exact = dir < 0 ? lo_.*coord : hi_.*coord;
      bool all_beyond = true, unsure = false;
      for (const auto& x : iv) {
        const FilterSign f = (dir < 0 ? bound - x[a] : x[a] - bound).certain_sign();
        if (f == FilterSign::Positive) continue;
        if (f == FilterSign::Negative) {
          all_beyond = false;
          break;
        }
        unsure = true;
      }
      if (!all_beyond) continue;
      if (!unsure || all([&](const Point3& p) { return dir < 0 ? p.*coord < exact : p.*coord > exact; })) return true;
    }
  }
  // Each plane: in intervals first -- a vertex certainly on the hull's side
  // rules the plane out, all certainly beyond culls -- exactly otherwise.
  for (const auto& h : planes_) {
    bool beyond = true, unsure = false;
    for (const auto& x : iv) {
      const FilterSign f = (h.nx * x[0] + h.ny * x[1] + h.nz * x[2] - h.ic).certain_sign();
      if (f == FilterSign::Positive) {
        beyond = false;
        break;
      }
      if (f == FilterSign::Uncertain) unsure = true;
    }
    if (!beyond) continue;
    if (!unsure || all([&](const Point3& p) { return dot(h.n, p) < h.c; })) return true;
  }
  return false;
}

}  // namespace psp
