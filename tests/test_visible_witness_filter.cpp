// The witness pre-test of `psp check --visible` (checker/segment_filter.hpp,
// issue 13 item 5): it only skips polygons the witness segment misses. A
// segment that meets an occluder where their bounding boxes barely touch
// (at a vertex, along an edge) is still rejected, and on small grids no
// polygon the full test finds is ever skipped.
#include "visible_cert_support.hpp"
#include "support.hpp"

#include "checker/segment_filter.hpp"
#include "checker/visible_geometry.hpp"
#include "exact/core/window.hpp"

#include <catch2/catch.hpp>
#include <random>

using namespace psp;
using namespace psp::test;

namespace {

// The square face 1 at z = 10 seen from the window [0,10]^2 at z = 0 past
// the small occluder 0; the certificate's witness replaced by `witness`.
check::Verdict with_witness(const Polygon& occluder, const std::string& witness) {
  Scene s;
  s.polygons = {occluder, quad(1, 1, 9, 9, 10)};
  const Certified c = certify(s, source_of(parse_window("0,0,10,10,0")), {1});
  REQUIRE(c.answer.visible);
  REQUIRE(check_files(c.files).verified);
  auto l = lines_of(c.files.certificate);
  const long w = find_line(l, "witness ");
  REQUIRE(w >= 0);
  l[static_cast<size_t>(w)] = witness;
  auto f = c.files;
  f.certificate = text_of(l);
  return check_files(f);
}

void blocked_by_0(const check::Verdict& v) {
  INFO(v.message);
  CHECK_FALSE(v.verified);
  CHECK(v.message.find("the segment p -> q meets polygon 0") != std::string::npos);
}

}  // namespace

TEST_CASE("visible certificate: a witness meeting an occluder where their boxes only touch is rejected",
          "[visible-cert][tamper][witness]") {
  // The vertical segment x = y = 5 has a box of no width in x and y.
  SECTION("at the occluder's vertex, its box's corner") {
    blocked_by_0(with_witness(polygon_of({{5, 5, 3}, {1, 4, 3}, {4, 1, 3}}), "witness 1 5 5 0 5 5 10"));
  }
  SECTION("across the occluder's edge, its box's face") {
    blocked_by_0(with_witness(polygon_of({{5, 3, 4}, {5, 7, 4}, {2, 5, 4}}), "witness 1 5 5 0 5 5 10"));
  }
  SECTION("along the occluder's edge, in a vertical occluder") {
    blocked_by_0(with_witness(polygon_of({{5, 5, 2}, {5, 5, 6}, {3, 3, 4}}), "witness 1 5 5 0 5 5 10"));
  }
  // A diagonal segment through the occluder's vertex, the rest of it on one
  // side of every plane through the segment that the pre-test uses.
  SECTION("through a vertex, the other vertices off the segment's planes") {
    blocked_by_0(with_witness(polygon_of({{5, 5, 5}, {9, 6, 5}, {9, 7, 5}}), "witness 1 2 2 0 8 8 10"));
  }
  SECTION("at the segment's end, a vertex touching q") {
    blocked_by_0(with_witness(polygon_of({{8, 8, 10}, {8, 9, 12}, {9, 8, 12}}), "witness 1 2 2 0 8 8 10"));
  }
  SECTION("a near miss passes: the occluder's vertex just off the segment") {
    const auto v = with_witness(polygon_of({{Rat(5) + Rat(1, 1000000), 5, 3}, {7, 4, 3}, {7, 6, 3}}),
                                "witness 1 5 5 0 5 5 10");
    INFO(v.message);
    CHECK(v.verified);
  }
}

TEST_CASE("visible certificate: the witness pre-test never skips a polygon the segment meets",
          "[visible-cert][witness]") {
  // Coordinates in {0, 1/2, 1, 3/2, 2}: many segments touch, cross or lie in
  // the triangles' planes, edges and vertices.
  std::mt19937 rng(20261217);
  std::uniform_int_distribution<int> half(0, 4);
  auto point = [&] { return Point3{Rat(half(rng), 2), Rat(half(rng), 2), Rat(half(rng), 2)}; };
  long meets = 0, skipped = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point3 p = point(), q = point(), a = point(), b = point(), c = point();
    const Rat n[3] = {(b.y - a.y) * (c.z - a.z) - (b.z - a.z) * (c.y - a.y),
                      (b.z - a.z) * (c.x - a.x) - (b.x - a.x) * (c.z - a.z),
                      (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)};
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;  // no area: not a scene's polygon
    const Polygon t = polygon_of({a, b, c});
    const bool may = check::SegmentFilter(p, q).may_meet(t), full = check::segment_meets_polygon(t, p, q);
    CAPTURE(p.x, p.y, p.z, q.x, q.y, q.z, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z);
    if (full) REQUIRE(may);
    meets += full;
    skipped += !may;
  }
  CHECK(meets > 500);     // the property is not vacuous
  CHECK(skipped > 5000);  // and the pre-test skips most misses
}
