#include "fuzz/differential.hpp"

#include "checker/checker.hpp"
#include "exact/tree/builder.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tree/visibility.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/tree/tree_io.hpp"

#include <chrono>
#include <functional>
#include <sstream>

namespace psp::fuzz {

namespace {

long decisions_below(const PspTree& t, int v) {
  const Node& n = t.nodes[static_cast<size_t>(v)];
  long d = static_cast<long>(n.records.size());
  if (!n.is_leaf()) d += 1 + decisions_below(t, n.child[0]) + decisions_below(t, n.child[1]);
  return d;
}

// Exact decisions (splits and recorded sides) and how many the float tree
// does not reproduce; below a structural difference all count as lost.
void compare_decisions(const PspTree& e, const PspTree& f, int x, int y, long& total, long& wrong) {
  const Node& a = e.nodes[static_cast<size_t>(x)];
  const Node& b = f.nodes[static_cast<size_t>(y)];
  std::map<int, Side> theirs;
  for (const auto& r : b.records) theirs[r.line] = r.side;
  for (const auto& r : a.records) {
    ++total;
    auto it = theirs.find(r.line);
    wrong += it == theirs.end() || it->second != r.side;
  }
  if (a.is_leaf()) return;
  ++total;
  if (b.is_leaf() || b.split != a.split) {
    ++wrong;
    const long below = decisions_below(e, a.child[0]) + decisions_below(e, a.child[1]);
    total += below;
    wrong += below;
    return;
  }
  compare_decisions(e, f, a.child[0], b.child[0], total, wrong);
  compare_decisions(e, f, a.child[1], b.child[1], total, wrong);
}

PipelineResult build(const FuzzScene& s, ArithMode m, double tol) {
  PipelineOptions o;
  o.arith = m;
  o.tolerance = tol;
  o.leaves.skeleton = false;
  return build_tree(s.scene, s.window, o);
}

std::string trims_text(const PspTree& t) {
  std::string s;
  for (Trim m : {Trim::C, Trim::G, Trim::CG}) s += std::to_string(trim(t, m).stats().nodes) + " ";
  return s;
}

}  // namespace

Outcome run_scene(const FuzzScene& s, const DiffOptions& o) {
  Outcome out;
  const auto start = std::chrono::steady_clock::now();
  PipelineResult exact;
  try {
    exact = build(s, ArithMode::Filtered, 0);
  } catch (const std::exception& e) {
    out.exact_failure = std::string("the exact build threw: ") + e.what();
    return out;
  }
  out.exact_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.nodes = static_cast<long>(exact.tree.nodes.size());
  // Degenerate incidences of the exact build: exact zeros.
  const auto lines = edge_lines(s.scene);
  long meeting = 0;
  for (size_t i = 0; i < lines.size(); ++i)
    for (size_t j = i + 1; j < lines.size(); ++j)
      if (lines[i].polygon != lines[j].polygon && sgn(side(lines[i].plucker, lines[j].plucker)) == 0) ++meeting;
  out.degenerate["edge lines meeting"] = meeting;
  out.degenerate["hyperplane through a ray"] = exact.signs.zeros;
  out.degenerate["ray on the quadric"] = exact.leaves.rays_on_quadric;
  out.degenerate["real line only on a boundary"] = exact.leaves.touching_leaves;
  // The exact build against itself, its certificate and an oracle.
  try {
    if (o.unfiltered) {
      const PipelineResult plain = build(s, ArithMode::Exact, 0);
      const std::string d = first_difference(exact.tree, plain.tree);
      if (!d.empty()) out.exact_failure = "filtered and unfiltered exact builds differ at " + d;
      for (size_t i = 0; i < exact.tree.nodes.size() && out.exact_failure.empty(); ++i)
        if (exact.tree.nodes[i].emptiness != plain.tree.nodes[i].emptiness)
          out.exact_failure = "filtered and unfiltered exact builds differ in emptiness at node " + std::to_string(i);
    }
    if (o.certify && out.exact_failure.empty()) {
      std::ostringstream cert;
      PipelineOptions po;
      po.leaves.skeleton = false;
      po.certificate = &cert;
      po.certificate_open = true;  // the visibility section may follow
      const PipelineResult c = build_tree(s.scene, s.window, po);
      const std::string base = cert.str();
      for (Trim m : {Trim::None, Trim::CG}) {
        std::istringstream t(tree_text(trim(c.tree, m), m, m == Trim::None)), k(base + "end\n");
        const check::Verdict v = check::check(s.scene, t, "tree", &k, "certificate");
        if (!v.verified) out.exact_failure = "the checker rejects the certificate (" + to_string(m) + "): " + v.message;
      }
      // The visibility map too, where the scene allows one (polygons above
      // the window, pairwise separable).
      if (out.exact_failure.empty() && !visibility_unsupported(s.scene, s.window)) {
        std::ostringstream vcert;
        vcert << base;
        std::optional<TrimResult> v;
        try {
          v = timed_trim(c.tree, Trim::CGV, &vcert);
        } catch (const std::invalid_argument&) {
          ++out.degenerate["no separating plane (V skipped)"];
        }
        if (v) {
          std::istringstream t(tree_text(v->tree, Trim::CGV, false)), k(vcert.str());
          const check::Verdict cv = check::check(s.scene, t, "tree", &k, "certificate");
          if (!cv.verified) out.exact_failure = "the checker rejects the certificate (CGV): " + cv.message;
          out.visibility_checked = cv.verified;
          out.degenerate["cyclic visibility piece"] += v->visibility.cyclic_pieces;
        }
      }
    }
    SplitMix64 rng(s.seed + 17);
    for (int i = 0; i < o.oracle_lines && out.exact_failure.empty(); ++i) {
      // A random line through the window's interior, upwards.
      const Window& w = s.window;
      auto unit = [&]() {
        Rat r(rng.uniform(1, (1 << 16) - 1), 1 << 16);
        r.canonicalize();
        return r;
      };
      const Point3 p{w.x0 + (w.x1 - w.x0) * unit(), w.y0 + (w.y1 - w.y0) * unit(), w.z};
      const Point3 q{p.x + (w.x1 - w.x0) * (2 * unit() - 1), p.y + (w.y1 - w.y0) * (2 * unit() - 1),
                     p.z + (w.x1 - w.x0) * unit()};
      const Vec6<Int> l = plucker_integer(p, q);
      std::vector<std::int8_t> sign(lines.size());
      bool boundary = false;
      for (size_t e = 0; e < lines.size(); ++e) {
        sign[e] = static_cast<std::int8_t>(sgn(side(l, lines[e].plucker)));
        boundary = boundary || sign[e] == 0;
      }
      if (boundary) continue;
      int v = 0;
      for (; !exact.tree.nodes[static_cast<size_t>(v)].is_leaf();) {
        const Node& n = exact.tree.nodes[static_cast<size_t>(v)];
        v = sign[static_cast<size_t>(n.split)] > 0 ? n.child[0] : n.child[1];
      }
      const Node& leaf = exact.tree.nodes[static_cast<size_t>(v)];
      if (leaf.stabs != label_from_signs(exact.tree, sign))
        out.exact_failure = "oracle: a sampled line's leaf label is not its own";
      else if (leaf.emptiness == Emptiness::Empty)
        out.exact_failure = "oracle: a real line lies in a leaf certified empty";
    }
  } catch (const std::exception& e) {
    out.exact_failure = std::string("the exact checks threw: ") + e.what();
  }
  // The float build, decision by decision.
  const auto fstart = std::chrono::steady_clock::now();
  try {
    const PipelineResult f = build(s, ArithMode::Double, o.tolerance);
    out.float_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - fstart).count();
    out.first_difference = first_difference(exact.tree, f.tree);
    out.float_tree_differs = !out.first_difference.empty();
    compare_decisions(exact.tree, f.tree, 0, 0, out.decisions, out.differing_decisions);
    out.float_trim_differs = trims_text(exact.tree) != trims_text(f.tree);
  } catch (const std::exception& e) {
    out.float_error = true;
    out.first_difference = std::string("the float build threw: ") + e.what();
    out.decisions = decisions_below(exact.tree, 0);
    out.differing_decisions = out.decisions;
  }
  return out;
}

Scene minimise(const Scene& s, const Window&, const std::function<bool(const Scene&)>& still) {
  Scene best = s;
  bool progress = true;
  while (progress && best.polygons.size() > 1) {
    progress = false;
    for (size_t i = 0; i < best.polygons.size(); ++i) {
      Scene smaller = best;
      smaller.polygons.erase(smaller.polygons.begin() + static_cast<long>(i));
      if (still(smaller)) {
        best = std::move(smaller);
        progress = true;
        break;
      }
    }
  }
  return best;
}

}  // namespace psp::fuzz
