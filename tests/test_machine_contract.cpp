// The machine contract's pieces (issue 11): the exit-code table, the JSON
// and XML writers that must stay valid whatever bytes they quote, JUnit
// counts, and scenes read from a stream (`-`).
#include "cli/args.hpp"
#include "cli/fuzz_report.hpp"
#include "cli/input.hpp"
#include "cli/junit.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/json_read.hpp"
#include "exact/core/json_write.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/utf8.hpp"
#include "exact/core/version.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

#include <regex>
#include <set>
#include <sstream>

using namespace psp;

namespace {

std::string random_bytes(SplitMix64& g, size_t n) {
  std::string s;
  for (size_t i = 0; i < n; ++i) {
    // Weighted towards the hard cases: controls, quotes, '<', '&', UTF-8 lead and tail bytes.
    static const char pool[] = "\x00\x01\x1f\x7f\"\\<>&'\n\r\t\xc2\xa9\xe2\x82\xac\xed\xa0\xf0\x9f\x98\x80\xf4\x90\xc0\xff\xef\xbf\xbe";
    s += g.uniform(0, 3) == 0 ? static_cast<char>(g.uniform(0, 255)) : pool[g.uniform(0, sizeof pool - 2)];
  }
  return s;
}

bool valid_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    if (static_cast<unsigned char>(s[i]) < 0x80) {
      ++i;
      continue;
    }
    const size_t n = utf8_length(s, i);
    if (!n) return false;
    i += n;
  }
  return true;
}

