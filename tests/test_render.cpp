// Pictures of what the library computes (issue 11, item 5): every pixel of a
// view is compared with CGAL's exact ray shooting, and the picture files
// decode back to the pixels they were made from.
#include "checker/checker.hpp"
#include "exact/tools/pictures/export.hpp"
#include "exact/tools/pictures/image_io.hpp"
#include "exact/tools/pictures/palette.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tools/ray_shoot.hpp"
#include "exact/tools/pictures/render.hpp"
#include "exact/tools/pictures/scene_picture.hpp"
#include "exact/tools/tree_file.hpp"
#include "exact/tree/tree_io.hpp"
#include "support.hpp"

#include <catch2/catch.hpp>
#include <zlib.h>

#include <regex>
#include <set>
#include <sstream>

using namespace psp;
using namespace psp::test;

namespace {

PspTree tree_of(const Scene& s, const Window& w, Trim mode) {
  PipelineOptions o;
  o.leaves.skeleton = false;
  o.leaves.emptiness = mode == Trim::G || mode == Trim::CG || mode == Trim::CGV;
  return trim(build_tree(s, w, o).tree, mode);
}

// The independent answer: CGAL's first hit beyond the eye (t > 0; the eye is
// on the window's plane and every polygon above it), smallest id on a tie.
int cgal_first(const Scene& s, const Point3& eye, const Point3& d) {
  const Point3 q{eye.x + d.x, eye.y + d.y, eye.z + d.z};
  int best = -1;
  Rat t;
  for (const Hit& h : cgal_hits(eye, q, s))
    if (h.t > 0 && (best < 0 || h.t < t)) best = h.polygon, t = h.t;
  return best;
}

struct Compared {
  long pixels = 0, by_tree = 0, by_rays = 0, boundary = 0, wrong = 0;
};

// Pixel for pixel against CGAL -- the boundary pixels too: the tree has no
// answer on a split hyperplane, and there the view's answer is the library's
// own exact ray shooting (closed polygons), which CGAL's closed triangles
// must agree with. So nothing is left unchecked; the boundary pixels are
// also counted, to see that they are rare in generic scenes.
Compared compare_with_cgal(const PspTree& tree, const Scene& s, const ViewOptions& o) {
  const View v = render_view(tree, s, o);
  Compared c;
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      const ViewPixel& px = v.at(i, j);
      const int want = cgal_first(s, o.eye, pixel_direction(o, i, j));
      ++c.pixels;
      c.by_tree += px.by_tree;
      c.by_rays += !px.by_tree;
      c.boundary += px.on_boundary;
      if (px.visible != want) {
        ++c.wrong;
        UNSCOPED_INFO("pixel " << i << "," << j << ": view says " << px.visible << ", CGAL " << want
                               << (px.by_tree ? " (tree)" : " (ray shooting)"));
      }
      // The tree answers wherever its leaf applies.
      if (!px.by_tree) CHECK(px.on_boundary);
      if (px.leaf < 0) CHECK(!px.by_tree);
    }
  CHECK(c.boundary == v.boundary_pixels);
  return c;
}

// Window [-1,1]^2 at z = 0, eye at the origin; 40 x 40 pixels see
// u_i = (2i - 39)/40. Overlapping (in the view) convex polygons, all
// disjoint in space: a quad at z = 40 whose edge x = 1 lies exactly on the
// rays of column 20 (u = 1/40), a pentagon in front of part of it (in the
// view it covers that edge for w in [-0.0875, 0.1525]), a tilted triangle
// behind, and a small triangle with a vertex exactly on pixel (25, 15)'s ray.
const char* kOverlapScene =
    "OFF\n15 4 0\n"
    "1 -10 40\n20 -10 40\n20 10 40\n1 10 40\n"
    "-14 -6 20\n-2 -8 20\n2 2 20\n-8 9 20\n-17 3 20\n"
    "-30 -30 60\n30 -25 80\n0 30 70\n"
    "11/4 -9/4 10\n6 -3 10\n4 1 10\n"
    "4 0 1 2 3\n5 4 5 6 7 8\n3 9 10 11\n3 12 13 14\n";

}  // namespace

