#include "exact/tools/theorems.hpp"

#include "exact/core/polygon_normal.hpp"

#include "checker/cone_check.hpp"
#include "exact/core/atomic_file.hpp"
#include "checker/checker.hpp"
#include "exact/tree/builder.hpp"
#include "exact/core/json_read.hpp"
#include "exact/core/version.hpp"
#include "exact/certify/certify.hpp"
#include "exact/tree/lp_engine.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/polyhedra/simplex.hpp"
#include "exact/tools/skeleton_lemma.hpp"
#include "exact/tree/tree_io.hpp"
#include "exact/tree/trim.hpp"
#include "exact/tree/visibility.hpp"
#include "exact/core/window.hpp"

#include <algorithm>
#include <cerrno>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <sstream>
#include <fstream>
#include <sys/stat.h>

namespace psp {

namespace {

std::string str(long x) { return std::to_string(x); }

Scene random_of(int n, std::uint64_t seed, std::int64_t size = 65536) { return random_scene(n, seed, size); }

// The scenes a theorem runs on: SPEC §7's for n = 1..max_n, with progress.
void for_each_scene(const TheoremOptions& o, const std::function<void(const Scene&)>& f) {
  const double total = static_cast<double>(o.max_n) * o.scenes;
  long done = 0;
  for (int n = 1; n <= o.max_n; ++n)
    for (int k = 0; k < o.scenes; ++k) {
      const Scene s = random_of(n, o.seed + static_cast<std::uint64_t>(k));
      if (o.progress) o.progress(done / total, s.source);
      f(s);
      ++done;
    }
  if (o.progress) o.progress(1.0, "done");
}

PspTree build(const Scene& s, bool emptiness) {
  PspTree t = empty_tree(s, default_window(s));
  RayEngine e(LeafAnalysisOptions{emptiness, emptiness});
  build_depth_first(t, e);
  return t;
}

Rat unit(SplitMix64& g) {
  Rat r(g.uniform(1, (1 << 20) - 1), 1 << 20);
  r.canonicalize();
  return r;
}

// A random rational line crossing the window's interior upwards.
std::pair<Point3, Point3> window_line(SplitMix64& g, const Window& w) {
  const Point3 p{w.x0 + (w.x1 - w.x0) * unit(g), w.y0 + (w.y1 - w.y0) * unit(g), w.z};
  const Rat span = (w.x1 - w.x0) + (w.y1 - w.y0);
  return {p, Point3{p.x + span * (2 * unit(g) - 1), p.y + span * (2 * unit(g) - 1), p.z + span * unit(g)}};
}

// --- exact 3-D geometry, independent of the Plücker side operator ---
struct V3 {
  Rat x, y, z;
};
V3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(const V3& a, const V3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Rat dot3(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

V3 newell(const Polygon& p) {
  const Normal3 n = newell_normal(p);  // exact/core/polygon_normal.hpp
  return {n.x, n.y, n.z};
}

// Where the line p + t d meets the polygon: -1 no, 0 its boundary (or the
// line lies in its plane and meets it), 1 its interior, transversally; t set
// for transversal hits.
int meets(const Polygon& poly, const Point3& p, const Point3& q, Rat* t) {
  const V3 d = sub(q, p), n = newell(poly);
  const auto& v = poly.vertices;
  const Rat nd = dot3(n, d);
  if (nd == 0) {
    if (dot3(n, sub(p, v[0])) != 0) return -1;  // parallel, off the plane
    // In the plane: meets the closed polygon iff its vertices are not all
    // strictly on one side of the line.
    int pos = 0, neg = 0;
    for (const auto& x : v) {
      const int s = sgn(dot3(cross(d, sub(x, p)), n));
      pos += s > 0;
      neg += s < 0;
    }
    return (pos == static_cast<int>(v.size()) || neg == static_cast<int>(v.size())) ? -1 : 0;
  }
  const Rat tt = dot3(n, sub(v[0], p)) / nd;
  if (t) *t = tt;
  const Point3 x{p.x + tt * d.x, p.y + tt * d.y, p.z + tt * d.z};
  bool boundary = false;
  for (size_t i = 0; i < v.size(); ++i) {
    const int s = sgn(dot3(cross(sub(v[(i + 1) % v.size()], v[i]), sub(x, v[i])), n));
    if (s < 0) return -1;
    boundary = boundary || s == 0;
  }
  return boundary ? 0 : 1;
}

// The first polygon the line meets (transversally, in its interior) after the
// window, by exact ray shooting; -1 for none.
int shoot(const Scene& s, const Window& w, const Point3& p, const Point3& q) {
  const Rat tw = (w.z - p.z) / (q.z - p.z);
  int best = -1;
  Rat tb;
  for (size_t k = 0; k < s.polygons.size(); ++k) {
    Rat t;
    if (meets(s.polygons[k], p, q, &t) == 1 && t > tw && (best < 0 || t < tb)) {
      best = static_cast<int>(k);
      tb = t;
    }
  }
  return best;
}

// --------------------------------------------------------- the claims ---

TheoremResult skeleton_lemma(const TheoremOptions& o) {
  TheoremResult r;
  r.name = "skeleton-lemma";
  // (a) every leaf of generated trees: the complete test against the 1-skeleton.
  long leaves = 0, missed = 0, boundary_only = 0, not_pointed = 0;
  for_each_scene(o, [&](const Scene& s) {
    PspTree t = empty_tree(s, default_window(s));
    RayEngine e(LeafAnalysisOptions{true, true});
    build_depth_first(t, e);
    leaves += e.leaves.skeleton_tests;
    not_pointed += e.leaves.skeleton_not_applicable;
    for (const auto& d : e.leaves.disagreements)
      (d.kind == SkeletonDisagreement::Kind::MissedRealLine ? missed : boundary_only)++;
  });
  r.lines.push_back("tree leaves: " + str(leaves) + " tested (" + str(not_pointed) +
                    " not pointed), " + str(missed) + " with a real line the 1-skeleton misses, " +
                    str(boundary_only) + " where the skeleton touches the quadric only on the boundary");
  // (b) adversarial: simplicial cones of six real lines' halfspaces.
  const auto c = search_cone_counterexample(o.seed, o.trials);
  if (!c) {
    r.lines.push_back("adversarial: no counterexample in " + str(o.trials) + " random cones of real lines");
    r.holds = missed == 0;
    return r;
  }
  make_directories(o.out);
  const std::string file = o.out + "/skeleton-counterexample.pspcone";
  write_file_atomically(file, to_pspcone(*c));
  std::ifstream in(file);
  const check::Verdict v = check::check_cone(in, file);
  r.holds = false;
  r.counterexample = file;
  r.counterexample_verified = v.verified;
  r.lines.push_back("adversarial: counterexample after " + str(c->trials) + " random cones: " + file);
  r.lines.push_back("the checker says: " + v.message);
  for (const auto& why : c->edge_reasons) r.lines.push_back("  " + why);
  return r;
}

// Sign vectors of the leaves over the distinct hyperplanes (each oriented by
// its first line), and the independent count of the arrangement's cells.
struct Arrangement {
  std::vector<Vec6<Int>> planes;  // distinct hyperplane normals
  std::vector<int> plane_of;      // line -> plane
  std::vector<int> orient;        // line -> +-1 against its plane
};

Arrangement arrangement_of(const PspTree& t) {
  Arrangement a;
  std::map<Vec6<Int>, int> index;
  for (const auto& h : t.normals) {
    Vec6<Int> key = h, neg = negated(h);
    make_primitive(key);
    make_primitive(neg);
    int o = 1;
    if (neg < key) std::swap(key, neg), o = -1;
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, static_cast<int>(a.planes.size())).first;
      a.planes.push_back(key);
    }
    a.plane_of.push_back(it->second);
    a.orient.push_back(o);
  }
  return a;
}

std::set<std::vector<int>> leaf_signs(const PspTree& t, const Arrangement& a) {
  std::set<std::vector<int>> out;
  std::vector<int> sign(a.planes.size(), 0);
  std::function<void(int)> walk = [&](int v) {
    const Node& n = t.nodes[static_cast<size_t>(v)];
    std::vector<std::pair<int, int>> undo;
    for (const auto& r : n.records) {
      const int p = a.plane_of[static_cast<size_t>(r.line)];
      undo.emplace_back(p, sign[static_cast<size_t>(p)]);
      sign[static_cast<size_t>(p)] = to_int(r.side) * a.orient[static_cast<size_t>(r.line)];
    }
    if (n.is_leaf()) {
      out.insert(sign);
    } else {
      const int p = a.plane_of[static_cast<size_t>(n.split)];
      const int saved = sign[static_cast<size_t>(p)];
      sign[static_cast<size_t>(p)] = a.orient[static_cast<size_t>(n.split)];
      walk(n.child[0]);
      sign[static_cast<size_t>(p)] = -a.orient[static_cast<size_t>(n.split)];
      walk(n.child[1]);
      sign[static_cast<size_t>(p)] = saved;
    }
    for (auto it = undo.rbegin(); it != undo.rend(); ++it) sign[static_cast<size_t>(it->first)] = it->second;
  };
  walk(0);
  return out;
}

// Is {x : r . x > 0 for all rows r} non-empty? By Gordan's theorem, iff 0
// is no convex combination of the rows: an exact LP. Either answer comes
// with a certificate checked here by plain exact arithmetic, not the LP: an
// interior point, or multipliers lambda >= 0, not all 0, with sum lambda r = 0.
struct Feasibility {
  bool feasible = false, certified = false;
};
Feasibility strictly_feasible(const std::vector<Vec6<Int>>& rows) {
  std::vector<std::vector<Int>> cols;
  for (const auto& r : rows) {
    std::vector<Int> c(r.begin(), r.end());
    c.push_back(1);
    cols.push_back(std::move(c));
  }
  std::vector<Int> target(7, Int(0));
  target[6] = 1;
  const auto a = cone_membership_guided(cols, target);
  Feasibility f;
  f.feasible = !a.member;
  if (a.member) {
    Vec6<Int> sum{0, 0, 0, 0, 0, 0};
    Int total = 0;
    bool nonneg = true;
    for (size_t j = 0; j < rows.size(); ++j) {
      nonneg = nonneg && a.lambda[j] >= 0;
      total += a.lambda[j];
      for (int k = 0; k < 6; ++k) sum[k] += a.lambda[j] * rows[j][k];
    }
    f.certified = nonneg && total > 0 && is_zero(sum);
  } else if (a.witness.size() == 7) {
    Vec6<Int> x;
    for (int k = 0; k < 6; ++k) x[k] = -a.witness[static_cast<size_t>(k)];
    f.certified = true;
    for (const auto& r : rows) f.certified = f.certified && sgn(dot(r, x)) > 0;
  }
  return f;
}

struct CellCount {
  long cells = 0, interior_points = 0, gordan = 0, uncertified = 0;
};

CellCount count_cells(const PspTree& t, const Arrangement& a, SplitMix64& g) {
  const auto& header = t.header;
  // A generic interior point to start: a random real line through the window
  // (the theorems' trees are SPEC §7's, each with its default window).
  if (!t.window) throw std::logic_error("count_cells: a tree without a window");
  std::vector<int> start;
  for (;;) {
    const auto [p, q] = window_line(g, *t.window);
    const Vec6<Int> l = plucker_integer(p, q);
    start.clear();
    bool generic = true;
    for (const auto& h : a.planes) {
      const int s = sgn(dot(h, l));
      generic = generic && s != 0;
      start.push_back(s);
    }
    if (generic) break;
  }
  auto rows_of = [&](const std::vector<int>& s) {
    std::vector<Vec6<Int>> rows(header.begin(), header.end());
    for (size_t j = 0; j < s.size(); ++j) rows.push_back(s[j] > 0 ? a.planes[j] : negated(a.planes[j]));
    return rows;
  };
  // Breadth-first over sign vectors, flipping one sign at a time: the cells
  // of an arrangement are connected through their facets.
  CellCount c;
  std::set<std::vector<int>> seen{start}, rejected;
  std::vector<std::vector<int>> todo{start};
  ++c.interior_points;  // the start: a real line, strictly inside
  while (!todo.empty()) {
    const auto s = todo.back();
    todo.pop_back();
    for (size_t j = 0; j < s.size(); ++j) {
      auto n = s;
      n[j] = -n[j];
      if (seen.count(n) || rejected.count(n)) continue;
      const Feasibility f = strictly_feasible(rows_of(n));
      if (!f.certified) ++c.uncertified;
      if (!f.feasible) {
        ++c.gordan;
        rejected.insert(n);
        continue;
      }
      ++c.interior_points;
      seen.insert(n);
      todo.push_back(n);
    }
  }
  c.cells = static_cast<long>(seen.size());
  return c;
}

TheoremResult arrangement_cells(const TheoremOptions& o) {
  TheoremResult r;
  r.name = "arrangement-cells";
  long scenes = 0, cells = 0, orders = 0, height_changes = 0, c_changes = 0;
  long interior = 0, gordan = 0, uncertified = 0;
  SplitMix64 g(o.seed);
  for_each_scene(o, [&](const Scene& s) {
    const PspTree t = build(s, false);
    const Arrangement a = arrangement_of(t);
    const auto signs = leaf_signs(t, a);
    const CellCount count = count_cells(t, a, g);
    ++scenes;
    cells += count.cells;
    interior += count.interior_points;
    gordan += count.gordan;
    uncertified += count.uncertified;
    if (static_cast<long>(signs.size()) != t.stats().leaves || count.cells != t.stats().leaves) {
      r.holds = false;
      r.lines.push_back("COUNTEREXAMPLE " + s.source + ": " + str(t.stats().leaves) + " leaves, " +
                        str(static_cast<long>(signs.size())) + " distinct sign vectors, " + str(count.cells) +
                        " cells counted by LP");
      return;
    }
    // Other insertion orders: the same cells, maybe another height and C size.
    for (int k = 0; k < 3; ++k) {
      std::vector<int> order(t.lines.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
      for (size_t i = order.size(); i > 1; --i)
        std::swap(order[i - 1], order[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(i) - 1))]);
      PspTree u = empty_tree(s, default_window(s));
      RayEngine e(LeafAnalysisOptions{false, false});
      build_in_order(u, e, order);
      ++orders;
      if (leaf_signs(u, a) != signs) {
        r.holds = false;
        r.lines.push_back("COUNTEREXAMPLE " + s.source + ": another insertion order gives other cells");
      }
      height_changes += u.stats().height != t.stats().height;
      c_changes += trim(u, Trim::C).stats().nodes != trim(t, Trim::C).stats().nodes;
    }
  });
  if (uncertified) {
    r.holds = false;
    r.lines.push_back("FAILED: " + str(uncertified) + " LP answers came without a valid certificate");
  }
  r.lines.push_back(str(scenes) + " scenes: leaves = distinct sign vectors = cells counted independently by "
                    "exact LP over sign vectors (" + str(cells) + " cells in all)");
  r.lines.push_back("certificates, checked by exact dot products: " + str(interior) +
                    " cells with a strictly interior point, " + str(gordan) +
                    " sign vectors refuted by Gordan multipliers, " + str(uncertified) + " uncertified");
  r.lines.push_back(str(orders) + " shuffled insertion orders: the same cells every time; the height changed in " +
                    str(height_changes) + " and the C-trimmed size in " + str(c_changes) + " of them");
  return r;
}

// Random convex polygons (triangles, quadrilaterals in random planes).
Polygon random_polygon(SplitMix64& g) {
  auto R = [&]() { return Rat(g.uniform(-9, 9)); };
  for (;;) {
    const Point3 o{R(), R(), R()};
    const V3 u{R(), R(), R()}, w{R(), R(), R()};
    if (cross(u, w).x == 0 && cross(u, w).y == 0 && cross(u, w).z == 0) continue;
    // A convex polygon in the (u, w) plane: a triangle or a quadrilateral.
    const std::vector<std::pair<int, int>> tri = {{0, 0}, {3, 0}, {0, 3}}, quad = {{0, 0}, {3, 0}, {4, 3}, {0, 2}};
    Polygon p;
    for (const auto& [a, b] : g.uniform(0, 1) ? tri : quad)
      p.vertices.push_back(Point3{o.x + a * u.x + b * w.x, o.y + a * u.y + b * w.y, o.z + a * u.z + b * w.z});
    if (!polygon_defect(p)) return p;
  }
}

TheoremResult stabbing_polyhedron(const TheoremOptions& o) {
  TheoremResult r;
  r.name = "stabbing-polyhedron";
  SplitMix64 g(o.seed);
  std::map<std::string, long> tried, strict_ok, closed_wrong;
  std::string example;
  const long per_kind = std::max(50, o.lines);
  for (long k = 0; k < per_kind * 2; ++k) {
    const Polygon poly = random_polygon(g);
    const auto& v = poly.vertices;
    const V3 n = newell(poly);
    auto R = [&]() { return Rat(g.uniform(-20, 20), g.uniform(1, 5)); };
    auto onplane = [&]() {  // a random point of the polygon's plane
      const Rat a = R(), b = R();
      const V3 e1 = sub(v[1], v[0]), e2 = sub(v[2], v[0]);
      return Point3{v[0].x + a * e1.x + b * e2.x, v[0].y + a * e1.y + b * e2.y, v[0].z + a * e1.z + b * e2.z};
    };
    std::vector<std::pair<std::string, std::pair<Point3, Point3>>> lines;
    lines.push_back({"generic", {{R(), R(), R()}, {R(), R(), R()}}});
    const Point3& c = v[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(v.size()) - 1))];
    lines.push_back({"through a vertex", {c, {R(), R(), R()}}});
    const size_t i = static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(v.size()) - 1));
    const V3 e = sub(v[(i + 1) % v.size()], v[i]);
    const Rat s1 = R(), s2 = s1 + 1;
    lines.push_back({"along an edge", {{v[i].x + s1 * e.x, v[i].y + s1 * e.y, v[i].z + s1 * e.z},
                                       {v[i].x + s2 * e.x, v[i].y + s2 * e.y, v[i].z + s2 * e.z}}});
    const Rat half(1, 2);
    const Point3 mid{(v[0].x + v[1].x) * half, (v[0].y + v[1].y) * half, (v[0].z + v[1].z) * half};
    lines.push_back({"through an edge point", {mid, {R(), R(), R()}}});
    Point3 a = onplane(), b = onplane();
    if (!(a == b)) lines.push_back({"in the plane", {a, b}});
    const Point3 off{a.x + n.x, a.y + n.y, a.z + n.z}, off2{b.x + n.x, b.y + n.y, b.z + n.z};
    if (!(a == b)) lines.push_back({"parallel to the plane", {off, off2}});
    for (const auto& [kind, pq] : lines) {
      if (pq.first == pq.second) continue;
      const Vec6<Int> l = plucker_integer(pq.first, pq.second);
      int pos = 0, negc = 0;
      for (size_t j = 0; j < v.size(); ++j) {
        const int s = sgn(side(l, plucker_integer(v[j], v[(j + 1) % v.size()])));
        pos += s > 0;
        negc += s < 0;
      }
      const int m = static_cast<int>(v.size());
      const bool strict = pos == m || negc == m;
      const bool closed = negc == 0 || pos == 0;
      const int truth = meets(poly, pq.first, pq.second, nullptr);
      ++tried[kind];
      if (strict == (truth == 1)) ++strict_ok[kind];
      else {
        r.holds = false;
        r.lines.push_back("COUNTEREXAMPLE to the strict criterion (" + kind + ")");
      }
      if (closed != (truth >= 0)) {
        ++closed_wrong[kind];
        if (example.empty()) {
          std::ostringstream x;
          x << "e.g. the line " << pq.first << "->" << pq.second << " lies in the plane of the polygon";
          for (const auto& w : v) x << ' ' << w;
          x << " and misses it, yet every side is 0";
          example = x.str();
        }
      }
    }
  }
  long total = 0, closed = 0;
  for (const auto& [kind, n] : tried) {
    total += n;
    closed += closed_wrong[kind];
    r.lines.push_back(kind + ": " + str(n) + " lines, strict criterion right on " + str(strict_ok[kind]) +
                      ", closed criterion wrong on " + str(closed_wrong[kind]));
  }
  r.lines.push_back("strict version (all sides of one strict sign <=> the line crosses the interior): " +
                    std::string(r.holds ? "holds" : "FAILS") + " on all " + str(total) + " lines");
  r.lines.push_back("closed version of the paper (all >= 0 or all <= 0 <=> the line meets the polygon): "
                    "fails on " + str(closed) + " lines, all in the polygon's plane" +
                    (example.empty() ? "" : "; " + example));
  return r;
}

