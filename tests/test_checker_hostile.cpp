// The checker as a trust base (issue 10): every way the issue found to
// fool or stall it, kept as a case. Each must now be REJECTED (or, for the
// solver's own trees, VERIFIED and right), quickly and without a crash.
#include "checker/checker.hpp"
#include "checker/separation.hpp"
#include "exact/tools/audit.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tree/query.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/version.hpp"
#include "exact/tree/trim.hpp"
#include "fuzz/attack.hpp"
#include "fuzz/canonical.hpp"
#include "fuzz/certified.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>

using namespace psp;
using namespace psp::test;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

check::Verdict run(const Scene& s, const std::string& tree, const std::string& cert) {
  std::istringstream t(tree), k(cert);
  return check::check(s, t, "tree", &k, "cert");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
std::string joined(const std::vector<std::string>& l) {
  std::string s;
  for (const auto& x : l) s += x + "\n";
  return s;
}

fuzz::CertifiedTree certified(const Scene& s, Trim m) {
  auto c = fuzz::certified_tree(s, default_window(s), m);
  REQUIRE(c.ok);
  REQUIRE(run(s, c.tree, c.cert).verified);
  return c;
}

}  // namespace

TEST_CASE("a pentagon with a collinear first corner: the old wrong V tree is REJECTED, the new one is right",
          "[checker][hostile]") {
  const Scene s = read_scene(data_path("hostile/pentagon_collinear_start.off"));
  const Window w = parse_window("0,0,4,4,0");
  // The tree and certificate the solver wrote before the fix: a leaf says
  // the pentagon (polygon 0) is seen where the triangle in front is.
  const auto v = run(s, slurp(data_path("hostile/pentagon_wrong_v.psptree")),
                     slurp(data_path("hostile/pentagon_wrong_v.pspcert")));
  INFO(v.message);
  CHECK_FALSE(v.verified);
  CHECK_THAT(v.message, Catch::Contains("not in one plane"));
  // The two polygons are not in one plane, by the checker's own test.
  CHECK_FALSE(check::in_one_plane(s.polygons[0], s.polygons[1]));
  for (const Trim m : {Trim::V, Trim::CGV}) {
    const auto c = fuzz::certified_tree(s, w, m);
    REQUIRE(c.ok);
    CHECK(run(s, c.tree, c.cert).verified);
  }
  // Every line through the window sees, by exact hit order, what the V
  // tree's leaf says.
  PipelineOptions o;
  o.leaves.skeleton = false;
  const PspTree t = trim(build_tree(s, w, o).tree, Trim::V);
  SplitMix64 g(7);
  int compared = 0;
  for (int i = 0; i < 400; ++i) {
    const TestLine l = random_window_line(g, w);
    const QueryResult r = query_line(t, s, l.p, l.q);
    if (r.on_boundary || r.visible_tie || !r.leaf_visible) continue;
    CHECK(*r.leaf_visible == (r.visible ? *r.visible : -1));
    ++compared;
  }
  CHECK(compared > 100);
}

TEST_CASE("a file that is not a tree is REJECTED by check and audit", "[checker][hostile][structure]") {
  const Scene s = random_scene(3, 2);
  const auto c = certified(s, Trim::CG);
  auto t = lines_of(c.tree);
  SECTION("a child rewired to an identical subtree") {
    // Two leaves with the same label and emptiness: point the parent of the
    // first at the second, so one subtree is reached twice.
    std::map<std::string, std::string> seen;  // leaf body -> id
    std::string a, b;
    for (const auto& l : t)
      if (l.rfind("l ", 0) == 0) {
        std::istringstream w(l);
        std::string k, id, body, x;
        w >> k >> id;
        while (w >> x) body += x + " ";
        if (seen.count(body) && a.empty()) a = seen[body], b = id;
        seen.emplace(body, id);
      }
    REQUIRE_FALSE(a.empty());
    for (auto& l : t)
      if (l.rfind("i ", 0) == 0) {
        auto w = lines_of(std::regex_replace(l, std::regex(" "), "\n"));
        if (w[3] == b) w[3] = a;
        else if (w[4] == b) w[4] = a;
        else continue;
        l = w[0] + " " + w[1] + " " + w[2] + " " + w[3] + " " + w[4];
        break;
      }
    const auto v = run(s, joined(t), c.cert);
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains("reached twice") || Catch::Contains("not reached"));
    std::istringstream in(joined(t));
    const auto r = audit_tree(s, check::read_tree_file(in, "tree"));
    REQUIRE_FALSE(r.issues.empty());
    CHECK(r.issues[0].kind == "not-a-tree");
  }
  SECTION("1,001 unreachable nodes") {
    long n = 0;
    for (auto& l : t)
      if (l.rfind("nodes ", 0) == 0) n = std::stol(l.substr(6)), l = "nodes " + std::to_string(n + 1001);
    auto at = std::find_if(t.begin(), t.end(), [](const std::string& l) { return l.rfind("records", 0) == 0; });
    std::vector<std::string> pad;
    for (long k = 0; k < 1001; ++k) pad.push_back("l " + std::to_string(n + k) + " e 2 0:+ 1:+");
    t.insert(at, pad.begin(), pad.end());
    const auto v = run(s, joined(t), c.cert);
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains("not reached from the root"));
    std::istringstream in(joined(t));
    CHECK_FALSE(audit_tree(s, check::read_tree_file(in, "tree")).issues.empty());
  }
}

