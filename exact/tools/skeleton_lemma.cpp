#include "exact/tools/skeleton_lemma.hpp"

#include "exact/certify/certify.hpp"
#include "exact/polyhedra/cone.hpp"
#include "exact/polyhedra/grassmann.hpp"
#include "exact/core/random_scene.hpp"

#include <sstream>

namespace psp {

std::string edge_miss_reason(const Vec6<Int>& u, const Vec6<Int>& v) {
  if (segment_meets_quadric(u, v)) return "";
  const Int qu = grassmann(u), qv = grassmann(v), s = side(u, v);
  const int su = sgn(qu);
  Int alpha = qu + qv - s, beta = s - 2 * qv, gamma = qv;
  if (su < 0) alpha = -alpha, beta = -beta, gamma = -gamma;
  std::ostringstream r;
  r << "Q(u) = " << qu << ", Q(v) = " << qv << " (one sign); ";
  r << "s*f(t) = " << gamma << " + (" << beta << ") t + (" << alpha << ") t^2: ";
  if (alpha <= 0) r << "concave, so its minimum on [0,1] is at an end";
  else if (beta >= 0) r << "convex with its vertex at t <= 0";
  else if (2 * alpha + beta <= 0) r << "convex with its vertex at t >= 1";
  else r << "discriminant " << Int(beta * beta - 4 * alpha * gamma) << " < 0";
  return r.str();
}

std::optional<ConeCounterexample> search_cone_counterexample(std::uint64_t seed, long max_trials) {
  SplitMix64 g(seed);
  auto rnd = [&]() { return Rat(g.uniform(-20, 20)); };
  for (long t = 1; t <= max_trials; ++t) {
    ConeCounterexample c;
    c.trials = t;
    Cone<Int> cone = whole_space<Int>();
    bool ok = true;
    for (int i = 0; i < 6 && ok; ++i) {
      Point3 p{rnd(), rnd(), rnd()}, q{rnd(), rnd(), rnd()};
      if (p == q) {
        ok = false;
        break;
      }
      const int s = g.uniform(0, 1) ? 1 : -1;
      Vec6<Int> h = hyperplane_normal(plucker_integer(p, q));
      if (s < 0) h = negated(h);
      try {
        add_halfspace(cone, h);
      } catch (const std::invalid_argument&) {
        ok = false;
      }
      c.lines.emplace_back(p, q);
      c.sides.push_back(s);
    }
    if (!ok || !cone.pointed() || cone.facet_count() != 6 || cone.ray_count() != 6) continue;
    const int s0 = sgn(grassmann(cone.ray(0)));
    bool one_sign = s0 != 0;
    for (size_t i = 0; i < 6 && one_sign; ++i) one_sign = sgn(grassmann(cone.ray(i))) == s0;
    if (!one_sign) continue;
    c.rays = cone.rays();
    bool misses = true;
    c.edge_reasons.clear();
    for (const auto& [i, j] : ray_edges(cone)) {
      const std::string why = edge_miss_reason(cone.ray(static_cast<size_t>(i)), cone.ray(static_cast<size_t>(j)));
      if (why.empty()) {
        misses = false;
        break;
      }
      c.edge_reasons.push_back("edge r" + std::to_string(i) + "-r" + std::to_string(j) + ": " + why);
    }
    if (!misses) continue;
    const auto e = decide_emptiness(cone);
    if (e.verdict != Emptiness::NonEmpty) continue;
    Vec6<Int> interior;
    for (auto& x : interior) x = 0;
    for (const auto& r : c.rays)
      for (int k = 0; k < 6; ++k) interior[k] += r[k];
    const auto line = real_line_inside(cone.facets(), *e.positive, *e.negative, interior, c.rays);
    if (!line) continue;
    c.inside = *line;
    return c;
  }
  return std::nullopt;
}

std::string to_pspcone(const ConeCounterexample& c) {
  std::ostringstream o;
  o << "PSPCONE 1.0\n"
    << "# A counterexample to the 1-skeleton lemma (Mount & Pu, Section 3.2): the cone\n"
    << "# {x : s_i side(x, e_i) >= 0} of six real lines e_i = p -> q. Every ray and\n"
    << "# every edge of it misses the Grassmann quadric, yet a real line lies inside.\n";
  for (size_t i = 0; i < c.rays.size(); ++i) {
    o << "# r" << i << " = (";
    for (int k = 0; k < 6; ++k) o << (k ? "," : "") << c.rays[i][k];
    o << "), Q = " << grassmann(c.rays[i]) << "\n";
  }
  for (const auto& r : c.edge_reasons) o << "# " << r << "\n";
  o << "facets " << c.lines.size() << "\n";
  for (size_t i = 0; i < c.lines.size(); ++i)
    o << "f " << c.lines[i].first.x << ' ' << c.lines[i].first.y << ' ' << c.lines[i].first.z << ' '
      << c.lines[i].second.x << ' ' << c.lines[i].second.y << ' ' << c.lines[i].second.z << ' '
      << (c.sides[i] > 0 ? '+' : '-') << "\n";
  o << "inside " << c.inside.first.x << ' ' << c.inside.first.y << ' ' << c.inside.first.z << ' '
    << c.inside.second.x << ' ' << c.inside.second.y << ' ' << c.inside.second.z << "\n";
  o << "claim skeleton-misses\nend\n";
  return o.str();
}

}  // namespace psp
