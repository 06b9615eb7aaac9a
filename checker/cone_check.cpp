#include "checker/cone_check.hpp"

#include "checker/linalg.hpp"
#include "checker/lines.hpp"

#include <chrono>
#include <new>
#include <set>
#include <sstream>

namespace psp::check {

namespace {

int sign_of_dot(const Vec6<Int>& a, const Vec6<Int>& b) {
  Int s = 0;
  for (int k = 0; k < 6; ++k) s += a[k] * b[k];
  return sgn(s);
}

Int side6(const Vec6<Int>& a, const Vec6<Int>& b) {
  return a[0] * b[3] + a[1] * b[4] + a[2] * b[5] + a[3] * b[0] + a[4] * b[1] + a[5] * b[2];
}

// Does Q(t u + (1-t) v), t in [0,1], vanish? (2Q(x) = side(x, x).)
bool segment_meets(const Vec6<Int>& u, const Vec6<Int>& v) {
  // In doubled units, 2Q = side(x, x): with qu = side(u,u), qv = side(v,v) and
  // b = side(u,v), 2Q(t u + (1-t) v) = t^2 qu + 2t(1-t) b + (1-t)^2 qv.
  const Int qu = side6(u, u), qv = side6(v, v), b = side6(u, v);
  const int su = sgn(qu), sv = sgn(qv);
  if (su * sv <= 0) return true;
  // f(t) = qv + t (2b - 2qv) + t^2 (qu + qv - 2b); both ends of one sign.
  Int alpha = qu + qv - 2 * b, beta = 2 * b - 2 * qv, gamma = qv;
  if (su < 0) {
    alpha = -alpha;
    beta = -beta;
    gamma = -gamma;
  }
  if (alpha <= 0 || beta >= 0 || 2 * alpha + beta <= 0) return false;
  return beta * beta - 4 * alpha * gamma >= 0;
}

}  // namespace

Verdict check_cone(std::istream& in, const std::string& name) {
  const auto start = std::chrono::steady_clock::now();
  Verdict v;
  Lines l(in, name);
  try {
    std::vector<std::string> tok;
    l.expect(tok, "PSPCONE", 2);
    if (tok[1].rfind("1.", 0) != 0) l.fail("unsupported cone format version '" + tok[1] + "' (1.x)");
    l.expect(tok, "facets", 2);
    const long k = l.small(tok[1], 6, 64);
    auto point = [&](size_t at) { return Point3{l.rational(tok[at]), l.rational(tok[at + 1]), l.rational(tok[at + 2])}; };
    std::vector<Vec6<Int>> a;
    for (long i = 0; i < k; ++i) {
      l.expect(tok, "f", 8);
      if (tok[7] != "+" && tok[7] != "-") l.fail("expected 'f px py pz qx qy qz +|-'");
      const Point3 p = point(1), q = point(4);
      if (p == q) l.fail("the two points coincide");
      Vec6<Int> h = hyperplane_normal(plucker_integer(p, q));  // a real line's halfspace
      if (tok[7] == "-") h = negated(h);
      a.push_back(h);
    }
    l.expect(tok, "inside", 7);
    const Point3 p = point(1), q = point(4);
    if (p == q) l.fail("the two points coincide");
    const Vec6<Int> line = plucker_integer(p, q);
    for (size_t i = 0; i < a.size(); ++i)
      if (sign_of_dot(a[i], line) <= 0) l.fail("the real line is not strictly inside facet " + std::to_string(i));
    l.expect(tok, "claim", 2);
    if (tok[1] != "skeleton-misses") l.fail("expected 'claim skeleton-misses'");
    l.expect(tok, "end", 1);
    // The rays: kernels of five independent facets that satisfy all facets.
    if (rank(a) < 6) throw Reject{name + ": the cone is not pointed"};
    WorkBudget budget;  // a cone file is one cell: its size bounds the work
    budget.left = 1000000 + 100000 * static_cast<std::int64_t>(a.size());
    const std::vector<Vec6<Int>> r = extreme_rays(a, budget);
    long edges = 0;
    for (size_t i = 0; i < r.size(); ++i) {
      if (side6(r[i], r[i]) == 0) throw Reject{name + ": a ray lies on the quadric"};
      for (size_t j = i + 1; j < r.size(); ++j) {
        // Adjacent iff the facets tight at both have rank 4 (a 2-face).
        std::vector<Vec6<Int>> common;
        for (const auto& c : a)
          if (sign_of_dot(c, r[i]) == 0 && sign_of_dot(c, r[j]) == 0) common.push_back(c);
        if (rank(common) != 4) continue;
        ++edges;
        if (segment_meets(r[i], r[j])) throw Reject{name + ": an edge of the cone meets the quadric"};
      }
    }
    v.verified = true;
    v.nodes = static_cast<long>(r.size());
    v.facts["rays"] = static_cast<long>(r.size());
    v.facts["edges"] = edges;
    v.message = "VERIFIED: none of the " + std::to_string(r.size()) + " rays and " + std::to_string(edges) +
                " edges of the cone meets the Grassmann quadric, yet the real line " +
                "lies strictly inside it: the 1-skeleton lemma fails for this cone";
  } catch (const Reject& f) {
    v.malformed = f.malformed;  // not a cone file at all: exit 2, like a malformed tree
    v.message = "REJECTED: " + f.what;
  } catch (const WorkBudget::Spent&) {
    v.message = "REJECTED: " + name + ": the cone needs more work than its size allows";
  } catch (const std::bad_alloc&) {
    v.limit_exceeded = true;
    v.message = "STOPPED: out of memory while checking " + name + "; nothing verified";
  } catch (const std::exception& e) {
    v.internal_error = true;
    v.message = std::string("ERROR: ") + name + ":" + std::to_string(l.number()) +
                ": an internal error of the checker: " + e.what() + "; nothing verified";
  }
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return v;
}

}  // namespace psp::check
