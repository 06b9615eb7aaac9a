#include "exact/core/scene.hpp"
#include "exact/core/window.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>

using namespace psp;

TEST_CASE("OFF with integer, decimal and p/q coordinates parses exactly", "[exact][parse]") {
  const Scene s = parse_off(
      "OFF # a comment\n"
      "# psp-window: -1/2,0,5/2,2,-0.25\n"
      "4 1 0\n"
      "0 0 1\n"
      "0.5 0 1\n"
      "1/2 3/2 1\n"
      "0 1.5 1\n"
      "4 0 1 2 3\n",
      "quad.off");
  REQUIRE(s.polygons.size() == 1);
  const auto& v = s.polygons[0].vertices;
  REQUIRE(v.size() == 4);
  CHECK(v[1].x == Rat(1, 2));
  CHECK(v[2].y == Rat(3, 2));
  CHECK(v[3].y == Rat(3, 2));
  CHECK(s.polygons[0].source_line == 8);
  REQUIRE(s.window_hint);
  const Window w = default_window(s);
  CHECK(w.x0 == Rat(-1, 2));
  CHECK(w.z == Rat(-1, 4));
  const auto lines = edge_lines(s);
  REQUIRE(lines.size() == 4);
  CHECK(lines[3].from == v[3]);
  CHECK(lines[3].to == v[0]);
}

TEST_CASE("the header line may carry the counts, and OBJ is read too", "[exact][parse]") {
  const Scene off = parse_off("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off");
  CHECK(off.polygons.size() == 1);
  const Scene obj = parse_obj(
      "# obj\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf -3 -1 -2\n",
      "t.obj");
  REQUIRE(obj.polygons.size() == 2);
  CHECK(obj.polygons[1].vertices[1] == Point3{1, 1, 0});
}

TEST_CASE("OFF round-trips through to_off exactly", "[exact][parse]") {
  const Scene s = parse_off("OFF\n3 1 0\n1/3 0 0\n1 -2/7 0\n0 1 5/9\n3 0 1 2\n", "t.off");
  const Window w{0, 0, 1, 1, Rat(-1, 3)};
  const Scene back = parse_off(to_off(s, &w), "back.off");
  REQUIRE(back.polygons.size() == 1);
  for (int i = 0; i < 3; ++i) CHECK(back.polygons[0].vertices[i] == s.polygons[0].vertices[i]);
  CHECK(to_string(default_window(back)) == to_string(w));
}

TEST_CASE("to_off_shared writes each point once and reads back as the same polygons", "[exact][parse]") {
  // Two quads sharing an edge, a triangle with a collinear vertex, one
  // point given twice as -0 and 0, and a polygon of 7 vertices.
  const Scene s = parse_off(
      "OFF\n13 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n1/2 0 0\n-0 0 0\n"
      "5 0 2\n6 0 2\n7 1/3 2\n6 1 2\n5 1 2\n"
      "4 0 1 2 3\n4 1 4 5 2\n4 7 6 1 2\n5 8 9 10 11 12\n",
      "t.off");
  const std::string shared = to_off_shared(s);
  const Scene back = parse_off(shared, "shared.off");
  REQUIRE(back.polygons.size() == s.polygons.size());
  for (size_t k = 0; k < s.polygons.size(); ++k) CHECK(back.polygons[k].vertices == s.polygons[k].vertices);
  // 6 + 1 + 5 distinct points (the -0 is 0), against 17 vertex lines unshared.
  CHECK(shared.rfind("OFF\n12 4 0\n", 0) == 0);
  CHECK(to_off(s).rfind("OFF\n17 4 0\n", 0) == 0);
}

