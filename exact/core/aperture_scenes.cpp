// Adversarial apertures (issue 12): scenes whose answer is decided by the
// construction, at the edge of what an inexact or open-set test gets right.
//
// Every scene is built in one frame -- the source S = [0,16]^2 at z = 0
// facing +z, the target above it -- and then moved by the jitter. Each
// proof below is in that frame; the jitter keeps it (see jitter()).
// docs/query-scenes.md has the same proofs with pictures in words.
#include "exact/core/query_scenes.hpp"

#include "exact/core/random_scene.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace psp {

namespace {

Point3 pt(const Rat& x, const Rat& y, const Rat& z) { return Point3{x, y, z}; }

Polygon poly(std::vector<Point3> v) {
  Polygon p;
  p.vertices = std::move(v);
  return p;
}

// The rectangle [x0,x1] x [y0,y1] at height z, counter-clockwise from +z.
Polygon rect_z(const Rat& x0, const Rat& y0, const Rat& x1, const Rat& y1, const Rat& z) {
  return poly({pt(x0, y0, z), pt(x1, y0, z), pt(x1, y1, z), pt(x0, y1, z)});
}

Polygon reversed(Polygon p) {
  std::vector<Point3> v = p.vertices.to_vector();
  std::reverse(v.begin(), v.end());
  return poly(v);
}

Rat pow2(int k) { return Rat(Int(1) << static_cast<unsigned>(k)); }
// 16 * 2^-k: the small quantity of every aperture (a fraction of the source's side).
Rat small(int k) { return Rat(16) / pow2(k); }

// The frame's source and target: S = [0,16]^2 at z = 0 (n_S = +z) and
// T = [0,16]^2 at z = 32 (facing S). Any segment from S to T stays over
// [0,16]^2: its points are convex combinations of points over that square.
Polygon frame_target() { return reversed(rect_z(0, 0, 16, 16, 32)); }

struct Base {
  std::vector<Polygon> polygons;  // the target among them
  int target = 0;
  std::optional<Segment3> witness;
  std::string reason;
};

Segment3 vertical(const Rat& x, const Rat& y, const Rat& z) { return {pt(x, y, 0), pt(x, y, z)}; }

// (a) SLIT. Walls at z = 16: W1 = [-16,c] x [-16,32], W2 = [c+w,32] x [-16,32],
// w = 16 * 2^-k, c in 1..7 (so 0 < c < c + w < 16). VISIBLE: the vertical
// segment at x = c + w/2, y = 8 runs from S's interior to T's interior and
// meets the plane z = 16 strictly inside the gap c < x < c + w, so it misses
// both walls; every inequality is strict, so nearby lines do the same.
Base slit(SplitMix64& g, int k, bool collinear) {
  const Rat c(g.uniform(1, 7)), w = small(k);
  Base b;
  if (collinear) {
    // The same point sets with midpoints on edges (a vertex between two
    // collinear edges), the target a pentagon starting at such a vertex.
    b.polygons.push_back(poly({pt(-16, -16, 16), pt((c - 16) / 2, -16, 16), pt(c, -16, 16), pt(c, 4, 16),
                               pt(c, 8, 16), pt(c, 32, 16), pt(-16, 32, 16)}));
    b.polygons.push_back(poly({pt(c + w, -16, 16), pt(32, -16, 16), pt(32, 32, 16), pt(c + w, 32, 16),
                               pt(c + w, 12, 16)}));
    b.polygons.push_back(poly({pt(16, 8, 32), pt(16, 0, 32), pt(0, 0, 32), pt(0, 16, 32), pt(16, 16, 32)}));
  } else {
    b.polygons = {rect_z(-16, -16, c, 32, 16), rect_z(c + w, -16, 32, 32, 16), frame_target()};
  }
  b.target = 2;
  b.witness = vertical(c + w / 2, 8, 32);
  b.reason = "a slit of width 16*2^-" + std::to_string(k) +
             " between the walls: the vertical segment through its middle sees the target";
  return b;
}

// (b) CRACK. The same walls abutting: W1 = [-16,c] x [-16,32], W2 = [c,32] x
// [-16,32] at z = 16, c = j + 2^-k. HIDDEN: W1 and W2 are closed, so their
// union is the closed square [-16,32]^2 at z = 16; a line from S's interior
// (z = 0, d_z > 0) reaches T (z = 32) only after crossing z = 16 over
// [0,16]^2, inside that square: a wall is met first, and no line sees T.
Base crack(SplitMix64& g, int k, bool collinear) {
  const Rat c = Rat(g.uniform(1, 7)) + Rat(1) / pow2(k);
  Base b;
  if (collinear) {
    // T-junctions on the crack: W1 has vertices at y = 4, 8 on x = c, W2 at y = 12.
    b.polygons.push_back(poly({pt(c, 4, 16), pt(c, 8, 16), pt(c, 32, 16), pt(-16, 32, 16), pt(-16, -16, 16),
                               pt((c - 16) / 2, -16, 16), pt(c, -16, 16)}));
    b.polygons.push_back(poly({pt(c, -16, 16), pt(32, -16, 16), pt(32, 32, 16), pt(c, 32, 16), pt(c, 12, 16)}));
    b.polygons.push_back(poly({pt(16, 8, 32), pt(16, 0, 32), pt(0, 0, 32), pt(0, 16, 32), pt(16, 16, 32)}));
  } else {
    b.polygons = {rect_z(-16, -16, c, 32, 16), rect_z(c, -16, 32, 32, 16), frame_target()};
  }
  b.target = 2;
  b.reason = "two closed walls abut exactly (a crack of width 0) and cover every segment from the source to the target";
  return b;
}

// (c) NEAR-DEPTH. W1 = [-16,8] x [-16,32] at z = 16, W2 = [c2,32] x [-16,32]
// at z = 16 + d, d = 16 * 2^-k. A segment from p in S (0 < p.x < 16) to q in
// T has x(16) = (p.x + q.x)/2 and x(16 + d) = x(16) + d (q.x - p.x)/32.
//   meet, c2 = 8 - d/2: if x(16) <= 8 it meets W1; else x(16 + d) > 8 +
//     d (0 - 16)/32 = c2 (strict, as p.x < 16), so it meets W2 (which lies
//     below T as d <= 8): HIDDEN. The line through S's edge x = 16, both
//     wall edges and T's edge x = 0 shows there is no slack at all.
//   overlap, c2 = 8 - 3d/2: the same argument with room to spare: HIDDEN.
//   gap, c2 = 8 + d/2: the vertical segment at x = 8 + d/4 passes z = 16 at
//     x > 8 and z = 16 + d at x < c2: VISIBLE.
Base near_depth(int k, int variant) {  // variant 0 meet, 1 overlap, 2 gap
  const Rat d = small(k);
  const Rat c2 = variant == 0 ? Rat(8 - d / 2) : variant == 1 ? Rat(8 - 3 * d / 2) : Rat(8 + d / 2);
  Base b;
  b.polygons = {rect_z(-16, -16, 8, 32, 16), rect_z(c2, -16, 32, 32, 16 + d), frame_target()};
  b.target = 2;
  const std::string dk = "16*2^-" + std::to_string(k);
  if (variant == 2) {
    b.witness = vertical(8 + d / 4, 8, 32);
    b.reason = "walls at depths 16 and 16+" + dk + " leave a gap of " + dk + " past the tight position";
  } else {
    b.reason = variant == 0 ? "walls at depths 16 and 16+" + dk + " whose edges meet on the extreme line from the source"
                            : "walls at depths 16 and 16+" + dk + " overlapping by " + dk + " past the tight position";
  }
  return b;
}

// (d) MESH-CRACK. A wall of 2 g^2 triangles over [-16,32]^2 sharing edges
// and vertices exactly, heights z in [12, 20] (dyadic, k bits). HIDDEN: the
// wall is the graph of a continuous function f over [-16,32]^2; along a
// segment from p in S (z = 0 < f) to q in T (z = 32 > f) the height minus f
// changes sign, so the segment meets the graph -- a closed triangle -- before T.
Base mesh_crack(SplitMix64& g, int k, int grid) {
  const int bits = std::min(k, 56);
  std::vector<std::vector<Point3>> v(static_cast<size_t>(grid + 1));
  for (int i = 0; i <= grid; ++i)
    for (int j = 0; j <= grid; ++j) {
      const Rat z = Rat(12) + Rat(g.uniform(0, std::int64_t{8} << bits)) / pow2(bits);
      v[static_cast<size_t>(i)].push_back(pt(Rat(-16) + Rat(48 * i) / grid, Rat(-16) + Rat(48 * j) / grid, z));
    }
  Base b;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const auto at = [&](int di, int dj) { return v[static_cast<size_t>(i + di)][static_cast<size_t>(j + dj)]; };
      if (g.uniform(0, 1)) {
        b.polygons.push_back(poly({at(0, 0), at(1, 0), at(1, 1)}));
        b.polygons.push_back(poly({at(0, 0), at(1, 1), at(0, 1)}));
      } else {
        b.polygons.push_back(poly({at(0, 0), at(1, 0), at(0, 1)}));
        b.polygons.push_back(poly({at(1, 0), at(1, 1), at(0, 1)}));
      }
    }
  b.polygons.push_back(frame_target());
  b.target = static_cast<int>(b.polygons.size()) - 1;
  b.reason = "a closed triangulated wall (shared edges, no gaps) over everything between the source and the target";
  return b;
}

