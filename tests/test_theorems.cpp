// The theorem checker (issue 6): the kept counterexample to the paper's
// 1-skeleton lemma, and every claim run on a small budget with the verdict
// its proof note proves.
#include "support.hpp"

#include "checker/cone_check.hpp"
#include "exact/polyhedra/cone.hpp"
#include "exact/polyhedra/grassmann.hpp"
#include "exact/tools/theorems.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace psp;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kCounterexample = std::string(PSP_TEST_DATA) + "/skeleton_counterexample.pspcone";

// The cone of a cone file, built by the solver's double description.
Cone<Int> solver_cone(const std::string& text) {
  Cone<Int> c = whole_space<Int>();
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("f ", 0) != 0) continue;
    std::istringstream w(line.substr(2));
    long x[6];
    std::string sign;
    for (long& v : x) w >> v;
    w >> sign;
    Vec6<Int> h = hyperplane_normal(plucker_integer(Point3{x[0], x[1], x[2]}, Point3{x[3], x[4], x[5]}));
    if (sign == "-") h = negated(h);
    add_halfspace(c, h);
  }
  return c;
}

check::Verdict check_text(const std::string& text) {
  std::istringstream in(text);
  return check::check_cone(in, "cone");
}

}  // namespace

TEST_CASE("the kept cone refutes the 1-skeleton lemma", "[theorem][skeleton]") {
  const std::string text = read_all(kCounterexample);
  const check::Verdict v = check_text(text);
  INFO(v.message);
  REQUIRE(v.verified);
  CHECK(v.facts.at("rays") == 6);
  CHECK(v.facts.at("edges") == 15);
  // The solver agrees: its copy of the paper's test says the skeleton misses
  // the quadric, the complete test finds a real line.
  const Cone<Int> c = solver_cone(text);
  REQUIRE(c.ray_count() == 6);
  const SkeletonResult s = skeleton_meets_quadric(c);
  REQUIRE(s.applicable);
  CHECK_FALSE(s.meets);
  CHECK(decide_emptiness(c).verdict == Emptiness::NonEmpty);
}

TEST_CASE("the cone checker rejects a broken counterexample", "[theorem][skeleton][mutation]") {
  const std::string text = read_all(kCounterexample);
  auto replace_line = [&](const std::string& prefix, const std::function<std::string(std::string)>& f) {
    std::istringstream in(text);
    std::ostringstream out;
    std::string line;
    bool done = false;
    while (std::getline(in, line)) {
      if (!done && line.rfind(prefix, 0) == 0) line = f(line), done = true;
      out << line << '\n';
    }
    REQUIRE(done);
    return out.str();
  };
  // A facet turned around: the line is no longer inside.
  const auto flipped = check_text(replace_line("f ", [](std::string l) {
    l.back() = l.back() == '+' ? '-' : '+';
    return l;
  }));
  CHECK_FALSE(flipped.verified);
  CHECK_THAT(flipped.message, Catch::Contains("not strictly inside"));
  // The claimed line replaced by one outside.
  const auto outside = check_text(replace_line("inside ", [](std::string) { return "inside 0 0 0 0 0 1"; }));
  CHECK_FALSE(outside.verified);
  // Truncated.
  const auto cut = check_text(text.substr(0, text.find("inside ")));
  CHECK_FALSE(cut.verified);
  CHECK_THAT(cut.message, Catch::Contains("expected 'inside"));
}

TEST_CASE("every claim gives the verdict its note proves on a small budget", "[theorem]") {
  TheoremOptions o;
  o.scenes = 2;
  o.max_n = 3;
  o.lines = 60;
  o.trials = 40000;
  o.out = test::temporary_directory("psp-theorem");  // never the source tree
  for (const auto& info : theorems()) {
    CAPTURE(info.name);
    const TheoremResult r = run_theorem(info.name, o);
    std::string details;
    for (const auto& l : r.lines) details += l + "\n";
    INFO(details);
    REQUIRE(!r.lines.empty());
    if (info.expected_to_hold) {
      CHECK(r.holds);
    } else {
      // Seed 1 finds one within the budget; it must pass the checker.
      REQUIRE_FALSE(r.holds);
      CHECK(r.counterexample_verified);
    }
  }
  CHECK_THROWS_AS(run_theorem("no-such-claim", o), std::invalid_argument);
}

TEST_CASE("one cell of the untrimmed tree holds real lines that see different polygons", "[theorem][visibility]") {
  // SPEC §7's scene n = 2, seed 8 is the first the search meets.
  TheoremOptions o;
  o.max_n = 2;
  o.scenes = 1;
  o.seed = 1;
  o.out = test::temporary_directory("psp-theorem-cell");
  const TheoremResult r = run_theorem("visible-polygon-per-cell", o);
  REQUIRE_FALSE(r.holds);
  REQUIRE(r.counterexample_verified);
  const std::string lines_file = o.out + "/visible-polygon-per-cell.jsonl";
  CHECK(verify_cell_counterexample(r.counterexample, lines_file));
  // Mutations: the same line twice sees one polygon; a line moved to the
  // other side of an edge line is in another cell; a missing line.
  std::istringstream both(read_all(lines_file));
  std::string first, second;
  std::getline(both, first);
  std::getline(both, second);
  const auto write = [](const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
  };
  CHECK_FALSE(verify_cell_counterexample(r.counterexample, write(o.out + "/twice.jsonl", first + "\n" + first + "\n")));
  CHECK_FALSE(verify_cell_counterexample(r.counterexample, write(o.out + "/one.jsonl", first + "\n")));
  // Any other line (here vertical through the origin) is outside that cell
  // or misses the window.
  const std::string up = "{\"line\": [\"0\", \"0\", \"0\", \"0\", \"0\", \"1\"]}";
  CHECK_FALSE(verify_cell_counterexample(r.counterexample, write(o.out + "/other.jsonl", first + "\n" + up + "\n")));
}