// RFC 8259's string grammar, strictly: no raw control character, only the
// escapes it defines.
bool json_string(const std::string& q) {
  if (q.size() < 2 || q.front() != '"' || q.back() != '"' || !valid_utf8(q)) return false;
  for (size_t i = 1; i + 1 < q.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(q[i]);
    if (c < 0x20 || c == '"') return false;
    if (c != '\\') continue;
    const char e = q[++i];
    if (e == 'u') {
      if (i + 4 >= q.size()) return false;
      for (int k = 1; k <= 4; ++k)
        if (!std::isxdigit(static_cast<unsigned char>(q[i + k]))) return false;
      i += 4;
    } else if (std::string("\"\\/bfnrt").find(e) == std::string::npos) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("the exit-code table is fixed and its rows distinct", "[contract]") {
  // Scripts and CI jobs depend on these numbers (docs/exit-codes.md).
  CHECK(kExitOk == 0);
  CHECK(kExitRejected == 1);
  CHECK(kExitUsage == 2);
  CHECK(kExitLimit == 3);
  CHECK(kExitInternal == 4);
  CHECK(std::set<int>{kExitOk, kExitRejected, kExitUsage, kExitLimit, kExitInternal}.size() == 5);
}

TEST_CASE("json_quote writes a valid JSON string for any bytes, and round-trips text", "[contract][json]") {
  SplitMix64 g(5);
  for (int k = 0; k < 3000; ++k) {
    const std::string s = random_bytes(g, static_cast<size_t>(g.uniform(0, 40)));
    const std::string q = json_quote(s);
    INFO(q);
    REQUIRE(json_string(q));
    // Valid UTF-8 keeps every character; ASCII comes back exactly.
    if (valid_utf8(s)) CHECK(q.find("\\ufffd") == std::string::npos);
    bool ascii = true;
    for (char c : s) ascii = ascii && static_cast<unsigned char>(c) < 0x80;
    if (ascii) CHECK(parse_json(q).text == s);
  }
  CHECK(json_quote("\xc3\xa9t\xc3\xa9") == "\"\xc3\xa9t\xc3\xa9\"");      // UTF-8 passes
  CHECK(json_quote("a\xff" "b") == "\"a\\ufffdb\"");                      // a stray byte does not
  CHECK(json_quote("\xed\xa0\x80") == "\"\\ufffd\\ufffd\\ufffd\"");       // nor a surrogate
  CHECK(json_quote("\xc0\x80") == "\"\\ufffd\\ufffd\"");                  // nor an overlong NUL
  CHECK(json_quote(std::string("\0\x7f", 2)) == "\"\\u0000\\u007f\"");
}

TEST_CASE("utf8_length accepts exactly RFC 3629's sequences", "[contract][json]") {
  CHECK(utf8_length("\xc2\xa9", 0) == 2);
  CHECK(utf8_length("\xe2\x82\xac", 0) == 3);
  CHECK(utf8_length("\xf0\x9f\x98\x80", 0) == 4);
  CHECK(utf8_length("\xf4\x8f\xbf\xbf", 0) == 4);  // U+10FFFF
  CHECK(utf8_length("\xf4\x90\x80\x80", 0) == 0);  // above U+10FFFF
  CHECK(utf8_length("\xe0\x9f\xbf", 0) == 0);      // overlong
  CHECK(utf8_length("\xed\xbf\xbf", 0) == 0);      // a surrogate
  CHECK(utf8_length("\xe2\x82", 0) == 0);          // cut short
  CHECK(utf8_length("\x80", 0) == 0);              // a tail byte alone
}

TEST_CASE("xml_escape leaves no markup and no character XML 1.0 forbids", "[contract][junit]") {
  SplitMix64 g(6);
  for (int k = 0; k < 3000; ++k) {
    const std::string x = cli::xml_escape(random_bytes(g, static_cast<size_t>(g.uniform(0, 40))));
    INFO(x);
    REQUIRE(valid_utf8(x));
    CHECK(x.find_first_of("<>\"'") == std::string::npos);
    CHECK(x.find("\xef\xbf\xbe") == std::string::npos);
    CHECK(x.find("\xef\xbf\xbf") == std::string::npos);
    bool controls = false;
    for (char c : x) controls = controls || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    CHECK_FALSE(controls);
    // Every '&' starts one of the entities we write.
    CHECK(std::regex_replace(x, std::regex("&(amp|lt|gt|quot|apos|#9|#10|#13);"), "").find('&') == std::string::npos);
  }
  CHECK(cli::xml_escape("a<b & \"c\"") == "a&lt;b &amp; &quot;c&quot;");
}

TEST_CASE("junit_xml counts cases and failures per suite and in total", "[contract][junit]") {
  std::vector<cli::JunitCase> cases(5);
  const char* suites[] = {"psp.fuzz.spec", "psp.fuzz.huge", "psp.fuzz.spec", "psp.fuzz.huge", "psp.fuzz.spec"};
  for (size_t i = 0; i < cases.size(); ++i) {
    cases[i].suite = suites[i];
    cases[i].name = "seed " + std::to_string(i) + " <&>";
    cases[i].seconds = 0.5;
  }
  cases[1].failed = true;
  cases[1].failure_type = "exact-build-failure";
  cases[1].failure_message = "the checker said \"REJECTED\" \x01";
  cases[4].failed = true;
  cases[2].system_out = "a finding";
  const std::string x = cli::junit_xml("psp fuzz", cases);
  INFO(x);
  CHECK(x.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"psp fuzz\" tests=\"5\" failures=\"2\"", 0) == 0);
  // Suites in first-seen order, each with its own counts.
  const auto spec = x.find("<testsuite name=\"psp.fuzz.spec\" tests=\"3\" failures=\"1\"");
  const auto huge = x.find("<testsuite name=\"psp.fuzz.huge\" tests=\"2\" failures=\"1\"");
  REQUIRE(spec != std::string::npos);
  REQUIRE(huge != std::string::npos);
  CHECK(spec < huge);
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = x.find(what); at != std::string::npos; at = x.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count("<testcase ") == 5);
  CHECK(count("<failure ") == 2);
  CHECK(count("<system-out>a finding</system-out>") == 1);
  CHECK(x.find("name=\"seed 0 &lt;&amp;&gt;\"") != std::string::npos);
  CHECK(x.find("message=\"the checker said &quot;REJECTED&quot; \xef\xbf\xbd\"") != std::string::npos);
  CHECK(cli::junit_xml("empty", {}).find("tests=\"0\" failures=\"0\"") != std::string::npos);
}

