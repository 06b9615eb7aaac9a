// The tables of concepts (issue 11): each row is usable the way the command
// line uses it, and the rows that name files name files that exist.
#include "support.hpp"

#include "exact/core/source.hpp"
#include "exact/core/trims.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tools/theorems.hpp"
#include "fuzz/families.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>

using namespace psp;

TEST_CASE("tables: every trim's name and option parse back to it, and names are distinct", "[tables]") {
  std::set<std::string> seen;
  for (const auto& t : kTrims) {
    CHECK(parse_trim(t.name) == t.trim);
    CHECK(parse_trim(t.option) == t.trim);
    CHECK(to_string(t.trim) == t.name);
    CHECK(&trim_info(t.trim) == &t);
    CHECK(seen.insert(t.name).second);
    CHECK(std::string(t.summary).size() > 10);
  }
  CHECK_THROWS_AS(parse_trim("cgg"), std::invalid_argument);
  CHECK(trim_options_list() == "none, c, g, cg, v or cgv");
}

TEST_CASE("tables: every arithmetic mode parses back, and only double is inexact", "[tables]") {
  for (const auto& a : kArithModes) {
    CHECK(parse_arith(a.name) == a.mode);
    CHECK(to_string(a.mode) == a.name);
    CHECK(a.exact == (a.mode != ArithMode::Double));
  }
  CHECK_THROWS_AS(parse_arith("float"), std::invalid_argument);
}

TEST_CASE("tables: every fuzz family makes a valid scene of its own name", "[tables]") {
  REQUIRE(fuzz::families().size() == fuzz::family_names().size());
  for (const auto& f : fuzz::families()) {
    const fuzz::FuzzScene s = fuzz::make_scene(f.name, 3, 3);
    CHECK(s.family == f.name);
    for (const auto& p : s.scene.polygons) CHECK_FALSE(polygon_defect(p).has_value());
  }
  CHECK_THROWS_AS(fuzz::make_scene("nope", 1), std::invalid_argument);
}

// A family's window is the build's source: one of no area makes the exact
// build throw, which the fuzzer reports as a bug of the build. The city's
// first face alone is a vertical wall (flat in x or y), which did this;
// seed 2924558509273922561 is the libFuzzer input that found it.
TEST_CASE("tables: every fuzz family's window is a valid source at every small size", "[tables][fuzz]") {
  std::vector<std::uint64_t> seeds = {2924558509273922561ull};
  for (std::uint64_t s = 1; s <= 40; ++s) seeds.push_back(s);
  for (const auto& f : fuzz::families())
    for (int size = 1; size <= 4; ++size)
      for (const std::uint64_t seed : seeds) {
        const fuzz::FuzzScene s = fuzz::make_scene(f.name, seed, size);
        INFO(f.name << " seed " << seed << " size " << size);
        CHECK_NOTHROW(source_of(s.window));
      }
}

TEST_CASE("tables: every theorem runs through its row and names a proof note that exists", "[tables]") {
  std::set<std::string> names;
  for (const auto& t : theorems()) {
    CHECK(names.insert(t.name).second);
    CHECK(t.run != nullptr);
    // "a.md, b.md": each file exists in proofs-notes/.
    std::stringstream notes(t.note);
    std::string note;
    while (std::getline(notes, note, ',')) {
      note.erase(0, note.find_first_not_of(' '));
      INFO(note);
      std::ifstream in(std::string(PSP_SOURCE_DIR) + "/" + note);
      CHECK(in.good());
    }
  }
  CHECK_THROWS_AS(run_theorem("no-such-theorem", {}), std::invalid_argument);
}
