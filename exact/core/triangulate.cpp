#include "exact/core/triangulate.hpp"

#include "exact/core/polygon_normal.hpp"

#include <algorithm>
#include <numeric>

namespace psp {

Area3 twice_area(const Point3& a, const Point3& b, const Point3& c) {
  const Rat ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const Rat vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  return {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
}

namespace {

bool zero(const Area3& a) { return a.x == 0 && a.y == 0 && a.z == 0; }

struct P2 {
  Int x, y;
};

int orient(const P2& a, const P2& b, const P2& c) {
  return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

// p, collinear with a and b, lies on the closed segment ab.
bool within(const P2& a, const P2& b, const P2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// The closed segments ab and cd have a point in common.
bool meet(const P2& a, const P2& b, const P2& c, const P2& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) || (o3 == 0 && within(c, d, a)) ||
         (o4 == 0 && within(c, d, b));
}

// The face in the plane: projected along the largest component of its
// (nonzero) normal, one-to-one on its plane, mirrored when that component
// is negative so that the polygon runs counter-clockwise, and scaled by the
// common denominator to integers (orientations are unchanged).
std::vector<P2> project(const PolygonVertices& v, const Normal3& n) {
  const Rat* c[3] = {&n.x, &n.y, &n.z};
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (abs(*c[k]) > abs(*c[axis])) axis = k;
  const int ax = (axis + 1) % 3, ay = (axis + 2) % 3;
  const bool flip = sgn(*c[axis]) < 0;
  auto coord = [](const Point3& p, int k) -> const Rat& { return k == 0 ? p.x : k == 1 ? p.y : p.z; };
  Int l = 1;
  for (const Point3& p : v) {
    mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), coord(p, ax).get_den_mpz_t());
    mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), coord(p, ay).get_den_mpz_t());
  }
  std::vector<P2> out;
  out.reserve(v.size());
  for (const Point3& p : v) {
    const Rat x = coord(p, ax) * l, y = coord(p, ay) * l;
    out.push_back({x.get_num(), flip ? Int(-y.get_num()) : y.get_num()});
  }
  return out;
}

// Why the counter-clockwise polygon p is not simple, or empty: two
// vertices coincide, two non-adjacent edges meet, or adjacent edges
// overlap (the boundary doubles back). O(m^2).
std::string not_simple(const std::vector<P2>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x < p[b].x || (p[a].x == p[b].x && p[a].y < p[b].y);
  });
  for (std::size_t k = 1; k < m; ++k)
    if (p[order[k]].x == p[order[k - 1]].x && p[order[k]].y == p[order[k - 1]].y)
      return "vertices " + std::to_string(std::min(order[k], order[k - 1])) + " and " +
             std::to_string(std::max(order[k], order[k - 1])) + " coincide";
  for (std::size_t i = 0; i < m; ++i) {
    const P2 &a = p[i], &b = p[(i + 1) % m], &c = p[(i + 2) % m];
    if (orient(a, b, c) == 0 && (a.x - b.x) * (c.x - b.x) + (a.y - b.y) * (c.y - b.y) > 0)
      return "it doubles back at vertex " + std::to_string((i + 1) % m);
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // adjacent through vertex 0
      if (meet(a, b, p[j], p[(j + 1) % m]))
        return "edges " + std::to_string(i) + " and " + std::to_string(j) + " touch or cross";
    }
  }
  return "";
}

