// Certified from-region answers (issue 12; docs/visible-certificate-format.md):
// every answer of the search, certified with VisibleOptions::certify, is
// VERIFIED by the independent checker -- HIDDEN by its partition trees,
// VISIBLE by its witness -- on every adversarial aperture in both poses and
// on random scenes with a blocking square, with the skips on and off.
#include "visible_cert_support.hpp"
#include "support.hpp"

#include "exact/core/query_scenes.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"

#include <catch2/catch.hpp>

using namespace psp;
using namespace psp::test;

namespace {

// Certifies and checks one query; returns the verdict's answer.
std::string certified_answer(const Scene& scene, const Source& source, const std::vector<int>& target,
                             const VisibleOptions& o = {}) {
  const Certified c = certify(scene, source, target, o);
  CHECK(c.answer.uncertified == 0);
  const check::Verdict v = check_files(c.files);
  INFO(v.message);
  CHECK(v.verified);
  CHECK(v.answer == (c.answer.visible ? "VISIBLE" : "HIDDEN"));
  return v.answer;
}

}  // namespace

TEST_CASE("visible certificate: recording is off by default and changes no answer", "[visible-cert]") {
  Scene s;
  s.polygons = {quad(-100, -100, 100, 100, 5), quad(1, 1, 9, 9, 10)};
  const Source src = source_of(parse_window("0,0,10,10,0"));
  const VisibleAnswer plain = visible_from(s, src, {1});
  CHECK_FALSE(plain.visible);
  CHECK(plain.certificate.empty());
  VisibleOptions o;
  o.certify = true;
  const VisibleAnswer rec = visible_from(s, src, {1}, o);
  CHECK_FALSE(rec.visible);
  CHECK(rec.certificate.find("tree 1 +") != std::string::npos);
  CHECK(rec.stats.cells == plain.stats.cells);
}

TEST_CASE("visible certificate: every aperture in both poses certifies and verifies", "[visible-cert][apertures]") {
  long hidden = 0, visible = 0;
  for (const auto& info : apertures())
    for (int k : {1, 9, 30, 60})
      for (std::uint64_t seed : {1, 2, 3})
        for (bool upright : {false, true}) {
          ApertureOptions o;
          o.name = info.name;
          o.k = k;
          o.seed = seed;
          o.upright = upright;
          o.grid = 3;
          const QueryScene q = aperture_scene(o);
          CAPTURE(q.name, upright);
          const std::string a = certified_answer(q.scene, make_source(q.source), object_faces(q, q.target));
          CHECK(a == (q.expected == Expected::Visible ? "VISIBLE" : "HIDDEN"));
          (a == "HIDDEN" ? hidden : visible) += 1;
        }
  CHECK(hidden > 50);
  CHECK(visible > 50);
}

TEST_CASE("visible certificate: random scenes behind a blocking square, every face, skips on and off",
          "[visible-cert]") {
  const Window w = parse_window("28,28,36,36,-16");
  const Source src = source_of(w);
  long hidden = 0, visible = 0, with_empty = 0, with_split = 0;
  for (int n = 2; n <= 6; ++n)
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      Scene s = random_scene(n, seed, 64);
      s.polygons.push_back(quad(26, 26, 38, 38, -12));
      for (int f = 0; f < static_cast<int>(s.polygons.size()); ++f) {
        INFO("n " << n << " seed " << seed << " face " << f);
        const Certified c = certify(s, src, {f});
        const check::Verdict v = check_files(c.files);
        INFO(v.message);
        CHECK(v.verified);
        if (c.answer.visible) {
          ++visible;
          continue;
        }
        ++hidden;
        with_empty += v.facts.count("empty") ? 1 : 0;
        with_split += v.facts.count("split") ? 1 : 0;
        // The skips change no answer, and each tree they give verifies too.
        VisibleOptions all;
        all.early_exit = false;
        all.emptiness_on_split = false;
        all.shaft_culling = false;
        CHECK(certified_answer(s, src, {f}, all) == "HIDDEN");
      }
    }
  CHECK(hidden > 10);
  CHECK(visible > 10);
  CHECK(with_empty > 0);
  CHECK(with_split > 0);
}

TEST_CASE("visible certificate: a target with no part beyond the source needs no tree", "[visible-cert]") {
  Scene s;
  s.polygons = {quad(-100, -100, 100, 100, 5), quad(1, 1, 9, 9, -3)};
  const Source src = source_of(parse_window("0,0,10,10,0"));
  const Certified c = certify(s, src, {1});
  CHECK_FALSE(c.answer.visible);
  CHECK(c.files.certificate.find("tree") == std::string::npos);
  CHECK(check_files(c.files).verified);
  // An object: the face behind and a hidden one beyond.
  s.polygons.push_back(quad(1, 1, 9, 9, 10));
  CHECK(certified_answer(s, src, {1, 2}) == "HIDDEN");
}
