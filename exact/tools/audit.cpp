#include "exact/tools/audit.hpp"

#include "checker/separation.hpp"
#include "checker/structure.hpp"

#include "exact/tree/builder.hpp"
#include "exact/tree/lp_engine.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/polyhedra/simplex.hpp"
#include "exact/tree/trim.hpp"

#include <chrono>
#include <functional>

namespace psp {

namespace {

std::string vec(const Vec6<Int>& v) {
  std::string s = "(";
  for (int k = 0; k < 6; ++k) s += (k ? "," : "") + v[k].get_str();
  return s + ")";
}

// Why line e does not cut the cell: s h_e = (1/D) sum lambda_i a_i, lambda >= 0.
std::string farkas_proof(const std::vector<Vec6<Int>>& a, const Vec6<Int>& h, int line) {
  for (int s : {1, -1}) {
    const Vec6<Int> target = s > 0 ? h : negated(h);
    const auto r = farkas_nonpositive(a, negated(target));
    if (!r.nonpositive) continue;
    std::string out = std::string(s > 0 ? "+" : "-") + "h_" + std::to_string(line) + " = (1/" +
                      r.denominator.get_str() + ") * (";
    bool first = true;
    for (size_t i = 0; i < r.lambda.size(); ++i)
      if (r.lambda[i] != 0) {
        out += (first ? "" : " + ") + r.lambda[i].get_str() + " a_" + std::to_string(i);
        first = false;
      }
    return out + ") over the cell's constraints a_0..a_" + std::to_string(a.size() - 1) +
           " (header, then the path): the cell lies on one side";
  }
  return "";
}

// Two points of the cell on opposite strict sides of line e.
std::string witness_proof(const Cone<Int>& c, const Vec6<Int>& h) {
  std::string pos, neg;
  for (size_t i = 0; i < c.ray_count(); ++i) {
    const int s = sgn(dot(h, c.ray(i)));
    if (s > 0 && pos.empty()) pos = vec(c.ray(i));
    if (s < 0 && neg.empty()) neg = vec(c.ray(i));
  }
  for (const auto& l : c.lineality)
    if (sgn(dot(h, l)) != 0 && pos.empty()) {
      pos = vec(sgn(dot(h, l)) > 0 ? l : negated(l));
      neg = vec(sgn(dot(h, l)) > 0 ? negated(l) : l);
    }
  return "points of the cell on both sides: " + pos + " and " + neg;
}

std::string label_text(const std::vector<std::pair<int, int>>& stabs) {
  std::string s = "{";
  for (size_t i = 0; i < stabs.size(); ++i)
    s += (i ? " " : "") + std::to_string(stabs[i].first) + (stabs[i].second > 0 ? "+" : "-");
  return s + "}";
}

// A split's meaning: an edge line by index, a separator by its pair and its
// oriented plane (primitive normal, lower polygon below), so that two trees
// numbering the same separators differently still agree.
std::string split_meaning(long split, long lines, const std::vector<Separator>& table) {
  if (split < lines) return "line " + std::to_string(split);
  const Separator& s = table[static_cast<size_t>(split - lines)];
  Vec6<Rat> n;
  for (int k = 0; k < 6; ++k) n[k] = Rat(s.first < s.second ? s.normal[k] : Int(-s.normal[k]));
  return "separator of polygons " + std::to_string(std::min(s.first, s.second)) + " and " +
         std::to_string(std::max(s.first, s.second)) + " with normal " + vec(primitive_integer_multiple(n));
}

}  // namespace

AuditReport audit_tree(const Scene& scene, const check::TreeFile& file) {
  const auto start = std::chrono::steady_clock::now();
  AuditReport report;
  PspTree untrimmed = empty_tree(scene, file.source);
  if (static_cast<long>(untrimmed.lines.size()) != file.lines)
    throw std::invalid_argument("the tree file has " + std::to_string(file.lines) +
                                " lines, the scene " + std::to_string(untrimmed.lines.size()));
  RayEngine e(LeafAnalysisOptions{true, false});
  build_depth_first(untrimmed, e);
  const PspTree exact = trim(untrimmed, parse_trim(file.trim == "none" ? "none" : file.trim));
  // A file that is not a tree (a node reached twice, orphans) is wrong as a
  // whole: its meaning is not one tree (checker/structure.hpp).
  if (auto why = check::structure_defect(file)) {
    report.issues.push_back({0, "", "not-a-tree", *why, ""});
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }
  // The separator table: every plane must separate its pair (a claim about
  // the scene, used by a split or not).
  std::vector<Separator> table;
  for (size_t k = 0; k < file.separators.size(); ++k) {
    const auto& fs = file.separators[k];
    const long id = file.lines + static_cast<long>(k);
    const long polygons = static_cast<long>(scene.polygons.size());
    Separator s{static_cast<std::int32_t>(fs.first), static_cast<std::int32_t>(fs.second),
                primitive_integer_multiple(Vec6<Rat>{fs.n[0], fs.n[1], fs.n[2], 0, 0, 0})};
    table.push_back(s);
    if (fs.first >= polygons || fs.second >= polygons) {
      report.issues.push_back({-1, "", "wrong-separator", "separator " + std::to_string(id) + " names no such polygon", ""});
      continue;
    }
    if (auto why = check::separation_defect(scene.polygons[static_cast<size_t>(fs.first)],
                                            scene.polygons[static_cast<size_t>(fs.second)], fs.n))
      report.issues.push_back({-1, "", "wrong-separator",
                               "separator " + std::to_string(id) + " does not separate polygons " +
                                   std::to_string(fs.first) + " and " + std::to_string(fs.second),
                               *why});
  }
  const long lines = static_cast<long>(exact.lines.size());
  std::function<void(long, int, const std::string&)> walk = [&](long f, int x, const std::string& path) {
    if (f < 0 || f >= static_cast<long>(file.nodes.size()) || !file.nodes[static_cast<size_t>(f)].seen) {
      report.issues.push_back({f, path, "missing-node", "the file has no node " + std::to_string(f), ""});
      return;
    }
    ++report.nodes_compared;
    const auto& fn = file.nodes[static_cast<size_t>(f)];
    const Node& xn = exact.nodes[static_cast<size_t>(x)];
    if (!xn.is_leaf() && fn.split >= 0) {
      if (split_meaning(fn.split, lines, table) == split_meaning(xn.split, lines, exact.separators)) {
        walk(fn.pos, xn.child[0], path + "+");
        walk(fn.neg, xn.child[1], path + "-");
        return;
      }
      const auto a = node_constraints(exact, x);
      std::string proof = fn.split < lines ? farkas_proof(a, exact.normals[static_cast<size_t>(fn.split)],
                                                          static_cast<int>(fn.split))
                                           : "";
      report.issues.push_back({f, path, "split-differs",
                               "the file splits by " + split_meaning(fn.split, lines, table) +
                                   ", the exact tree by " + split_meaning(xn.split, lines, exact.separators),
                               proof.empty() ? "line " + std::to_string(fn.split) +
                                                   " does cut here; it is inserted out of SPEC's order"
                                             : proof});
      return;
    }
    if (xn.is_leaf() && fn.split >= 0) {
      const auto a = node_constraints(exact, x);
      const std::string proof =
          fn.split < lines ? farkas_proof(a, exact.normals[static_cast<size_t>(fn.split)], static_cast<int>(fn.split))
                           : "";
      report.issues.push_back({f, path, proof.empty() ? "extra-split" : "split-does-not-cut",
                               "the file splits by line " + std::to_string(fn.split) +
                                   " where the exact tree has a leaf",
                               proof.empty() ? "the line cuts the cell, but the exact (trimmed) tree "
                                               "merged it into one leaf"
                                             : proof});
      return;
    }
    if (!xn.is_leaf() && fn.split < 0) {
      report.issues.push_back({f, path, "missing-split",
                               "the file has a leaf where the exact tree splits by line " +
                                   std::to_string(xn.split),
                               witness_proof(node_cone(exact, x), exact.split_normal(xn.split))});
      return;
    }
    std::vector<std::pair<int, int>> want;
    for (const auto& s : xn.stabs) want.emplace_back(s.polygon, s.direction);
    if (want != fn.stabs)
      report.issues.push_back({f, path, "wrong-label",
                               "the file says " + label_text(fn.stabs) + ", exactly " + label_text(want),
                               ""});
    const char e_want = xn.emptiness == Emptiness::Empty ? 'e' : xn.emptiness == Emptiness::NonEmpty ? 'n' : 'u';
    if (fn.emptiness != 'u' && e_want != 'u' && fn.emptiness != e_want)
      report.issues.push_back({f, path, "wrong-emptiness",
                               std::string("the file says '") + fn.emptiness + "', exactly '" + e_want + "'",
                               ""});
  };
  walk(0, 0, "");
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace psp
