// Certificates and the independent checker: round trips in every trim,
// mutations the checker must reject (naming the node), malformed files,
// the audit of wrong trees, and the oracle against CGAL ray shooting.
#include "checker/checker.hpp"
#include "exact/tools/audit.hpp"
#include "exact/tree/builder.hpp"
#include "exact/certify/certify.hpp"
#include "exact/tree/query.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/tree_io.hpp"
#include "exact/tree/trim.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

using namespace psp;
using namespace psp::test;

namespace {

struct Certified {
  Scene scene;
  PspTree tree;
  std::string cert;
  CertificateStats stats;
};

Certified certify(const Scene& s, const Window& w) {
  Certified c;
  c.scene = s;
  c.tree = empty_tree(s, w);
  std::ostringstream out;
  CertifyingEngine e(out, LeafAnalysisOptions{true, false});
  build_depth_first(c.tree, e);
  e.finish();
  c.cert = out.str();
  c.stats = e.stats;
  return c;
}

check::Verdict run_check(const Certified& c, const std::string& tree_text, const std::string& cert) {
  std::istringstream t(tree_text), k(cert);
  return check::check(c.scene, t, "tree", &k, "cert");
}

std::string tree_of(const Certified& c, Trim m) { return tree_text(trim(c.tree, m), m, m == Trim::None); }

Scene random(int n, std::uint64_t seed) { return random_scene(n, seed); }

// Replaces the first line of text matching `pattern` by f(line).
std::string edit_first(const std::string& text, const std::regex& pattern,
                       const std::function<std::string(const std::string&)>& f) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  bool done = false;
  while (std::getline(in, line)) {
    if (!done && std::regex_search(line, pattern)) {
      line = f(line);
      done = true;
    }
    out << line << '\n';
  }
  REQUIRE(done);
  return out.str();
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> w;
  std::string x;
  while (s >> x) w.push_back(x);
  return w;
}
std::string join(const std::vector<std::string>& w) {
  std::string s;
  for (size_t i = 0; i < w.size(); ++i) s += (i ? " " : "") + w[i];
  return s;
}

}  // namespace

TEST_CASE("every tree certifies and checks in every trim mode", "[exact][cert]") {
  std::vector<std::pair<Scene, Window>> cases;
  for (const auto& v : load_vectors()) cases.emplace_back(v.scene, v.window);
  for (int n = 1; n <= 4; ++n)
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      Scene s = random(n, seed);
      const Window w = default_window(s);
      cases.emplace_back(std::move(s), w);
    }
  for (const auto& [s, w] : cases) {
    const Certified c = certify(s, w);
    REQUIRE(c.stats.uncertified == 0);
    for (Trim m : {Trim::None, Trim::C, Trim::G, Trim::CG}) {
      CAPTURE(s.source, to_string(m));
      const auto v = run_check(c, tree_of(c, m), c.cert);
      INFO(v.message);
      REQUIRE(v.verified);
      CHECK(v.nodes == static_cast<long>(c.tree.nodes.size()));
      CHECK(v.certified_empty_leaves + v.certified_nonempty_leaves == c.tree.stats().leaves);
    }
  }
}