// (e) TOUCHING. W covers x <= 8 at z = 16 ([-16,8] x [-16,32]), with extra
// collinear vertices on its edge x = 8 where the target touches it.
//   hidden: T lies in the plane x + z = 24 above W (16 <= z <= 24, x = 24 - z)
//     and touches W along its edge (or at one vertex). For q in T at z = 16 + s,
//     a segment from p in S meets z = 16 at x = (p.x s + 16 (8 - s))/(16 + s)
//     < 8 when s > 0 (p.x < 16): inside W, strictly before q. Only lines
//     through T's contact with W reach T unblocked, and those lines have no
//     interior: HIDDEN.
//   visible: T hangs from W's edge towards S (the plane x + z/2 = 16) or
//     continues W in its plane (x >= 8); the vertical segment to T's centroid
//     stays below z = 16 or off W: VISIBLE.
Base touching(SplitMix64& g, int k, bool hidden) {
  const bool edge = g.uniform(0, 1);
  const int shape = hidden ? 0 : static_cast<int>(g.uniform(1, 2));  // 1 hanging, 2 coplanar
  const Rat e = Rat(1) / pow2(k);
  const Rat ya = Rat(4) + e, yb = Rat(12) - e, ym = Rat(8) + e;  // the contact
  Base b;
  if (edge)
    b.polygons.push_back(poly({pt(-16, -16, 16), pt(8, -16, 16), pt(8, ya, 16), pt(8, yb, 16), pt(8, 32, 16),
                               pt(-16, 32, 16)}));
  else
    b.polygons.push_back(poly({pt(-16, -16, 16), pt(8, -16, 16), pt(8, ym, 16), pt(8, 32, 16), pt(-16, 32, 16)}));
  // The far points of T: over W (hidden), towards S (hanging), beside W (coplanar).
  const Rat fx = shape == 0 ? Rat(0) : shape == 1 ? Rat(12) : Rat(16);
  const Rat fz = shape == 0 ? Rat(24) : shape == 1 ? Rat(8) : Rat(16);
  if (edge)
    b.polygons.push_back(poly({pt(8, ya, 16), pt(8, yb, 16), pt(fx, yb, fz), pt(fx, ya, fz)}));
  else
    b.polygons.push_back(poly({pt(8, ym, 16), pt(fx, 12, fz), pt(fx, 4, fz)}));
  b.target = 1;
  const std::string how = edge ? "an edge" : "a vertex";
  if (hidden) {
    b.reason = "the target shares " + how + " with the occluder and lies behind it (plane x+z=24 over it)";
  } else {
    // T's centroid, over S's interior (8 < x < 16) and below z = 16 or beside W.
    Point3 c{0, 0, 0};
    const auto& v = b.polygons[1].vertices;
    for (const Point3& p : v) c = pt(c.x + p.x, c.y + p.y, c.z + p.z);
    const Rat n(static_cast<long>(v.size()));
    b.witness = vertical(c.x / n, c.y / n, c.z / n);
    b.reason = "the target shares " + how + " with the occluder and " +
               (shape == 1 ? "hangs from it towards the source" : "continues it in its plane");
  }
  return b;
}

