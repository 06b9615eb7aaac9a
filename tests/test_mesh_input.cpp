// Mesh input (issue 12): one mesh in every format gives one scene, binary
// numbers are the exact rationals they store, and hostile files are
// rejected fast, naming the place, with nothing allocated beyond their size.
#include "exact/core/mesh.hpp"
#include "exact/core/mesh_scene.hpp"
#include "mesh_files.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>

// The largest single allocation while a test watches (operator new only:
// vectors, strings, maps; GMP's limbs are the numbers' own size). The
// replacement is the standard's; GCC cannot see that malloc and free pair.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> g_watch{false};
std::atomic<std::size_t> g_largest{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_watch.load(std::memory_order_relaxed)) {
    std::size_t seen = g_largest.load(std::memory_order_relaxed);
    while (n > seen && !g_largest.compare_exchange_weak(seen, n, std::memory_order_relaxed)) {
    }
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace psp;
using namespace psp::test;

namespace {

// A closed box of quads and a triangle fan on top, with dyadic coordinates
// (exact in float, double and decimal text alike).
MeshText sample_mesh() {
  MeshText m;
  m.vertices = {{0, 0, 0}, {2.5, 0, 0}, {2.5, 1.25, 0}, {0, 1.25, 0},
                {0, 0, 3}, {2.5, 0, 3}, {2.5, 1.25, 3}, {0, 1.25, 3}, {1.25, 0.625, 4.5}};
  m.faces = {{0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7},
             {4, 5, 8}, {5, 6, 8}, {6, 7, 8}, {7, 4, 8}};
  return m;
}

MeshText integer_mesh() {
  MeshText m = sample_mesh();
  for (auto& v : m.vertices)
    for (double& c : v) c *= 8;  // 0.625 * 8 = 5
  return m;
}

void same_scene(const Scene& a, const Scene& b) {
  REQUIRE(a.polygons.size() == b.polygons.size());
  for (std::size_t k = 0; k < a.polygons.size(); ++k) {
    CAPTURE(k);
    REQUIRE(a.polygons[k].vertices == b.polygons[k].vertices);
  }
}

Rat exact(double d) {
  Rat r;
  mpq_set_d(r.get_mpq_t(), d);
  return r;
}

struct Watch {
  Watch() {
    g_largest = 0;
    g_watch = true;
  }
  ~Watch() { g_watch = false; }
  std::size_t largest() const { return g_largest.load(); }
};

}  // namespace

TEST_CASE("mesh input: one mesh as OFF, OBJ, PLY ascii, binary LE and BE gives one scene", "[exact][parse][mesh]") {
  const MeshText m = sample_mesh();
  const Scene off = parse_off(as_off(m), "m.off");
  REQUIRE(off.polygons.size() == 9);
  same_scene(off, parse_obj(as_obj(m), "m.obj"));
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"})
    for (const char* coordinate : {"float", "double", "float32", "float64"})
      for (const char* count : {"uchar", "int", "uint8"})
        for (const char* index : {"int", "uint", "ushort"})
          for (bool extras : {true, false}) {
            CAPTURE(format, coordinate, count, index, extras);
            PlyLayout l{format, coordinate, count, index, extras};
            const std::string text = as_ply(m, l);
            same_scene(off, mesh_scene(parse_mesh(text, "m.ply")));
          }
  // Integer coordinates, every integer type.
  const MeshText im = integer_mesh();
  const Scene ioff = parse_off(as_off(im), "i.off");
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"})
    for (const char* coordinate : {"int", "uint", "short", "ushort", "uchar", "int16"}) {
      CAPTURE(format, coordinate);
      same_scene(ioff, mesh_scene(parse_mesh(as_ply(im, {format, coordinate}), "i.ply")));
    }
  // Through files, dispatched by extension (any case); the polygons share
  // the file's vertex table and carry their lines (ascii) or 0 (binary).
  for (const char* suffix : {".off", ".obj", ".ply", ".PLY"}) {
    const std::string s = suffix;
    const std::string text = s == ".off" ? as_off(m) : s == ".obj" ? as_obj(m) : as_ply(m, {"binary_big_endian"});
    const std::string path = temp_file(text, suffix);
    const Scene file = read_scene(path);
    std::remove(path.c_str());
    same_scene(off, file);
    CHECK(file.polygons[0].vertices.shared());
    CHECK(file.polygons[0].source_line == (s == ".off" ? 12 : s == ".obj" ? 16 : 0));
  }
  const Scene ascii = mesh_scene(parse_mesh(as_ply(m), "m.ply"));
  CHECK(ascii.polygons[0].source_line == 34);  // 22 header lines, 9 vertices, 2 materials
}

TEST_CASE("mesh input: binary numbers are the exact rationals they store, ascii ones their decimals",
          "[exact][parse][mesh]") {
  MeshText m;
  m.vertices = {{0.1, 1.0 / 3, -2.7e-300}, {1e300, 0.2, 0.3}, {-0.7, 5e-324, 123456.789}};
  m.faces = {{0, 1, 2}};
  for (const char* format : {"binary_little_endian", "binary_big_endian"}) {
    const Mesh d = parse_mesh(as_ply(m, {format, "double"}), "d.ply");
    for (int i = 0; i < 3; ++i) {
      const Point3& p = (*d.vertices)[i];
      CHECK(p.x == exact(m.vertices[i][0]));
      CHECK(p.y == exact(m.vertices[i][1]));
      CHECK(p.z == exact(m.vertices[i][2]));
    }
    const Rat tenth = (*d.vertices)[0].x;
    CHECK(tenth != Rat(1, 10));
    CHECK(tenth == Rat(Int("3602879701896397"), Int("36028797018963968")));  // 0.1 as a double, 2^-55 scaled
    CHECK(d.format == (std::string(format) == "binary_big_endian" ? MeshFormat::PlyBinaryBig : MeshFormat::PlyBinaryLittle));
    // A float widens to the double of the same value: 0.1f is not 0.1.
    MeshText fm = m;
    fm.vertices[1] = {1e30, 0.2, 0.3};
    fm.vertices[2] = {-0.7, 1e-45, 123456.789};
    const Mesh f = parse_mesh(as_ply(fm, {format, "float"}), "f.ply");
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a) {
        const Point3& p = (*f.vertices)[i];
        CHECK((a == 0 ? p.x : a == 1 ? p.y : p.z) == exact(static_cast<double>(static_cast<float>(fm.vertices[i][a]))));
      }
    CHECK((*f.vertices)[0].x == exact(static_cast<double>(0.1f)));
    CHECK((*f.vertices)[0].x == Rat(13421773, 134217728));
  }
  // ASCII: the decimal text, exactly (as OFF and OBJ).
  const Mesh a = parse_mesh("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                            "0.1 -0.  1e-008 \n1/3 2.5e2 0\n0 1 0\n3 0 1 2\n",
                            "a.ply");
  CHECK((*a.vertices)[0].x == Rat(1, 10));
  CHECK((*a.vertices)[0].y == 0);
  CHECK((*a.vertices)[0].z == Rat(1, 100000000));
  CHECK((*a.vertices)[1].x == Rat(1, 3));
  CHECK((*a.vertices)[1].y == 250);
}