TEST_CASE("claims nobody checked are REJECTED: records of trimmed trees, uncertified emptiness, repeated records",
          "[checker][hostile]") {
  const Scene s = random_scene(2, 1);
  const auto cg = certified(s, Trim::CG);
  // A record in a CG tree.
  const std::string with_record = std::regex_replace(cg.tree, std::regex("records 0"), "records 1\nr 0 0 +");
  CHECK_THAT(run(s, with_record, cg.cert).message, Catch::Contains("untrimmed trees only"));
  // 'u' where the certificate proves 'n'.
  const std::string weaker = std::regex_replace(cg.tree, std::regex("^(l [0-9]+) n", std::regex::multiline), "$1 u",
                                                std::regex_constants::format_first_only);
  REQUIRE(weaker != cg.tree);
  CHECK_THAT(run(s, weaker, cg.cert).message, Catch::Contains("emptiness 'u', certified 'n'"));
  const auto none = certified(s, Trim::None);
  const auto r = std::regex_search(none.tree, std::regex("\nr [^\n]*\n"));
  REQUIRE(r);
  std::smatch m;
  std::regex_search(none.tree, m, std::regex("\n(r [^\n]*)\n"));
  std::string twice = none.tree;
  const auto at = twice.find("\n" + m[1].str() + "\n");
  twice.insert(at + 1, m[1].str() + "\n");  // the same record line again
  CHECK_THAT(run(s, twice, none.cert).message, Catch::Contains("recorded twice"));
}

TEST_CASE("every separator of the table is checked, by check and by audit", "[checker][hostile][separators]") {
  // Three stacked triangles above the window: V splits need separators.
  const Scene s = scene_from_text(
      "OFF\n9 3 0\n0 0 2\n4 0 2\n0 4 2\n0 0 4\n4 0 4\n4 4 4\n4 4 6\n0 4 6\n4 0 6\n3 0 1 2\n3 3 4 5\n3 6 7 8\n");
  const auto c = certified(s, Trim::V);
  REQUIRE(c.tree.find("\ns ") != std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(c.tree, m, std::regex("\ns ([0-9]+) ([0-9]+) ([0-9]+) (-?[0-9]+) (-?[0-9]+) (-?[0-9]+)\n")));
  const std::string swapped = "\ns " + m[1].str() + " " + m[3].str() + " " + m[2].str() + " " + m[4].str() + " " +
                              m[5].str() + " " + m[6].str() + "\n";
  const std::string bad = std::regex_replace(c.tree, std::regex(m[0].str()), swapped);
  REQUIRE(bad != c.tree);
  const auto v = run(s, bad, c.cert);
  CHECK_FALSE(v.verified);
  CHECK_THAT(v.message, Catch::Contains("does not separate"));
  std::istringstream in(bad);
  const auto r = audit_tree(s, check::read_tree_file(in, "tree"));
  REQUIRE_FALSE(r.issues.empty());
  bool named = false;
  for (const auto& i : r.issues) named = named || i.kind == "wrong-separator";
  CHECK(named);
  // The right tree audits CORRECT.
  std::istringstream good(c.tree);
  CHECK(audit_tree(s, check::read_tree_file(good, "tree")).issues.empty());
}