// (f) SHARED-EDGE. T shares S's edge y = 16 (z = 0); a roof at z = 24 over
// [-16,32]^2 is a second polygon. d = 16 * 2^-k.
//   visible: T stands up (y = 16, 0 <= z <= d), leans over S (towards y = 16 - d)
//     or away (y = 16 + d): the segment from (8,8,0) to T's centre goes up
//     (d_z > 0), crosses T's plane once, at its centre, and stays below z <= d/2 < 24.
//   hidden: T lies in S's plane beyond the edge, or below it (z <= 0); a line
//     leaving S's interior along +z has z > 0 at every point beyond S, so it
//     never meets T: no line at all sees it.
Base shared_edge(SplitMix64& g, int k, bool hidden) {
  const Rat d = small(k);
  const int shape = static_cast<int>(g.uniform(0, hidden ? 1 : 2));
  Base b;
  b.polygons.push_back(rect_z(-16, -16, 32, 32, 24));
  Rat fy, fz;  // T's far edge, from (0,fy,fz) to (16,fy,fz)
  if (hidden) {
    fy = shape == 0 ? Rat(16 + d) : Rat(16);
    fz = shape == 0 ? Rat(0) : Rat(-d);
  } else {
    fy = shape == 0 ? Rat(16) : shape == 1 ? Rat(16 - d) : Rat(16 + d);
    fz = d;
  }
  b.polygons.push_back(poly({pt(0, 16, 0), pt(16, 16, 0), pt(16, fy, fz), pt(0, fy, fz)}));
  b.target = 1;
  if (hidden) {
    b.reason = std::string("the target shares the source's edge and lies ") +
               (shape == 0 ? "in the source's plane" : "behind it") + ": lines leaving the source never reach it";
  } else {
    b.witness = Segment3{pt(8, 8, 0), pt(8, (16 + fy) / 2, fz / 2)};
    static const char* how[3] = {"stands up from it", "leans over the source", "leans away"};
    b.reason = std::string("the target shares the source's edge and ") + how[shape];
  }
  return b;
}