TEST_CASE("view of a random SPEC scene equals exact ray shooting, pixel for pixel", "[render]") {
  RandomSceneOptions ro;
  ro.triangles = 6;
  ro.seed = 3;
  ro.size = 4096;
  const Scene s = random_scene(ro);
  const Window w = spec_window(Int(ro.size));
  ViewOptions o;
  o.eye = {Rat(2048), Rat(2048), w.z};
  o.width = o.height = 40;
  for (Trim mode : {Trim::V, Trim::CGV, Trim::CG}) {
    INFO("trim " << to_string(mode));
    const Compared c = compare_with_cgal(tree_of(s, w, mode), s, o);
    CHECK(c.wrong == 0);
    CHECK(c.pixels == 1600);
    // Generic rays almost never lie on a boundary.
    CHECK(c.boundary * 50 <= c.pixels);
    CHECK(c.by_tree + c.by_rays == c.pixels);
  }
  // A view from off-centre with a narrower field.
  o.eye = {Rat(1000), Rat(3001, 2), w.z};
  o.half_width = Rat(3, 5);
  o.width = 30;
  o.height = 20;
  const PspTree v_tree = tree_of(s, w, Trim::V);
  CHECK(compare_with_cgal(v_tree, s, o).wrong == 0);
  // Not generic: an eye chosen so that pixel (20, 20)'s ray passes exactly
  // through a vertex of the scene (eye = vertex - (vertex.z - z0) d): that
  // ray meets two edge lines, a boundary, and is still answered exactly.
  o.width = o.height = 40;
  o.half_width = 1;
  const Point3 d = pixel_direction(o, 20, 20);
  bool placed = false;
  for (const auto& p : s.polygons)
    for (const Point3& x : p.vertices) {
      const Rat t = x.z - w.z;
      o.eye = {x.x - t * d.x, x.y - t * d.y, w.z};
      if (!placed && view_problem(w, o).empty()) {
        placed = true;
        const Compared c = compare_with_cgal(v_tree, s, o);
        CHECK(c.wrong == 0);
        CHECK(c.boundary >= 1);
        CHECK(render_view(v_tree, s, o).at(20, 20).on_boundary);
      }
    }
  CHECK(placed);
}

TEST_CASE("view of overlapping convex polygons, boundary rays included, equals ray shooting", "[render]") {
  const Scene s = scene_from_text(kOverlapScene);
  const Window w = parse_window("-1,-1,1,1,0");
  ViewOptions o;
  o.eye = {0, 0, 0};
  o.width = o.height = 40;
  for (Trim mode : {Trim::V, Trim::CGV, Trim::None}) {
    INFO("trim " << to_string(mode));
    const PspTree tree = tree_of(s, w, mode);
    const Compared c = compare_with_cgal(tree, s, o);
    CHECK(c.wrong == 0);
    const View v = render_view(tree, s, o);
    // The rays of column 20 graze the quad's edge x = 1 (rows 15..24 have
    // w in [-9/40, 9/40], inside the edge's |y| <= 10 at z = 40): on a
    // boundary, yet they see the closed quad where the pentagon is not in
    // front (rows 15..17 and 23..24).
    for (int j : {15, 16, 17, 23, 24}) {
      CHECK(v.at(20, j).on_boundary);
      CHECK(v.at(20, j).visible == 0);
    }
    CHECK(v.at(20, 20).on_boundary);
    CHECK(v.at(20, 20).visible == 1);
    CHECK(v.at(25, 15).on_boundary);  // through the small triangle's vertex
    CHECK(v.at(25, 15).visible == 3);
    std::set<int> seen(v.polygons_seen.begin(), v.polygons_seen.end());
    CHECK(seen == std::set<int>{0, 1, 2, 3});
    CHECK(v.boundary_pixels >= 10);
  }
}

TEST_CASE("the library's closed ray shooting on edges and vertices", "[render]") {
  const Scene s = scene_from_text(kOverlapScene);
  const Point3 eye{0, 0, 0};
  // Through the quad's edge point (1, -5, 40) and its corner (20, 10, 40).
  CHECK(first_closed_hit(s, eye, {Rat(1, 40), Rat(-1, 8), 1}).polygon == 0);
  CHECK(first_closed_hit(s, eye, {Rat(1, 2), Rat(1, 4), 1}).polygon == 0);
  CHECK(first_closed_hit(s, eye, {Rat(1, 2) + Rat(1, 1000), Rat(1, 4), 1}).polygon != 0);  // past the corner
  for (const Point3& d : {Point3{Rat(1, 40), Rat(-1, 8), 1}, Point3{Rat(1, 2), Rat(1, 4), 1}, Point3{Rat(-1, 3), Rat(1, 7), 1},
                          Point3{Rat(1, 2) + Rat(1, 1000), Rat(1, 4), 1}})
    CHECK(first_closed_hit(s, eye, d).polygon == cgal_first(s, eye, d));
  // Backwards: nothing.
  CHECK(first_closed_hit(s, eye, {0, 0, -1}).polygon == -1);
  // A ray in the small triangle's plane z = 10 meets it along a segment:
  // its first point (x = 37/13 on the line y = -2) counts.
  const RayHit h = first_closed_hit(s, Point3{0, -2, 10}, {1, 0, 0});
  CHECK(h.polygon == 3);
  CHECK(h.t == Rat(37, 13));
}

