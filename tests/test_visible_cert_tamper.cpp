// Tampered visible certificates (issue 12): every edit that changes what a
// certificate proves is REJECTED by `psp check --visible`, each for its own
// reason (the message names it); malformed, truncated and oversized files
// are rejected as malformed; and the checker's work stays within its budget.
#include "visible_cert_support.hpp"
#include "support.hpp"

#include "exact/core/random_scene.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>

using namespace psp;
using namespace psp::test;

namespace {

// Two walls at depths 5 and 11/2 overlapping by 1/2: together they hide the
// square (face 2), neither alone does, so the trees split and both block.
Certified walls() {
  Scene s;
  s.polygons = {quad(-100, -100, 5, 100, 5), quad(Rat(9, 2), -100, 100, 100, Rat(11, 2)), quad(1, 1, 9, 9, 10)};
  Certified c = certify(s, source_of(parse_window("0,0,10,10,0")), {2});
  REQUIRE_FALSE(c.answer.visible);
  return c;
}

// Rejected (not malformed unless said), with `reason` in the message.
void rejected(const VisibleCertificateFiles& f, const std::string& reason, bool malformed = false) {
  const check::Verdict v = check_files(f);
  INFO(v.message);
  CHECK_FALSE(v.verified);
  CHECK(v.malformed == malformed);
  CHECK(v.message.find(reason) != std::string::npos);
  CHECK(v.answer.empty());
}

// The certificate with line `i` replaced by `line`.
VisibleCertificateFiles with_line(VisibleCertificateFiles f, long i, const std::string& line) {
  auto l = lines_of(f.certificate);
  REQUIRE(i >= 0);
  l[static_cast<size_t>(i)] = line;
  f.certificate = text_of(l);
  return f;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("visible certificate: the walls' certificate verifies, with splits and both walls blocking",
          "[visible-cert][tamper]") {
  const Certified c = walls();
  const check::Verdict v = check_files(c.files);
  INFO(v.message);
  REQUIRE(v.verified);
  CHECK(v.answer == "HIDDEN");
  CHECK(v.facts.at("split") > 0);
  CHECK(c.files.certificate.find("blocked 0 ") != std::string::npos);
  CHECK(c.files.certificate.find("blocked 1 ") != std::string::npos);
}

TEST_CASE("visible certificate: tampered side, leaf, occluder and separator facts are rejected",
          "[visible-cert][tamper]") {
  const Certified c = walls();
  const auto lines = lines_of(c.files.certificate);
  const long b = find_line(lines, "blocked ");
  auto w = words(lines[static_cast<size_t>(b)]);

  SECTION("a flipped sign: the edges' side") {
    w[2] = w[2] == "+" ? "-" : "+";
    rejected(with_line(c.files, b, joined(w)), "edge 0: the multipliers do not sum");
  }
  SECTION("a negative multiplier in a side fact") {
    auto s = words(lines[static_cast<size_t>(b + 1)]);
    s[5] = "-" + s[5];
    rejected(with_line(c.files, b + 1, joined(s)), "multiplier is negative");
  }
  SECTION("a dropped multiplier in a side fact") {
    auto s = words(lines[static_cast<size_t>(b + 1)]);
    s[5] = "0";
    rejected(with_line(c.files, b + 1, joined(s)), "do not sum");
  }
  SECTION("a side fact missing") {
    auto l = lines;
    l.erase(l.begin() + b + 2);
    auto f = c.files;
    f.certificate = text_of(l);
    rejected(f, "expected 'side 1'");
  }
  SECTION("the separator's side missing") {
    const long before = find_line(lines, "before ", static_cast<size_t>(b));
    rejected(with_line(c.files, before, "before 1 0"), "the separator's side: the multipliers do not sum");
  }
  SECTION("another polygon named") {
    w[1] = w[1] == "0" ? "1" : "0";
    rejected(with_line(c.files, b, joined(w)), "blocked by polygon " + w[1]);
  }
  SECTION("the tree's own face named") {
    w[1] = "2";
    rejected(with_line(c.files, b, joined(w)), "blocked by polygon 2: it is the tree's own face");
  }
  SECTION("a polygon that does not exist") {
    w[1] = "3";
    rejected(with_line(c.files, b, joined(w)), "out of range");
  }
  SECTION("a wrong separator: the plane moved past the target") {
    w[6] = "100";
    rejected(with_line(c.files, b, joined(w)), "the separator: the target face reaches below the plane");
  }
  SECTION("a wrong separator: the plane under the occluder") {
    w[6] = "4";
    rejected(with_line(c.files, b, joined(w)), "the separator: the occluder reaches above the plane");
  }
  SECTION("a wrong separator: the normal reversed (the target first)") {
    for (size_t k = 3; k < 6; ++k) w[k] = w[k] == "0" ? "0" : "-" + w[k];
    w[6] = "-" + w[6];
    rejected(with_line(c.files, b, joined(w)), "the separator: the target face reaches below the plane");
  }
  SECTION("a zero split") {
    const long s = find_line(lines, "split ");
    REQUIRE(s >= 0);
    rejected(with_line(c.files, s, "split 0 0 0 0 0 0"), "the zero vector is no hyperplane");
  }
  SECTION("a leaf removed (the last of the first tree)") {
    const long next = find_line(lines, "tree 2 -");
    long leaf = next - 1;
    while (leaf > 0 && lines[static_cast<size_t>(leaf)].rfind("blocked", 0) != 0 &&
           lines[static_cast<size_t>(leaf)].rfind("empty", 0) != 0)
      --leaf;
    auto l = lines;
    l.erase(l.begin() + leaf, l.begin() + next);
    auto f = c.files;
    f.certificate = text_of(l);
    rejected(f, "expected a node: 'split', 'blocked', 'empty' or 'infeasible', found 'tree'");
  }
  SECTION("a tree removed") {
    const long next = find_line(lines, "tree 2 -");
    auto l = lines;
    l.erase(l.begin() + next, l.end() - 1);
    auto f = c.files;
    f.certificate = text_of(l);
    rejected(f, "expected 'tree 2 -'");
  }
}

TEST_CASE("visible certificate: a tampered infeasible root is rejected", "[visible-cert][tamper]") {
  const Certified c = walls();
  const auto lines = lines_of(c.files.certificate);
  const long i = find_line(lines, "infeasible ");
  REQUIRE(i >= 0);
  auto w = words(lines[static_cast<size_t>(i)]);
  SECTION("a multiplier changed") {
    w[3] = w[3] + "1";
    rejected(with_line(c.files, i, joined(w)), "infeasible: the multipliers do not sum to zero");
  }
  SECTION("every multiplier zero") {
    for (size_t k = 3; k < w.size(); k += 2) w[k] = "0";
    rejected(with_line(c.files, i, joined(w)), "infeasible: every multiplier is zero");
  }
}

TEST_CASE("visible certificate: an empty leaf with a flipped sign is rejected", "[visible-cert][tamper]") {
  // The first random scene behind the square whose certificate has an empty leaf.
  const Window win = parse_window("28,28,36,36,-16");
  for (int n = 2; n <= 6; ++n)
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      Scene s = random_scene(n, seed, 64);
      s.polygons.push_back(quad(26, 26, 38, 38, -12));
      for (int f = 0; f < static_cast<int>(s.polygons.size()); ++f) {
        const Certified c = certify(s, source_of(win), {f});
        const auto lines = lines_of(c.files.certificate);
        const long e = find_line(lines, "empty ");
        if (c.answer.visible || e < 0) continue;
        REQUIRE(check_files(c.files).verified);
        auto w = words(lines[static_cast<size_t>(e)]);
        const size_t sign = 2 + std::stoul(w[1]);
        w[sign] = w[sign] == "+" ? "-" : "+";
        rejected(with_line(c.files, e, joined(w)), "side of the wrong sign");
        return;
      }
    }
  FAIL("no certificate with an empty leaf");
}

TEST_CASE("visible certificate: the answer, the query and the witness must agree", "[visible-cert][tamper]") {
  const Certified c = walls();
  SECTION("the answer changed in the query only") {
    auto f = c.files;
    f.query = replaced(f.query, "answer HIDDEN", "answer VISIBLE");
    rejected(f, "the certificate proves HIDDEN, the query says VISIBLE");
  }
  SECTION("the answer changed to VISIBLE in both") {
    auto f = c.files;
    f.query = replaced(f.query, "answer HIDDEN", "answer VISIBLE");
    f.certificate = replaced(f.certificate, "answer HIDDEN", "answer VISIBLE");
    rejected(f, "expected 'witness");
  }
  SECTION("the source or the target changed in the certificate") {
    auto f = c.files;
    f.certificate = replaced(f.certificate, "source 0,0,0;", "source 1,0,0;");
    rejected(f, "the certificate's source is not the query's");
    f = c.files;
    f.certificate = replaced(f.certificate, "target 1 2", "target 1 1");
    rejected(f, "the certificate's target is not the query's");
  }
  // A witness through both walls, and others that miss the rules.
  auto f = c.files;
  f.query = replaced(f.query, "answer HIDDEN", "answer VISIBLE");
  std::string head = f.certificate.substr(0, f.certificate.find("tree "));
  head = replaced(head, "answer HIDDEN", "answer VISIBLE");
  auto witness = [&](const std::string& w) {
    auto g = f;
    g.certificate = head + w + "\nend\n";
    return g;
  };
  SECTION("a witness that is blocked") {
    rejected(witness("witness 2 5 5 0 5 5 10"), "the segment p -> q meets polygon 0");
  }
  SECTION("a witness outside the source") {
    rejected(witness("witness 2 11 5 0 5 5 10"), "p is not strictly inside the source");
  }
  SECTION("a witness on the face's edge") {
    rejected(witness("witness 2 5 5 0 1 5 10"), "q is not strictly inside face 2");
  }
  SECTION("a witness to another face") { rejected(witness("witness 0 5 5 0 0 0 5"), "face 0 is not a target face"); }
  SECTION("a VISIBLE certificate changed to HIDDEN") {
    Scene s;
    s.polygons = {quad(-100, -100, 5, 100, 5), quad(1, 1, 9, 9, 10)};
    const Certified v = certify(s, source_of(parse_window("0,0,10,10,0")), {0});
    REQUIRE(v.answer.visible);
    REQUIRE(check_files(v.files).verified);
    auto g = v.files;
    g.query = replaced(g.query, "answer VISIBLE", "answer HIDDEN");
    g.certificate = replaced(g.certificate, "answer VISIBLE", "answer HIDDEN");
    rejected(g, "expected 'tree 0 +'");
  }
}

TEST_CASE("visible certificate: a scene changed after certifying is rejected", "[visible-cert][tamper]") {
  const Certified c = walls();
  SECTION("the first wall moved aside: it no longer blocks") {
    auto f = c.files;
    Scene s = parse_off(f.scene, "scene.off");
    for (auto& v : s.polygons[0].vertices) v.x += 300;
    f.scene = to_off(s);
    rejected(f, "blocked by polygon 0");
  }
  SECTION("a polygon fewer") {
    auto f = c.files;
    Scene s = parse_off(f.scene, "scene.off");
    s.polygons.erase(s.polygons.begin());
    f.scene = to_off(s);
    rejected(f, "out of range");
  }
}

TEST_CASE("visible certificate: truncated, oversized and malformed files", "[visible-cert][tamper]") {
  const Certified c = walls();
  const auto lines = lines_of(c.files.certificate);
  SECTION("truncated between lines") {
    auto f = c.files;
    f.certificate =
        text_of(std::vector<std::string>(lines.begin(), lines.begin() + static_cast<long>(lines.size() / 2)));
    rejected(f, "file ends inside", true);
  }
  SECTION("truncated in the middle of a line") {
    auto f = c.files;
    f.certificate = f.certificate.substr(0, f.certificate.find("side 1 ") + 9);
    const check::Verdict v = check_files(f);
    CHECK_FALSE(v.verified);
    CHECK(v.message.find("certificate.pspvcert:") != std::string::npos);
  }
  SECTION("no end") {
    auto f = c.files;
    f.certificate = text_of(std::vector<std::string>(lines.begin(), lines.end() - 1));
    rejected(f, "file ends; expected 'end'", true);
  }
  SECTION("text after the end") {
    auto f = c.files;
    f.certificate += "tree 2 +\n";
    rejected(f, "unexpected 'tree' after 'end'");
  }
  SECTION("a huge number") {
    const long s = find_line(lines, "side 0 ");
    auto w = words(lines[static_cast<size_t>(s)]);
    w[2] = std::string(20000, '7');
    rejected(with_line(c.files, s, joined(w)), "a number of 20000 characters", true);
  }
  SECTION("a huge coordinate of the source") {
    auto f = c.files;
    f.certificate = replaced(f.certificate, "source 0,", "source " + std::string(20000, '1') + "/" + std::string(20000, '3') + ",");
    rejected(f, "the source: a coordinate of more than 10000 characters", true);
  }
  SECTION("a huge count of terms") {
    const long s = find_line(lines, "side 0 ");
    auto w = words(lines[static_cast<size_t>(s)]);
    w[3] = "5000";
    rejected(with_line(c.files, s, joined(w)), "'5000' is out of range [0, 1000]");
  }
  SECTION("a huge count of target faces") {
    auto f = c.files;
    f.query = replaced(f.query, "target 1 2", "target 99999999999 2");
    rejected(f, "out of range", false);
  }
  SECTION("garbage and binary data") {
    auto f = c.files;
    f.certificate = "PSPVCERT 1.0\nsource x\n";
    rejected(f, "the source", true);
    f.certificate = std::string("PSPVCERT 1.0\n\0\0\0", 16);
    rejected(f, "NUL byte", true);
    f.certificate = "PSPCERT 1.0\n";
    rejected(f, "expected 'PSPVCERT'", true);
  }
}

TEST_CASE("visible certificate: an empty leaf that asks for too much work is rejected in bounded time",
          "[visible-cert][tamper]") {
  // 40 splits deep, then an empty leaf over all 48 constraints: C(48, 5)
  // candidate rays, more than the budget of a 3 KB file allows.
  const Certified c = walls();
  std::string head = c.files.certificate.substr(0, c.files.certificate.find("tree "));
  std::string body = "tree 2 +\n";
  SplitMix64 rng(5);
  for (int i = 0; i < 40; ++i) {
    body += "split";
    for (int k = 0; k < 6; ++k) body += " " + std::to_string(static_cast<long>(rng.uniform(1, 2001)) - 1001);
    body += "\n";
  }
  body += "empty 48";
  for (int t = 0; t < 48; ++t) body += " " + std::to_string(t);
  body += " + leaf\n";
  auto f = c.files;
  f.certificate = head + body + "end\n";
  const auto start = std::chrono::steady_clock::now();
  rejected(f, "more work than its size allows");
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 60);
}

