#include "fuzz/query_fuzz.hpp"

#include "exact/core/polygon_normal.hpp"
#include "exact/core/query_scenes.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/source.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/visible.hpp"
#include "checker/visible_check.hpp"
#include "exact/query/visible_files.hpp"
#include "exact/tools/ray_shoot.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace psp::fuzz {

namespace {

Point3 add(const Point3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 scaled(const Vec3& a, const Rat& s) { return {a.x * s, a.y * s, a.z * s}; }

// A point with positive weights on every vertex: strictly inside. Weights
// over many scales bring points near edges and corners too.
Point3 interior(const std::vector<Point3>& v, SplitMix64& g) {
  Rat x = 0, y = 0, z = 0, total = 0;
  for (const auto& p : v) {
    const Rat w(g.uniform(1, std::int64_t{1} << g.uniform(0, 30)));
    x += w * p.x, y += w * p.y, z += w * p.z, total += w;
  }
  return {x / total, y / total, z / total};
}

// A point of a polygon's edge pushed out of the polygon by 2^-k in its
// plane: lines through it pass just beside the edge (slits, cracks).
Point3 beside_edge(const Polygon& poly, SplitMix64& g) {
  const auto& v = poly.vertices;
  const size_t i = static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(v.size()) - 1));
  const Point3& a = v[i];
  const Point3& b = v[(i + 1) % v.size()];
  const Rat t = Rat(g.uniform(1, 999)) / 1000;
  const Point3 e = add(a, scaled(b - a, t));
  const Normal3 nn = newell_normal(poly);
  const Vec3 out = cross(b - a, Vec3{nn.x, nn.y, nn.z});  // away from the interior
  const Rat len2 = dot(out, out);
  if (len2 == 0) return e;
  return add(e, scaled(out, 1 / (Rat(Int(1) << static_cast<unsigned>(g.uniform(3, 40))) * len2)));
}

struct Case {
  std::string name;
  Scene scene;
  Source source;
  std::vector<std::vector<int>> targets;  // each an object (its faces)
  Expected expected = Expected::Unknown;  // of targets[0], when known
};

Case aperture_case(SplitMix64& g) {
  const auto& all = apertures();
  ApertureOptions o;
  o.name = all[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(all.size()) - 1))].name;
  o.k = static_cast<int>(g.uniform(1, 60));
  o.seed = g.next();
  o.upright = g.uniform(0, 3) == 0;
  o.grid = static_cast<int>(g.uniform(1, 4));
  const QueryScene q = aperture_scene(o);
  return {q.name, q.scene, make_source(q.source), {object_faces(q, q.target)}, q.expected};
}

// Random triangles seen from a random triangle or parallelogram anywhere,
// in any orientation (through the scene, beside it, facing away).
Case random_case(SplitMix64& g) {
  const int n = static_cast<int>(g.uniform(2, 8));
  const std::uint64_t seed = g.next();
  Case c;
  c.scene = random_scene(n, seed, 64);
  for (;;) {
    const Point3 o{Rat(g.uniform(-32, 96)), Rat(g.uniform(-32, 96)), Rat(g.uniform(-32, 96))};
    const Vec3 u{Rat(g.uniform(-24, 24)), Rat(g.uniform(-24, 24)), Rat(g.uniform(-24, 24))};
    const Vec3 v{Rat(g.uniform(-24, 24)), Rat(g.uniform(-24, 24)), Rat(g.uniform(-24, 24))};
    if (is_zero(cross(u, v))) continue;
    std::vector<Point3> s = {o, add(o, u), add(o, v)};
    if (g.uniform(0, 1)) s = {o, add(o, u), add(add(o, u), v), add(o, v)};
    c.source = make_source(s);
    break;
  }
  for (int f = 0; f < n; ++f) c.targets.push_back({f});
  c.name = "random n=" + std::to_string(n) + " seed=" + std::to_string(seed) + " source " + to_string(c.source);
  return c;
}

Case terrain_case(SplitMix64& g) {
  TerrainOptions o;
  o.cells = static_cast<int>(g.uniform(1, 3));
  o.seed = g.next();
  const QueryScene q = terrain_scene(o);
  Case c{q.name, q.scene, make_source(q.source), {}, Expected::Unknown};
  c.targets = scene_objects(q.scene);
  return c;
}