TEST_CASE("mesh input: OBJ groups, index forms and negative indices", "[exact][parse][mesh]") {
  const Mesh m = parse_mesh(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n"
      "f 1 2 3\n"                  // before any group: "default"
      "o body\ng left arm\n"       // an 'o' no face follows makes no group
      "f 1/1 2/1/1 4//1\n"
      "g right\nf -4 -3 -1\n"
      "g left arm\nf -1/1/1 -2 -3\n"
      "o body\nf 1 2 3\n",
      "g.obj");
  REQUIRE(m.faces.size() == 5);
  CHECK(m.groups == std::vector<std::string>{"default", "left arm", "right", "body"});
  std::vector<std::uint32_t> group;
  for (const auto& f : m.faces) group.push_back(f.group);
  CHECK(group == std::vector<std::uint32_t>{0, 1, 2, 1, 3});
  CHECK(m.faces[1].index == std::vector<std::uint32_t>{0, 1, 3});
  CHECK(m.faces[2].index == std::vector<std::uint32_t>{0, 1, 3});
  CHECK(m.faces[3].index == std::vector<std::uint32_t>{3, 2, 1});
  CHECK(m.faces[4].line == 16);
  // PLY and OFF have one group.
  CHECK(parse_mesh(as_off(sample_mesh()), "s.off").groups == std::vector<std::string>{"all"});
  CHECK(parse_mesh(as_ply(sample_mesh()), "s.ply").groups == std::vector<std::string>{"all"});
}

