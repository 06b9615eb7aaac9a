// Certified HIDDEN answers where an occluder crosses a target face (issue 12;
// docs/visible-certificate-format.md, "Cut target faces"; format 1.1): the
// search cuts the face by the occluder's plane and searches each piece
// alone; the certificate records the cuts and each piece's trees, and the
// checker makes the pieces itself, refusing a dropped piece, a wrong plane,
// a wrong occluder, a plane that does not cut, swapped trees and nesting
// past its bounds. A certificate without cuts stays format 1.0.
#include "visible_cert_support.hpp"

#include "checker/pvs_check.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"
#include "exact/query/pvs.hpp"
#include "support.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

using namespace psp;
using namespace psp::test;

namespace {

// A wall in the plane x = a, over y in [y0, y1] and z in [5, 15].
Polygon wall_x(Rat a, Rat y0 = -1, Rat y1 = 11) {
  Polygon p;
  p.vertices = {{a, y0, 5}, {a, y1, 5}, {a, y1, 15}, {a, y0, 15}};
  return p;
}

// tests/data/crossing_target.off: a wall (1, x = 5) pierces the square (0,
// z = 10) seen from the window 20,0,30,10,0; a ledge (2, z = 8) hides the
// square's x > 5 part, the wall its x < 5 part.
Scene crossing() {
  Scene s;
  s.polygons = {quad(0, 0, 10, 10, 10), wall_x(5), quad(7, -5, 15, 15, 8)};
  return s;
}

// Two walls crossing the target and each other, seen from the corner
// window 20,20,30,30,0: A (1) in the plane x = 5, B (2) in y = 5, both over
// z in [4, 13]; every line from the window to the square (0, z = 10)
// crosses both planes inside the walls. Lines to the square's x < 5 part
// meet A first (below z = 10), those to its y < 5 part B, and a ledge (3,
// z = 8) hides the corner x, y > 5. The search cuts the face by A, and its
// piece x >= 5 (A behind it) by B: nested cuts.
Scene cross_walls() {
  Scene s;
  Polygon a, b;
  a.vertices = {{5, -30, 4}, {5, 40, 4}, {5, 40, 13}, {5, -30, 13}};
  b.vertices = {{-30, 5, 4}, {-30, 5, 13}, {40, 5, 13}, {40, 5, 4}};
  s.polygons = {quad(0, 0, 10, 10, 10), a, b, quad(7, 7, 15, 15, 8)};
  return s;
}

const Source& corner_window() {
  static const Source s = source_of(parse_window("20,20,30,30,0"));
  return s;
}

const Source& side_window() {
  static const Source s = source_of(parse_window("20,0,30,10,0"));
  return s;
}

Certified hidden(const Scene& s, const Source& src, const std::vector<int>& target = {0}) {
  Certified c = certify(s, src, target);
  REQUIRE_FALSE(c.answer.visible);
  REQUIRE(c.answer.uncertified == 0);
  return c;
}

void verified(const VisibleCertificateFiles& f) {
  const check::Verdict v = check_files(f);
  INFO(v.message);
  REQUIRE(v.verified);
  CHECK(v.answer == "HIDDEN");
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

VisibleCertificateFiles with_lines(VisibleCertificateFiles f, const std::vector<std::string>& lines) {
  f.certificate = text_of(lines);
  return f;
}

// The lines [begin, end) of the first leaf piece after the cut at line
// `cut`: its two trees, up to the next tree + or cut.
std::pair<size_t, size_t> first_piece(const std::vector<std::string>& l, size_t cut) {
  size_t b = cut + 1;
  while (l[b].rfind("cut ", 0) == 0) ++b;
  REQUIRE(l[b].rfind("tree ", 0) == 0);
  size_t e = b + 1;
  while (e < l.size() && !(l[e].rfind("cut ", 0) == 0 || (l[e].rfind("tree ", 0) == 0 && l[e].back() == '+') ||
                           l[e] == "end"))
    ++e;
  return {b, e};
}

}  // namespace

TEST_CASE("visible cuts: a wall piercing the target: HIDDEN, certified with one cut, verified", "[visible-cert][cuts]") {
  const Certified c = hidden(crossing(), side_window());
  CHECK(c.answer.stats.target_pieces == 1);
  const auto l = lines_of(c.files.certificate);
  CHECK(l[0] == "PSPVCERT 1.1");
  const long cut = find_line(l, "cut ");
  REQUIRE(cut >= 0);
  // The wall's plane x = 5, with the normal (-1, 0, 0): its first piece is x <= 5.
  CHECK(l[static_cast<size_t>(cut)] == "cut 0 1 -1 0 0 -5");
  verified(c.files);
  const check::Verdict v = check_files(c.files);
  CHECK(v.facts.at("cut") == 1);
  CHECK(v.facts.at("tree") == 4);
  CHECK(v.message.find("1 cuts by occluders' planes, 2 pieces") != std::string::npos);
  // The query file is format 1.0 as ever.
  CHECK(lines_of(c.files.query)[0] == "PSPQUERY 1.0");
}

TEST_CASE("visible cuts: several walls cut the pieces again; nested cuts verify", "[visible-cert][cuts]") {
  const Certified c = hidden(cross_walls(), corner_window());
  CHECK(c.answer.stats.target_pieces >= 2);
  CHECK(find_line(lines_of(c.files.certificate), "cut 0 1 ") >= 0);
  CHECK(find_line(lines_of(c.files.certificate), "cut 0 2 ") >= 0);
  const auto l = lines_of(c.files.certificate);
  // The pieces' depths, read as the checker reads them (pre-order).
  long cuts = 0, deepest = 0;
  std::vector<long> pending = {0};
  for (const auto& line : l)
    if (line.rfind("cut ", 0) == 0) {
      ++cuts;
      REQUIRE_FALSE(pending.empty());
      const long d = pending.back() + 1;
      pending.pop_back();
      pending.insert(pending.end(), {d, d});
      deepest = std::max(deepest, d);
    } else if (line.rfind("tree ", 0) == 0 && line.back() == '+') {
      REQUIRE_FALSE(pending.empty());
      pending.pop_back();
    }
  CHECK(pending.empty());
  CHECK(cuts == c.answer.stats.target_pieces);
  CHECK(deepest >= 2);  // a piece of a cut cut again
  verified(c.files);
  // With the skips off, the same: certified and verified.
  VisibleOptions o;
  o.shaft_culling = false;
  o.early_exit = false;
  o.emptiness_on_split = false;
  const Certified d = certify(cross_walls(), corner_window(), {0}, o);
  REQUIRE_FALSE(d.answer.visible);
  REQUIRE(d.answer.uncertified == 0);
  verified(d.files);
  // The two walls and the square as one object (faces that cross one
  // another): its answer, certified either way, verifies.
  const Certified all = certify(cross_walls(), corner_window(), {0, 1, 2});
  const check::Verdict v = check_files(all.files);
  INFO(v.message);
  CHECK(v.verified);
}

TEST_CASE("visible cuts: more cuts than the file's bound are rejected at the first cut past it", "[visible-cert][cuts][tamper]") {
  // 100,000 honest cuts need 100,001 proven pieces, too big for a test: the
  // same counter with a bound of one less than an honest file's cuts.
  const Certified c = hidden(cross_walls(), corner_window());
  long cuts = 0;
  for (const auto& line : lines_of(c.files.certificate)) cuts += line.rfind("cut ", 0) == 0;
  REQUIRE(cuts >= 2);
  auto check_with = [&](long max_cuts) {
    const Scene scene = parse_off(c.files.scene, "scene.off");
    std::istringstream q(c.files.query), cert(c.files.certificate);
    check::VisibleCheckLimits limits;
    limits.max_cuts = max_cuts;
    return check::check_visible(scene, q, "query.pspquery", cert, "certificate.pspvcert", 0, nullptr, limits);
  };
  const check::Verdict at = check_with(cuts);
  INFO(at.message);
  CHECK(at.verified);
  const check::Verdict past = check_with(cuts - 1);
  INFO(past.message);
  CHECK_FALSE(past.verified);
  CHECK(past.message.find("more than " + std::to_string(cuts - 1) + " cuts") != std::string::npos);
  CHECK(check::VisibleCheckLimits{}.max_cuts == 100000);  // the format's bound
  CHECK(check::VisibleCheckLimits{}.max_cut_depth == 1000);
}

TEST_CASE("visible cuts: a VISIBLE answer with a crossing is a witness, format 1.0", "[visible-cert][cuts]") {
  Scene s = crossing();
  s.polygons.pop_back();  // no ledge: the square's x > 5 part is seen
  const Certified c = certify(s, side_window(), {0});
  REQUIRE(c.answer.visible);
  CHECK(lines_of(c.files.certificate)[0] == "PSPVCERT 1.0");
  CHECK(find_line(lines_of(c.files.certificate), "witness ") >= 0);
  const check::Verdict v = check_files(c.files);
  INFO(v.message);
  CHECK(v.verified);
  CHECK(v.answer == "VISIBLE");
}

TEST_CASE("visible cuts: a certificate without cuts is format 1.0, byte for byte as before", "[visible-cert][cuts]") {
  Scene s;
  s.polygons = {quad(-100, -100, 100, 100, 5), quad(1, 1, 9, 9, 10)};
  const Certified c = certify(s, source_of(parse_window("0,0,10,10,0")), {1});
  REQUIRE_FALSE(c.answer.visible);
  CHECK(c.files.certificate.rfind("PSPVCERT 1.0\n", 0) == 0);
  CHECK(c.files.certificate.find("\ncut ") == std::string::npos);
  CHECK(c.answer.stats.target_pieces == 0);
}

TEST_CASE("visible cuts: tampered cuts are rejected, each for its reason", "[visible-cert][cuts][tamper]") {
  const Certified c = hidden(cross_walls(), corner_window());
  const auto l = lines_of(c.files.certificate);
  const size_t cut = static_cast<size_t>(find_line(l, "cut "));
  const auto w = words(l[cut]);  // cut f O n0 n1 n2 c

  SECTION("a piece dropped") {
    const auto [b, e] = first_piece(l, cut);
    auto t = l;
    t.erase(t.begin() + static_cast<long>(b), t.begin() + static_cast<long>(e));
    const check::Verdict v = check_files(with_lines(c.files, t));
    INFO(v.message);
    CHECK_FALSE(v.verified);
    CHECK(v.message.find("REJECTED") != std::string::npos);
  }
  SECTION("a cut dropped: the trees are for pieces the checker does not make") {
    auto t = l;
    t.erase(t.begin() + static_cast<long>(cut));
    const check::Verdict v = check_files(with_lines(c.files, t));
    INFO(v.message);
    CHECK_FALSE(v.verified);
  }
  SECTION("a piece's trees swapped with the next piece's") {
    long last = -1;  // the innermost cut: two leaf pieces follow it
    for (long i = 0; i < static_cast<long>(l.size()); ++i)
      if (l[static_cast<size_t>(i)].rfind("cut ", 0) == 0) last = i;
    const auto [b, e] = first_piece(l, static_cast<size_t>(last));
    REQUIRE(b == static_cast<size_t>(last) + 1);
    const auto [b2, e2] = first_piece(l, e - 1);
    REQUIRE(b2 == e);  // the next piece follows at once
    std::vector<std::string> t(l.begin(), l.begin() + static_cast<long>(b));
    t.insert(t.end(), l.begin() + static_cast<long>(b2), l.begin() + static_cast<long>(e2));
    t.insert(t.end(), l.begin() + static_cast<long>(b), l.begin() + static_cast<long>(e));
    t.insert(t.end(), l.begin() + static_cast<long>(e2), l.end());
    REQUIRE(t != l);
    const check::Verdict v = check_files(with_lines(c.files, t));
    INFO(v.message);
    CHECK_FALSE(v.verified);
  }
  SECTION("the wrong plane: the offset moved") {
    auto t = l, x = w;
    x[6] = to_string(Rat(parse_rational(x[6]).value) + 1);
    t[cut] = joined(x);
    rejected(with_lines(c.files, t), "cut by polygon " + w[2] + ": the plane is not the polygon's (its vertex 0 is off it)");
  }
  SECTION("the wrong plane: another normal through the same vertex") {
    auto t = l, x = w;
    x[3] = "0", x[4] = "1", x[5] = "0", x[6] = "-30";  // y = -30: through wall A's vertex 0, not its vertex 1
    t[cut] = joined(x);
    rejected(with_lines(c.files, t), "the plane is not the polygon's (its vertex 1 is off it)");
  }
  SECTION("the wrong occluder: another wall named with this one's plane") {
    auto t = l, x = w;
    x[2] = w[2] == "2" ? "3" : "2";
    t[cut] = joined(x);
    rejected(with_lines(c.files, t), "cut by polygon " + x[2] + ": the plane is not the polygon's");
  }
  SECTION("the wrong occluder: the ledge with its own plane, which does not cut the target") {
    auto t = l, x = w;
    x[2] = "3", x[3] = "0", x[4] = "0", x[5] = "1", x[6] = "8";
    t[cut] = joined(x);
    rejected(with_lines(c.files, t), "cut by polygon 3: its plane does not cut the piece (no vertex strictly on its "
                                     "negative side)");
  }
  SECTION("the face itself, a zero normal, another face, a short line") {
    auto x = w;
    x[2] = "0";
    auto t = l;
    t[cut] = joined(x);
    rejected(with_lines(c.files, t), "cut by polygon 0: it is the face itself");
    x = w, x[3] = x[4] = x[5] = "0";
    t[cut] = joined(x);
    rejected(with_lines(c.files, t), "the plane's normal is zero");
    x = w, x[1] = "3";
    t[cut] = joined(x);
    rejected(with_lines(c.files, t), "expected a piece of face 0, found 'cut 3'");
    t[cut] = "cut 0 1 -1 0 0";
    rejected(with_lines(c.files, t), "'cut f O n0 n1 n2 c' needs 6 values", true);
  }
  SECTION("the plane turned over: the same cut, its pieces in the other order, so the trees are not theirs") {
    auto t = l, x = w;
    for (int i = 3; i <= 6; ++i) x[static_cast<size_t>(i)] = to_string(-Rat(parse_rational(x[static_cast<size_t>(i)]).value));
    t[cut] = joined(x);
    const check::Verdict v = check_files(with_lines(c.files, t));
    INFO(v.message);
    CHECK_FALSE(v.verified);
    CHECK(v.message.find("REJECTED") != std::string::npos);
  }
  SECTION("the plane scaled by 3: the same pieces in the same order, still a proof") {
    auto t = l, x = w;
    for (int i = 3; i <= 6; ++i) x[static_cast<size_t>(i)] = to_string(3 * Rat(parse_rational(x[static_cast<size_t>(i)]).value));
    t[cut] = joined(x);
    verified(with_lines(c.files, t));
  }
  SECTION("a cut in a 1.0 file") {
    auto t = l;
    t[0] = "PSPVCERT 1.0";
    rejected(with_lines(c.files, t), "'cut' is a fact of format 1.1; the file is PSPVCERT 1.0");
  }
  SECTION("a cut where trees were expected, after the pieces are all read") {
    auto t = l;
    t.insert(t.end() - 1, l[cut]);
    rejected(with_lines(c.files, t), "expected 'end', found 'cut'");
  }
}

TEST_CASE("visible cuts: cuts nested past the bound are rejected before any tree", "[visible-cert][cuts][tamper]") {
  // 1001 walls at x = k/1002 all pierce the unit square: a certificate may
  // cut it by each in turn (each piece x >= k/1002 cut by the next), but
  // not deeper than 1000.
  Scene s;
  s.polygons.push_back(quad(0, 0, 1, 1, 10));
  for (int k = 1; k <= 1001; ++k) s.polygons.push_back(wall_x(Rat(k, 1002), -1, 2));
  const Source src = source_of(parse_window("0,0,1,1,0"));
  VisibleAnswer a;  // HIDDEN, claimed
  std::string body;
  for (int k = 1; k <= 1001; ++k) body += "cut 0 " + std::to_string(k) + " 1 0 0 " + to_string(Rat(k, 1002)) + "\n";
  a.certificate = body;
  const VisibleCertificateFiles f = visible_certificate_files(s, src, {0}, a);
  CHECK(f.certificate.rfind("PSPVCERT 1.1\n", 0) == 0);
  rejected(f, "cuts are nested deeper than 1000");
  // 1000 deep is within the bound: the checker reads on, to the missing trees.
  std::string shallower;
  for (int k = 1; k <= 1000; ++k)
    shallower += "cut 0 " + std::to_string(k) + " 1 0 0 " + to_string(Rat(k, 1002)) + "\n";
  a.certificate = shallower;
  rejected(visible_certificate_files(s, src, {0}, a), "expected 'tree 0 +' (each target face beyond the source, + then -), found 'end'");
}

TEST_CASE("visible cuts: psp pvs --certify certifies objects a wall crosses; check --pvs verifies",
          "[visible-cert][cuts][pvs]") {
  const Scene s = cross_walls();
  const std::string dir = temporary_directory("psp-visible-cuts");
  PvsOptions o;
  o.visible.certify = true;
  write_pvs_scene(dir, visible_certificate_scene(s));
  std::vector<std::vector<int>> objects;
  for (int k = 0; k < static_cast<int>(s.polygons.size()); ++k) objects.push_back({k});
  long cut_certificates = 0;
  o.answered = [&](PvsEntry& e) {
    REQUIRE(e.answer.uncertified == 0);
    const VisibleCertificateFiles f = visible_query_files(corner_window(), e.faces, e.answer);
    cut_certificates += f.certificate.rfind("PSPVCERT 1.1", 0) == 0;
    write_pvs_object(dir, e.object, f);
  };
  const PvsResult r = pvs(s, corner_window(), objects, o);
  REQUIRE_FALSE(r.entries[0].answer.visible);
  CHECK(cut_certificates >= 1);
  const check::PvsVerdict v = check::check_pvs_dir(dir);
  INFO(v.message);
  CHECK(v.verified);
  CHECK(v.rejected.empty());
  CHECK(v.hidden >= 1);
}