TEST_CASE("malformed scene files name the file, the line and the problem", "[exact][parse]") {
  struct Case {
    const char* text;
    int line;
    const char* says;
  };
  auto c = GENERATE(values<Case>({
      {"", 0, "empty file"},
      {"PLY\n", 1, "expected 'OFF'"},
      {"COFF\n3 1 0\n", 1, "not supported"},
      {"OFF\n3 x 0\n", 2, "face count"},
      {"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", 4, "exactly 3 coordinates"},
      {"OFF\n3 1 0\n0 0 0\n1 0 zz\n0 1 0\n3 0 1 2\n", 4, "z coordinate"},
      {"OFF\n3 1 0\n0 0 0\n1 0 1/0\n0 1 0\n3 0 1 2\n", 4, "zero denominator"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n", 4, "file ends after 2 of 3 vertices"},
      {"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 6, "file ends after 1 of 2 faces"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", 6, "out of range"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", 6, "lists 2 values"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n", 6, "colours"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", 6, "collinear"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 2\n", 6, "zero-length edge"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", 6, "at least 3 vertices"},
      {"OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 1\n0 1 0\n4 0 1 2 3\n", 7, "not planar"},
      {"OFF\n4 1 0\n0 0 0\n2 0 0\n1 1/2 0\n1 2 0\n4 0 1 2 3\n", 7, "not convex"},
      {"OFF\n4 1 0\n0 0 0\n1 1 0\n1 0 0\n0 1 0\n4 0 1 2 3\n", 7, "not convex"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", 7, "unexpected content"},
      {"OFF\n# psp-window: 1,0,0,1,0\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 2, "psp-window"},
  }));
  CAPTURE(c.text);
  try {
    parse_off(c.text, "bad.off");
    FAIL("accepted a malformed file");
  } catch (const InputError& e) {
    CHECK(e.file() == "bad.off");
    CHECK(e.line() == c.line);
    CHECK_THAT(e.what(), Catch::Contains(c.says));
    CHECK_THAT(e.what(), Catch::StartsWith("bad.off"));
  }
}

TEST_CASE("malformed OBJ statements are rejected with their line", "[exact][parse]") {
  CHECK_THROWS_WITH(parse_obj("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "b.obj"),
                    Catch::Contains("b.obj:3") && Catch::Contains("no vertex"));
  CHECK_THROWS_WITH(parse_obj("v 0 0\n", "b.obj"), Catch::Contains("b.obj:1"));
  CHECK_THROWS_WITH(parse_obj("v 0 0 0\nbogus 1\n", "b.obj"),
                    Catch::Contains("b.obj:2") && Catch::Contains("unknown OBJ statement"));
}

TEST_CASE("a missing file is an error naming it", "[exact][parse]") {
  CHECK_THROWS_WITH(read_scene("/nonexistent/none.off"),
                    Catch::Contains("/nonexistent/none.off") && Catch::Contains("cannot open"));
}

TEST_CASE("windows parse negative rationals and reject bad rectangles", "[exact][parse]") {
  const Window w = parse_window("-3/2,1/3,5/2,7/3,-1/2");
  CHECK(w.x0 == Rat(-3, 2));
  CHECK(w.z == Rat(-1, 2));
  CHECK_THROWS_WITH(parse_window("0,0,1"), Catch::Contains("five values"));
  CHECK_THROWS_WITH(parse_window("0,0,0,1,0"), Catch::Contains("x0 < x1"));
  CHECK_THROWS_WITH(parse_window("0,a,1,1,0"), Catch::Contains("y0"));
}

TEST_CASE("the default window is SPEC §7's for the bounding box", "[exact]") {
  const Scene s = parse_off("OFF\n3 1 0\n2 4 0\n10 4 8\n2 12 4\n3 0 1 2\n", "t.off");
  const Window w = default_window(s);
  CHECK(to_string(w) == "2,4,10,12,-2");
  const Scene flat = parse_off("OFF\n3 1 0\n0 0 0\n0 1 0\n0 0 1\n3 0 1 2\n", "f.off");
  CHECK_THROWS_WITH(default_window(flat), Catch::Contains("flat"));
}