// (h) PLANE-CROSSING. An occluder crosses S's plane z = 0 along x = x_c,
// x_c = 16 + d (just beyond S's edge x = 16), d = 16 * 2^-k.
//   hidden: the roof z = x_c - x, x in [-4, x_c + 4] (y in [-16,32]); over
//     [0,16]^2 it is between z = d and z = 16 + d. Along a segment from p in
//     S to q in T, z + x - x_c goes from p.x - x_c < 0 to 32 + q.x - x_c > 0,
//     so it meets the roof over [0,16]^2 before T: HIDDEN.
//   visible: the board z = 2 (x - x_c), x in [-4, x_c + 4]: below S over
//     [0,16] (z <= -2d), above z = 0 only where x > x_c > 16, off every
//     segment from S to T. The vertical segment at (8,8) meets its plane only
//     behind S (z < 0): VISIBLE. (Whole lines would meet it: only the part
//     beyond S counts.)
Base plane_crossing(int k, bool hidden) {
  const Rat xc = Rat(16) + small(k);
  Base b;
  const Rat x0(-4), x1 = xc + 4;
  auto z = [&](const Rat& x) { return hidden ? Rat(xc - x) : Rat(2 * (x - xc)); };
  b.polygons.push_back(poly({pt(x0, -16, z(x0)), pt(x1, -16, z(x1)), pt(x1, 32, z(x1)), pt(x0, 32, z(x0))}));
  b.polygons.push_back(frame_target());
  b.target = 1;
  if (hidden) {
    b.reason = "a roof crossing the source's plane just beyond its edge covers every segment to the target";
  } else {
    b.witness = vertical(8, 8, 32);
    b.reason = "an occluder crossing the source's plane blocks the target only behind the source";
  }
  return b;
}