Case city_case(SplitMix64& g) {
  CityOptions o;
  o.boxes = static_cast<int>(g.uniform(1, 12));
  o.seed = g.next();
  o.view_cell = static_cast<int>(g.uniform(0, 3));
  const int faces[4] = {5, 6, 10, 12};  // 6 and 12: closed boxes, whose back faces drop
  o.box_faces = faces[g.uniform(0, 3)];
  const QueryScene q = city_scene(o);
  Case c{q.name, q.scene, make_source(q.source), {}, Expected::Unknown};
  std::vector<int> object = q.object;
  for (int k = 0; k < object_count(q); ++k) c.targets.push_back(object_faces(q, k));
  return c;
}

// Walls that pierce a target square (and one another), seen from a window
// off a corner, with ledges under the square: HIDDEN answers whose proofs
// cut the target faces, again and again (format 1.1's cut facts), and
// VISIBLE ones past the walls. Every face is a target: each wall is crossed
// by the square and by the walls across it. No two polygons share a plane
// (distinct wall positions and ledge heights: no coplanar overlaps).
Case crossing_case(SplitMix64& g) {
  Case c;
  // The square [0,16]^2 at z = 10, the window beyond its corner (16, 16),
  // mirrored in x and y at random.
  const bool fx = g.uniform(0, 1) == 1, fy = g.uniform(0, 1) == 1;
  auto at = [&](const Rat& x, const Rat& y, const Rat& z) { return Point3{fx ? 16 - x : x, fy ? 16 - y : y, z}; };
  auto quad = [&](const Point3& a, const Point3& b, const Point3& c2, const Point3& d) {
    Polygon p;
    p.vertices = {a, b, c2, d};
    return p;
  };
  c.scene.polygons.push_back(quad(at(0, 0, 10), at(16, 0, 10), at(16, 16, 10), at(0, 16, 10)));
  const int walls = static_cast<int>(g.uniform(1, 4));
  std::vector<std::int64_t> used[2];
  std::string what;
  for (int w = 0; w < walls; ++w) {
    const int kind = static_cast<int>(g.uniform(0, 1));  // the plane x = a or y = a
    const std::int64_t a = g.uniform(1, 15);
    if (std::find(used[kind].begin(), used[kind].end(), a) != used[kind].end()) continue;
    used[kind].push_back(a);
    // Low and high enough that every line from the window to the square
    // crosses the wall's plane inside it.
    const Rat lo(g.uniform(1, 2)), hi(g.uniform(50, 80)), A(a);
    c.scene.polygons.push_back(kind == 0 ? quad(at(A, -40, lo), at(A, 60, lo), at(A, 60, hi), at(A, -40, hi))
                                         : quad(at(-40, A, lo), at(-40, A, hi), at(60, A, hi), at(60, A, lo)));
    what += std::string(what.empty() ? "" : ",") + (kind == 0 ? "x=" : "y=") + std::to_string(a);
  }
  // The ledges: the first one aimed at the corner no wall covers (beyond
  // the last wall of each kind, give or take: sometimes a gap, VISIBLE).
  const int ledges = static_cast<int>(g.uniform(1, 2));
  std::int64_t h = g.uniform(5, 7);
  auto last = [](const std::vector<std::int64_t>& v) { return v.empty() ? std::int64_t{0} : *std::max_element(v.begin(), v.end()); };
  for (int l = 0; l < ledges; ++l, h += g.uniform(1, 2)) {  // distinct heights below the square
    const bool aimed = l == 0;
    const Rat lx(aimed ? last(used[0]) + g.uniform(-1, 6) : g.uniform(0, 16)),
        ly(aimed ? last(used[1]) + g.uniform(-1, 6) : g.uniform(0, 16)), w(aimed ? 60 : g.uniform(4, 40)),
        d(aimed ? 60 : g.uniform(4, 40)), H(h);
    c.scene.polygons.push_back(quad(at(lx, ly, H), at(lx + w, ly, H), at(lx + w, ly + d, H), at(lx, ly + d, H)));
  }
  const Rat sx(g.uniform(18, 40)), sy(g.uniform(18, 40)), size(g.uniform(1, 10));
  std::vector<Point3> window = {at(sx, sy, 0), at(sx + size, sy, 0), at(sx + size, sy + size, 0), at(sx, sy + size, 0)};
  if (fx != fy) std::reverse(window.begin(), window.end());  // a mirror turns it over: n_S stays +z
  c.source = make_source(window);
  for (int f = 0; f < static_cast<int>(c.scene.polygons.size()); ++f) c.targets.push_back({f});
  c.name = "crossing walls " + what + ", " + std::to_string(ledges) + " ledges, mirrored " + std::to_string(fx) +
           std::to_string(fy) + ", source " + to_string(c.source);
  return c;
}