TheoremResult trims_preserve_visibility(const TheoremOptions& o) {
  TheoremResult r;
  r.name = "trims-preserve-visibility";
  const Trim modes[] = {Trim::None, Trim::C, Trim::G, Trim::CG, Trim::V, Trim::CGV};
  std::map<std::string, long> agree;
  long lines = 0, boundary = 0;
  SplitMix64 g(o.seed);
  long certified = 0;
  for_each_scene(o, [&](const Scene& s) {
    const Window w = default_window(s);
    // The base tree with its certificate, left open for a visibility section.
    PspTree base = empty_tree(s, w);
    std::ostringstream build_cert;
    CertifyingEngine engine(build_cert, LeafAnalysisOptions{true, false});
    build_depth_first(base, engine);
    engine.finish(false);
    std::vector<PspTree> trees;
    for (Trim m : modes) {
      if (m != Trim::V && m != Trim::CGV) {
        trees.push_back(trim(base, m));
        continue;
      }
      // V and CGV are certified and checked by the independent checker.
      std::ostringstream cert;
      cert << build_cert.str();
      CellCertifier cells;
      trees.push_back(m == Trim::V ? trim_visibility(base, s, false, nullptr, &cert, &cells)
                                   : trim_visibility(trim_empty(base), s, true, nullptr, &cert, &cells));
      cert << "end\n";
      std::istringstream tree_in(tree_text(trees.back(), m, false)), cert_in(cert.str());
      const check::Verdict v = check::check(s, tree_in, s.source + " " + to_string(m), &cert_in, "certificate");
      if (v.verified) {
        ++certified;
      } else {
        r.holds = false;
        r.lines.push_back("FAILED to certify the " + to_string(m) + " tree of " + s.source + ": " + v.message);
      }
    }
    for (int i = 0; i < o.lines; ++i) {
      const auto [p, q] = window_line(g, w);
      const Vec6<Int> l = plucker_integer(p, q);
      bool on_boundary = false;
      for (const auto& e : base.lines) on_boundary = on_boundary || sgn(side(l, e.plucker)) == 0;
      if (on_boundary) {
        ++boundary;
        continue;
      }
      ++lines;
      const int truth = shoot(s, w, p, q);
      for (size_t k = 0; k < trees.size(); ++k) {
        const PspTree& t = trees[k];
        int v = 0;
        while (!t.nodes[static_cast<size_t>(v)].is_leaf()) {
          const Node& n = t.nodes[static_cast<size_t>(v)];
          v = sgn(dot(t.split_normal(n.split), l)) > 0 ? n.child[0] : n.child[1];
        }
        const Node& leaf = t.nodes[static_cast<size_t>(v)];
        int answer = -1;
        if (t.visibility) {
          answer = leaf.visible;
        } else {  // the first of the leaf's stabbed polygons along the line
          const Rat tw = (w.z - p.z) / (q.z - p.z);
          Rat best;
          for (const auto& st : leaf.stabs) {
            Rat tt;
            meets(s.polygons[static_cast<size_t>(st.polygon)], p, q, &tt);
            if (tt > tw && (answer < 0 || tt < best)) answer = st.polygon, best = tt;
          }
        }
        if (answer == truth) ++agree[to_string(modes[k])];
        else {
          r.holds = false;
          std::ostringstream x;
          x << "COUNTEREXAMPLE (" << to_string(modes[k]) << ", " << s.source << "): " << p << "->" << q
            << " sees " << truth << ", the tree says " << answer;
          r.lines.push_back(x.str());
        }
      }
    }
  });
  std::string per;
  for (Trim m : modes) per += " " + to_string(m) + " " + str(agree[to_string(m)]);
  r.lines.push_back(str(lines) + " sampled real lines (" + str(boundary) + " on an edge line skipped): the visible "
                    "polygon from each tree agrees with exact ray shooting:" + per);
  r.lines.push_back(str(certified) + " V and CGV trees certified and verified by the independent checker");
  return r;
}

