// A tree whose header is any convex source polygon (issue 12, item 1): the
// window and its four corners give the same tree and files; exact rigid maps
// of scene and source give the same tree (rotations) or its mirror image;
// the CGV tree of a tilted source sees what psp::visible and psp::pvs say;
// its trees of every trim are certified and VERIFIED, and a tampered source
// line is rejected with its reason; lines and views through the source.
#include "support.hpp"

#include "checker/checker.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/source.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/visible.hpp"
#include "exact/tools/pictures/render.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tools/ray_shoot.hpp"
#include "exact/tree/query.hpp"
#include "exact/tree/tree_io.hpp"
#include "fuzz/certified.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <sstream>

using namespace psp;

namespace {

const Trim kAll[] = {Trim::None, Trim::C, Trim::G, Trim::CG, Trim::V, Trim::CGV};

// The base tree (emptiness decided, as G and CGV need) and one trim of it.
PspTree base_tree(const Scene& s, const Source& src) {
  PipelineOptions o;
  o.leaves.emptiness = true;
  o.leaves.skeleton = false;
  return build_tree(s, src, o).tree;
}

// A hexagon in the tilted plane x + y + 4z = -10, counter-clockwise about
// (1, 1, 4), given with a repeated vertex and a vertex on an edge: six
// corners. Every point of [0, 64]^3 is strictly beyond it.
std::vector<Point3> hexagon_vertices() {
  std::vector<Point3> v;
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{
           {22, 32}, {27, 23}, {32, 23}, {37, 23}, {37, 23}, {42, 32}, {37, 41}, {27, 41}})
    v.push_back({Rat(a), Rat(b), Rat(-10 - a - b) / 4});
  return v;
}

// A random scene in [0, 64]^3, a square that blocks part of the view and a
// small square just above it, in its shadow from the whole source.
Scene scene_of_seed(std::uint64_t seed, int n) {
  Scene s = random_scene(n, seed, 64);
  s.polygons.push_back(test::polygon_of({{26, 26, 2}, {38, 26, 2}, {38, 38, 2}, {26, 38, 2}}));
  const Rat h = Rat(17) / 8;
  s.polygons.push_back(test::polygon_of({{31, 31, h}, {33, 31, h}, {33, 33, h}, {31, 33, h}}));
  return s;
}

using test::all_frames;
using test::Frame;

// The leaf labels of a tree as a multiset, directions multiplied by `flip`.
std::map<std::vector<std::pair<int, int>>, long> labels(const PspTree& t, int flip) {
  std::map<std::vector<std::pair<int, int>>, long> out;
  for (const auto& n : t.nodes) {
    if (!n.is_leaf()) continue;
    std::vector<std::pair<int, int>> l;
    for (const auto& s : n.stabs) l.emplace_back(s.polygon, s.direction * flip);
    ++out[l];
  }
  return out;
}

check::Verdict check_texts(const Scene& s, const std::string& tree, const std::string& cert) {
  std::istringstream t(tree), c(cert);
  return check::check(s, t, "tree", &c, "certificate");
}

// The text with its header line (the third line) replaced.
std::string with_header(const std::string& text, const std::string& header) {
  const size_t a = text.find('\n', text.find('\n') + 1) + 1, b = text.find('\n', a);
  return text.substr(0, a) + header + text.substr(b);
}

}  // namespace