TEST_CASE("mesh input: a psp-window comment is read from PLY headers too", "[exact][parse][mesh]") {
  std::string text = as_ply(sample_mesh(), {"binary_little_endian"});
  text.insert(text.find("comment"), "comment psp-window: 0,0,5/2,5/4,-1\n");
  const Scene s = mesh_scene(parse_mesh(text, "w.ply"));
  CHECK(s.window_hint.value_or("") == "0,0,5/2,5/4,-1");
  std::string bad = as_ply(sample_mesh());
  bad.insert(bad.find("comment"), "comment psp-window: 0,0,0,0,0\n");
  CHECK_THAT(input_error([&] { parse_mesh(bad, "w.ply"); }), Catch::StartsWith("w.ply:3: psp-window comment"));
}

TEST_CASE("mesh input: malformed PLY headers and records name the line or the byte", "[exact][parse][mesh]") {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  REQUIRE(mesh_scene(parse_mesh(head + body, "ok.ply")).polygons.size() == 1);
  struct Case {
    std::string text;
    const char* starts;
    const char* says;
  };
  auto replace = [&](std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
  };
  const std::vector<Case> cases = {
      {"", "h.ply: ", "empty file"},
      {"PLY\n" + head.substr(4) + body, "h.ply:1: ", "not a PLY file"},
      {"OFF\n3 1 0\n", "h.ply:1: ", "not a PLY file"},
      {replace(head, "end_header\n", "") + body, "h.ply:9: ", "unknown PLY header line '0'"},
      {replace(head, "end_header\n", ""), "h.ply:8: ", "without 'end_header'"},
      {replace(head, "ascii 1.0", "ascii 2.0") + body, "h.ply:2: ", "version '2.0'"},
      {replace(head, "ascii", "binary_middle_endian") + body, "h.ply:2: ", "unknown PLY format"},
      {replace(head, "format ascii 1.0\n", "") + body, "h.ply:2: ", "before the 'format' line"},
      {replace(head, "property float y", "property float64x y") + body, "h.ply:5: ", "unknown type 'float64x'"},
      {replace(head, "property float y", "property float x") + body, "h.ply:5: ", "a second property 'x'"},
      {replace(head, "property float z\n", "") + body, "h.ply:3: ", "no property z"},
      {replace(head, "list uchar int", "list float int") + body, "h.ply:8: ", "must be an integer type"},
      {replace(head, "list uchar int", "list uchar float") + body, "h.ply:7: ", "not an integer type"},
      {replace(head, "vertex_indices", "corners") + body, "h.ply:7: ", "no list property vertex_indices"},
      {replace(head, "end_header", "end_header now") + body, "h.ply:9: ", "takes nothing"},
      {replace(head, "element face 1", "element face -1") + body, "h.ply:7: ", "not a non-negative integer"},
      {replace(head, "element face 1", "element face 1\nelement face 1") + body, "h.ply:8: ", "a second element"},
      {replace(head, "ply\n", "ply\nproperty int w\n") + body, "h.ply:2: ", "before any 'element'"},
      {head + replace(body, "1 0 0", "1 nan 0"), "h.ply:11: ", "vertex 1: "},
      {head + replace(body, "1 0 0", "1 inf 0"), "h.ply:11: ", "y coordinate"},
      {head + replace(body, "1 0 0", "1 0"), "h.ply:11: ", "ends before its property 'z'"},
      {head + replace(body, "1 0 0", "1 0 0 0"), "h.ply:11: ", "more than its 3 properties"},
      {head + replace(body, "3 0 1 2", "3 0 1 7"), "h.ply:13: ", "vertex index 7 out of range (3 vertices)"},
      {head + replace(body, "3 0 1 2", "3 0 1 -2"), "h.ply:13: ", "not a non-negative integer"},
      {head + replace(body, "3 0 1 2", "4 0 1 2"), "h.ply:13: ", "claims 4 values"},
      {head + replace(body, "3 0 1 2", "3 0 1 2 5"), "h.ply:13: ", "more than its 1 properties"},
      {head + replace(body, "3 0 1 2\n", ""), "h.ply:7: ", "element face claims 1 records of at least 2 bytes each as text"},
      {head + replace(body, "3 0 1 2\n", "\n\n\n"), "h.ply:15: ", "after 0 of 1 face records"},
      {head + body + "0 0 0\n", "h.ply:14: ", "unexpected content after the last element"},
      {head + replace(body, "0 1 0", "0 1 0 1e100000000"), "h.ply:12: ", ""},
      {replace(head, "property float z", "property int z") + replace(body, "0 1 0", "0 1 0.5"), "h.ply:12: ",
       "not an integer"},
      {head + replace(body, "3 0 1 2", "3 0 0 0"), "h.ply:13: ", "degenerate"},
      {head + replace(body, "3 0 1 2", "0"), "h.ply:13: ", "at least 3 vertices, this one has 0"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string e = input_error([&] { mesh_scene(parse_mesh(c.text, "h.ply")); });
    CHECK_THAT(e, Catch::StartsWith(c.starts) && Catch::Contains(c.says));
  }
}

TEST_CASE("mesh input: every truncation of a binary PLY is an error naming a byte and a record",
          "[exact][parse][mesh][hostile]") {
  for (const char* format : {"binary_little_endian", "binary_big_endian"}) {
    const std::string text = as_ply(sample_mesh(), {format, "double"});
    const std::size_t body = text.find("end_header\n") + 11;
    REQUIRE(mesh_scene(parse_mesh(text, "t.ply")).polygons.size() == 9);
    for (std::size_t cut = body; cut < text.size(); ++cut) {
      CAPTURE(format, cut);
      const std::string e = input_error([&] { mesh_scene(parse_mesh(text.substr(0, cut), "t.ply")); });
      // The counts no longer fit, or the file ends inside a record.
      REQUIRE_THAT(e, Catch::StartsWith("t.ply:") || Catch::StartsWith("t.ply: byte "));
      REQUIRE(!e.empty());
    }
    // A byte too many.
    CHECK_THAT(input_error([&] { parse_mesh(text + "x", "t.ply"); }),
               Catch::Contains("byte " + std::to_string(text.size()) + ": unexpected data after the last element"));
  }
  // The counts claim more than the bytes: named at the element's header line.
  const std::string text = as_ply(sample_mesh(), {"binary_little_endian", "double", "uchar", "int", false});
  const std::string cut = text.substr(0, text.find("end_header\n") + 11 + 220);
  CHECK_THAT(input_error([&] { parse_mesh(cut, "c.ply"); }),
             Catch::StartsWith("c.ply:9: element face claims 9 records of at least 1 bytes each, but only 220 "
                               "bytes follow the header (and the elements before it take 216)"));
  // Through a file (the streamed reader), a record cut short.
  const std::string path = temp_file(text.substr(0, text.size() - 1), ".ply");
  CHECK_THAT(input_error([&] { read_scene(path); }),
             Catch::Contains(": byte ") && Catch::Contains("(face 8 of 9): list 'vertex_indices' claims 3 values"));
  std::remove(path.c_str());
}

TEST_CASE("mesh input: hostile binary values -- list counts, NaN, infinities, indices", "[exact][parse][mesh][hostile]") {
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::size_t at = head.size();
  auto vertex = [](double x, double y, double z) {
    return ply_bytes("float", x, false) + ply_bytes("float", y, false) + ply_bytes("double", z, false);
  };
  const std::string vertices = vertex(0, 0, 0) + vertex(1, 0, 0) + vertex(0, 1, 0);
  auto face = [](std::vector<int> f, int count) {
    std::string s = ply_bytes("uchar", count, false);
    for (int i : f) s += ply_bytes("int", i, false);
    return s;
  };
  REQUIRE(mesh_scene(parse_mesh(head + vertices + face({0, 1, 2}, 3), "b.ply")).polygons.size() == 1);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::string body;
    std::string says;
  };
  const std::vector<Case> cases = {
      {vertex(0, 0, 0) + vertex(nan, 0, 0) + vertex(0, 1, 0) + face({0, 1, 2}, 3),
       "byte " + std::to_string(at + 16) + " (vertex 1 of 3): x coordinate is NaN"},
      {vertex(0, 0, 0) + vertex(0, 0, -inf) + vertex(0, 1, 0) + face({0, 1, 2}, 3),
       "byte " + std::to_string(at + 24) + " (vertex 1 of 3): z coordinate is infinite"},
      {vertex(0, inf, 0) + vertex(0, 0, 0) + vertex(0, 1, 0) + face({0, 1, 2}, 3), "y coordinate is infinite"},
      {vertices + face({0, 1, 9}, 3), "byte " + std::to_string(at + 48 + 9) + " (face 0 of 1): vertex index 9 out of range (3 vertices)"},
      {vertices + face({0, -1, 2}, 3), "(face 0 of 1): vertex index -1 is negative"},
      {vertices + face({0, 1, 2}, 255), "(face 0 of 1): list 'vertex_indices' claims 255 values of 4 bytes"},
      {vertices + face({}, 0), "byte " + std::to_string(at + 48) + " (face 0): a face needs at least 3 vertices, this one has 0"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.says);
    CHECK_THAT(input_error([&] { mesh_scene(parse_mesh(head + c.body, "b.ply")); }),
               Catch::StartsWith("b.ply: ") && Catch::Contains(c.says));
  }
  // A count of 0 is a degenerate face: skipped when asked.
  MeshOptions skip;
  skip.skip_degenerate = true;
  MeshReport report;
  const Scene s = mesh_scene(parse_mesh(head + vertices + face({}, 0), "b.ply"), skip, &report);
  CHECK(s.polygons.empty());
  CHECK(report.skipped_degenerate == 1);
  CHECK(report.skipped_places == std::vector<std::string>{"b.ply: byte " + std::to_string(at + 48) + " (face 0)"});
  // An int list count of 2^31 - 1 in a small file: refused before reserving.
  const std::string int_head = "ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty double x\nproperty double y\n"
                               "property double z\nelement face 1\nproperty list int uint vertex_indices\nend_header\n";
  Watch w;
  const std::string e = input_error([&] { parse_mesh(int_head + ply_bytes("int", 2147483647, true) + "0123", "i.ply"); });
  const std::size_t largest = w.largest();
  CHECK_THAT(e, Catch::Contains("claims 2147483647 values of 4 bytes, more than the 4 bytes left"));
  CHECK(largest < 4096);
}