TEST_CASE("visible certificate: a directory with a file missing is malformed", "[visible-cert][tamper]") {
  const check::Verdict v = check::check_visible_dir("/nonexistent/psp-visible-cert");
  CHECK_FALSE(v.verified);
  CHECK(v.malformed);
  CHECK(v.message.find("cannot open the scene") != std::string::npos);
}

TEST_CASE("visible certificate: random edits never crash the checker nor prove a wrong answer",
          "[visible-cert][tamper]") {
  // The walls' face is HIDDEN: a VERIFIED edit may only prove HIDDEN again.
  const Certified c = walls();
  const auto lines = lines_of(c.files.certificate);
  SplitMix64 rng(11);
  const std::vector<std::string> tokens = {"0", "1", "-1", "2", "+", "-", "1000", "99999999999999999999", "1/2",
                                           "split", "blocked", "empty", "infeasible", "leaf", "side", "before",
                                           "tree", "end", "zero", "x", ""};
  long verified = 0;
  for (int trial = 0; trial < 600; ++trial) {
    auto l = lines;
    const size_t at = static_cast<size_t>(rng.uniform(0, static_cast<std::int64_t>(l.size()) - 1));
    switch (rng.uniform(0, 3)) {
      case 0: {  // one token replaced
        auto w = words(l[at]);
        if (w.empty()) continue;
        w[static_cast<size_t>(rng.uniform(0, static_cast<std::int64_t>(w.size()) - 1))] =
            tokens[static_cast<size_t>(rng.uniform(0, static_cast<std::int64_t>(tokens.size()) - 1))];
        l[at] = joined(w);
        break;
      }
      case 1:  // a line deleted
        l.erase(l.begin() + static_cast<long>(at));
        break;
      case 2:  // a line repeated
        l.insert(l.begin() + static_cast<long>(at), l[at]);
        break;
      default:  // two lines swapped
        std::swap(l[at], l[static_cast<size_t>(rng.uniform(0, static_cast<std::int64_t>(l.size()) - 1))]);
    }
    auto f = c.files;
    f.certificate = text_of(l);
    const check::Verdict v = check_files(f);
    INFO(f.certificate << v.message);
    CHECK_FALSE(v.internal_error);
    CHECK_FALSE(v.limit_exceeded);
    if (v.verified) {
      CHECK(v.answer == "HIDDEN");
      ++verified;
    }
  }
  CHECK(verified < 300);  // most edits break the proof
}
