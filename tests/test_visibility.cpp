// The visibility trims (issue 6, beyond the paper): every leaf of a V or CGV
// tree names the polygon its real lines see first, checked against exact
// ray shooting (CGAL), and the trees are smaller than CG.
#include "checker/checker.hpp"
#include "exact/tree/builder.hpp"
#include "exact/certify/certify.hpp"
#include "exact/tree/query.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/tree/tree_io.hpp"
#include "exact/tree/trim.hpp"
#include "exact/tree/visibility.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

#include <functional>
#include <sstream>

using namespace psp;
using namespace psp::test;

namespace {
std::optional<int> first_hit(const std::vector<Hit>& hits, const Rat& t_window) {
  std::optional<int> best;
  Rat tb;
  for (const auto& h : hits)
    if (h.t > t_window && (!best || h.t < tb)) best = h.polygon, tb = h.t;
  return best;
}
}  // namespace

TEST_CASE("separating planes put each polygon strictly on its side", "[exact][visibility]") {
  Polygon a, b, c;
  a.vertices = {{0, 0, 1}, {4, 0, 1}, {0, 4, 1}};
  b.vertices = {{0, 0, 3}, {4, 0, 3}, {0, 4, 2}};
  c.vertices = {{4, 0, 1}, {0, 4, 1}, {4, 4, 5}};  // shares an edge with a
  for (const auto& [p, q] : {std::pair{a, b}, std::pair{a, c}, std::pair{b, c}}) {
    const auto s = separating_plane(p, q);
    REQUIRE(s);
    auto at = [&](const Point3& v) -> Rat {
      return Rat(s->normal[0]) * v.x + Rat(s->normal[1]) * v.y + Rat(s->normal[2]) * v.z;
    };
    Rat pmax = at(p.vertices[0]), qmin = at(q.vertices[0]);
    for (const auto& v : p.vertices) pmax = std::max(pmax, at(v));
    for (const auto& v : q.vertices) qmin = std::min(qmin, at(v));
    CHECK(pmax <= qmin);
  }
  // Two triangles through each other have none.
  Polygon d, e;
  d.vertices = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  e.vertices = {{1, 1, -1}, {1, 1, 1}, {2, 0, 1}};
  CHECK_FALSE(separating_plane(d, e));
}

TEST_CASE("V and CGV leaves name the polygon every real line sees first", "[exact][visibility][oracle]") {
  std::vector<std::pair<Scene, Window>> cases;
  for (const auto& v : load_vectors())
    if (!visibility_unsupported(v.scene, v.window)) cases.emplace_back(v.scene, v.window);
  for (int n = 2; n <= 5; ++n) {
    Scene s = random_scene(n, static_cast<std::uint64_t>(40 + n));
    const Window w = default_window(s);
    cases.emplace_back(std::move(s), w);
  }
  REQUIRE(cases.size() >= 6);
  for (const auto& [s, w] : cases) {
    PspTree t = empty_tree(s, w);
    RayEngine e;
    build_depth_first(t, e);
    const PspTree v = trim(t, Trim::V), cgv = trim(t, Trim::CGV), cg = trim(t, Trim::CG);
    CHECK(cgv.stats().nodes <= cg.stats().nodes);
    for (const PspTree* x : {&v, &cgv})
      for (const auto& n : x->nodes)
        if (n.is_leaf()) CHECK(n.stabs.size() <= 1);
    SplitMix64 rng(21);
    int seen = 0;
    for (int i = 0; i < 600; ++i) {
      const TestLine tl = random_window_line(rng, w);
      const auto hits = cgal_hits(tl.p, tl.q, s);
      const Rat tw = (w.z - tl.p.z) / (tl.q.z - tl.p.z);
      const std::optional<int> expected = first_hit(hits, tw);
      for (const PspTree* x : {&v, &cgv}) {
        const QueryResult r = query_line(*x, s, tl.p, tl.q);
        if (r.on_boundary) continue;
        CAPTURE(s.source, i, tl.p, tl.q);
        REQUIRE(r.leaf_visible);
        REQUIRE(*r.leaf_visible == (expected ? *expected : -1));
      }
      seen += expected.has_value();
    }
    CHECK(seen > 0);
  }
}