// "px py pz qx qy qz" as exact rationals; nullopt unless six valid ones.
std::optional<std::pair<Point3, Point3>> line_of(const std::vector<std::string>& values) {
  if (values.size() != 6) return std::nullopt;
  Rat c[6];
  for (size_t i = 0; i < 6; ++i) {
    const ParsedRational r = parse_rational(values[i]);
    if (!r.ok) return std::nullopt;
    c[i] = r.value;
  }
  return std::make_pair(Point3{c[0], c[1], c[2]}, Point3{c[3], c[4], c[5]});
}

// The real lines "piece-nonempty px py pz qx qy qz" a visibility section
// certifies, as point pairs.
std::vector<std::pair<Point3, Point3>> certified_real_lines(const std::string& certificate) {
  std::vector<std::pair<Point3, Point3>> out;
  std::istringstream in(certificate);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string head;
    words >> head;
    if (head != "piece-nonempty") continue;
    std::vector<std::string> values;
    for (std::string w; words >> w;) values.push_back(w);
    if (auto l = line_of(values)) out.push_back(*l);
  }
  return out;
}

TheoremResult visible_polygon_per_cell(const TheoremOptions& o) {
  TheoremResult r;
  r.name = "visible-polygon-per-cell";
  // The CGV trim certifies a real line in each piece it keeps; two of them
  // with the same strict sign against every edge line lie in one cell of
  // the edge lines' arrangement, hence in one leaf of any PSP tree of the
  // scene. Exact 3-D ray shooting then says which polygon each one sees.
  // Small scenes suffice, so this claim searches more seeds than the others.
  const int seeds = std::max(o.scenes * 10, 50);
  long scenes = 0, pieces = 0, real_splits = 0;
  for (int n = 2; n <= std::max(2, o.max_n); ++n)
    for (int k = 0; k < seeds; ++k) {
      const Scene s = random_of(n, o.seed + static_cast<std::uint64_t>(k));
      const Window w = default_window(s);
      if (o.progress) o.progress(static_cast<double>(k) / seeds, s.source);
      if (visibility_unsupported(s, w)) continue;
      ++scenes;
      const PspTree base = build(s, true);
      VisibilityStats stats;
      std::ostringstream cert;
      CellCertifier cells;
      trim_visibility(trim_empty(base), s, true, &stats, &cert, &cells);
      real_splits += stats.real_splits;
      std::map<std::vector<int>, std::pair<std::pair<Point3, Point3>, int>> seen;  // cell -> a line, its polygon
      for (const auto& [p, q] : certified_real_lines(cert.str())) {
        ++pieces;
        const Vec6<Int> l = plucker_integer(p, q);
        std::vector<int> signs;
        for (const auto& e : base.lines) signs.push_back(sgn(side(l, e.plucker)));
        if (std::count(signs.begin(), signs.end(), 0)) continue;
        const int sees = shoot(s, w, p, q);
        const auto it = seen.find(signs);
        if (it == seen.end()) {
          seen[signs] = {{p, q}, sees};
          continue;
        }
        if (it->second.second == sees) continue;
        // Two real lines strictly inside one cell that see different polygons.
        make_directories(o.out);
        const std::string scene_file = o.out + "/visible-polygon-per-cell.off";
        const std::string lines_file = o.out + "/visible-polygon-per-cell.jsonl";
        write_file_atomically(scene_file, to_off(s, &w));
        std::ostringstream jl;
        for (const auto& [a, b] : {it->second.first, std::make_pair(p, q)})
          jl << "{\"version\": \"" << kVersion << "\", \"line\": [\"" << to_string(a.x) << "\", \"" << to_string(a.y) << "\", \"" << to_string(a.z)
             << "\", \"" << to_string(b.x) << "\", \"" << to_string(b.y) << "\", \"" << to_string(b.z) << "\"]}\n";
        write_file_atomically(lines_file, jl.str());
        r.holds = false;
        r.counterexample = scene_file;
        r.counterexample_verified = verify_cell_counterexample(scene_file, lines_file);
        r.lines.push_back("COUNTEREXAMPLE " + s.source + ": two real lines with the same strict side against all " +
                          str(static_cast<long>(base.lines.size())) + " edge lines (one cell, one leaf of the "
                          "untrimmed tree) see polygon " + str(it->second.second) + " and polygon " + str(sees));
        r.lines.push_back("scene " + scene_file + ", lines " + lines_file + " (psp query SCENE --batch < LINES)");
        r.lines.push_back("searched " + str(scenes) + " scenes, " + str(pieces) + " certified real lines, " +
                          str(real_splits) + " separator splits with real lines on both sides");
        return r;
      }
    }
  r.lines.push_back("no counterexample: " + str(scenes) + " scenes, " + str(pieces) +
                    " certified real lines, each cell's lines see one polygon");
  return r;
}