using Builder = std::function<Base(SplitMix64&, const ApertureOptions&)>;

struct ApertureRow {
  ApertureInfo info;
  Builder build;
};

// THE table of apertures: the CLI, the fuzz families, the tests and
// docs/query-scenes.md follow it.
const std::vector<ApertureRow>& rows() {
  using E = Expected;
  static const std::vector<ApertureRow> table = {
      {{"slit", E::Visible, "two coplanar walls leave a slit of width 16*2^-k"},
       [](SplitMix64& g, const ApertureOptions& o) { return slit(g, o.k, false); }},
      {{"crack", E::Hidden, "two coplanar walls abut exactly (width 0)"},
       [](SplitMix64& g, const ApertureOptions& o) { return crack(g, o.k, false); }},
      {{"near-depth", E::Hidden, "walls at depths z and z+16*2^-k whose edges meet on the extreme line"},
       [](SplitMix64&, const ApertureOptions& o) { return near_depth(o.k, 0); }},
      {{"near-depth-overlap", E::Hidden, "the same walls overlapping by 16*2^-k"},
       [](SplitMix64&, const ApertureOptions& o) { return near_depth(o.k, 1); }},
      {{"near-depth-gap", E::Visible, "the same walls leaving a gap of 16*2^-k"},
       [](SplitMix64&, const ApertureOptions& o) { return near_depth(o.k, 2); }},
      {{"mesh-crack", E::Hidden, "a wall of grid x grid cells of triangles sharing edges (cracks between faces)"},
       [](SplitMix64& g, const ApertureOptions& o) { return mesh_crack(g, o.k, o.grid); }},
      {{"touching-hidden", E::Hidden, "the target shares an edge or a vertex with the occluder it lies behind"},
       [](SplitMix64& g, const ApertureOptions& o) { return touching(g, o.k, true); }},
      {{"touching-visible", E::Visible, "the target shares an edge or a vertex with an occluder and is in view"},
       [](SplitMix64& g, const ApertureOptions& o) { return touching(g, o.k, false); }},
      {{"shared-edge", E::Visible, "the target shares an edge with the source, standing or leaning (height 16*2^-k)"},
       [](SplitMix64& g, const ApertureOptions& o) { return shared_edge(g, o.k, false); }},
      {{"shared-edge-hidden", E::Hidden, "the target shares an edge with the source, in its plane or behind it"},
       [](SplitMix64& g, const ApertureOptions& o) { return shared_edge(g, o.k, true); }},
      {{"collinear-crack", E::Hidden, "the crack with collinear vertices (T-junctions) on walls and target"},
       [](SplitMix64& g, const ApertureOptions& o) { return crack(g, o.k, true); }},
      {{"collinear-slit", E::Visible, "the slit with collinear vertices on walls and target"},
       [](SplitMix64& g, const ApertureOptions& o) { return slit(g, o.k, true); }},
      {{"plane-crossing", E::Hidden, "an occluder crossing the source's plane 16*2^-k beyond its edge covers the target"},
       [](SplitMix64&, const ApertureOptions& o) { return plane_crossing(o.k, true); }},
      {{"plane-crossing-visible", E::Visible, "an occluder crossing the source's plane is in the way only behind it"},
       [](SplitMix64&, const ApertureOptions& o) { return plane_crossing(o.k, false); }},
  };
  return table;
}