TEST_CASE("mesh input: a billion vertices claimed in 200 bytes is refused at once, nothing reserved",
          "[exact][parse][mesh][hostile]") {
  for (const char* format : {"ascii", "binary_little_endian"}) {
    std::string text = std::string("ply\nformat ") + format +
                       " 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    text += std::string(200 - text.size(), '\0');
    REQUIRE(text.size() == 200);
    CAPTURE(format);
    const std::string path = temp_file(text, ".ply");
    const auto start = std::chrono::steady_clock::now();
    std::string e, streamed;
    std::size_t largest = 0;
    {
      Watch w;
      e = input_error([&] { parse_mesh(text, "big.ply"); });
      largest = w.largest();
    }
    streamed = input_error([&] { read_scene(path); });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::remove(path.c_str());
    CHECK_THAT(e, Catch::StartsWith("big.ply:3: element vertex claims 1000000000 records"));
    CHECK_THAT(streamed, Catch::StartsWith(path + ":3: element vertex claims 1000000000 records"));
    CHECK(largest < 4096);
    CHECK(seconds < 0.5);
  }
  // OFF and OBJ reserve no more than the file can hold either.
  Watch w;
  CHECK_THAT(input_error([&] { parse_off("OFF\n1000000000 1000000000 0\n0 0 0\n", "big.off"); }),
             Catch::Contains("file ends after 1 of 1000000000 vertices"));
  CHECK(w.largest() < 4096);
}

