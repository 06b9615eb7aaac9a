#include "exact/tools/experiment.hpp"

#include "exact/core/atomic_file.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/version.hpp"
#include "exact/tree/ray_engine.hpp"
#include "exact/core/window.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace psp {

const std::vector<std::string>& scene_columns() {
  static const std::vector<std::string> columns = {
      "faces", "lines", "leaves", "transparent_leaves", "nodes", "height",
      "c_leaves", "c_nodes", "c_height", "g_leaves", "g_nodes", "g_height",
      "cg_leaves", "cg_nodes", "cg_height", "v_leaves", "v_nodes", "v_height", "cgv_leaves", "cgv_nodes",
      "cgv_height", "cgv_separator_splits", "cgv_real_splits",
      "build_seconds", "leaf_analysis_seconds", "c_seconds", "g_seconds", "cg_seconds",
      "v_seconds", "cgv_seconds",
      "cut_tests", "lp_calls", "dd_steps", "empty_leaves", "boundary_only_leaves",
      "skeleton_disagreements", "skeleton_missed_real_lines"};
  return columns;
}

SceneRow run_scene(int n, std::uint64_t seed, std::int64_t size, std::string* scene_off,
                   std::string* disagreements, int threads, CpuSlots* slots) {
  const Scene scene = random_scene(n, seed, size);
  PipelineOptions o;
  o.threads = threads;
  o.slots = slots;
  o.leaves.skeleton = true;  // the sweep is also the census of the paper's 1-skeleton claim (params: "skeleton on")
  const Window window = default_window(scene);
  const PipelineResult r = build_tree(scene, window, o);
  if (!r.leaves.disagreements.empty() && scene_off && disagreements) {
    *scene_off = to_off(scene, &window);
    disagreements->clear();
    for (const auto& d : r.leaves.disagreements)
      *disagreements += "{\"node\": " + std::to_string(d.node) + ", \"path\": \"" +
                        node_path(r.tree, d.node) + "\", \"reason\": \"" + to_string(d.kind) +
                        "\"}\n";
  }
  SceneRow row;
  row.n = n;
  row.seed = seed;
  auto& v = row.values;
  const TreeStats s = r.tree.stats();
  v["faces"] = static_cast<double>(scene.polygons.size());
  v["lines"] = static_cast<double>(r.tree.lines.size());
  v["leaves"] = static_cast<double>(s.leaves);
  v["transparent_leaves"] = static_cast<double>(s.transparent_leaves);
  v["nodes"] = static_cast<double>(s.nodes);
  v["height"] = s.height;
  for (const auto& info : kTrims) {
    if (info.trim == Trim::None) continue;
    const Trim mode = info.trim;
    const std::string name = info.option;
    const TrimResult t = timed_trim(r.tree, mode);
    const TreeStats ts = t.tree.stats();
    v[name + "_leaves"] = static_cast<double>(ts.leaves);
    v[name + "_nodes"] = static_cast<double>(ts.nodes);
    v[name + "_height"] = ts.height;
    v[name + "_seconds"] = t.seconds;
    if (mode == Trim::CGV) {
      v["cgv_separator_splits"] = static_cast<double>(t.visibility.separator_splits);
      v["cgv_real_splits"] = static_cast<double>(t.visibility.real_splits);
    }
  }
  v["build_seconds"] = r.build_seconds;
  v["leaf_analysis_seconds"] = r.leaves.seconds;
  v["cut_tests"] = static_cast<double>(r.cut_tests);
  v["lp_calls"] = static_cast<double>(r.lp_calls);
  v["dd_steps"] = static_cast<double>(r.dd_steps);
  v["empty_leaves"] = static_cast<double>(r.leaves.empty_leaves);
  v["boundary_only_leaves"] = static_cast<double>(r.leaves.touching_leaves);
  long missed = 0;
  for (const auto& d : r.leaves.disagreements)
    missed += d.kind == SkeletonDisagreement::Kind::MissedRealLine;
  v["skeleton_disagreements"] = static_cast<double>(r.leaves.disagreements.size());
  v["skeleton_missed_real_lines"] = static_cast<double>(missed);
  return row;
}