TEST_CASE("tree source: a window and its four corners give the same tree and files, every trim",
          "[tree][source]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene s = random_scene(4, seed);
    const Window w = default_window(s);
    // The corners with a repeated and a collinear vertex: the same four corners.
    const Point3 a{w.x0, w.y0, w.z}, b{w.x1, w.y0, w.z}, c{w.x1, w.y1, w.z}, d{w.x0, w.y1, w.z};
    const Point3 mid{(w.x0 + w.x1) / 2, w.y0, w.z};
    const Source corners = make_source({a, mid, b, b, c, d});
    REQUIRE(window_of(corners));
    CHECK(to_string(*window_of(corners)) == to_string(w));
    // The same square from another corner: no window, the same tree.
    const Source turned = make_source({b, c, d, a});
    CHECK_FALSE(window_of(turned));
    const PspTree tw = base_tree(s, source_of(w)), ts = base_tree(s, corners), tt = base_tree(s, turned);
    for (const Trim m : kAll) {
      CAPTURE(seed, to_string(m));
      const PspTree x = timed_trim(tw, m).tree, y = timed_trim(ts, m).tree, z = timed_trim(tt, m).tree;
      CHECK(first_difference(x, y) == "");
      CHECK(first_difference(x, z) == "");
      CHECK(tree_text(x, m, m == Trim::None) == tree_text(y, m, m == Trim::None));
      const std::string turned_text = tree_text(z, m, m == Trim::None);
      CHECK(turned_text.rfind("PSPTREE 1.2\n", 0) == 0);
      CHECK(turned_text.find("\nsource 4 ") != std::string::npos);
      // Certificates: byte for byte the window's, and both VERIFIED.
      const auto cw = fuzz::certified_tree(s, w, m), cs = fuzz::certified_tree(s, corners, m);
      REQUIRE(cw.ok);
      REQUIRE(cs.ok);
      CHECK(cw.tree == cs.tree);
      CHECK(cw.cert == cs.cert);
      CHECK(cw.cert.rfind("PSPCERT 1.0\n", 0) == 0);
      const auto ct = fuzz::certified_tree(s, turned, m);
      REQUIRE(ct.ok);
      CHECK(ct.cert.rfind("PSPCERT 1.1\n", 0) == 0);
      CHECK(check_texts(s, ct.tree, ct.cert).verified);
    }
  }
}

TEST_CASE("tree source: exact rigid maps of a tilted hexagon and its scene give the same tree or its mirror",
          "[tree][source][symmetry]") {
  const std::vector<Point3> hex = hexagon_vertices();
  const Source source = make_source(hex);
  REQUIRE(source.corners.size() == 6);  // the repeat and the vertex on an edge are gone
  CHECK_FALSE(window_of(source));
  const Scene s = scene_of_seed(2, 4);
  REQUIRE_FALSE(visibility_unsupported(s, source));
  const PspTree base = base_tree(s, source);
  std::vector<PspTree> trees;
  for (const Trim m : kAll) trees.push_back(timed_trim(base, m).tree);
  REQUIRE(trees[0].stats().leaves > 20);
  const auto frames = all_frames();
  long rotations = 0, mirrors = 0;
  for (size_t i = 0; i < frames.size(); i += 3) {
    const Frame& f = frames[i];
    // The scene's polygons keep their vertex order (the insertion order);
    // a mirror turns the source over, so its vertices are reversed to keep
    // its normal the image of n_S.
    Scene ms;
    for (const auto& p : s.polygons) {
      std::vector<Point3> v;
      for (const auto& x : p.vertices) v.push_back(f(x));
      ms.polygons.push_back(test::polygon_of(v));
    }
    std::vector<Point3> sv;
    for (const auto& x : hex) sv.push_back(f(x));
    if (f.mirrors()) std::reverse(sv.begin(), sv.end());
    const Source msrc = make_source(sv);
    const PspTree mbase = base_tree(ms, msrc);
    for (size_t k = 0; k < std::size(kAll); ++k) {
      CAPTURE(i, to_string(kAll[k]));
      const PspTree t = timed_trim(mbase, kAll[k]).tree;
      const TreeStats a = trees[k].stats(), b = t.stats();
      CHECK(a.nodes == b.nodes);
      CHECK(a.leaves == b.leaves);
      CHECK(a.transparent_leaves == b.transparent_leaves);
      CHECK(a.height == b.height);
      // A rotation keeps every side; a mirror negates every side (edge
      // splits swap their children, stabbing directions flip).
      CHECK(labels(trees[k], f.mirrors() ? -1 : 1) == labels(t, 1));
      if (!f.mirrors()) CHECK(first_difference(trees[k], t) == "");
    }
    (f.mirrors() ? mirrors : rotations) += 1;
  }
  CHECK(rotations + mirrors == 16);
  CHECK(rotations >= 4);
  CHECK(mirrors >= 4);
}

