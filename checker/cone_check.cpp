#include "checker/cone_check.hpp"

#include "checker/linalg.hpp"

#include <chrono>
#include <set>
#include <sstream>

namespace psp::check {

namespace {

struct Fail {
  std::string what;
};

Rat rational(const std::string& s, const std::string& where) {
  auto r = parse_rational(s);
  if (!r.ok) throw Fail{where + ": " + r.error};
  return r.value;
}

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
  int number = 0;
  auto next = [&](std::vector<std::string>& tok) {
    std::string raw;
    while (std::getline(in, raw)) {
      ++number;
      if (auto h = raw.find('#'); h != std::string::npos) raw.erase(h);
      std::istringstream w(raw);
      tok.clear();
      std::string t;
      while (w >> t) tok.push_back(t);
      if (!tok.empty()) return true;
    }
    return false;
  };
  try {
    auto at = [&]() { return name + ":" + std::to_string(number); };
    std::vector<std::string> tok;
    if (!next(tok) || tok.size() != 2 || tok[0] != "PSPCONE" || tok[1].rfind("1.", 0) != 0)
      throw Fail{at() + ": expected 'PSPCONE 1.x'"};
    if (!next(tok) || tok.size() != 2 || tok[0] != "facets") throw Fail{at() + ": expected 'facets K'"};
    const long k = std::stol(tok[1]);
    if (k < 6 || k > 64) throw Fail{at() + ": between 6 and 64 facets"};
    std::vector<Vec6<Int>> a;
    for (long i = 0; i < k; ++i) {
      if (!next(tok) || tok.size() != 8 || tok[0] != "f" || (tok[7] != "+" && tok[7] != "-"))
        throw Fail{at() + ": expected 'f px py pz qx qy qz +|-'"};
      const Point3 p{rational(tok[1], at()), rational(tok[2], at()), rational(tok[3], at())};
      const Point3 q{rational(tok[4], at()), rational(tok[5], at()), rational(tok[6], at())};
      if (p == q) throw Fail{at() + ": the two points coincide"};
      Vec6<Int> h = hyperplane_normal(plucker_integer(p, q));  // a real line's halfspace
      if (tok[7] == "-") h = negated(h);
      a.push_back(h);
    }
    if (!next(tok) || tok.size() != 7 || tok[0] != "inside") throw Fail{at() + ": expected 'inside p q'"};
    const Point3 p{rational(tok[1], at()), rational(tok[2], at()), rational(tok[3], at())};
    const Point3 q{rational(tok[4], at()), rational(tok[5], at()), rational(tok[6], at())};
    if (p == q) throw Fail{at() + ": the two points coincide"};
    const Vec6<Int> line = plucker_integer(p, q);
    for (size_t i = 0; i < a.size(); ++i)
      if (sign_of_dot(a[i], line) <= 0)
        throw Fail{at() + ": the real line is not strictly inside facet " + std::to_string(i)};
    if (!next(tok) || tok.size() != 2 || tok[0] != "claim" || tok[1] != "skeleton-misses")
      throw Fail{at() + ": expected 'claim skeleton-misses'"};
    if (!next(tok) || tok.size() != 1 || tok[0] != "end") throw Fail{at() + ": expected 'end'"};
    // The rays: kernels of five independent facets that satisfy all facets.
    if (rank(a) < 6) throw Fail{name + ": the cone is not pointed"};
    std::set<Vec6<Int>> rays;
    for_each_kernel_of_five(a, [&](const Vec6<Int>& r) {
      int s = 0;
      for (const auto& c : a) {
        const int t = sign_of_dot(c, r);
        if (t == 0) continue;
        if (s == 0) s = t;
        else if (t != s) return;
      }
      Vec6<Int> ray = s < 0 ? negated(r) : r;
      make_primitive(ray);
      rays.insert(ray);
    });
    const std::vector<Vec6<Int>> r(rays.begin(), rays.end());
    long edges = 0;
    for (size_t i = 0; i < r.size(); ++i) {
      if (side6(r[i], r[i]) == 0) throw Fail{name + ": a ray lies on the quadric"};
      for (size_t j = i + 1; j < r.size(); ++j) {
        // Adjacent iff the facets tight at both have rank 4 (a 2-face).
        std::vector<Vec6<Int>> common;
        for (const auto& c : a)
          if (sign_of_dot(c, r[i]) == 0 && sign_of_dot(c, r[j]) == 0) common.push_back(c);
        if (rank(common) != 4) continue;
        ++edges;
        if (segment_meets(r[i], r[j])) throw Fail{name + ": an edge of the cone meets the quadric"};
      }
    }
    v.verified = true;
    v.nodes = static_cast<long>(r.size());
    v.facts["rays"] = static_cast<long>(r.size());
    v.facts["edges"] = edges;
    v.message = "VERIFIED: none of the " + std::to_string(r.size()) + " rays and " + std::to_string(edges) +
                " edges of the cone meets the Grassmann quadric, yet the real line " +
                "lies strictly inside it: the 1-skeleton lemma fails for this cone";
  } catch (const Fail& f) {
    v.message = "REJECTED: " + f.what;
  } catch (const std::exception& e) {
    v.message = std::string("REJECTED: ") + name + ":" + std::to_string(number) + ": " + e.what();
  }
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return v;
}

}  // namespace psp::check