// Polygons in the target face's own plane (SPEC §8's ties; proofs-notes/
// visible-certificates.md, "Ties"): the target, then one to three coplanar
// occluders -- a duplicate (either orientation), one covering it, one
// overlapping it, one sharing its edge, one apart -- and sometimes a ledge
// below; the plane tilted at random. HIDDEN answers carry "blocked O s
// tie" facts; a duplicate or a cover makes the first target HIDDEN by
// construction. Every face is a target, and the target with its
// duplicate is one object (which is VISIBLE: faces of one object never tie).
Case tie_case(SplitMix64& g) {
  Case c;
  const Rat a(g.uniform(-2, 2)), b(g.uniform(-2, 2));
  auto at = [&](const Rat& x, const Rat& y) { return Point3{x, y, 10 + (a * x + b * y) / 8}; };
  auto rect = [&](const Rat& x0, const Rat& y0, const Rat& x1, const Rat& y1, bool reversed) {
    Polygon p;
    p.vertices = {at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y1)};
    if (reversed) std::reverse(p.vertices.begin(), p.vertices.end());
    return p;
  };
  const Rat x0(g.uniform(2, 6)), y0(g.uniform(2, 6)), x1 = x0 + g.uniform(2, 6), y1 = y0 + g.uniform(2, 6);
  c.scene.polygons.push_back(rect(x0, y0, x1, y1, false));
  if (g.uniform(0, 2) == 0) {  // a triangle target: half of the rectangle
    c.scene.polygons[0].vertices.pop_back();
  }
  const int occluders = static_cast<int>(g.uniform(1, 3));
  std::string what;
  int duplicate = -1;
  for (int k = 0; k < occluders; ++k) {
    const int kind = static_cast<int>(g.uniform(0, 4));
    const bool rev = g.uniform(0, 1) == 1;
    const Rat d(g.uniform(1, 3));
    switch (kind) {
      case 0: {  // a duplicate, either orientation
        Polygon p = c.scene.polygons[0];
        if (rev) std::reverse(p.vertices.begin(), p.vertices.end());
        duplicate = static_cast<int>(c.scene.polygons.size());
        c.scene.polygons.push_back(p);
        what += ",duplicate";
        c.expected = Expected::Hidden;
        break;
      }
      case 1:
        c.scene.polygons.push_back(rect(x0 - d, y0 - d, x1 + d, y1 + 1, rev));
        what += ",cover";
        c.expected = Expected::Hidden;
        break;
      case 2:
        c.scene.polygons.push_back(rect(x0 + 1, y0 - d, x1 + d, y1 - 1, rev));
        what += ",overlap";
        break;
      case 3:
        c.scene.polygons.push_back(rect(x1, y0, x1 + d, y1, rev));
        what += ",shared-edge";
        break;
      default:
        c.scene.polygons.push_back(rect(x1 + 1, y0, x1 + 1 + d, y1 + d, rev));
        what += ",apart";
        break;
    }
  }
  if (g.uniform(0, 1)) {  // a ledge below, off the plane, over part of the target
    Polygon p;
    const Rat h(g.uniform(4, 7)), lx = x0 + g.uniform(-2, 2);
    p.vertices = {{lx, y0 - 4, h}, {lx + 6, y0 - 4, h}, {lx + 6, y1 + 4, h}, {lx, y1 + 4, h}};
    c.scene.polygons.push_back(p);
    what += ",ledge";
  }
  const Rat sx(g.uniform(-4, 10)), sy(g.uniform(-4, 10)), size(g.uniform(1, 8));
  c.source = make_source({{sx, sy, 0}, {sx + size, sy, 0}, {sx + size, sy + size, 0}, {sx, sy + size, 0}});
  for (int f = 0; f < static_cast<int>(c.scene.polygons.size()); ++f) c.targets.push_back({f});
  if (duplicate > 0) c.targets.push_back({0, duplicate});
  c.name = "ties " + what.substr(1) + ", tilt " + a.get_str() + "," + b.get_str() + ", source " + to_string(c.source);
  return c;
}

