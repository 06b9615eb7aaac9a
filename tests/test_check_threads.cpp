// `psp check --threads N` (issue 13, item 5): the facts' arithmetic runs on
// N threads, resolved in the certificate's order (checker/fact_pool.hpp),
// so the verdict, its message, the work and every count are those of one
// thread -- on valid certificates and on tampered ones, whichever fact
// fails first (proofs-notes/certificates.md, "Checking in parallel").
#include "checker/checker.hpp"
#include "checker/lines.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/window.hpp"
#include "fuzz/certified.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

using namespace psp;
using namespace psp::test;

namespace {

check::Verdict run(const Scene& s, const std::string& tree, const std::string& cert, int threads) {
  std::istringstream t(tree), k(cert);
  return check::check(s, t, "tree", &k, "cert", 0, threads);
}

// The verdict for 2 and 3 threads is the one for 1 (times aside).
check::Verdict same_for_all_threads(const Scene& s, const std::string& tree, const std::string& cert) {
  const check::Verdict one = run(s, tree, cert, 1);
  CHECK(one.threads == 1);
  for (const int n : {2, 3}) {
    const check::Verdict v = run(s, tree, cert, n);
    CAPTURE(n, one.message);
    CHECK(v.threads == n);
    CHECK(v.verified == one.verified);
    CHECK(v.malformed == one.malformed);
    CHECK(v.limit_exceeded == one.limit_exceeded);
    CHECK(v.internal_error == one.internal_error);
    CHECK(v.message == one.message);
    if (one.verified) {
      CHECK(v.facts == one.facts);
      CHECK(v.work == one.work);
      CHECK(v.nodes == one.nodes);
      CHECK(v.certified_empty_leaves == one.certified_empty_leaves);
      CHECK(v.degenerate_incidences == one.degenerate_incidences);
    }
  }
  return one;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
std::string text_of(const std::vector<std::string>& l) {
  std::string s;
  for (const auto& x : l) s += x + "\n";
  return s;
}
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}
std::string joined(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
  return s;
}
long find_line(const std::vector<std::string>& l, const std::regex& r, size_t from = 0) {
  for (size_t i = from; i < l.size(); ++i)
    if (std::regex_search(l[i], r)) return static_cast<long>(i);
  return -1;
}

fuzz::CertifiedTree certified(const Scene& s, Trim m) {
  auto c = fuzz::certified_tree(s, default_window(s), m);
  REQUIRE(c.ok);
  return c;
}

}  // namespace

TEST_CASE("check --threads: valid certificates verify with the same report for 1, 2 and 3 threads",
          "[checker][threads][cert]") {
  for (const int n : {3, 5})
    for (const Trim m : {Trim::None, Trim::CG, Trim::CGV}) {
      const Scene s = random_scene(n, 2);
      const auto c = fuzz::certified_tree(s, default_window(s), m);
      if (!c.ok) continue;  // V needs separable polygons
      CAPTURE(n, to_string(m));
      const check::Verdict v = same_for_all_threads(s, c.tree, c.cert);
      INFO(v.message);
      CHECK(v.verified);
    }
}

TEST_CASE("check --threads: a tampered certificate gets the serial message, the first failing fact's",
          "[checker][threads][tamper]") {
  const Scene s = random_scene(5, 1);
  const auto c = certified(s, Trim::CG);
  auto l = lines_of(c.cert);
  auto rejected_alike = [&](const std::vector<std::string>& edited, const std::string& says) {
    const check::Verdict v = same_for_all_threads(s, c.tree, text_of(edited));
    INFO(v.message);
    CHECK_FALSE(v.verified);
    CHECK_THAT(v.message, Catch::Contains(says));
  };
  const std::regex side("^side [0-9]+ [+-] [0-9]+ ([2-9]|[1-9][0-9]+) "), cut("^cut "), empty("^empty [0-9]+ [+-]");
  const long a = find_line(l, side), b = find_line(l, side, static_cast<size_t>(a) + 500);
  REQUIRE(a >= 0);
  REQUIRE(b > a);
  auto dropped_multiplier = [](std::string line) {
    auto w = words(line);
    w[4] = std::to_string(std::stoi(w[4]) - 1);
    w.resize(w.size() - 2);
    return joined(w);
  };
  SECTION("an early side fact and a later one broken: the early one is named") {
    auto e = l;
    e[static_cast<size_t>(a)] = dropped_multiplier(e[static_cast<size_t>(a)]);
    e[static_cast<size_t>(b)] = dropped_multiplier(e[static_cast<size_t>(b)]);
    rejected_alike(e, "cert:" + std::to_string(a + 1) + ": ");
    rejected_alike(e, "do not sum");
  }
  SECTION("a broken side fact, then a structural error later: the side fact is named") {
    auto e = l;
    e[static_cast<size_t>(a)] = dropped_multiplier(e[static_cast<size_t>(a)]);
    e.resize(static_cast<size_t>(b));  // the file ends early
    rejected_alike(e, "cert:" + std::to_string(a + 1) + ": ");
  }
  SECTION("a structural error right after a valid stretch: the structural message") {
    auto e = l;
    e.resize(static_cast<size_t>(b));
    rejected_alike(e, "ends");
  }
  SECTION("a cut witness moved out of its cell") {
    auto e = l;
    const long k = find_line(e, cut, static_cast<size_t>(a));
    REQUIRE(k >= 0);
    auto w = words(e[static_cast<size_t>(k)]);
    for (size_t i = 2; i < 8; ++i) w[i] = Int(-Int(w[i])).get_str();
    e[static_cast<size_t>(k)] = joined(w);
    rejected_alike(e, "not strictly inside");
  }
  SECTION("an emptiness fact with the wrong sign") {
    auto e = l;
    const long k = find_line(e, empty);
    REQUIRE(k >= 0);
    auto w = words(e[static_cast<size_t>(k)]);
    w[2] = w[2] == "+" ? "-" : "+";
    e[static_cast<size_t>(k)] = joined(w);
    rejected_alike(e, "wrong sign");
  }
}

