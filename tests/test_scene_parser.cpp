// The scene parser of issue 10: the O(m) face test against a copy of the
// old O(m^2) one on thousands of random small faces, the input limits, the
// streamed reader against the in-memory one, and the shared vertex table.
#include "exact/core/random_scene.hpp"
#include "exact/core/scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <sstream>
#include <unistd.h>

using namespace psp;

namespace {

// ---- The reference: the face test as it was before issue 10, verbatim ----
struct OldVec3 {
  Rat x, y, z;
};
OldVec3 old_sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
OldVec3 old_cross(const OldVec3& a, const OldVec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Rat old_dot3(const OldVec3& a, const OldVec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

std::optional<std::string> old_polygon_defect(const std::vector<Point3>& v) {
  const size_t m = v.size();
  if (m < 3) return "a face needs at least 3 vertices, this one has " + std::to_string(m);
  for (size_t i = 0; i < m; ++i)
    if (v[i] == v[(i + 1) % m])
      return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % m) +
             " of the face coincide (zero-length edge)";
  OldVec3 n{0, 0, 0};
  for (size_t i = 0; i < m; ++i) {
    const Point3& a = v[i];
    const Point3& b = v[(i + 1) % m];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  if (n.x == 0 && n.y == 0 && n.z == 0) {
    for (size_t i = 1; i < m; ++i) {
      const OldVec3 c = old_cross(old_sub(v[i], v[0]), old_sub(v[(i + 1) % m], v[0]));
      if (c.x != 0 || c.y != 0 || c.z != 0)
        return std::string("the face is not convex: it crosses itself (zero signed area)");
    }
    return std::string("the face is degenerate: its vertices are collinear");
  }
  for (size_t i = 0; i < m; ++i)
    if (old_dot3(n, old_sub(v[i], v[0])) != 0)
      return "the face is not planar: vertex " + std::to_string(i) +
             " is off the plane of the others";
  for (size_t i = 0; i < m; ++i) {
    OldVec3 e = old_sub(v[(i + 1) % m], v[i]);
    for (size_t j = 0; j < m; ++j)
      if (old_dot3(old_cross(e, old_sub(v[j], v[i])), n) < 0)
        return "the face is not convex: vertex " + std::to_string(j) + " lies outside edge " +
               std::to_string(i) + "->" + std::to_string((i + 1) % m);
  }
  return std::nullopt;
}
// ---- end of the reference ----

// The kind of a defect, from its message.
std::string kind(const std::optional<std::string>& defect) {
  if (!defect) return "ok";
  for (const char* k : {"at least 3", "coincide", "crosses itself", "collinear", "not planar",
                        "goes round", "doubles back", "not convex"})
    if (defect->find(k) != std::string::npos) {
      // The kinds the old test can give, and the new one's refinements.
      const std::string s = k;
      return s == "goes round" || s == "doubles back" ? "not convex" : s;
    }
  return "unknown: " + *defect;
}

bool pairwise_distinct(const std::vector<Point3>& v) {
  for (size_t i = 0; i < v.size(); ++i)
    for (size_t j = i + 1; j < v.size(); ++j)
      if (v[i] == v[j]) return false;
  return true;
}

using P2 = std::pair<long, long>;

long cross2(const P2& o, const P2& a, const P2& b) {
  return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
}

// Convex hull, counter-clockwise, no collinear points (monotone chain).
std::vector<P2> hull(std::vector<P2> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<P2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// An affine map of the plane into 3-space, of rank 2: integer, or rational
// (then some coordinates are fractions), with normals along every axis
// and both signs.
struct Embedding {
  Rat o[3], u[3], w[3];
  Point3 operator()(const P2& p) const {
    Rat c[3];
    for (int k = 0; k < 3; ++k) c[k] = o[k] + u[k] * p.first + w[k] * p.second;
    return {c[0], c[1], c[2]};
  }
};

Embedding random_embedding(SplitMix64& g) {
  for (;;) {
    Embedding e;
    const bool rational = g.uniform(0, 3) == 0;
    auto coefficient = [&](int lo, int hi) {
      Rat r(g.uniform(lo, hi), rational ? g.uniform(1, 5) : 1);
      r.canonicalize();
      return r;
    };
    for (int k = 0; k < 3; ++k) {
      e.o[k] = coefficient(-9, 9);
      e.u[k] = coefficient(-3, 3);
      e.w[k] = coefficient(-3, 3);
    }
    // The identity-like maps are common, so that projections along x, y and
    // z (either sign) all occur.
    if (g.uniform(0, 2) == 0) {
      const int axis = static_cast<int>(g.uniform(0, 2));
      for (int k = 0; k < 3; ++k) e.u[k] = e.w[k] = 0;
      e.u[(axis + 1) % 3] = g.uniform(0, 1) ? 1 : -1;
      e.w[(axis + 2) % 3] = g.uniform(0, 1) ? 1 : -1;
    }
    const Rat n[3] = {e.u[1] * e.w[2] - e.u[2] * e.w[1], e.u[2] * e.w[0] - e.u[0] * e.w[2],
                      e.u[0] * e.w[1] - e.u[1] * e.w[0]};
    if (n[0] != 0 || n[1] != 0 || n[2] != 0) return e;
  }
}

// A random small face of one of several families (2-D, before embedding).
std::vector<P2> random_face(SplitMix64& g, std::string& family) {
  auto pt = [&](int r) { return P2{g.uniform(-r, r), g.uniform(-r, r)}; };
  const int which = static_cast<int>(g.uniform(0, 9));
  std::vector<P2> f;
  switch (which) {
    case 0: {  // random points on a small grid: everything happens
      family = "random";
      const int m = static_cast<int>(g.uniform(3, 7));
      for (int i = 0; i < m; ++i) f.push_back(pt(2));
      break;
    }
    case 1:
    case 2: {  // convex, possibly reversed, rotated start
      family = "convex";
      std::vector<P2> p;
      for (int i = 0; i < 9; ++i) p.push_back(pt(4));
      f = hull(p);
      if (g.uniform(0, 1)) std::reverse(f.begin(), f.end());
      break;
    }
    case 3: {  // convex with collinear vertices inserted on edges
      family = "collinear";
      std::vector<P2> p;
      for (int i = 0; i < 9; ++i) p.push_back(pt(3));
      for (auto& q : p) q = {2 * q.first, 2 * q.second};
      const auto h = hull(p);
      for (size_t i = 0; i < h.size(); ++i) {
        f.push_back(h[i]);
        const P2& b = h[(i + 1) % h.size()];
        if (g.uniform(0, 1)) f.push_back({(h[i].first + b.first) / 2, (h[i].second + b.second) / 2});
      }
      break;
    }
    case 4: {  // a spike: go along an edge and back part of the way (or beyond)
      family = "spike";
      std::vector<P2> p;
      for (int i = 0; i < 9; ++i) p.push_back(pt(3));
      const auto h = hull(p);
      if (h.size() < 3) return h;
      const size_t at = static_cast<size_t>(g.uniform(0, static_cast<long>(h.size()) - 1));
      for (size_t i = 0; i < h.size(); ++i) {
        f.push_back(h[i]);
        if (i == at) {
          const P2& a = h[i];
          const P2& b = h[(i + 1) % h.size()];
          const long t = g.uniform(1, 3);  // beyond b, then back to b (or not)
          f.push_back({a.first + (b.first - a.first) * (t + 1), a.second + (b.second - a.second) * (t + 1)});
          if (g.uniform(0, 1)) f.push_back({a.first + (b.first - a.first) * t, a.second + (b.second - a.second) * t});
        }
      }
      break;
    }
    case 5: {  // stars {m/k}: pentagram and friends, and the convex k = 1
      family = "star";
      static const P2 ring[] = {{4, 0}, {3, 3}, {0, 4}, {-3, 3}, {-4, 0}, {-3, -3}, {0, -4}, {3, -3}};
      const int m = static_cast<int>(g.uniform(0, 1)) ? 8 : 5;
      std::vector<P2> base;
      if (m == 8) {
        base.assign(ring, ring + 8);
      } else {
        base = {{0, 5}, {-5, 2}, {-3, -4}, {3, -4}, {5, 2}};
      }
      int k = static_cast<int>(g.uniform(1, m - 1));
      for (int i = 0, at = 0; i < m; ++i, at = (at + k) % m) f.push_back(base[static_cast<size_t>(at)]);
      break;
    }
    case 6: {  // a convex face listed two or three times: goes round k times
      family = "wound";
      std::vector<P2> p;
      for (int i = 0; i < 7; ++i) p.push_back(pt(4));
      const auto h = hull(p);
      const int k = static_cast<int>(g.uniform(1, 3));
      for (int r = 0; r < k; ++r) f.insert(f.end(), h.begin(), h.end());
      break;
    }
    case 7: {  // convex with one vertex moved by one: often just not convex
      family = "perturbed";
      std::vector<P2> p;
      for (int i = 0; i < 9; ++i) p.push_back(pt(4));
      f = hull(p);
      if (f.empty()) return f;
      auto& q = f[static_cast<size_t>(g.uniform(0, static_cast<long>(f.size()) - 1))];
      q.first += g.uniform(-1, 1);
      q.second += g.uniform(-1, 1);
      break;
    }
    default: {  // convex with a repeated vertex somewhere, consecutive or not
      family = "repeated";
      std::vector<P2> p;
      for (int i = 0; i < 9; ++i) p.push_back(pt(3));
      f = hull(p);
      if (f.empty()) return f;
      const size_t from = static_cast<size_t>(g.uniform(0, static_cast<long>(f.size()) - 1));
      const size_t to = static_cast<size_t>(g.uniform(0, static_cast<long>(f.size())));
      f.insert(f.begin() + static_cast<long>(to), f[from]);
      break;
    }
  }
  return f;
}

Polygon owned(const std::vector<Point3>& v) {
  Polygon p;
  p.vertices = PolygonVertices(v);
  return p;
}

std::string temp_file(const std::string& text, const std::string& suffix = ".off") {
  char name[] = "/tmp/psp-scene-parser-XXXXXX";
  const int fd = mkstemp(name);
  REQUIRE(fd >= 0);
  close(fd);
  const std::string path = std::string(name) + suffix;
  std::rename(name, path.c_str());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("scene faces: the O(m) test agrees with the old O(m^2) one on random faces",
          "[exact][parse][scene]") {
  SplitMix64 g(20261216);
  std::map<std::string, std::map<std::string, long>> seen;  // family -> kind -> count
  long wound = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    std::string family;
    const std::vector<P2> f2 = random_face(g, family);
    const Embedding e = random_embedding(g);
    std::vector<Point3> v;
    for (const auto& p : f2) v.push_back(e(p));
    // Sometimes lift one vertex off the plane.
    if (!v.empty() && g.uniform(0, 11) == 0) {
      v[static_cast<size_t>(g.uniform(0, static_cast<long>(v.size()) - 1))].z += 1;
      family += "+lifted";
    }
    const auto old = old_polygon_defect(v);
    const auto now = polygon_defect(owned(v));
    std::string points;
    for (const auto& p : v) points += "(" + to_string(p.x) + "," + to_string(p.y) + "," + to_string(p.z) + ") ";
    CAPTURE(trial, family, points, old.value_or("ok"), now.value_or("ok"));
    // The old test accepted a convex face listed k >= 2 times (it goes round
    // k times, through repeated vertices); the new one rejects it, and
    // otherwise they agree, down to the kind of defect.
    if (!old && !pairwise_distinct(v)) {
      ++wound;
      REQUIRE(now);
      REQUIRE_THAT(*now, Catch::Contains("goes round"));
    } else {
      REQUIRE(kind(now) == kind(old));
    }
    ++seen[family][kind(now)];
  }
  // Every family met, and the interesting outcomes happened often.
  INFO([&] {
    std::ostringstream o;
    for (const auto& [fam, kinds] : seen) {
      o << fam << ":";
      for (const auto& [k, c] : kinds) o << " " << k << "=" << c;
      o << "\n";
    }
    return o.str();
  }());
  CHECK(seen["convex"]["ok"] > 2000);
  CHECK(seen["collinear"]["ok"] > 1000);
  CHECK(seen["spike"]["not convex"] > 1000);
  CHECK(seen["star"]["not convex"] > 1000);
  CHECK(seen["star"]["ok"] > 100);
  CHECK(seen["random"]["crosses itself"] + seen["random"]["not convex"] > 500);
  CHECK(seen["perturbed"]["not convex"] > 200);
  CHECK(seen["repeated"]["coincide"] > 200);
  CHECK(wound > 500);
  long planar = 0;
  for (const auto& [fam, kinds] : seen)
    if (fam.find("lifted") != std::string::npos) planar += kinds.count("not planar") ? kinds.at("not planar") : 0;
  CHECK(planar > 500);
}

TEST_CASE("scene faces: pentagram, a square twice, collinear vertices, a spike",
          "[exact][parse][scene]") {
  auto face = [](std::vector<P2> f) {
    std::vector<Point3> v;
    for (const auto& p : f) v.push_back(Point3{p.first, p.second, 1});
    return v;
  };
  const auto pentagram = face({{0, 5}, {-3, -4}, {5, 2}, {-5, 2}, {3, -4}});
  CHECK(old_polygon_defect(pentagram));
  CHECK_THAT(polygon_defect(owned(pentagram)).value_or(""), Catch::Contains("not convex"));
  const auto twice = face({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {1, 1}, {0, 1}});
  CHECK_FALSE(old_polygon_defect(twice));  // the old test's hole
  CHECK_THAT(polygon_defect(owned(twice)).value_or(""), Catch::Contains("goes round 2 times"));
  const auto collinear = face({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
  CHECK_FALSE(polygon_defect(owned(collinear)));
  const auto spike = face({{0, 0}, {3, 0}, {2, 0}, {2, 2}, {0, 2}});
  CHECK_THAT(polygon_defect(owned(spike)).value_or(""), Catch::Contains("not convex"));
  const auto back = face({{0, 0}, {2, 0}, {1, 0}, {1, 1}});
  CHECK_THAT(polygon_defect(owned(back)).value_or(""), Catch::Contains("not convex"));
  // Clockwise seen from +z is fine: the normal follows the vertex order.
  const auto clockwise = face({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  CHECK_FALSE(polygon_defect(owned(clockwise)));
}

TEST_CASE("scene faces: collinear vertices accepted, repeated consecutive ones named with their line",
          "[exact][parse][scene]") {
  const Scene s = parse_off(
      "OFF\n6 1 0\n0 0 0\n1 0 0\n2 0 0\n2 2 0\n1 2 0\n0 2 0\n6 0 1 2 3 4 5\n", "c.off");
  REQUIRE(s.polygons.size() == 1);
  CHECK(s.polygons[0].vertices.size() == 6);  // nothing dropped: SPEC §3 uses every edge
  const std::string e = error_of([] {
    parse_off("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n# a comment\n5 0 1 1 2 3\n", "r.off");
  });
  CHECK_THAT(e, Catch::StartsWith("r.off:8: ") && Catch::Contains("coincide"));
  const std::string obj = error_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 2 3\n", "r.obj"); });
  CHECK_THAT(obj, Catch::StartsWith("r.obj:5: ") && Catch::Contains("coincide"));
}

TEST_CASE("scene faces: a convex face of 20000 vertices parses in linear time", "[exact][parse][scene]") {
  // Vertices on the parabola y = x^2 (strictly convex); the old test took
  // about 25 s for 5000 of them, 16 times that for 20000.
  const int m = 20000;
  std::ostringstream off;
  off << "OFF\n" << m << " 1 0\n";
  for (long k = 0; k < m; ++k) off << k << ' ' << k * k << " 5\n";
  off << m;
  for (int k = 0; k < m; ++k) off << ' ' << k;
  off << '\n';
  const auto start = std::chrono::steady_clock::now();
  const Scene s = parse_off(off.str(), "parabola.off");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(s.polygons.size() == 1);
  CHECK(s.polygons[0].vertices.size() == static_cast<size_t>(m));
  CHECK(seconds < 5.0);  // about 0.05 s here
  // One vertex moved inwards makes it non-convex, found as fast.
  std::string text = off.str();
  // (Moved by 1 it would lie on the segment of its neighbours: still convex.)
  const std::string moved = "\n10000 100000000 5\n", inside = "\n10000 100000002 5\n";
  const size_t at = text.find(moved);
  REQUIRE(at != std::string::npos);
  text.replace(at, moved.size(), inside);
  CHECK_THAT(error_of([&] { parse_off(text, "p.off"); }),
             Catch::Contains("p.off:" + std::to_string(m + 3)) && Catch::Contains("not convex"));
}

TEST_CASE("scene limits: a number longer than the limit is an error with its line", "[exact][parse][scene]") {
  const std::string big(kMaxNumberChars, '7'), too_big(kMaxNumberChars + 1, '7');
  // At the limit: a huge but valid coordinate.
  const Scene ok = parse_off("OFF\n3 1 0\n0 0 0\n" + big + " 0 0\n0 1 0\n3 0 1 2\n", "big.off");
  REQUIRE(ok.polygons.size() == 1);
  CHECK(ok.polygons[0].vertices[1].x.get_num().get_str().size() == kMaxNumberChars);
  CHECK_THAT(error_of([&] { parse_off("OFF\n3 1 0\n0 0 0\n1 " + too_big + " 0\n0 1 0\n3 0 1 2\n", "b.off"); }),
             Catch::StartsWith("b.off:4: y coordinate") && Catch::Contains("limit of 100000"));
  CHECK_THAT(error_of([&] { parse_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 " + too_big + "\n", "b.off"); }),
             Catch::StartsWith("b.off:6: vertex index") && Catch::Contains("limit"));
  CHECK_THAT(error_of([&] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 " + too_big + "/3\n", "b.obj"); }),
             Catch::StartsWith("b.obj:3: z coordinate"));
  CHECK_THAT(error_of([&] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 " + too_big + "\n", "b.obj"); }),
             Catch::StartsWith("b.obj:4: face index"));
}

TEST_CASE("scene limits: a line longer than 16 MiB is an error with its line, streamed or not",
          "[exact][parse][scene]") {
  // A long comment line below the limit is fine, and longer than the
  // reader's first buffer (1 MiB), so the buffer grows.
  const std::string fine = "OFF\n# " + std::string(3u << 20, 'c') + "\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  CHECK(parse_off(fine, "fine.off").polygons.size() == 1);
  const std::string path = temp_file(fine);
  CHECK(read_scene(path).polygons.size() == 1);
  std::remove(path.c_str());
  const std::string bad = "OFF\n3 1 0\n0 0 0\n#" + std::string(kMaxSceneLineBytes, ' ') + "\n1 0 0\n0 1 0\n3 0 1 2\n";
  CHECK_THAT(error_of([&] { parse_off(bad, "long.off"); }),
             Catch::StartsWith("long.off:4: ") && Catch::Contains("16 MiB"));
  const std::string bad_path = temp_file(bad);
  CHECK_THAT(error_of([&] { read_scene(bad_path); }),
             Catch::StartsWith(bad_path + ":4: ") && Catch::Contains("16 MiB"));
  std::remove(bad_path.c_str());
  // The last line, without a newline, too.
  const std::string last_path = temp_file("v 0 0 0\n" + std::string(kMaxSceneLineBytes + 5, '#'), ".obj");
  CHECK_THAT(error_of([&] { read_scene(last_path); }), Catch::Contains(".obj:2: "));
  std::remove(last_path.c_str());
}

TEST_CASE("scene reader: the streamed reader gives what the in-memory parser gives", "[exact][parse][scene]") {
  SplitMix64 g(99);
  for (int trial = 0; trial < 40; ++trial) {
    // A scene of random triangles, written with CR LF or LF, comments,
    // blank lines, no final newline; big enough (trial 0) to cross the
    // reader's 1 MiB buffer many times.
    const int n = trial == 0 ? 60000 : static_cast<int>(g.uniform(1, 50));
    std::ostringstream off;
    const char* eol = trial % 2 ? "\r\n" : "\n";
    off << "OFF # header" << eol << "# psp-window: 0,0,1,1,-1" << eol << 3 * n << ' ' << n << " 0" << eol;
    for (int i = 0; i < n; ++i) {
      off << i << ' ' << g.uniform(6, 100) << "/3 7" << eol << i + 1 << " 0.5 7" << eol << i
          << " 1 " << g.uniform(7, 9) << eol;
      if (g.uniform(0, 9) == 0) off << eol << "   # note" << eol;
    }
    for (int i = 0; i < n; ++i) off << "3 " << 3 * i << ' ' << 3 * i + 1 << ' ' << 3 * i + 2 << (i + 1 < n ? eol : "");
    const std::string text = off.str();
    const std::string path = temp_file(text);
    const Scene a = parse_off(text, path), b = read_scene(path);
    std::remove(path.c_str());
    REQUIRE(a.polygons.size() == static_cast<size_t>(n));
    REQUIRE(b.polygons.size() == a.polygons.size());
    for (size_t k = 0; k < a.polygons.size(); ++k) {
      REQUIRE(a.polygons[k].vertices == b.polygons[k].vertices);
      REQUIRE(a.polygons[k].source_line == b.polygons[k].source_line);
    }
    CHECK(b.window_hint.value_or("") == "0,0,1,1,-1");
    // Truncated anywhere, both readers fail alike.
    const size_t cut = static_cast<size_t>(g.uniform(1, static_cast<long>(text.size()) - 1));
    const std::string part = text.substr(0, cut);
    const std::string part_path = temp_file(part);
    std::string ea = error_of([&] { parse_off(part, part_path); });
    std::string eb = error_of([&] { read_scene(part_path); });
    std::remove(part_path.c_str());
    CAPTURE(cut);
    CHECK(ea == eb);
  }
}

TEST_CASE("scene reader: parsed polygons share one vertex table, copied only when edited",
          "[exact][parse][scene]") {
  Scene s = parse_off("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n", "t.off");
  const Scene& cs = s;
  REQUIRE(cs.polygons[0].vertices.shared());
  REQUIRE(cs.polygons[1].vertices.shared());
  CHECK(&cs.polygons[0].vertices[0] == &cs.polygons[1].vertices[0]);  // one vertex, stored once
  CHECK(&cs.polygons[0].vertices[2] == &cs.polygons[1].vertices[1]);
  // Iterators and algorithms of a std::vector work.
  const auto& v = cs.polygons[1].vertices;
  CHECK(std::distance(v.begin(), v.end()) == 3);
  CHECK(std::find(v.begin(), v.end(), Point3{1, 1, 0}) - v.begin() == 1);
  CHECK(v.end()[-1] == Point3{0, 1, 0});
  const std::vector<Point3> copy = v;
  CHECK(copy.size() == 3);
  CHECK(copy[2] == Point3{0, 1, 0});
  // Editing a copy of a polygon leaves the original and its neighbours alone.
  Polygon edited = cs.polygons[0];
  edited.vertices[1].x += 5;
  CHECK_FALSE(edited.vertices.shared());
  CHECK(edited.vertices[1] == Point3{6, 0, 0});
  CHECK(cs.polygons[0].vertices[1] == Point3{1, 0, 0});
  CHECK(cs.polygons[0].vertices.shared());
  // Editing in place too.
  for (auto& p : s.polygons[1].vertices) p.z = 2;
  CHECK(cs.polygons[1].vertices[0].z == 2);
  CHECK(cs.polygons[0].vertices[0].z == 0);
  s.polygons[0].vertices = {{0, 0, 3}, {1, 0, 3}, {0, 1, 3}};
  CHECK(cs.polygons[0].vertices.size() == 3);
  CHECK(cs.polygons[0].vertices[2] == Point3{0, 1, 3});
}