// The polygons outside one target object, gathered once per target: is
// [p, q] clear? q on the face (exact ray shooting at the face alone), and
// no closed polygon outside the object meets the segment (SPEC §8: a tie
// among the object's own faces is a first hit in it; a tie with any other
// polygon is not).
class Clearance {
 public:
  Clearance(const Scene& scene, const std::vector<int>& target) : scene_(scene) {
    for (int k = 0; k < static_cast<int>(scene.polygons.size()); ++k)
      if (std::find(target.begin(), target.end(), k) == target.end()) {
        occluders.push_back(k);
        others_.polygons.push_back(scene.polygons[static_cast<size_t>(k)]);
      }
  }

  bool clear(const Point3& p, const Point3& q, int face) const {
    const Point3 d{q.x - p.x, q.y - p.y, q.z - p.z};
    Scene alone;
    alone.polygons.push_back(scene_.polygons[static_cast<size_t>(face)]);
    const RayHit at_face = first_closed_hit(alone, p, d);
    if (at_face.polygon != 0 || at_face.t != 1) return false;
    const RayHit other = first_closed_hit(others_, p, d);
    return other.polygon < 0 || other.t > 1;
  }

  std::vector<int> occluders;  // the scene's indices of the polygons outside the object

 private:
  const Scene& scene_;
  Scene others_;
};

std::vector<Point3> vertices(const Polygon& p) { return p.vertices; }

class Runner {
 public:
  Runner(const QueryFuzzOptions& o, QueryFuzzReport& r) : o_(o), r_(r) {}

  void run(const Case& c, SplitMix64& g) {
    VisibleOptions certified;
    certified.certify = o_.certify;
    const VisibilityQuery query(c.scene, c.source, certified);
    VisibleOptions uncut;
    uncut.shaft_culling = false;
    const VisibilityQuery plain(c.scene, c.source, uncut);
    VisibleOptions every;
    every.early_exit = false;
    const VisibilityQuery all_cells(c.scene, c.source, every);
    VisibleOptions fronts;
    fronts.back_faces = false;
    const VisibilityQuery all_faces(c.scene, c.source, fronts);
    for (size_t t = 0; t < c.targets.size(); ++t) {
      const std::vector<int>& target = c.targets[t];
      const std::string where = c.name + ", target " + std::to_string(t);
      VisibleAnswer a;
      try {
        a = query.answer(target);
        if (plain.answer(target).visible != a.visible) finding("switch", where + ": --no-shaft-culling changes the answer");
        if (all_cells.answer(target).visible != a.visible) finding("switch", where + ": --all-cells changes the answer");
        if (all_faces.answer(target).visible != a.visible)
          finding("switch", where + ": --no-back-faces changes the answer");
      } catch (const std::exception& e) {
        finding("error", where + ": " + e.what());
        continue;
      }
      ++r_.targets;
      (a.visible ? r_.visible : r_.hidden) += 1;
      if (o_.certify) check_certificate(c, target, a, where);
      if (t == 0 && c.expected != Expected::Unknown) {
        ++r_.known;
        if (a.visible != (c.expected == Expected::Visible))
          finding("answer", where + ": " + (a.visible ? "VISIBLE" : "HIDDEN") + " but the scene is " +
                                to_string(c.expected) + " by construction");
      }
      const Clearance clearance(c.scene, target);
      if (a.visible) {
        if (!a.witness || !clearance.clear(a.witness->first, a.witness->second, a.witness_face) ||
            !strictly_inside(c.source, a.witness->first))
          finding("witness", where + ": the witness fails exact ray shooting");
        // The sampler's power: how many VISIBLE answers it confirms.
        if (sampled_free(c, target, clearance, g)) ++r_.visible_sampled;
        continue;
      }
      if (sampled_free(c, target, clearance, g)) finding("sample", where + ": HIDDEN, but a sampled segment is clear");
    }
  }