Int binomial(long n, long k) {
  if (k < 0 || n < k) return 0;
  Int b;
  mpz_bin_uiui(b.get_mpz_t(), static_cast<unsigned long>(n), static_cast<unsigned long>(k));
  return b;
}

TheoremResult size_bound(const TheoremOptions& o) {
  TheoremResult r;
  r.name = "size-bound";
  std::map<int, std::pair<double, double>> by_n;  // n -> (max ratio, sum ratio)
  std::map<int, int> count;
  for_each_scene(o, [&](const Scene& s) {
    const PspTree t = build(s, false);
    const long m = static_cast<long>(arrangement_of(t).planes.size());
    Int bound = 0;
    for (long i = 0; i <= 5; ++i) bound += 2 * binomial(m - 1, i);
    const long leaves = t.stats().leaves;
    if (Int(leaves) > bound) {
      r.holds = false;
      r.lines.push_back("COUNTEREXAMPLE " + s.source + ": " + str(leaves) + " leaves > " + bound.get_str());
    }
    const double ratio = static_cast<double>(leaves) / bound.get_d();
    const int n = static_cast<int>(s.polygons.size());
    by_n[n].first = std::max(by_n[n].first, ratio);
    by_n[n].second += ratio;
    ++count[n];
  });
  for (const auto& [n, x] : by_n) {
    const long m = 3L * n;
    Int bound = 0;
    for (long i = 0; i <= 5; ++i) bound += 2 * binomial(m - 1, i);
    char line[200];
    std::snprintf(line, sizeof line, "n = %d (m = %ld hyperplanes, bound %s): leaves/bound mean %.4f, max %.4f",
                  n, m, bound.get_str().c_str(), x.second / count[n], x.first);
    r.lines.push_back(line);
  }
  return r;
}

