// Occluders in the target face's plane (issue 12; SPEC §8; proofs-notes/
// visible-certificates.md, "Ties"): a line through both meets them at one
// point, which is never a first hit in the target -- the witness must meet
// no other closed polygon. So a duplicate face hides the target, a
// coplanar polygon covering it hides it, one overlapping it leaves the rest
// VISIBLE, and faces of one object never tie. HIDDEN answers carry
// "blocked O s tie" facts (format 1.1) that the checker verifies, refusing
// a tie with a polygon off the plane, with a target face, or in a 1.0 file.
#include "visible_cert_support.hpp"

#include "checker/pvs_check.hpp"
#include "exact/core/source.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/pvs_certify.hpp"
#include "exact/tools/ray_shoot.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

using namespace psp;
using namespace psp::test;

namespace {

const Source& under() {
  static const Source s = make_source({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}});
  return s;
}

void verified(const VisibleCertificateFiles& f, const std::string& answer) {
  const check::Verdict v = check_files(f);
  INFO(v.message);
  REQUIRE(v.verified);
  CHECK(v.answer == answer);
}

void rejected(const VisibleCertificateFiles& f, const std::string& reason) {
  const check::Verdict v = check_files(f);
  INFO(v.message);
  CHECK_FALSE(v.verified);
  CHECK(v.message.find(reason) != std::string::npos);
}

// A witness of face `face` whose end meets no other polygon (exact ray shooting).
void real_witness(const Scene& s, const VisibleAnswer& a) {
  REQUIRE(a.witness);
  const auto& [p, q] = *a.witness;
  const RayHit hit = first_closed_hit(s, p, Point3{q.x - p.x, q.y - p.y, q.z - p.z});
  CHECK(hit.polygon == a.witness_face);
  CHECK(hit.t == 1);
  CHECK_FALSE(hit.tie);
}

}  // namespace

TEST_CASE("visible: a duplicate face hides the target, with a checked tie certificate", "[visible][ties][degenerate]") {
  Scene s;
  s.polygons = {quad(2, 2, 6, 6, 5), quad(2, 2, 6, 6, 5)};
  // Before the tie rule this threw "the witness fails the exact segment test".
  for (const int t : {0, 1}) {
    INFO("target " << t);
    const Certified c = certify(s, under(), {t});
    CHECK_FALSE(c.answer.visible);
    CHECK(c.answer.uncertified == 0);
    CHECK(c.files.certificate.rfind("PSPVCERT 1.1\n", 0) == 0);
    CHECK(c.files.certificate.find(" tie\n") != std::string::npos);
    verified(c.files, "HIDDEN");
  }
  // As one object the two faces share their first hits: VISIBLE.
  const VisibleAnswer both = visible_from(s, under(), {0, 1});
  CHECK(both.visible);
  // The same duplicate given reversed (the other orientation) ties too.
  Scene r;
  r.polygons = {quad(2, 2, 6, 6, 5), Polygon{}};
  r.polygons[1].vertices = {{2, 6, 5}, {6, 6, 5}, {6, 2, 5}, {2, 2, 5}};
  CHECK_FALSE(visible_from(r, under(), {0}).visible);
  CHECK_FALSE(visible_from(r, under(), {1}).visible);
}

TEST_CASE("visible: coplanar polygons -- covered is HIDDEN, overlapped is VISIBLE beside the overlap",
          "[visible][ties][degenerate]") {
  Scene s;
  // 0 inside 1 (both z = 5); 2 overlaps 1 at a corner; 3 far above, half behind 1.
  s.polygons = {quad(3, 3, 4, 4, 5), quad(2, 2, 6, 6, 5), quad(5, 5, 8, 8, 5), quad(-2, -2, 4, 12, 9)};
  const Certified covered = certify(s, under(), {0});
  CHECK_FALSE(covered.answer.visible);
  REQUIRE(covered.answer.uncertified == 0);
  verified(covered.files, "HIDDEN");
  for (const int t : {1, 2, 3}) {
    INFO("target " << t);
    const Certified c = certify(s, under(), {t});
    CHECK(c.answer.visible);
    real_witness(s, c.answer);
    verified(c.files, "VISIBLE");
  }
  // A sliver: 1 covers all of 4 but a strip 2^-40 wide: VISIBLE through it.
  s.polygons.push_back(quad(2, 2, 6 + Rat(1, Int(1) << 40), 6, 5));
  const VisibleAnswer sliver = visible_from(s, under(), {4});
  CHECK(sliver.visible);
  real_witness(s, sliver);
}

TEST_CASE("visible ties: the checker refuses a tie off the plane, with a target face, or in format 1.0",
          "[visible][ties][visible-cert]") {
  Scene s;
  s.polygons = {quad(2, 2, 6, 6, 5), quad(1, 1, 7, 7, 5), quad(1, 1, 7, 7, 3)};  // 2: an ordinary occluder below
  const Certified c = certify(s, under(), {0});
  REQUIRE_FALSE(c.answer.visible);
  REQUIRE(c.answer.uncertified == 0);
  verified(c.files, "HIDDEN");
  std::vector<std::string> lines = lines_of(c.files.certificate);
  const long at = find_line(lines, "blocked ");
  REQUIRE(at >= 0);
  // Whatever blocked it, name the tie with 2 (below, not in the plane) ...
  {
    auto l = lines;
    l[static_cast<size_t>(at)] = "blocked 2 + tie";
    VisibleCertificateFiles f = c.files;
    f.certificate = text_of(l);
    rejected(f, "not in the target face's plane");
  }
  // ... and with 1 in a certificate that claims 1.0.
  {
    auto l = lines;
    l[static_cast<size_t>(at)] = "blocked 1 + tie";
    l[0] = "PSPVCERT 1.0";
    VisibleCertificateFiles f = c.files;
    f.certificate = text_of(l);
    rejected(f, "format 1.1");
  }
  // A tie with a face of the target: the query's target made {0, 1}.
  Scene dup;
  dup.polygons = {quad(2, 2, 6, 6, 5), quad(2, 2, 6, 6, 5)};
  const Certified d = certify(dup, under(), {0});
  REQUIRE_FALSE(d.answer.visible);
  VisibleCertificateFiles f = d.files;
  for (std::string* text : {&f.query, &f.certificate}) {
    const size_t t = text->find("target 1 0\n");
    REQUIRE(t != std::string::npos);
    text->replace(t, 11, "target 2 0 1\n");
  }
  rejected(f, "a tie with a face of the target");
}

TEST_CASE("pvs: a mesh with duplicate faces is answered and certified, not an error", "[pvs][ties][visible-cert]") {
  Scene s;
  s.polygons = {quad(2, 2, 6, 6, 5), quad(2, 2, 6, 6, 5), quad(0, 0, 10, 10, 9)};
  const std::string dir = temporary_directory("psp-ties");
  PvsOptions o;
  o.jobs = 2;
  o.visible.certify = true;
  PvsCertifier certifier(dir, s);
  o.answered = certifier.for_source(under());
  const PvsResult r = pvs(s, under(), scene_objects(s), o);
  REQUIRE(r.entries.size() == 3);
  CHECK_FALSE(r.entries[0].answer.visible);
  CHECK_FALSE(r.entries[1].answer.visible);
  CHECK(r.entries[2].answer.visible);
  CHECK(certifier.uncertified().empty());
  const check::PvsVerdict v = check::check_pvs_dir(dir);
  INFO(v.message);
  CHECK(v.verified);
}