TEST_CASE("tree source: the CGV tree of a tilted source sees what psp::visible and psp::pvs say",
          "[tree][source][oracle]") {
  const Source source = make_source(hexagon_vertices());
  long seen = 0, faces = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene s = scene_of_seed(seed, 5);
    const std::vector<int> v = test::cgv_visible_faces(s, source);
    const PvsResult all = pvs(s, source, scene_objects(s));
    REQUIRE(all.entries.size() == s.polygons.size());
    for (int f = 0; f < static_cast<int>(s.polygons.size()); ++f) {
      CAPTURE(seed, f);
      const bool tree = std::binary_search(v.begin(), v.end(), f);
      CHECK(visible_from(s, source, {f}).visible == tree);
      CHECK(all.entries[static_cast<size_t>(f)].answer.visible == tree);
      seen += tree;
      ++faces;
    }
  }
  CHECK(seen > 3);
  CHECK(seen < faces);  // the square hides something
}

TEST_CASE("tree source: a general source's trees of every trim are VERIFIED; tampered source lines are rejected",
          "[tree][source][checker]") {
  const Source source = make_source(hexagon_vertices());
  const Scene s = scene_of_seed(3, 3);
  for (const Trim m : kAll) {
    CAPTURE(to_string(m));
    const auto c = fuzz::certified_tree(s, source, m);
    REQUIRE(c.ok);
    CHECK(c.uncertified == 0);
    CHECK(c.tree.rfind("PSPTREE 1.2\n", 0) == 0);
    CHECK(c.cert.rfind("PSPCERT 1.1\n", 0) == 0);
    const check::Verdict v = check_texts(s, c.tree, c.cert);
    CHECK(v.verified);
    CHECK(v.message.find("VERIFIED") != std::string::npos);
  }
  const auto c = fuzz::certified_tree(s, source, Trim::CG);
  REQUIRE(c.ok);
  const std::string line = c.tree.substr(c.tree.find("\nsource ") + 1, c.tree.find('\n', c.tree.find("\nsource ") + 1) -
                                                                            c.tree.find("\nsource "));
  CAPTURE(line);
  // The same corners with a repeated vertex: the same header, the same tree.
  {
    const std::string first = line.substr(9, line.find(' ', 9) - 9);  // "source 6 " then corner 0
    std::string repeated = "source 7 " + first + line.substr(8);
    repeated.pop_back();  // the newline
    CHECK(check_texts(s, with_header(c.tree, repeated), c.cert).verified);
  }
  // Every error of the tree reader is one of format (exit 2); the
  // certificate's geometric ones are rejections (exit 1).
  struct Case {
    std::string header, reason;
    bool geometric;
  };
  const std::vector<Case> cases = {
      {"source 3 0,0,0 1,0,0 0,1,1/0", "denominator", false},
      {"source 3 0,0,0 1,0,0 0,1", "must be x,y,z", false},
      {"source 3 0,0,0 1,0,0 0,1,0,5", "must be x,y,z", false},
      {"source 3 0,0,0 1,0,0", "lists 2 corners", false},
      {"source 2 0,0,0 1,0,0", "out of range", true},
      {"source 1025 0,0,0", "out of range", true},
      {"source", "corner count", false},
      {"source 4 0,0,0 1,0,0 1,1,1 0,1,0", "not planar", true},
      {"source 4 0,0,0 4,0,0 1,1,0 0,4,0", "not convex", true},
      {"source 4 0,0,0 1,0,0 2,0,0 1,0,0", "the source line", true},
      {"source 3 0,0,0 0,0,0 1,1,1", "three distinct", true},
      {"source 4 0,0,0 1,0,0 2,0,0 3,0,0", "collinear", true},
      {"sourc 3 0,0,0 1,0,0 0,1,0", "expected 'window' or 'source'", false},
      // Valid polygons, but not the certificate's header.
      {"source 3 0,0,-10 10,0,-10 0,10,-10", "header", true},
      {"window 0 0 64 64 -16", "header", true},
  };
  for (const auto& k : cases) {
    CAPTURE(k.header);
    const check::Verdict v = check_texts(s, with_header(c.tree, k.header), c.cert);
    CAPTURE(v.message);
    CHECK_FALSE(v.verified);
    CHECK(v.message.find("REJECTED") != std::string::npos);
    if (k.reason != "header") CHECK(v.malformed);
    if (!k.reason.empty()) CHECK(v.message.find(k.reason) != std::string::npos);
    // The same line in the certificate: a geometric defect is a rejection.
    const check::Verdict w = check_texts(s, c.tree, with_header(c.cert, k.header));
    CAPTURE(w.message);
    CHECK_FALSE(w.verified);
    CHECK(w.malformed == !k.geometric);
    if (!k.reason.empty()) CHECK(w.message.find(k.reason) != std::string::npos);
  }
  // The certificate's header tampered: named.
  const check::Verdict v =
      check_texts(s, c.tree, with_header(c.cert, "source 3 0,0,-10 10,0,-10 0,10,-10"));
  CHECK_FALSE(v.verified);
  CHECK(v.message.find("the certificate's header") != std::string::npos);
}