// Ear clipping of a simple counter-clockwise polygon. A vertex is an ear
// when it turns strictly left and no other remaining vertex lies in the
// closed triangle it makes with its neighbours (so the cut never runs
// along or through a collinear vertex). Flags are kept per vertex and
// re-tested only for the neighbours of a clipped ear: removing a vertex
// never puts a point into another vertex's triangle, so a flag "ear" stays
// true; a stale "not an ear" is caught by a full re-test before giving up.
// O(m^2).
std::string clip_ears(const std::vector<P2>& p, std::vector<FaceTriangle>& out) {
  const std::size_t m = p.size();
  std::vector<std::size_t> prev(m), next(m);
  for (std::size_t i = 0; i < m; ++i) {
    prev[i] = (i + m - 1) % m;
    next[i] = (i + 1) % m;
  }
  auto inside = [&](const P2& a, const P2& b, const P2& c, const P2& q) {
    return orient(a, b, q) >= 0 && orient(b, c, q) >= 0 && orient(c, a, q) >= 0;
  };
  auto is_ear = [&](std::size_t i) {
    const std::size_t a = prev[i], c = next[i];
    if (orient(p[a], p[i], p[c]) <= 0) return false;
    for (std::size_t j = next[c]; j != a; j = next[j])
      if (inside(p[a], p[i], p[c], p[j])) return false;
    return true;
  };
  std::vector<char> ear(m);
  auto retest_all = [&](std::size_t from, std::size_t left) {
    for (std::size_t k = 0, j = from; k < left; ++k, j = next[j]) ear[j] = is_ear(j);
  };
  retest_all(0, m);
  std::size_t left = m, i = 0;
  while (left > 3) {
    std::size_t k = 0;
    while (k < left && !ear[i]) ++k, i = next[i];
    if (k == left) {
      retest_all(i, left);
      k = 0;
      while (k < left && !ear[i]) ++k, i = next[i];
      if (k == left) return "no ear found among " + std::to_string(left) + " vertices";
    }
    const std::size_t a = prev[i], c = next[i];
    out.push_back({a, i, c});
    next[a] = c;
    prev[c] = a;
    --left;
    ear[a] = is_ear(a);
    ear[c] = is_ear(c);
    i = c;
  }
  const std::size_t a = prev[i], c = next[i];
  if (orient(p[a], p[i], p[c]) <= 0) return "the last triangle is degenerate";
  out.push_back({a, i, c});
  return "";
}

Int twice_area2(const P2& a, const P2& b, const P2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

FaceTriangulation fan(const PolygonVertices& v) {
  FaceTriangulation t;
  t.fan = true;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    if (zero(twice_area(v[0], v[i], v[i + 1]))) {
      t.error = "the fan triangle of vertices 0, " + std::to_string(i) + ", " + std::to_string(i + 1) +
                " is degenerate";
      t.triangles.clear();
      return t;
    }
    t.triangles.push_back({0, i, i + 1});
  }
  return t;
}

}  // namespace

FaceTriangulation triangulate_face(const PolygonVertices& v, FaceProblem problem) {
  if (problem == FaceProblem::NotPlanar) return fan(v);
  FaceTriangulation t;
  const Normal3 n = newell_normal(Polygon{v, 0});
  if (n.zero()) {
    // Zero signed area, not collinear: planar and self-crossing, or not
    // planar at all (the plane of a non-collinear triple tells).
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
      const Area3 a = twice_area(v[0], v[i], v[i + 1]);
      if (zero(a)) continue;
      const Rat at = a.x * v[0].x + a.y * v[0].y + a.z * v[0].z;
      for (const Point3& q : v)
        if (a.x * q.x + a.y * q.y + a.z * q.z != at) return fan(v);
      break;
    }
    t.error = "not a simple polygon (zero signed area: it crosses itself)";
    return t;
  }
  if (v.size() > kMaxTriangulatedVertices) {
    t.error = "more than " + std::to_string(kMaxTriangulatedVertices) +
              " vertices, the limit of ear clipping";
    return t;
  }
  const std::vector<P2> p = project(v, n);
  if (std::string why = not_simple(p); !why.empty()) {
    t.error = "not a simple polygon: " + why;
    return t;
  }
  if (std::string why = clip_ears(p, t.triangles); !why.empty()) {
    t.error = "ear clipping failed: " + why;
    t.triangles.clear();
    return t;
  }
  // The triangles cover the face exactly once: their areas add up to its.
  Int face = 0, sum = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) face += twice_area2(p[0], p[i], p[i + 1]);
  for (const FaceTriangle& f : t.triangles) sum += twice_area2(p[f[0]], p[f[1]], p[f[2]]);
  if (face != sum) {
    t.error = "the triangles' areas do not add up to the face's";
    t.triangles.clear();
  }
  return t;
}

}  // namespace psp