TEST_CASE("mesh input: PLY elements other than vertex and face are skipped, lists and all", "[exact][parse][mesh]") {
  // Elements before, between and after, with list properties of every
  // count type; a vertex list property too.
  const std::string text =
      "ply\nformat binary_little_endian 1.0\nelement camera 2\nproperty list ushort float path\nproperty char id\n"
      "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list uint short vertex_index\nelement note 0\nproperty int n\nend_header\n";
  std::string body;
  body += ply_bytes("ushort", 2, false) + ply_bytes("float", 1, false) + ply_bytes("float", 2, false) + ply_bytes("char", -3, false);
  body += ply_bytes("ushort", 0, false) + ply_bytes("char", 4, false);
  for (double v : {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0}) body += ply_bytes("double", v, false);
  body += ply_bytes("uint", 3, false) + ply_bytes("short", 0, false) + ply_bytes("short", 1, false) + ply_bytes("short", 2, false);
  const Scene s = mesh_scene(parse_mesh(text + body, "e.ply"));
  REQUIRE(s.polygons.size() == 1);
  CHECK(s.polygons[0].vertices[1] == Point3{1, 0, 0});
}

TEST_CASE("mesh input: the streamed PLY reader gives what the in-memory one gives, across its buffer",
          "[exact][parse][mesh]") {
  // A 200 x 200 grid of triangles: about 2 MB binary, more than the
  // reader's 1 MiB buffer, so records straddle its refills.
  MeshText grid;
  const int n = 200;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) grid.vertices.push_back({i * 0.25, j * 0.125, (i * j % 7) * 0.5});
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + 1, c = a + n, d = c + 1;
      grid.faces.push_back({a, c, b});
      grid.faces.push_back({b, c, d});
    }
  for (const char* format : {"binary_little_endian", "binary_big_endian", "ascii"}) {
    CAPTURE(format);
    const std::string text = as_ply(grid, {format, "double"});
    const std::string path = temp_file(text, ".ply");
    const Scene a = mesh_scene(parse_mesh(text, path)), b = read_scene(path);
    REQUIRE(a.polygons.size() == 2 * (n - 1) * (n - 1));
    same_scene(a, b);
    // Cut anywhere: both readers fail alike.
    for (std::size_t cut : {text.size() / 3, text.size() / 2 + 7, text.size() - 5}) {
      const std::string part = text.substr(0, cut);
      std::ofstream(path, std::ios::binary | std::ios::trunc) << part;
      CAPTURE(cut);
      CHECK(input_error([&] { parse_mesh(part, path); }) == input_error([&] { read_scene(path); }));
    }
    std::remove(path.c_str());
  }
}