TEST_CASE("hostile certificates are REJECTED in bounded time: deep split trees, costly regions, binary data",
          "[checker][hostile][bounds]") {
  const Scene s = random_scene(2, 3);
  const auto c = certified(s, Trim::G);
  std::smatch m;
  REQUIRE(std::regex_search(c.cert, m, std::regex("\n(empty [0-9]+ [+-]) ([^\n]*)\n")));
  auto with_tree = [&](const std::string& tree) {
    return std::regex_replace(c.cert, std::regex("\n" + std::regex_replace(m[0].str().substr(1, m[0].length() - 2),
                                                                           std::regex(R"([.^$|()\[\]{}*+?\\])"),
                                                                           R"(\$&)") +
                                                 "\n"),
                              "\n" + m[1].str() + " " + tree + "\n");
  };
  SECTION("nested 200,000 deep: no stack overflow") {
    std::string deep;
    for (int k = 0; k < 200000; ++k) deep += "split 1 0 0 0 0 0 ";
    for (int k = 0; k <= 200000; ++k) deep += "leaf ";
    const auto v = run(s, c.tree, with_tree(deep));
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains("longer than") || Catch::Contains("nested deeper"));
  }
  SECTION("nested 40 deep") {
    std::string deep;
    for (int k = 0; k < 40; ++k) deep += "split 1 " + std::to_string(k) + " 0 0 0 0 ";
    for (int k = 0; k <= 40; ++k) deep += "leaf ";
    CHECK_THAT(run(s, c.tree, with_tree(deep)).message, Catch::Contains("nested deeper than 32"));
  }
  SECTION("a chain of 30 splits, each region larger: the work budget stops it") {
    std::string chain;
    for (int k = 0; k < 30; ++k)
      chain += "split " + std::to_string(k + 1) + " " + std::to_string(k * k + 2) + " " + std::to_string(3 * k + 5) +
               " -" + std::to_string(k + 7) + " " + std::to_string(11 - k) + " 1 leaf ";
    chain += "leaf";
    const auto v = run(s, c.tree, with_tree(chain));
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains("more work than its size allows") || Catch::Contains("wrong sign") ||
                              Catch::Contains("not pointed"));
    CHECK(v.seconds < 60);  // a bound for a hostile case, not a benchmark
  }
  SECTION("NUL bytes and endless lines as the tree or the certificate") {
    const std::string zeros(1 << 20, '\0'), endless((1 << 22) + 10, 'x');
    CHECK_THAT(run(s, zeros, c.cert).message, Catch::Contains("NUL byte"));
    CHECK_THAT(run(s, c.tree, zeros).message, Catch::Contains("NUL byte"));
    CHECK_THAT(run(s, endless, c.cert).message, Catch::Contains("longer than"));
    CHECK_THAT(run(s, c.tree, "PSPCERT 1.0\n" + endless).message, Catch::Contains("longer than"));
  }
}

TEST_CASE("the campaign's oracle: meanings differ exactly when the claims differ", "[checker][campaign]") {
  const Scene s = random_scene(2, 1);
  const auto c = certified(s, Trim::None);
  const auto m = fuzz::tree_meaning(c.tree);
  REQUIRE(m);
  // Comments, blank lines and node order mean nothing.
  auto l = lines_of(c.tree);
  std::swap(l[6], l[7]);
  l.insert(l.begin() + 3, "# a comment");
  CHECK(fuzz::tree_meaning(joined(l)) == m);
  // A flipped label does.
  const std::string flipped = std::regex_replace(c.tree, std::regex(":\\+"), ":-", std::regex_constants::format_first_only);
  REQUIRE(flipped != c.tree);
  CHECK(fuzz::tree_meaning(flipped) != m);
  CHECK_FALSE(fuzz::tree_meaning("PSPTREE 1.0\n"));
}