TEST_CASE("the checker rejects each corrupted fact and names the node", "[exact][cert][mutation]") {
  const Certified c = certify(random(3, 2), default_window(random(3, 2)));
  const std::string none = tree_of(c, Trim::None), g = tree_of(c, Trim::G);
  REQUIRE(run_check(c, none, c.cert).verified);
  struct Mutation {
    const char* name;
    std::string tree, cert;
    const char* says;
  };
  std::vector<Mutation> m;
  // A recorded side flipped in the tree file.
  m.push_back({"flipped recorded side",
               edit_first(none, std::regex("^r "), [](const std::string& l) {
                 auto w = words(l);
                 w[3] = w[3] == "+" ? "-" : "+";
                 return join(w);
               }),
               c.cert, "recorded sides differ"});
  // A split dropped: an internal node turned into a leaf.
  m.push_back({"dropped split",
               edit_first(none, std::regex("^i [1-9]"), [](const std::string& l) {
                 return "l " + words(l)[1] + " u 0";
               }),
               c.cert, "is not reached from the root"});  // its subtree is orphaned: not a tree
  // A label swapped.
  m.push_back({"swapped label",
               edit_first(none, std::regex("^l [0-9]+ [enu] 1 "), [](const std::string& l) {
                 auto w = words(l);
                 w[4] = w[4].substr(0, w[4].size() - 1) + (w[4].back() == '+' ? "-" : "+");
                 return join(w);
               }),
               c.cert, "wrong label"});
  // A witness point moved out of the cell: negated.
  m.push_back({"perturbed witness", none,
               edit_first(c.cert, std::regex("^cut "), [](const std::string& l) {
                 auto w = words(l);
                 for (int k = 2; k < 8; ++k) w[static_cast<size_t>(k)] = Int(-Int(w[static_cast<size_t>(k)])).get_str();
                 return join(w);
               }),
               "not strictly inside"});
  // A Farkas multiplier dropped from a side fact with two or more terms.
  m.push_back({"dropped multiplier", none,
               edit_first(c.cert, std::regex("^side [0-9]+ [+-] [0-9]+ ([2-9]|[1-9][0-9]+) "),
                          [](const std::string& l) {
                            auto w = words(l);
                            w[4] = std::to_string(std::stoi(w[4]) - 1);
                            w.resize(w.size() - 2);
                            return join(w);
                          }),
               "do not sum"});
  // A kept leaf of the G tree marked empty.
  m.push_back({"removed kept leaf",
               edit_first(g, std::regex("^l [0-9]+ n "), [](const std::string& l) {
                 auto w = words(l);
                 w[2] = "e";
                 return join(w);
               }),
               c.cert, "emptiness"});
  // An emptiness certificate with the wrong sign of Q.
  m.push_back({"wrong emptiness sign", g,
               edit_first(c.cert, std::regex("^empty [0-9]+ [+-]"), [](const std::string& l) {
                 auto w = words(l);
                 w[2] = w[2] == "+" ? "-" : "+";
                 return join(w);
               }),
               "wrong sign"});
  // A real line moved outside its leaf.
  m.push_back({"moved real line", g,
               edit_first(c.cert, std::regex("^nonempty "), [](const std::string& l) {
                 auto w = words(l);
                 std::swap(w[2], w[5]);
                 std::swap(w[3], w[6]);
                 std::swap(w[4], w[7]);  // reversed: it crosses the window downwards
                 return join(w);
               }),
               "not strictly inside"});
  for (const auto& x : m) {
    CAPTURE(x.name);
    const auto v = run_check(c, x.tree, x.cert);
    INFO(v.message);
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains(x.says));
    CHECK_THAT(v.message, Catch::Contains("node") || Catch::Contains("leaf"));
  }
}

TEST_CASE("truncated or malformed certificates are rejected with a clear error", "[exact][cert]") {
  const Certified c = certify(random(2, 1), default_window(random(2, 1)));
  const std::string tree = tree_of(c, Trim::None);
  std::vector<std::pair<std::string, std::string>> bad = {
      {c.cert.substr(0, c.cert.rfind('\n', c.cert.size() / 2) + 1), "ends"},
      {c.cert.substr(0, c.cert.size() / 2 + 7), "needs"},  // cut inside a line
      {"", "file ends"},
      {"PSPCERT 2.0\n", "unsupported certificate version"},
      {std::regex_replace(c.cert, std::regex("^lines [0-9]+", std::regex::multiline), "lines 99"),
       "line count"},
      {std::regex_replace(c.cert, std::regex("^node 1$", std::regex::multiline), "node 7"), "expected 'node 1'"},
      {std::regex_replace(c.cert, std::regex("^side ([0-9]+) ([+-]) [0-9]+", std::regex::multiline), "side $1 $2 -5"),
       "denominator must be positive"},
      {std::regex_replace(c.cert, std::regex("^cut ([0-9]+) [-0-9]+", std::regex::multiline), "cut $1 1x"),
       "not an integer"},
      {std::regex_replace(c.cert, std::regex("^side ([0-9]+) ([+-]) ([0-9]+) ([0-9]+) [0-9]+",
                                             std::regex::multiline),
                          "side $1 $2 $3 $4 999999999999"),
       "out of range"},
      {c.cert + "garbage 1 2\n", "unexpected"},
  };
  for (const auto& [text, says] : bad) {
    CAPTURE(says);
    const auto v = run_check(c, tree, text);
    INFO(v.message);
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains(says));
  }
  // Numbers are decimal: a leading zero is no octal prefix ("09" is nine).
  {
    const std::string padded = std::regex_replace(tree, std::regex("^([il]) ([1-9]) ", std::regex::multiline), "$1 0$2 ");
    REQUIRE(padded != tree);
    std::istringstream t(padded), k(c.cert);
    CHECK(check::check(c.scene, t, "tree", &k, "cert").verified);
  }
  // A malformed tree file, too.
  std::istringstream t("PSPTREE 1.0\nwindow 0 0 1\n"), k(c.cert);
  const auto v = check::check(c.scene, t, "t.psptree", &k, "cert");
  CHECK_FALSE(v.verified);
  CHECK_THAT(v.message, Catch::Contains("t.psptree:2"));
}