TEST_CASE("tree source: lines and views through a tilted source", "[tree][source][query]") {
  const Source source = make_source(hexagon_vertices());
  const Scene s = scene_of_seed(1, 4);
  const PspTree cgv = timed_trim(base_tree(s, source), Trim::CGV).tree;
  const PspTree none = base_tree(s, source);
  SplitMix64 g(7);
  long located = 0;
  for (int i = 0; i < 200; ++i) {
    // p strictly inside the source, q ahead of it along n_S, tilted a little.
    Rat x = 0, y = 0, z = 0, total = 0;
    for (const auto& c : source.corners) {
      const Rat w(g.uniform(1, 1000));
      x += w * c.x, y += w * c.y, z += w * c.z, total += w;
    }
    const Point3 p{x / total, y / total, z / total};
    REQUIRE(strictly_inside(source, p));
    const Vec3& n = source.normal;
    const Point3 d{n.x + Rat(g.uniform(0, 40)) - 20, n.y + Rat(g.uniform(0, 40)) - 20, n.z};
    const Point3 q{p.x + d.x, p.y + d.y, p.z + d.z};
    const QueryResult r = query_line(cgv, s, p, q), u = query_line(none, s, p, q);
    REQUIRE(r.in_tree);
    CHECK(r.through_window);
    CHECK_FALSE(query_line(cgv, s, q, p).in_tree);  // against n_S: outside the domain
    if (r.on_boundary || r.leaf < 0) continue;
    const RayHit hit = first_closed_hit(s, p, d);
    CHECK(r.leaf_visible.value_or(-1) == hit.polygon);
    CHECK(u.visible.value_or(-1) == hit.polygon);  // the untrimmed leaf's stabbed set, first beyond the source
    ++located;
  }
  CHECK(located > 150);
  // A small view from the source's centre: every pixel's line in the domain.
  ViewOptions o;
  o.eye = source_centre(source);
  o.width = o.height = 12;
  CHECK(view_problem(source, o) == "");
  const View view = render_view(cgv, s, o);
  CHECK(view.pixels.size() == 144);
  CHECK_FALSE(view.polygons_seen.empty());
  o.eye = source.corners[0];
  CHECK(view_problem(source, o).find("not strictly inside the source") != std::string::npos);
}