// The jitter: a signed permutation of the axes (about z only when upright),
// an integer translation in [-64,64]^3, a shuffled polygon order and a
// random first vertex of each polygon. All are affine bijections or
// relabellings, which keep lines, interiors and the order along lines, so
// every proof above holds in the moved scene. A mirror (determinant -1)
// would turn n_S around, so then every vertex list is reversed as well.
struct Jitter {
  int perm[3] = {0, 1, 2};
  int sign[3] = {1, 1, 1};
  Rat shift[3];
  bool mirror = false;

  Jitter(SplitMix64& g, bool upright) {
    const int n = upright ? 2 : 3;
    for (int i = n - 1; i > 0; --i) std::swap(perm[i], perm[g.uniform(0, i)]);
    for (int i = 0; i < n; ++i) sign[i] = g.uniform(0, 1) ? 1 : -1;
    for (auto& s : shift) s = Rat(g.uniform(-64, 64));
    int inversions = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) inversions += perm[i] > perm[j];
    mirror = (inversions % 2 == 1) != (sign[0] * sign[1] * sign[2] < 0);
  }
  Point3 operator()(const Point3& p) const {
    const Rat* c[3] = {&p.x, &p.y, &p.z};
    Rat out[3];
    for (int i = 0; i < 3; ++i) out[i] = sign[i] * *c[perm[i]] + shift[i];
    return Point3{out[0], out[1], out[2]};
  }
  std::vector<Point3> move(const std::vector<Point3>& v, SplitMix64& g) const {
    std::vector<Point3> out;
    for (const Point3& p : v) out.push_back((*this)(p));
    if (mirror) std::reverse(out.begin(), out.end());
    std::rotate(out.begin(), out.begin() + g.uniform(0, static_cast<std::int64_t>(out.size()) - 1), out.end());
    return out;
  }
};

std::uint64_t name_hash(const std::string& s) {  // FNV-1a: the same on every compiler
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

}  // namespace

const std::vector<ApertureInfo>& apertures() {
  static const std::vector<ApertureInfo> infos = [] {
    std::vector<ApertureInfo> v;
    for (const auto& r : rows()) v.push_back(r.info);
    return v;
  }();
  return infos;
}

std::vector<std::string> aperture_names() {
  std::vector<std::string> v;
  for (const auto& a : apertures()) v.push_back(a.name);
  return v;
}

QueryScene aperture_scene(const ApertureOptions& o) {
  const ApertureRow* row = nullptr;
  for (const auto& r : rows())
    if (r.info.name == o.name) row = &r;
  if (!row) {
    std::string all;
    for (const auto& n : aperture_names()) all += (all.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown aperture '" + o.name + "' (one of " + all + ")");
  }
  if (o.k < 1 || o.k > 60) throw std::invalid_argument("aperture k must be in 1..60, not " + std::to_string(o.k));
  if (o.grid < 1 || o.grid > 48)
    throw std::invalid_argument("aperture grid must be in 1..48, not " + std::to_string(o.grid));
  SplitMix64 g(o.seed ^ name_hash(o.name) ^ (static_cast<std::uint64_t>(o.k) << 56));
  const Base b = row->build(g, o);

  const Jitter jit(g, o.upright);
  QueryScene q;
  q.name = o.name + " k=" + std::to_string(o.k) + " seed=" + std::to_string(o.seed) +
           (o.name == "mesh-crack" ? " grid=" + std::to_string(o.grid) : "") + (o.upright ? " upright" : "");
  q.scene.source = "aperture(" + q.name + ")";
  q.source = jit.move(rect_z(0, 0, 16, 16, 0).vertices.to_vector(), g);
  std::vector<int> order(b.polygons.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  for (size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(i) - 1))]);
  for (size_t k = 0; k < order.size(); ++k) {
    const int from = order[k];
    q.scene.polygons.push_back(poly(jit.move(b.polygons[static_cast<size_t>(from)].vertices.to_vector(), g)));
    q.object.push_back(static_cast<int>(k));
    if (from == b.target) q.target = static_cast<int>(k);
  }
  q.expected = row->info.expected;
  q.reason = b.reason;
  if (b.witness) q.witness = Segment3{jit(b.witness->p), jit(b.witness->q)};
  return q;
}

}  // namespace psp