TEST_CASE("check --threads: the work budget stops a costly region alike", "[checker][threads][tamper][bounds]") {
  const Scene s = random_scene(2, 3);
  const auto c = certified(s, Trim::G);
  auto l = lines_of(c.cert);
  const long k = find_line(l, std::regex("^empty [0-9]+ [+-] "));
  REQUIRE(k >= 0);
  auto w = words(l[static_cast<size_t>(k)]);
  std::string chain = w[0] + " " + w[1] + " " + w[2];
  for (int i = 0; i < 30; ++i)
    chain += " split " + std::to_string(i + 1) + " " + std::to_string(i * i + 2) + " " + std::to_string(3 * i + 5) +
             " -" + std::to_string(i + 7) + " " + std::to_string(11 - i) + " 1 leaf";
  l[static_cast<size_t>(k)] = chain + " leaf";
  const check::Verdict v = same_for_all_threads(s, c.tree, text_of(l));
  INFO(v.message);
  CHECK_FALSE(v.verified);
}

TEST_CASE("check --threads: random edits of certificates get the same verdict for 1, 2 and 3 threads",
          "[checker][threads][tamper]") {
  SplitMix64 rng(20261217);
  auto pick = [&](size_t n) { return static_cast<size_t>(rng.next() % n); };
  long verified = 0, edits = 0;
  for (const Trim m : {Trim::None, Trim::CG}) {
    const Scene s = random_scene(3, 3);
    const auto c = certified(s, m);
    const auto l = lines_of(c.cert);
    for (int i = 0; i < 30; ++i) {
      auto e = l;
      const size_t at = 3 + pick(e.size() - 4);
      switch (rng.next() % 4) {
        case 0: {  // a number changed
          auto w = words(e[at]);
          if (w.size() < 2) continue;
          const size_t t = 1 + pick(w.size() - 1);
          w[t] = w[t] == "0" ? "1" : w[t] == "+" ? "-" : "0";
          e[at] = joined(w);
          break;
        }
        case 1:
          e.erase(e.begin() + static_cast<long>(at));
          break;
        case 2:
          e.insert(e.begin() + static_cast<long>(at), e[at]);
          break;
        default:
          std::swap(e[at], e[3 + pick(e.size() - 4)]);
      }
      CAPTURE(to_string(m), i, at);
      verified += same_for_all_threads(s, c.tree, text_of(e)).verified;
      ++edits;
    }
  }
  CHECK(edits > 40);
  CHECK(verified < edits);
}

TEST_CASE("check: the certificate reader splits words as >> does, comments and blank lines skipped",
          "[checker][lines]") {
  SplitMix64 rng(7);
  const std::string alphabet = std::string("ab1-+/#") + ' ' + '\t' + '\v' + '\f' + '\r' + '\x85' + '\xa0';
  for (int i = 0; i < 2000; ++i) {
    std::string text;
    const int n = static_cast<int>(rng.next() % 40);
    for (int k = 0; k < n; ++k) text += rng.next() % 8 == 0 ? '\n' : alphabet[rng.next() % alphabet.size()];
    // The reference: each line's words before '#', by >>, empty lines skipped.
    std::vector<std::vector<std::string>> want;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::istringstream w(line.substr(0, line.find('#')));
      std::vector<std::string> words;
      for (std::string x; w >> x;) words.push_back(x);
      if (!words.empty()) want.push_back(words);
    }
    std::istringstream in(text);
    check::Lines reader(in, "text");
    std::vector<std::vector<std::string>> got;
    for (std::vector<std::string> tok; reader.next(tok);) got.push_back(tok);
    CAPTURE(text);
    CHECK(got == want);
  }
}