 private:
  // Sampled segments from the source to the target's faces; true when one
  // is clear (which proves VISIBLE).
  bool sampled_free(const Case& c, const std::vector<int>& target, const Clearance& clearance, SplitMix64& g) {
    const std::vector<int>& occluders = clearance.occluders;
    for (int i = 0; i < o_.samples; ++i) {
      const int face = target[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(target.size()) - 1))];
      const Polygon& f = c.scene.polygons[static_cast<size_t>(face)];
      const Point3 q = interior(vertices(f), g);
      Point3 p;
      if (i % 2 == 0 || occluders.empty()) {
        p = interior(c.source.corners, g);
      } else {
        // Aim past an occluder's edge: the line from q through a point
        // beside the edge, cut by the source's plane.
        const Point3 e = beside_edge(c.scene.polygons[static_cast<size_t>(
                                         occluders[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(occluders.size()) - 1))])],
                                     g);
        const Rat hq = height_above(c.source, q), he = height_above(c.source, e);
        if (hq == he) continue;
        p = add(q, scaled(e - q, hq / (hq - he)));
        if (!strictly_inside(c.source, p)) continue;
      }
      if (!(height_above(c.source, q) > 0)) continue;
      ++r_.samples;
      if (clearance.clear(p, q, face)) {
        ++r_.free_samples;
        return true;
      }
    }
    return false;
  }

  // The answer's certificate, written as psp visible --certify writes it
  // and read back by the independent checker from the texts alone.
  void check_certificate(const Case& c, const std::vector<int>& target, const VisibleAnswer& a,
                         const std::string& where) {
    if (a.uncertified > 0) {
      finding("certificate", where + ": " + std::to_string(a.uncertified) + " facts could not be made");
      return;
    }
    const VisibleCertificateFiles f = visible_certificate_files(c.scene, c.source, target, a);
    const Scene scene = parse_off(f.scene, "scene.off");
    std::istringstream query(f.query), cert(f.certificate);
    const check::Verdict v = check::check_visible(scene, query, "query.pspquery", cert, "certificate.pspvcert");
    ++r_.certificates;
    r_.certificate_bytes += static_cast<long>(f.certificate.size());
    if (f.certificate.rfind("PSPVCERT 1.1\n", 0) == 0) ++r_.cut_certificates;
    if (f.certificate.find(" tie\n") != std::string::npos) ++r_.tie_certificates;
    if (!v.verified)
      finding("certificate", where + ": the checker rejects the certificate: " + v.message);
    else if (v.answer != (a.visible ? "VISIBLE" : "HIDDEN"))
      finding("certificate", where + ": the checker proves " + v.answer);
  }

  void finding(const std::string& kind, const std::string& what) { r_.findings.push_back({kind, what}); }

  const QueryFuzzOptions& o_;
  QueryFuzzReport& r_;
};

}  // namespace

QueryFuzzReport query_fuzz(const QueryFuzzOptions& options, const std::function<void(long, long)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  QueryFuzzReport r;
  SplitMix64 g(options.seed);
  Runner runner(options, r);
  for (long i = 0; (options.max_cases == 0 || i < options.max_cases) && elapsed() < options.seconds; ++i) {
    Case c;
    try {
      switch (i % 9) {
        case 0: case 2: case 4: c = aperture_case(g); break;
        case 1: case 3: c = random_case(g); break;
        case 5: c = crossing_case(g); break;
        case 6: c = terrain_case(g); break;
        case 7: c = city_case(g); break;
        default: c = tie_case(g); break;
      }
    } catch (const std::exception& e) {
      r.findings.push_back({"error", "case " + std::to_string(i) + ": the generator failed: " + e.what()});
      continue;
    }
    runner.run(c, g);
    ++r.cases;
    if (progress) progress(r.cases, options.max_cases);
  }
  r.seconds = elapsed();
  return r;
}

}  // namespace psp::fuzz