TEST_CASE("a scene read from a stream equals the file's, in either format", "[contract][stdin]") {
  const Scene r = random_scene(3, 7);
  const Window w = default_window(r);
  const std::string off = "# leading comment\n" + to_off(r, &w);
  std::istringstream in(off);
  const Scene s = read_scene(in, "stdin");
  CHECK(to_off(s, nullptr) == to_off(parse_off(off, "x.off"), nullptr));
  REQUIRE(s.window_hint);  // the psp-window comment is read as from a file
  CHECK(*s.window_hint == to_string(w));
  CHECK(s.source == "stdin");
  const std::string obj = "# a comment\no tri\nv 0 0 1\nv 4 0 1\nv 0 4 1\nf 1 2 3\n";
  std::istringstream oin(obj);
  CHECK(to_off(read_scene(oin, "stdin"), nullptr) == to_off(parse_obj(obj, "x.obj"), nullptr));
  // Errors name the stream like a file: stdin:LINE.
  for (const auto& [text, says] : std::vector<std::pair<std::string, std::string>>{
           {"", "stdin: empty file"},
           {"hello\n", "stdin:1: expected 'OFF'"},
           {"v 0 0 1\nv 1 0 zz\n", "stdin:2: z coordinate"},
           {"OFF\n3 1 0\n0 0 0\n1 0 0\n1 0 zz\n3 0 1 2\n", "stdin:5: z coordinate"}}) {
    std::istringstream bad(text);
    CHECK_THROWS_WITH(read_scene(bad, "stdin"), Catch::StartsWith(says));
  }
}

TEST_CASE("standard input can be named once per run", "[contract][stdin]") {
  CHECK_NOTHROW(cli::claim_stdin("audit", {{"the scene", "a.off"}, {"the tree", "t"}}));
  CHECK_NOTHROW(cli::claim_stdin("audit", {{"the scene", "-"}, {"the tree", "t"}}));
  CHECK_THROWS_AS(cli::claim_stdin("audit", {{"the scene", "-"}, {"the tree", "-"}}), cli::UsageError);
  CHECK_THROWS_WITH(cli::claim_stdin("query", {{"the scene", "x"}, {"the tree", "-"}, {"--batch", "-"}}),
                    Catch::Contains("the tree and --batch both name it"));
  CHECK(cli::input_name("-") == "stdin");
  CHECK(cli::input_name("a.off") == "a.off");
  CHECK_THROWS_AS(cli::InputFile("/nonexistent/t.psptree", "tree file"), InputError);
}

TEST_CASE("the fuzz reports agree: a failed scene is a <failure> and a bug, a finding is neither", "[contract][junit]") {
  cli::FuzzCampaign c;
  c.families = {"spec", "huge", "thin"};  // thin ran no scene: still in the summary
  c.out = "findings";
  const char* fam[] = {"spec", "huge", "spec", "huge"};
  for (int i = 0; i < 4; ++i) {
    cli::FuzzSceneRecord r;
    r.family = fam[i];
    r.seed = static_cast<std::uint64_t>(10 + i);
    c.stats[r.family].scenes++;
    if (i == 1) r.exact_failure = "the checker REJECTED the exact tree: <node 3>", r.reproducer = "findings/x.off";
    if (i == 2) r.float_differs = true, r.float_reproducer = "findings/y.off";
    c.scenes.push_back(r);
  }
  c.stats["huge"].exact_failures = 1;
  CHECK(c.bugs() == 1);
  const JsonValue s = parse_json(cli::fuzz_summary_json(c));
  CHECK(s["version"].as_string() == kVersion);
  CHECK(s["scenes"].as_int() == 4);
  CHECK(s["bugs"].as_int() == 1);
  CHECK(s["float_findings"].as_int() == 1);
  REQUIRE(s["families"].items.size() == 3);
  CHECK(s["families"].items[2]["scenes"].as_int() == 0);
  REQUIRE(s["exact_failures"].items.size() == 1);
  CHECK(s["exact_failures"].items[0]["seed"].as_int() == 11);
  CHECK(s["exact_failures"].items[0]["reproducer"].as_string() == "findings/x.off");
  const std::string x = cli::fuzz_junit(c);
  INFO(x);
  CHECK(x.find("<testsuites name=\"psp fuzz\" tests=\"4\" failures=\"1\"") != std::string::npos);
  CHECK(x.find("<testsuite name=\"psp.fuzz.huge\" tests=\"2\" failures=\"1\"") != std::string::npos);
  CHECK(x.find("<testcase classname=\"psp.fuzz.huge\" name=\"huge seed 11\"") != std::string::npos);
  CHECK(x.find("<failure type=\"exact-build-failure\" message=\"the checker REJECTED the exact tree: &lt;node 3&gt;\">") !=
        std::string::npos);
  CHECK(x.find("psp fuzz --replay findings/x.off") != std::string::npos);
  CHECK(x.find("<system-out>finding (not a failure)") != std::string::npos);
}