TEST_CASE("mesh input: a stream (standard input) is told PLY by its first line, and has no size to check",
          "[exact][parse][mesh][stdin]") {
  const MeshText m = sample_mesh();
  const Scene off = parse_off(as_off(m), "m.off");
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    CAPTURE(format);
    const std::string text = as_ply(m, {format, "float"});
    std::istringstream in(text);
    const Scene s = read_scene(in, "stdin");
    same_scene(off, s);
    CHECK(s.source == "stdin");
    // Cut short: found while reading (nothing was reserved ahead).
    std::istringstream cut(text.substr(0, text.size() - 14));  // into the last face
    Watch w;
    const std::string e = input_error([&] { read_scene(cut, "stdin"); });
    CHECK(w.largest() < (std::size_t{1} << 21));  // the reader's buffer, nothing more
    CHECK_THAT(e, Catch::StartsWith("stdin"));
    if (std::string(format) != "ascii")
      CHECK_THAT(e, Catch::Contains("(face 8 of 9)") && Catch::Contains("the file ends inside"));
  }
  // A list count of 2^31 - 1 from a stream: the list grows only as values come.
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty double x\n"
                           "property double y\nproperty double z\nelement face 1\n"
                           "property list int uint vertex_indices\nend_header\n";
  std::istringstream big(head + ply_bytes("int", 2147483647, false) + std::string(40, '\0'));
  Watch w;
  CHECK_THAT(input_error([&] { read_scene(big, "stdin"); }),
             Catch::Contains("vertex index 0 out of range (0 vertices)"));
  CHECK(w.largest() < (std::size_t{1} << 21));
}