TEST_CASE("a bounded campaign of mutations fools the checker never", "[checker][campaign]") {
  fuzz::AttackOptions o;
  o.max_mutations = 3000;
  o.seconds = 60;
  o.size = 2;
  o.per_tree = 150;
  o.per_tree_seconds = 5;
  o.families = {"spec", "mesh", "collinear", "duplicate"};
  const auto r = fuzz::run_attack(o, nullptr);
  std::ostringstream text;
  fuzz::print_report(text, r);
  INFO(text.str());
  CHECK(r.failures == 0);
  CHECK(r.mutations > 1000);
  CHECK(r.rejected > r.mutations / 2);  // most mutations change a claim
  CHECK(r.by_operator.size() >= 12);
}

TEST_CASE("single-byte flips of a CG tree: whatever is VERIFIED means the original tree", "[checker][hostile]") {
  // Issue 10 found 4 of 300 such flips VERIFIED (shared subtrees, orphans).
  const Scene s = random_scene(3, 2);
  const auto c = certified(s, Trim::CG);
  const auto meaning = fuzz::tree_meaning(c.tree);
  REQUIRE(meaning);
  SplitMix64 g(300);
  long verified = 0, rejected = 0;
  for (int k = 0; k < 1000; ++k) {
    std::string t = c.tree;
    const auto at = static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(t.size()) - 1));
    const char pool[] = "0123456789 \n-+:enu#li";
    const char was = t[at];
    t[at] = pool[g.uniform(0, static_cast<std::int64_t>(sizeof pool) - 2)];
    if (t[at] == was) continue;
    const auto v = run(s, t, c.cert);
    if (!v.verified) {
      ++rejected;
      continue;
    }
    ++verified;
    INFO("flip at byte " << at << ": " << v.message);
    CHECK(fuzz::tree_meaning(t) == meaning);
  }
  CHECK(rejected > 800);
}

TEST_CASE("a renamed trim can be a right tree: the oracle compares with the solver's tree of that trim",
          "[checker][campaign]") {
  // Found by psp-attack: a byte flip turned "trim CG" into "trim C". With no
  // empty leaf, the CG tree is also the C tree, so VERIFIED is right.
  const std::string dir = "hostile/renamed_trim/";
  const Scene s = read_scene(data_path(dir + "scene.off"));
  const std::string tree = slurp(data_path(dir + "tree.psptree"));
  REQUIRE(fuzz::trim_named(tree) == "C");
  CHECK(run(s, tree, slurp(data_path(dir + "certificate.pspcert"))).verified);
  const auto c = fuzz::certified_tree(s, default_window(s), Trim::C);
  REQUIRE(c.ok);
  CHECK(fuzz::tree_meaning(tree) == fuzz::tree_meaning(c.tree));
}

TEST_CASE("a window changed in both files can be a right tree: the oracle asks the solver for that window",
          "[checker][campaign]") {
  // Found by psp-attack: both files' x0 moved from 0 to -1 for a scene of
  // coordinates near 2^-40; the tree for that window is the same shape, and
  // the checker proves it for the window the files state.
  const std::string dir = "hostile/other_window/";
  const Scene s = read_scene(data_path(dir + "scene.off"));
  const std::string tree = slurp(data_path(dir + "tree.psptree"));
  CHECK(run(s, tree, slurp(data_path(dir + "certificate.pspcert"))).verified);
  std::istringstream in(tree);
  const auto f = check::read_tree_file(in, "tree");
  CHECK(to_string(*f.window) != to_string(default_window(s)));
  const auto c = fuzz::certified_tree(s, *f.window, Trim::CG);
  REQUIRE(c.ok);
  CHECK(fuzz::tree_meaning(tree) == fuzz::tree_meaning(c.tree));
}