TEST_CASE("view problems are named", "[render]") {
  const Window w = parse_window("0,0,4,4,1");
  ViewOptions o;
  o.eye = {2, 2, 1};
  CHECK(view_problem(w, o).empty());
  o.eye = {0, 2, 1};
  CHECK(view_problem(w, o).find("strictly inside") != std::string::npos);
  o.eye = {5, 2, 1};
  CHECK(!view_problem(w, o).empty());
  o.eye = {2, 2, 2};
  CHECK(view_problem(w, o).find("plane") != std::string::npos);
  o.eye = {2, 2, 1};
  o.half_width = 0;
  CHECK(!view_problem(w, o).empty());
  o.half_width = 1;
  o.width = 0;
  CHECK(!view_problem(w, o).empty());
}

TEST_CASE("a tree read back from its file renders the same view", "[render]") {
  const Scene s = scene_from_text(kOverlapScene);
  const Window w = parse_window("-1,-1,1,1,0");
  ViewOptions o;
  o.eye = {Rat(1, 3), Rat(-1, 5), 0};
  o.width = o.height = 24;
  for (Trim mode : {Trim::V, Trim::CG}) {
    const PspTree tree = tree_of(s, w, mode);
    std::istringstream in(tree_text(tree, mode, false));
    const PspTree back = tree_from_file(s, check::read_tree_file(in, "t"));
    const View a = render_view(tree, s, o), b = render_view(back, s, o);
    for (size_t k = 0; k < a.pixels.size(); ++k) {
      CHECK(a.pixels[k].visible == b.pixels[k].visible);
      CHECK(a.pixels[k].on_boundary == b.pixels[k].on_boundary);
    }
    CHECK(a.leaves_seen == b.leaves_seen);
  }
}