TheoremResult depth_first_equals_fig4(const TheoremOptions& o) {
  TheoremResult r;
  r.name = "depth-first-equals-fig4";
  long trees = 0, nodes = 0;
  for (int n = 1; n <= std::min(o.max_n, 4); ++n)
    for (int k = 0; k < o.scenes; ++k) {
      const Scene s = random_of(n, o.seed + static_cast<std::uint64_t>(k));
      PspTree a = empty_tree(s, default_window(s)), b = a;
      LpEngine e1(LpBackend::Simplex), e2(LpBackend::Simplex);
      build_depth_first(a, e1);
      build_sequential(b, e2);
      const std::string d = first_difference(a, b);
      ++trees;
      nodes += static_cast<long>(a.nodes.size());
      if (!d.empty()) {
        r.holds = false;
        r.lines.push_back("COUNTEREXAMPLE " + s.source + ": " + d);
      }
    }
  r.lines.push_back(str(trees) + " trees (" + str(nodes) + " nodes): the depth-first builder and Fig. 4's "
                    "insertion agree node for node");
  return r;
}

}  // namespace

// Re-reads a visible-polygon-per-cell counterexample from its files and
// checks it with the side signs and exact 3-D ray shooting alone (no tree,
// no trim): both lines cross the window's interior towards +z, have the same
// nonzero side against every edge line, and see different polygons.
bool verify_cell_counterexample(const std::string& scene_file, const std::string& lines_file) {
  const Scene s = read_scene(scene_file);
  if (!s.window_hint) return false;
  const Window w = parse_window(*s.window_hint);
  std::ifstream in(lines_file);
  std::vector<std::pair<Point3, Point3>> lines;
  std::string text;
  while (std::getline(in, text)) {
    std::vector<std::string> values;
    try {
      const JsonValue v = parse_json(text);  // kept alive for the loop below
      for (const JsonValue& x : v["line"].items) values.push_back(x.text);
    } catch (const std::exception&) {
      return false;  // not a JSON object with a "line" array
    }
    const auto l = line_of(values);
    if (!l) return false;
    lines.push_back(*l);
  }
  if (lines.size() != 2) return false;
  std::vector<int> signs[2];
  int sees[2];
  for (int i = 0; i < 2; ++i) {
    const auto& [p, q] = lines[static_cast<size_t>(i)];
    const Vec6<Int> l = plucker_integer(p, q);
    for (const auto& h : header_normals(w))
      if (sgn(dot(h, l)) <= 0) return false;  // strictly through the window, towards +z
    for (const auto& e : edge_lines(s)) {
      signs[i].push_back(sgn(side(l, e.plucker)));
      if (signs[i].back() == 0) return false;
    }
    sees[i] = shoot(s, w, p, q);
  }
  return signs[0] == signs[1] && sees[0] != sees[1];
}