namespace {

struct CertifiedVisibility {
  std::string tree, cert;
  long uncertified = 0;
  VisibilityStats stats;
};

// The build's certificate, then the visibility section of `mode`.
CertifiedVisibility certify_visibility(const Scene& s, const Window& w, Trim mode) {
  PspTree t = empty_tree(s, w);
  std::ostringstream out;
  CertifyingEngine e(out, LeafAnalysisOptions{true, false});
  build_depth_first(t, e);
  e.finish(false);
  CellCertifier cells;
  const PspTree v = mode == Trim::V ? trim_visibility(t, s, false, nullptr, &out, &cells)
                                    : trim_visibility(trim_empty(t), s, true, nullptr, &out, &cells);
  out << "end\n";
  CertifiedVisibility c;
  c.tree = tree_text(v, mode, false);
  c.cert = out.str();
  c.uncertified = e.stats.uncertified + cells.stats.uncertified;
  return c;
}

check::Verdict check_texts(const Scene& s, const std::string& tree, const std::string& cert) {
  std::istringstream t(tree), k(cert);
  return check::check(s, t, "tree", &k, "cert");
}

// Replaces line `index` (0-based, among lines starting with `prefix`) by f(line).
std::string edit_nth(const std::string& text, const std::string& prefix, size_t index,
                     const std::function<std::string(std::vector<std::string>)>& f) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  size_t seen = 0;
  bool done = false;
  while (std::getline(in, line)) {
    if (!done && line.rfind(prefix, 0) == 0 && seen++ == index) {
      std::istringstream ws(line);
      std::vector<std::string> w;
      std::string x;
      while (ws >> x) w.push_back(x);
      line = f(w);
      done = true;
    }
    out << line << '\n';
  }
  REQUIRE(done);
  return out.str();
}

std::string join(const std::vector<std::string>& w) {
  std::string s;
  for (size_t i = 0; i < w.size(); ++i) s += (i ? " " : "") + w[i];
  return s;
}

}  // namespace

TEST_CASE("V and CGV trees certify and the checker verifies them", "[exact][visibility][cert]") {
  std::vector<std::pair<Scene, Window>> cases;
  for (int n = 2; n <= 5; ++n)
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      Scene s = random_scene(n, seed);
      const Window w = default_window(s);
      cases.emplace_back(std::move(s), w);
    }
  {  // A duplicate polygon: overlapping coplanar pairs fall back to the index rule.
    RandomSceneOptions o;
    o.triangles = 3;
    o.seed = 5;
    Scene s = random_scene(o);
    s.polygons.push_back(s.polygons[1]);
    const Window w = default_window(s);
    cases.emplace_back(std::move(s), w);
  }
  long separator_facts = 0;
  for (const auto& [s, w] : cases)
    for (Trim mode : {Trim::V, Trim::CGV}) {
      CAPTURE(s.source, to_string(mode));
      const CertifiedVisibility c = certify_visibility(s, w, mode);
      REQUIRE(c.uncertified == 0);
      const check::Verdict v = check_texts(s, c.tree, c.cert);
      INFO(v.message);
      REQUIRE(v.verified);
      for (const char* k : {"separator_side", "separator_cut"})
        if (v.facts.count(k)) separator_facts += v.facts.at(k);
    }
  CHECK(separator_facts > 0);
}

TEST_CASE("the checker rejects a wrong visible polygon, a bad separator and a missing section",
          "[exact][visibility][cert][mutation]") {
  RandomSceneOptions o;
  o.triangles = 5;
  o.seed = 2;
  const Scene s = random_scene(o);
  const Window w = default_window(s);
  const CertifiedVisibility c = certify_visibility(s, w, Trim::CGV);
  REQUIRE(check_texts(s, c.tree, c.cert).verified);
  struct Mutation {
    const char* name;
    std::string tree, cert;
    const char* says;
  };
  std::vector<Mutation> m;
  // A leaf that sees polygon p claims another polygon.
  m.push_back({"other visible polygon", edit_nth(c.tree, "l ", 0, [&](std::vector<std::string> x) {
                 if (x[3] == "1") {
                   const int p = std::stoi(x[4]);
                   x[4] = std::to_string((p + 1) % static_cast<int>(s.polygons.size())) + x[4].substr(x[4].find(':'));
                 } else {
                   x[3] = "1";
                   x.push_back("0:+");
                 }
                 return join(x);
               }),
               c.cert, "wrong label"});
  // A separator's plane turned upside down: it no longer separates.
  m.push_back({"flipped separator", edit_nth(c.tree, "s ", 0, [](std::vector<std::string> x) {
                 for (int k = 4; k < 7; ++k) x[static_cast<size_t>(k)] = Int(-Int(x[static_cast<size_t>(k)])).get_str();
                 return join(x);
               }),
               c.cert, "does not separate"});
  // The certificate without its visibility section.
  std::string cut = c.cert.substr(0, c.cert.find("visibility ")) + "end\n";
  m.push_back({"no visibility section", c.tree, cut, "no visibility section"});
  // A V certificate for the CGV tree.
  m.push_back({"wrong section", c.tree, certify_visibility(s, w, Trim::V).cert, "for a tree with trim CGV"});
  for (const auto& x : m) {
    CAPTURE(x.name);
    const auto v = check_texts(s, x.tree, x.cert);
    INFO(v.message);
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains(x.says));
  }
  // A flipped separator side fact: find the first one after the section starts.
  const size_t at = c.cert.find("visibility ");
  const size_t side = c.cert.find("\nside ", at);
  REQUIRE(side != std::string::npos);
  {
    std::string bad = c.cert;
    const size_t sign = bad.find(' ', bad.find(' ', side + 1) + 1) + 1;
    bad[sign] = bad[sign] == '+' ? '-' : '+';
    const auto v = check_texts(s, c.tree, bad);
    INFO(v.message);
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains("do not sum"));
  }
}