namespace {

// Line 2 of the files psp writes names the producer (docs/tree-format.md);
// `line` replaces it, or removes it when empty (the files of older versions).
std::string with_producer(const std::string& text, const std::string& line) {
  auto l = lines_of(text);
  REQUIRE(l.size() > 2);
  REQUIRE(l[1] == std::string("# producer: psp ") + kVersion);
  if (line.empty()) l.erase(l.begin() + 1);
  else l[1] = line;
  return joined(l);
}

// Verdicts compared across files whose line numbers differ by one.
std::string unnumbered(const std::string& message) {
  return std::regex_replace(message, std::regex(":[0-9]+:"), ":N:");
}

// Small claims that change the tree or a fact, most of which the checker
// rejects: a leaf's emptiness flipped, a split's line moved, a number of a
// cut or side fact raised by one.
std::vector<std::pair<std::string, std::string>> mutations(const fuzz::CertifiedTree& c, SplitMix64& g, int count) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto tree = lines_of(c.tree), cert = lines_of(c.cert);
  for (int k = 0; k < count; ++k) {
    auto t = tree, f = cert;
    if (k % 2 == 0) {
      auto& l = t[static_cast<size_t>(g.uniform(2, static_cast<std::int64_t>(t.size()) - 1))];
      if (l.rfind("l ", 0) == 0 && l.find(" e ") != std::string::npos) l.replace(l.find(" e "), 3, " n ");
      else if (l.rfind("l ", 0) == 0 && l.find(" n ") != std::string::npos) l.replace(l.find(" n "), 3, " e ");
      else if (l.rfind("i ", 0) == 0) {
        std::istringstream w(l);
        std::string i, id, split, pos, neg;
        w >> i >> id >> split >> pos >> neg;
        l = "i " + id + " " + std::to_string(std::stol(split) == 0 ? 1 : 0) + " " + pos + " " + neg;
      } else {
        continue;
      }
    } else {
      auto& l = f[static_cast<size_t>(g.uniform(2, static_cast<std::int64_t>(f.size()) - 1))];
      if (l.rfind("cut ", 0) != 0 && l.rfind("side ", 0) != 0) continue;
      l = std::regex_replace(l, std::regex(" ([0-9]+)$"), " 1$1");
    }
    out.emplace_back(joined(t), joined(f));
  }
  return out;
}

}  // namespace

TEST_CASE("the producer line means nothing: missing, garbage or another version never changes a verdict",
          "[checker][hostile][version]") {
  // Old files have no producer line; a hostile one can hold anything after
  // '#'. The checker must give every variant the verdict of the file without
  // it -- so no producer line can turn REJECTED into VERIFIED.
  const std::vector<std::string> variants = {
      "",                                               // missing: a file of an older psp
      "# producer: psp 0.0.1",                          // another version
      "# producer: psp 99.1.2-rc1 \x01\xff\xfe garbage",  // garbage bytes
      "#",
      "# producer: psp " + std::string(100000, '9'),    // long
      "# producer: psp 1.2.3\r",
      "   # producer: psp " + std::string(kVersion) + " # VERIFIED",
  };
  SplitMix64 g(11);
  long rejected = 0, checks = 0;
  const Scene s = random_scene(2, 1);
  for (const Trim m : {Trim::None, Trim::CG, Trim::CGV}) {
    CAPTURE(to_string(m));
    const auto c = certified(s, m);
    auto cases = mutations(c, g, 24);
    cases.emplace_back(c.tree, c.cert);  // and the right files: VERIFIED with every variant
    for (size_t k = 0; k < cases.size(); ++k) {
      const auto& [tree, cert] = cases[k];
      const auto base = run(s, tree, cert);
      if (k + 1 < cases.size()) {
        if (base.verified) continue;  // a mutation that kept the meaning (a leading 0, ...)
        ++rejected;
      } else {
        REQUIRE(base.verified);
      }
      for (size_t v = 0; v < variants.size(); ++v) {
        CAPTURE(k, v);
        // In the tree, in the certificate, or in both, by turns.
        const int where = static_cast<int>((k + v) % 3);
        const std::string t = where != 1 ? with_producer(tree, variants[v]) : tree;
        const std::string f = where != 0 ? with_producer(cert, variants[v]) : cert;
        const auto x = run(s, t, f);
        ++checks;
        CHECK(x.verified == base.verified);
        CHECK(x.malformed == base.malformed);
        CHECK(unnumbered(x.message) == unnumbered(base.message));
      }
    }
  }
  CHECK(rejected >= 20);
  INFO(checks << " checks");
  // A version that is not a comment is not in the format: never VERIFIED.
  const auto c = certified(s, Trim::CG);
  for (const std::string& line : std::vector<std::string>{std::string("producer: psp ") + kVersion, std::string("version ") + kVersion, kVersion}) {
    CAPTURE(line);
    const auto t = run(s, with_producer(c.tree, line), c.cert);
    CHECK_FALSE(t.verified);
    CHECK(t.malformed);
    const auto f = run(s, c.tree, with_producer(c.cert, line));
    CHECK_FALSE(f.verified);
    CHECK(f.malformed);
  }
}