namespace {

std::uint32_t u32(const std::string& s, size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

// A minimal PNG reader for the files png_bytes writes (8-bit RGB, no
// interlace): checks the signature, every chunk's CRC, inflates the IDATs
// and undoes the row filters (0..4, all of them, so a writer change to
// other filters is still read right).
Image decode_png(const std::string& png) {
  REQUIRE(png.size() > 8);
  REQUIRE(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  size_t at = 8;
  int w = 0, h = 0;
  std::string idat;
  bool end = false;
  while (at + 12 <= png.size() && !end) {
    const std::uint32_t len = u32(png, at);
    const std::string type = png.substr(at + 4, 4);
    REQUIRE(at + 12 + len <= png.size());
    const std::string data = png.substr(at + 8, len);
    const auto crc = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(png.data() + at + 4), len + 4);
    CHECK(static_cast<std::uint32_t>(crc) == u32(png, at + 8 + len));
    if (type == "IHDR") {
      w = static_cast<int>(u32(data, 0));
      h = static_cast<int>(u32(data, 4));
      CHECK(data.substr(8) == std::string("\x08\x02\x00\x00\x00", 5));
    } else if (type == "IDAT") {
      idat += data;
    } else if (type == "IEND") {
      end = true;
    }
    at += 12 + len;
  }
  CHECK(end);
  CHECK(at == png.size());
  const size_t stride = 3 * static_cast<size_t>(w);
  std::string raw(static_cast<size_t>(h) * (stride + 1), '\0');
  uLongf size = static_cast<uLongf>(raw.size());
  REQUIRE(uncompress(reinterpret_cast<Bytef*>(&raw[0]), &size, reinterpret_cast<const Bytef*>(idat.data()),
                     static_cast<uLong>(idat.size())) == Z_OK);
  REQUIRE(size == raw.size());
  Image img(w, h, Rgb{});
  std::vector<int> prev(stride, 0), cur(stride);
  for (int y = 0; y < h; ++y) {
    const int filter = static_cast<unsigned char>(raw[static_cast<size_t>(y) * (stride + 1)]);
    REQUIRE(filter <= 4);
    for (size_t x = 0; x < stride; ++x) {
      const int byte = static_cast<unsigned char>(raw[static_cast<size_t>(y) * (stride + 1) + 1 + x]);
      const int a = x >= 3 ? cur[x - 3] : 0, b = prev[x], c = x >= 3 ? prev[x - 3] : 0;
      int pred = 0;
      if (filter == 1) pred = a;
      if (filter == 2) pred = b;
      if (filter == 3) pred = (a + b) / 2;
      if (filter == 4) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      cur[x] = (byte + pred) & 0xff;
    }
    for (int x = 0; x < w; ++x)
      img.at(x, y) = {static_cast<std::uint8_t>(cur[3 * x]), static_cast<std::uint8_t>(cur[3 * x + 1]),
                      static_cast<std::uint8_t>(cur[3 * x + 2])};
    prev = cur;
  }
  return img;
}

}  // namespace

TEST_CASE("the view's PNG decodes to its pixels, and its colours are the answers", "[render]") {
  const Scene s = scene_from_text(kOverlapScene);
  const Window w = parse_window("-1,-1,1,1,0");
  ViewOptions o;
  o.eye = {0, 0, 0};
  o.width = 40;
  o.height = 30;
  const View v = render_view(tree_of(s, w, Trim::V), s, o);
  const Image img = view_image(v);
  const Image back = decode_png(png_bytes(img));
  REQUIRE(back.width == 40);
  REQUIRE(back.height == 30);
  CHECK(back.pixels == img.pixels);
  long plain = 0;
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      const ViewPixel& px = v.at(i, j);
      if (px.on_boundary) {
        CHECK(back.at(i, j) == kBoundaryMarker);
      } else if (!px.leaf_edge) {
        CHECK(back.at(i, j) == polygon_colour(px.visible));
        ++plain;
      }
    }
  CHECK(plain > 600);
  // Leaf edges: a pixel whose right neighbour is in another leaf.
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i + 1 < o.width; ++i)
      if (v.at(i, j).leaf != v.at(i + 1, j).leaf) CHECK(v.at(i, j).leaf_edge);
  // Distinct colours for the first polygons, none the marker's.
  for (int a = 0; a < 24; ++a) {
    CHECK(polygon_colour(a) != kBoundaryMarker);
    CHECK(polygon_colour(a) != kBackground);
    for (int b = 0; b < a; ++b) CHECK(polygon_colour(a) != polygon_colour(b));
  }
}

TEST_CASE("the view's SVG: run-length rectangles covering each row once", "[render]") {
  const Scene s = scene_from_text(kOverlapScene);
  const Window w = parse_window("-1,-1,1,1,0");
  ViewOptions o;
  o.eye = {0, 0, 0};
  o.width = o.height = 40;
  const View v = render_view(tree_of(s, w, Trim::V), s, o);
  const std::string svg = view_svg(v);
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("</svg>\n") == svg.size() - 7);
  const std::regex rect(R"re(<rect x="(\d+)" y="(\d+)" width="(\d+)" height="1" fill="#[0-9a-f]{6}" class="([^"]*)"/>)re");
  std::vector<long> covered(static_cast<size_t>(o.height), 0);
  long rects = 0, boundary = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), rect); it != std::sregex_iterator(); ++it) {
    const int x = std::stoi((*it)[1]), y = std::stoi((*it)[2]), width = std::stoi((*it)[3]);
    REQUIRE(y < o.height);
    // Each run is one class, the class of its first pixel.
    for (int i = x; i < x + width; ++i) {
      const ViewPixel& px = v.at(i, y);
      const std::string cls = (*it)[4];
      if (px.on_boundary) CHECK(cls == "boundary");
      else CHECK(cls.rfind(px.visible >= 0 ? "poly-" + std::to_string(px.visible) : "none", 0) == 0);
    }
    CHECK(covered[static_cast<size_t>(y)] == x);  // runs are in order, without gaps or overlaps
    covered[static_cast<size_t>(y)] += width;
    ++rects;
    if ((*it)[4] == "boundary") boundary += width;
  }
  for (long c : covered) CHECK(c == o.width);
  // Every element is a rect we matched (plus the comment).
  size_t opened = 0;
  for (size_t at = 0; (at = svg.find("<rect", at)) != std::string::npos; ++at) ++opened;
  CHECK(static_cast<long>(opened) == rects);
  CHECK(boundary == v.boundary_pixels);
  CHECK(rects < o.width * o.height / 3);  // run-length, not one per pixel
}