// THE table of theorems: `psp theorem`, its --list, the tests and
// docs/tables.md read it. A new theorem is a row here, its check a function
// above and its proof (or refutation) a note in proofs-notes/.
const std::vector<TheoremInfo>& theorems() {
  static const std::vector<TheoremInfo> list = {
      {"skeleton-lemma", "a Plücker polyhedron misses the Grassmann quadric iff its 1-skeleton does (paper, 3.2)",
       "proofs-notes/skeleton-lemma.md", false, skeleton_lemma},
      {"arrangement-cells", "the untrimmed tree's leaves are exactly the cells of the arrangement of the inserted "
                            "hyperplanes inside the header, whatever the insertion order",
       "proofs-notes/arrangement.md", true, arrangement_cells},
      {"stabbing-polyhedron", "a line stabs a convex polygon iff all its edge sides have one sign (paper, 2)",
       "proofs-notes/stabbing.md", true, stabbing_polyhedron},
      {"trims-preserve-visibility", "the none, C, G, CG, V and CGV trees see what exact ray shooting sees",
       "proofs-notes/trims-preserve-visibility.md, proofs-notes/visibility-map.md", true, trims_preserve_visibility},
      {"visible-polygon-per-cell", "all real lines of one cell of the untrimmed tree see the same polygon first "
                                   "(so a cell could carry its visible polygon without separator splits)",
       "proofs-notes/visibility-map.md", false, visible_polygon_per_cell},
      {"size-bound", "leaves <= 2 sum_{i<=5} C(m-1, i) for m hyperplanes in 6-D", "proofs-notes/arrangement.md", true,
       size_bound},
      {"depth-first-equals-fig4", "the depth-first builder builds Fig. 4's tree",
       "proofs-notes/depth-first-equals-fig4.md", true, depth_first_equals_fig4},
  };
  return list;
}

TheoremResult run_theorem(const std::string& name, const TheoremOptions& o) {
  for (const auto& t : theorems())
    if (t.name == name) return t.run(o);
  throw std::invalid_argument("unknown theorem '" + name + "' (psp theorem --list)");
}

}  // namespace psp
