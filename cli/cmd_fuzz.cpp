// psp fuzz [--seconds T] [--seed K] [--family F[,F...]] [--out DIR]
//          [--eps E] [--size N] [--replay SCENE.off]
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/json.hpp"
#include "cli/progress.hpp"
#include "exact/core/atomic_file.hpp"
#include "fuzz/differential.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <sys/stat.h>

namespace psp::cli {

namespace {

struct FamilyStats {
  long scenes = 0, float_trees = 0, float_trims = 0, float_errors = 0, exact_failures = 0;
  long visibility = 0;  // scenes whose CGV tree was certified and checked
  long decisions = 0, wrong_decisions = 0;
  std::map<std::string, long> degenerate;  // kind -> scenes with it
};

void write_finding(const std::string& dir, const std::string& kind, const fuzz::FuzzScene& s,
                   const Scene& minimal, const fuzz::Outcome& o, double eps) {
  make_directories(dir);
  const std::string base = dir + "/" + kind + "-" + s.family + "-" + std::to_string(s.seed);
  write_file_atomically(base + ".off", to_off(minimal, &s.window));
  JsonObject j;
  j.add("kind", kind).add("family", s.family).add("seed", static_cast<long>(s.seed)).add("note", s.note)
      .add("eps", eps).add("first_difference", o.first_difference).add("exact_failure", o.exact_failure)
      .add("decisions", o.decisions).add("differing_decisions", o.differing_decisions)
      .add("polygons", static_cast<long>(s.scene.polygons.size()))
      .add("polygons_minimised", static_cast<long>(minimal.polygons.size()))
      .add("replay", "psp fuzz --replay " + base + ".off --eps " + [&] {
        char b[32];
        std::snprintf(b, sizeof b, "%.17g", eps);
        return std::string(b);
      }());
  write_file_atomically(base + ".json", j.str() + "\n");
}

int replay(const std::string& file, const fuzz::DiffOptions& o) {
  fuzz::FuzzScene s;
  s.scene = read_scene(file);
  s.window = default_window(s.scene);
  s.family = "replay";
  const fuzz::Outcome r = fuzz::run_scene(s, o);
  std::cout << "scene " << file << " (" << s.scene.polygons.size() << " polygons), eps " << o.tolerance << "\n"
            << "exact build: " << r.nodes << " nodes, "
            << (r.exact_failure.empty() ? "all checks pass" : "FAILURE: " + r.exact_failure) << "\n"
            << "float build: "
            << (r.float_error ? "threw" : r.float_tree_differs ? "differs" : "identical tree") << "; "
            << r.differing_decisions << " of " << r.decisions << " exact decisions not reproduced\n";
  if (!r.first_difference.empty()) std::cout << "first difference: " << r.first_difference << "\n";
  for (const auto& [k, n] : r.degenerate) std::cout << "degenerate: " << k << ": " << n << "\n";
  return r.exact_failure.empty() ? 0 : 1;
}

}  // namespace

int cmd_fuzz(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"seconds", true, "how long to run (default 60)"},
      {"seed", true, "first seed (default 1); scene i uses seed + i"},
      {"family", true, "comma list of scene families (default: all)"},
      {"out", true, "where findings go (default fuzz-findings)"},
      {"eps", true, "the float build's sign tolerance (default 1e-9)"},
      {"size", true, "triangles per scene at most (default 4)"},
      {"max-scenes", true, "stop after this many scenes"},
      {"no-certify", false, "do not certify and check every exact build"},
      {"replay", true, "rerun one reproducer scene and print both answers"},
      {"quiet", false, "no progress bar"},
      {"help", false, "this help"},
  };
  Args args("fuzz", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp fuzz [options]\nfamilies:";
    for (const auto& f : fuzz::family_names()) std::cout << ' ' << f;
    std::cout << "\n" << Args::usage(specs);
    return 0;
  }
  fuzz::DiffOptions o;
  o.tolerance = args.get_double("eps", 1e-9);
  o.certify = !args.has("no-certify");
  if (args.has("replay")) return replay(args.get("replay"), o);
  const double seconds = args.get_double("seconds", 60);
  const auto seed = static_cast<std::uint64_t>(args.get_int("seed", 1, 0, INT64_MAX));
  const int size = static_cast<int>(args.get_int("size", 4, 1, 40));
  const long max_scenes = args.get_int("max-scenes", INT64_MAX, 1, INT64_MAX);
  const std::string out = args.get("out", "fuzz-findings");
  std::vector<std::string> families;
  {
    std::stringstream ss(args.get("family", ""));
    std::string f;
    while (std::getline(ss, f, ','))
      if (!f.empty()) families.push_back(f);
    if (families.empty()) families = fuzz::family_names();
    for (const auto& f : families) {
      bool known = false;
      for (const auto& g : fuzz::family_names()) known = known || f == g;
      if (!known) throw UsageError("psp fuzz: unknown family '" + f + "'");
    }
  }
  std::map<std::string, FamilyStats> stats;
  std::map<std::string, int> written;  // kind/family -> reproducers written
  Progress progress("fuzz", !args.has("quiet"));
  const auto start = std::chrono::steady_clock::now();
  long scenes = 0, bugs = 0;
  for (long i = 0; i < max_scenes; ++i) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed >= seconds) break;
    const std::string& family = families[static_cast<size_t>(i) % families.size()];
    const fuzz::FuzzScene s = fuzz::make_scene(family, seed + static_cast<std::uint64_t>(i), size);
    if (s.scene.polygons.empty()) continue;
    const fuzz::Outcome r = fuzz::run_scene(s, o);
    FamilyStats& st = stats[family];
    ++st.scenes;
    ++scenes;
    st.decisions += r.decisions;
    st.wrong_decisions += r.differing_decisions;
    st.float_errors += r.float_error;
    st.float_trees += r.float_tree_differs;
    st.float_trims += r.float_trim_differs;
    st.visibility += r.visibility_checked;
    for (const auto& [k, n] : r.degenerate) st.degenerate[k] += n > 0;
    auto record = [&](const std::string& kind, const std::function<bool(const fuzz::Outcome&)>& still) {
      if (written[kind + family]++ >= 3) return;  // a few reproducers per kind and family
      const Scene minimal = fuzz::minimise(s.scene, s.window, [&](const Scene& smaller) {
        fuzz::FuzzScene t = s;
        t.scene = smaller;
        return still(fuzz::run_scene(t, o));
      });
      write_finding(out, kind, s, minimal, r, o.tolerance);
    };
    if (!r.exact_failure.empty()) {
      ++st.exact_failures;
      ++bugs;
      std::cerr << "psp fuzz: EXACT BUILD FAILURE (" << family << ", seed " << s.seed << "): " << r.exact_failure << "\n";
      record("exact-failure", [](const fuzz::Outcome& x) { return !x.exact_failure.empty(); });
    }
    if (r.float_tree_differs || r.float_error)
      record("float-differs", [](const fuzz::Outcome& x) { return x.float_tree_differs || x.float_error; });
    progress.update(elapsed / seconds, std::to_string(scenes) + " scenes, " + std::to_string(bugs) + " bugs");
  }
  progress.finish();
  std::printf("%-10s %7s %11s %11s %8s %10s %9s %9s %9s %9s %6s %7s\n", "family", "scenes", "float_trees",
              "float_trims", "errors", "decisions%", "meets", "plane/ray", "ray/quad", "boundary", "CGV", "BUGS");
  for (const auto& f : families) {
    const FamilyStats& st = stats[f];
    auto deg = [&](const char* k) { auto it = st.degenerate.find(k); return it == st.degenerate.end() ? 0L : it->second; };
    std::printf("%-10s %7ld %11ld %11ld %8ld %10.4f %9ld %9ld %9ld %9ld %6ld %7ld\n", f.c_str(), st.scenes,
                st.float_trees, st.float_trims, st.float_errors,
                st.decisions ? 100.0 * static_cast<double>(st.wrong_decisions) / static_cast<double>(st.decisions) : 0.0,
                deg("edge lines meeting"), deg("hyperplane through a ray"), deg("ray on the quadric"),
                deg("real line only on a boundary"), st.visibility, st.exact_failures);
  }
  std::printf("%ld scenes in %.0f s; float disagreements are findings (in %s/), exact-build failures are bugs: %ld\n",
              scenes, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              out.c_str(), bugs);
  return bugs ? 1 : 0;
}

}  // namespace psp::cli