TEST_CASE("exports: DOT of the top levels, OBJ and PLY with visible/hidden and segments", "[render]") {
  const Scene s = scene_from_text(kOverlapScene);
  const Window w = parse_window("-1,-1,1,1,0");
  const PspTree tree = tree_of(s, w, Trim::V);
  // DOT: every node of depth <= 2 (at most 7), edges between them.
  const std::string dot = tree_dot(tree, 2);
  CHECK(dot.rfind("digraph", 0) == 0);
  const std::regex decl(R"(\n  n\d+ \[)"), edge(R"( -> n\d+)");
  const auto count = [](const std::string& t, const std::regex& r) {
    return std::distance(std::sregex_iterator(t.begin(), t.end(), r), std::sregex_iterator());
  };
  const long nodes = count(dot, decl), edges = count(dot, edge);
  CHECK(nodes >= 3);
  CHECK(nodes <= 7);
  CHECK(edges == nodes - 1);
  CHECK(count(tree_dot(tree, 64), decl) == static_cast<long>(tree.nodes.size()));
  CHECK(tree_dot(tree, 0).find("-node subtree") != std::string::npos);

  const std::vector<Segment> segs = {{Point3{0, 0, 0}, Point3{1, 0, 40}}, {Point3{0, 0, 0}, Point3{0, 0, 60}}};
  const std::string obj = obj_text(s, {0, 3}, segs);
  const auto lines_starting = [](const std::string& t, const std::string& prefix) {
    long n = 0;
    std::istringstream in(t);
    for (std::string l; std::getline(in, l);) n += l.rfind(prefix, 0) == 0;
    return n;
  };
  CHECK(lines_starting(obj, "v ") == 15 + 4);
  CHECK(lines_starting(obj, "f ") == 4);
  CHECK(lines_starting(obj, "l ") == 2);
  const auto vis = obj.find("g visible\n"), hid = obj.find("g hidden\n"), seg = obj.find("g segments\n");
  REQUIRE(vis != std::string::npos);
  REQUIRE(hid != std::string::npos);
  REQUIRE(seg != std::string::npos);
  CHECK(obj.substr(vis, hid - vis).find("# polygon 3\nf 13 14 15\n") != std::string::npos);
  CHECK(obj.substr(hid, seg - hid).find("# polygon 1\nf 5 6 7 8 9\n") != std::string::npos);
  CHECK(obj.find("l 16 17\nl 18 19\n") != std::string::npos);

  const std::string ply = ply_text(s, {0, 3}, segs);
  CHECK(ply.rfind("ply\nformat ascii 1.0\n", 0) == 0);
  CHECK(ply.find("element vertex 19\n") != std::string::npos);
  CHECK(ply.find("element face 4\n") != std::string::npos);
  CHECK(ply.find("element edge 2\n") != std::string::npos);
  const std::string body = ply.substr(ply.find("end_header\n") + 11);
  std::istringstream in(body);
  std::vector<std::string> rows;
  for (std::string l; std::getline(in, l);) rows.push_back(l);
  REQUIRE(rows.size() == 19 + 4 + 2);
  const Rgb c3 = polygon_colour(3);
  CHECK(rows[19 + 3] == "3 12 13 14 " + std::to_string(c3.r) + " " + std::to_string(c3.g) + " " +
                            std::to_string(c3.b) + " 1");
  CHECK(rows[19 + 1].rfind("5 4 5 6 7 8 170 170 170 0", 0) == 0);
  CHECK(rows[23] == "15 16 20 20 20");
}

TEST_CASE("the scene picture draws every polygon, the window and the eye", "[render]") {
  const Scene s = scene_from_text(kOverlapScene);
  const Window w = parse_window("-1,-1,1,1,0");
  ScenePictureOptions o;
  o.width = 200;
  o.height = 150;
  ViewOptions v;
  v.eye = {0, 0, 0};
  o.view = v;
  const std::string svg = scene_svg(s, w, o);
  const std::regex poly(R"(<polygon [^>]*class="polygon poly-\d+"/>)");
  CHECK(std::distance(std::sregex_iterator(svg.begin(), svg.end(), poly), std::sregex_iterator()) == 4);
  CHECK(svg.find("class=\"window\"") != std::string::npos);
  CHECK(svg.find("class=\"eye\"") != std::string::npos);
  const Image img = scene_image(s, w, o);
  REQUIRE(img.width == 200);
  long coloured = 0;
  for (const Rgb& c : img.pixels) coloured += c != Rgb{255, 255, 255};
  CHECK(coloured > 600);  // the polygons cover a fair part of the picture
  CHECK(decode_png(png_bytes(img)).pixels == img.pixels);
}