std::string params_text(const ExperimentParams& p) {
  // Keep in step with run_scene: every choice it makes is a line here.
  return "# psp experiment: how every row of the scenes*.csv files here was built.\n"
         "# A resume or a merge with other values is refused (use another --out).\n"
         "version " + std::string(kVersion) + "\n"
         "columns " + csv_header() + "\n"
         "size " + std::to_string(p.size) + "\n"
         "scenes SPEC-7 random_scene(n, seed, size)\n"
         "window default: [0,S]x[0,S] at z = -S/4\n"
         "arith filtered\n"
         "cut rays\n"
         "lazy_leaves on\n"
         "emptiness complete\n"
         "skeleton on\n"
         "trims none c g cg v cgv\n";
}

ParamsDifference params_difference(const std::string& a, const std::string& b) {
  auto parse = [](const std::string& text) {
    std::map<std::string, std::string> kv;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      const size_t sp = line.find(' ');
      kv[line.substr(0, sp)] = sp == std::string::npos ? "" : line.substr(sp + 1);
    }
    return kv;
  };
  const auto x = parse(a), y = parse(b);
  std::set<std::string> keys;
  for (const auto& [k, v] : x) keys.insert(k);
  for (const auto& [k, v] : y) keys.insert(k);
  for (const auto& k : keys) {
    const auto i = x.find(k), j = y.find(k);
    const std::string u = i == x.end() ? "(none)" : i->second, w = j == y.end() ? "(none)" : j->second;
    if (u != w) return {k, u, w};
  }
  return {};
}

std::string csv_header() {
  std::string h = "n,seed";
  for (const auto& c : scene_columns()) h += "," + c;
  return h;
}

std::string csv_line(const SceneRow& row) {
  std::ostringstream out;
  out << row.n << ',' << row.seed;
  out.precision(10);
  for (const auto& c : scene_columns()) {
    auto it = row.values.find(c);
    out << ',';
    if (it != row.values.end()) out << it->second;
  }
  return out.str();
}

std::vector<SceneRow> read_rows(const std::string& path) {
  std::vector<SceneRow> rows;
  std::ifstream in(path);
  if (!in) return rows;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line)) return rows;
  if (line != csv_header())
    throw InputError(path, 1, "its columns differ from this version's (" + csv_header() +
                                  "); use another --out");
  const size_t columns = scene_columns().size() + 2;
  while (std::getline(lines, line)) {
    if (lines.eof() && !text.empty() && text.back() != '\n') break;  // torn last line
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (f.size() != columns) continue;
    SceneRow r;
    r.n = std::stoi(f[0]);
    r.seed = std::stoull(f[1]);
    for (size_t i = 2; i < f.size(); ++i)
      if (!f[i].empty()) r.values[scene_columns()[i - 2]] = std::stod(f[i]);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<std::pair<int, std::uint64_t>> shard_scenes(int min_n, int max_n, int scenes,
                                                        int shard, int shards) {
  std::vector<std::pair<int, std::uint64_t>> out;
  long index = 0;
  for (int n = min_n; n <= max_n; ++n)
    for (int s = 1; s <= scenes; ++s, ++index)
      if (index % shards == shard - 1) out.emplace_back(n, static_cast<std::uint64_t>(s));
  return out;
}

bool fit_power_law(const std::vector<std::pair<double, double>>& n_size, int n_from, int n_to,
                   double& a, double& c) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (const auto& [n, s] : n_size) {
    if (n < n_from || n > n_to || s <= 0) continue;
    const double x = std::log(n), y = std::log(s);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++k;
  }
  const double den = k * sxx - sx * sx;
  if (k < 2 || den == 0) return false;
  c = (k * sxy - sx * sy) / den;
  a = std::exp((sy - c * sx) / k);
  return true;
}

