#include "exact/core/face_check.hpp"

#include <cmath>

namespace psp {

namespace {

// Exact arithmetic of the face test, in N = Int (every coordinate of the
// face an integer: the common case, and much faster) or N = Rat.
template <class N>
struct FaceCoordinates;

template <>
struct FaceCoordinates<Rat> {
  const PolygonVertices& v;
  const Rat& operator()(size_t i, int axis) const {
    const Point3& p = v[i];
    return axis == 0 ? p.x : axis == 1 ? p.y : p.z;
  }
};

template <>
struct FaceCoordinates<Int> {
  const PolygonVertices& v;
  const Int& operator()(size_t i, int axis) const {
    const Point3& p = v[i];
    return axis == 0 ? p.x.get_num() : axis == 1 ? p.y.get_num() : p.z.get_num();
  }
};

bool all_integral(const PolygonVertices& v) {
  for (const Point3& p : v)
    if (p.x.get_den() != 1 || p.y.get_den() != 1 || p.z.get_den() != 1) return false;
  return true;
}

// The face test after the vertex count and the zero-length edges; O(m).
//
// Newell's normal n is twice the vector area. With n != 0 and every vertex
// on the plane n . x = n . v0, the face is convex exactly when, walking its
// edges e_i = v(i+1) - v(i):
//   (1) every turn is to the left or straight: t_i = (e_i x e(i+1)) . n >= 0;
//   (2) a straight turn goes on, not back: t_i = 0 implies e_i . e(i+1) > 0;
//   (3) the edge directions go round exactly once.
// (1) and (2) say that the direction angle never decreases and each step
// turns by less than a half turn; (3) that the steps add up to one full
// turn; a closed polygon with both is convex (and simple). Conversely a
// convex face, vertices listed along its boundary in either orientation
// (its Newell normal follows the order), satisfies all three. The previous
// O(m^2) test -- every vertex on the left of, or on, every edge line --
// accepted the same faces except ones going round k >= 2 times (a square
// listed twice), which (3) rejects (proofs-notes/convex-faces.md; the
// agreement is tested against a copy of the old test in
// tests/test_scene_limits.cpp).
//
// The turns are computed in the projection along the largest component c of
// n (one-to-one on the plane), with the second projected coordinate negated
// when n_c < 0, so that the projected polygon turns counter-clockwise: then
// sign(t_i) is the sign of the 2-D cross product. (3) is counted exactly:
// split the directions into the half-turn [0, pi) ("upper": y > 0, or y = 0
// and x > 0) and [pi, 2 pi); under (1) and (2) each step moves the angle by
// less than a half turn, so the direction crosses angle 0 exactly when it
// passes from the lower half to the upper one. One turn = one such passage.
template <class N, class Coord>
FaceCheck face_defect(size_t m, const Coord& c) {
  N n[3] = {0, 0, 0};
  for (size_t i = 0; i < m; ++i) {
    const size_t j = (i + 1) % m;
    n[0] += (c(i, 1) - c(j, 1)) * (c(i, 2) + c(j, 2));
    n[1] += (c(i, 2) - c(j, 2)) * (c(i, 0) + c(j, 0));
    n[2] += (c(i, 0) - c(j, 0)) * (c(i, 1) + c(j, 1));
  }
  if (n[0] == 0 && n[1] == 0 && n[2] == 0) {
    for (size_t i = 1; i < m; ++i) {
      const size_t j = (i + 1) % m;
      N a[3], b[3];
      for (int k = 0; k < 3; ++k) {
        a[k] = c(i, k) - c(0, k);
        b[k] = c(j, k) - c(0, k);
      }
      if (a[1] * b[2] != a[2] * b[1] || a[2] * b[0] != a[0] * b[2] || a[0] * b[1] != a[1] * b[0])
        return {FaceProblem::NotConvex, "the face is not convex: it crosses itself (zero signed area)"};
    }
    return {FaceProblem::Degenerate, "the face is degenerate: its vertices are collinear"};
  }
  // A triangle with a nonzero normal is planar and convex.
  if (m == 3) return {};
  const N plane = n[0] * c(0, 0) + n[1] * c(0, 1) + n[2] * c(0, 2);
  for (size_t i = 0; i < m; ++i)
    if (n[0] * c(i, 0) + n[1] * c(i, 1) + n[2] * c(i, 2) != plane)
      return {FaceProblem::NotPlanar, "the face is not planar: vertex " + std::to_string(i) +
                                           " is off the plane of the others"};
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (abs(n[k]) > abs(n[axis])) axis = k;
  const int ax = (axis + 1) % 3, ay = (axis + 2) % 3;
  const bool flip = sgn(n[axis]) < 0;
  auto edge = [&](size_t i, N& x, N& y) {
    const size_t j = (i + 1) % m;
    x = c(j, ax) - c(i, ax);
    y = c(j, ay) - c(i, ay);
    if (flip) y = -y;
  };
  auto upper = [](const N& x, const N& y) { return sgn(y) > 0 || (sgn(y) == 0 && sgn(x) > 0); };
  N x0, y0, x1, y1, t, u;
  edge(0, x0, y0);
  long rounds = 0;
  for (size_t i = 0; i < m; ++i) {
    edge((i + 1) % m, x1, y1);  // e_i = (x0, y0), e(i+1) = (x1, y1)
    t = x0 * y1 - y0 * x1;
    const int turn = sgn(t);
    if (turn < 0)
      return {FaceProblem::NotConvex, "the face is not convex: vertex " + std::to_string((i + 2) % m) +
                                           " lies outside edge " + std::to_string(i) + "->" +
                                           std::to_string((i + 1) % m)};
    if (turn == 0) {
      u = x0 * x1 + y0 * y1;
      if (sgn(u) < 0)
        return {FaceProblem::NotConvex, "the face is not convex: it doubles back at vertex " +
               std::to_string((i + 1) % m) + " (edges " + std::to_string(i) + "->" +
               std::to_string((i + 1) % m) + " and " + std::to_string((i + 1) % m) + "->" +
               std::to_string((i + 2) % m) + " point in opposite directions)"};
    }
    if (!upper(x0, y0) && upper(x1, y1)) ++rounds;
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  if (rounds != 1)
    return {FaceProblem::NotConvex, "the face is not convex: its boundary goes round " +
                                         std::to_string(rounds) + " times (a convex face goes round once)"};
  return {};
}

// A floating-point filter for the common face, a triangle (issue 12: the
// checker reads every face of a certificate's scene.off): true only when
// its normal (v1 - v0) x (v2 - v0) -- Newell's normal of a triangle -- is
// provably nonzero, so that face_defect would return no defect; false
// sends it to the exact test. Never an epsilon on a geometric sign: each
// coordinate converts with relative error below u = 2^-52 (mpq_get_d
// truncates), and a component a_i b_j - a_k b_l of the differences is then
// off by less than 9 u (A_i B_j + A_k B_l), A and B the sums |x1| + |x0|
// and |x2| + |x0| of the coordinates' magnitudes: 1e-13 bounds that more
// than fifty times. Coordinates far from 1 in size (past 2^+-300, where
// products could underflow or overflow) are left to the exact test.
bool surely_a_triangle(const PolygonVertices& v) {
  double c[3][3];
  for (int i = 0; i < 3; ++i) {
    const Point3& p = v[static_cast<size_t>(i)];
    const Rat* xyz[3] = {&p.x, &p.y, &p.z};
    for (int k = 0; k < 3; ++k) {
      const mpq_srcptr q = xyz[k]->get_mpq_t();
      if (mpz_sgn(mpq_numref(q)) == 0) {
        c[i][k] = 0;
        continue;
      }
      const long bits = static_cast<long>(mpz_sizeinbase(mpq_numref(q), 2)) -
                        static_cast<long>(mpz_sizeinbase(mpq_denref(q), 2));
      if (bits > 300 || bits < -300) return false;
      c[i][k] = mpq_get_d(q);
    }
  }
  double a[3], b[3], am[3], bm[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = c[1][k] - c[0][k], b[k] = c[2][k] - c[0][k];
    am[k] = std::fabs(c[1][k]) + std::fabs(c[0][k]), bm[k] = std::fabs(c[2][k]) + std::fabs(c[0][k]);
  }
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double n = a[i] * b[j] - a[j] * b[i], bound = 1e-13 * (am[i] * bm[j] + am[j] * bm[i]);
    if (std::fabs(n) > bound) return true;
  }
  return false;
}

// Fewer than 3 distinct points among the vertices (O(m)).
bool fewer_than_three_distinct(const PolygonVertices& v) {
  size_t b = 1;
  while (b < v.size() && v[b] == v[0]) ++b;
  for (size_t c = b + 1; c < v.size(); ++c)
    if (!(v[c] == v[0]) && !(v[c] == v[b])) return false;
  return true;
}

}  // namespace

FaceCheck check_face(const PolygonVertices& v) {
  const size_t m = v.size();
  if (m < 3)
    return {FaceProblem::Degenerate, "a face needs at least 3 vertices, this one has " + std::to_string(m)};
  for (size_t i = 0; i < m; ++i)
    if (v[i] == v[(i + 1) % m]) {
      const std::string which = "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % m) +
                                " of the face coincide (zero-length edge)";
      if (fewer_than_three_distinct(v))
        return {FaceProblem::Degenerate, "the face is degenerate, fewer than 3 distinct vertices: " + which};
      return {FaceProblem::RepeatedVertex, which};
    }
  if (m == 3 && surely_a_triangle(v)) return {};
  if (all_integral(v)) return face_defect<Int>(m, FaceCoordinates<Int>{v});
  return face_defect<Rat>(m, FaceCoordinates<Rat>{v});
}

std::optional<std::string> polygon_defect(const Polygon& polygon) {
  FaceCheck c = check_face(polygon.vertices);
  if (!c) return std::nullopt;
  return std::move(c.why);
}

}  // namespace psp