TEST_CASE("the audit catches a tree built for a slightly different scene", "[exact][cert][audit]") {
  Scene s = random(3, 5);
  const Window w = default_window(s);
  PspTree exact = empty_tree(s, w);
  RayEngine e;
  build_depth_first(exact, e);
  {
    std::istringstream in(tree_text(exact, Trim::None));
    CHECK(audit_tree(s, check::read_tree_file(in, "t")).issues.empty());
  }
  // Move one vertex: the tree of that scene is wrong for this one.
  Scene moved = s;
  moved.polygons[1].vertices[0].x += 9000;
  PspTree wrong = empty_tree(moved, w);
  RayEngine e2;
  build_depth_first(wrong, e2);
  std::istringstream in(tree_text(wrong, Trim::None));
  const AuditReport r = audit_tree(s, check::read_tree_file(in, "t"));
  REQUIRE_FALSE(r.issues.empty());
  bool proof = false;
  for (const auto& i : r.issues) proof = proof || !i.proof.empty();
  CHECK(proof);
}

TEST_CASE("the oracle answers like exact 3-D ray shooting", "[exact][oracle][query]") {
  for (const auto& v : load_vectors()) {
    PspTree t = empty_tree(v.scene, v.window);
    RayEngine e;
    build_depth_first(t, e);
    SplitMix64 rng(12);
    int visible_checked = 0;
    for (int i = 0; i < 1500; ++i) {
      const TestLine tl = random_window_line(rng, v.window);
      const QueryResult r = query_line(t, v.scene, tl.p, tl.q);
      REQUIRE(r.through_window);
      const auto hits = cgal_hits(tl.p, tl.q, v.scene);
      CAPTURE(v.name, i, tl.p, tl.q);
      std::vector<int> mine, theirs;
      for (const auto& h : r.stabbed) mine.push_back(h.polygon);
      for (const auto& h : hits) theirs.push_back(h.polygon);
      if (r.on_boundary) continue;  // the line meets an edge: its own signs decide
      REQUIRE(mine == theirs);
      for (size_t k = 0; k < hits.size(); ++k) REQUIRE(r.stabbed[k].t == hits[k].t);
      // The first hit after the window.
      std::optional<int> first;
      Rat best;
      const Rat tw = (v.window.z - tl.p.z) / (tl.q.z - tl.p.z);
      for (const auto& h : hits)
        if (h.t > tw && (!first || h.t < best)) first = h.polygon, best = h.t;
      REQUIRE(r.visible == first);
      visible_checked += first.has_value();
    }
    CHECK(visible_checked > 0);
  }
}

TEST_CASE("ints() writes every integer as mpz_get_str does", "[exact][cert]") {
  // The one- and two-limb fast path and its 19-digit chunks (issue 13).
  const Int two64 = Int(1) << 64, ten19("10000000000000000000");
  const std::vector<Int> values{0, 1, -1, 9, 10, -10, ten19 - 1, ten19, ten19 + 1, -ten19, two64 - 1, two64,
                                -two64, two64 * 7 + 5, ten19 * ten19, ten19 * ten19 - 1, ten19 * ten19 + 100,
                                -(ten19 * ten19 * 3 + 42), (Int(1) << 128) - 1, -((Int(1) << 128) - 1),
                                Int(1) << 128, (Int(1) << 200) + 3, -(Int(1) << 190)};
  for (size_t i = 0; i + 6 <= values.size(); ++i) {
    Vec6<Int> v;
    std::string want;
    for (int k = 0; k < 6; ++k) {
      v[k] = values[i + k];
      want += (k ? " " : "") + v[k].get_str();
    }
    CHECK(ints(v) == want);
  }
}