namespace {
std::string fmt(double v, int digits = 4) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
}  // namespace

std::string write_summary(const std::string& dir, const std::vector<SceneRow>& rows) {
  std::map<int, std::vector<const SceneRow*>> by_n;
  for (const auto& r : rows) by_n[r.n].push_back(&r);
  // Means and standard deviations per n; nontransparent leaves derived.
  std::vector<std::string> metrics = scene_columns();
  metrics.push_back("nontransparent_leaves");
  std::string summary = "n,scenes";
  for (const auto& m : metrics) summary += "," + m + "," + m + "_std";
  summary += "\n";
  std::map<std::string, std::vector<std::pair<double, double>>> series;
  for (const auto& [n, list] : by_n) {
    summary += std::to_string(n) + "," + std::to_string(list.size());
    for (const auto& m : metrics) {
      double sum = 0, sq = 0;
      int k = 0;
      for (const SceneRow* r : list) {
        double v;
        if (m == "nontransparent_leaves") {
          v = r->values.at("leaves") - r->values.at("transparent_leaves");
        } else {
          auto it = r->values.find(m);
          if (it == r->values.end()) continue;
          v = it->second;
        }
        sum += v;
        sq += v * v;
        ++k;
      }
      if (k == 0) {
        summary += ",,";
        continue;
      }
      const double mean = sum / k, var = std::max(0.0, sq / k - mean * mean);
      summary += "," + fmt(mean, 10) + "," + fmt(std::sqrt(var), 6);
      series[m].emplace_back(n, mean);
    }
    summary += "\n";
  }
  write_file_atomically(dir + "/summary.csv", summary);

  const int max_n = by_n.empty() ? 0 : by_n.rbegin()->first;
  const int n_from = 3, n_to = max_n;  // the paper drops the two leftmost points
  struct Want {
    std::string trim, column, paper_a, paper_c;
  };
  const Want wants[] = {{"none", "nodes", "0.315", "5.17"},
                        {"C", "c_nodes", "", ""},
                        {"G", "g_nodes", "", ""},
                        {"CG", "cg_nodes", "0.879", "4.31"},
                        {"V", "v_nodes", "", ""},
                        {"CGV", "cgv_nodes", "", ""}};
  std::string fits = "trim,a,c,n_from,n_to,paper_a,paper_c\n";
  std::string md =
      "| trim | a (ours) | c (ours) | a (paper) | c (paper) | fitted on |\n"
      "|---|---|---|---|---|---|\n";
  for (const auto& w : wants) {
    double a = 0, c = 0;
    const bool ok = fit_power_law(series[w.column], n_from, n_to, a, c);
    const std::string range = "n = " + std::to_string(n_from) + ".." + std::to_string(n_to);
    if (ok)
      fits += w.trim + "," + fmt(a, 6) + "," + fmt(c, 6) + "," + std::to_string(n_from) + "," +
              std::to_string(n_to) + "," + w.paper_a + "," + w.paper_c + "\n";
    md += "| " + w.trim + " | " + (ok ? fmt(a) : "-") + " | " + (ok ? fmt(c) : "-") + " | " +
          (w.paper_a.empty() ? "-" : w.paper_a) + " | " + (w.paper_c.empty() ? "-" : w.paper_c) +
          " | " + (ok ? range : "too few n (needs n >= 4)") + " |\n";
  }
  write_file_atomically(dir + "/fits.csv", fits);
  std::string doc = "# Tree size fits s(n) = a n^c\n\nLeast squares of ln(mean nodes) on ln(n), "
                    "the paper's Section 4.3 (leftmost two points dropped).\n\n" + md;
  write_file_atomically(dir + "/fits.md", doc);
  return md;
}

}  // namespace psp
