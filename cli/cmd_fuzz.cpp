// psp fuzz [--seconds T] [--seed K] [--family F[,F...]] [--out DIR]
//          [--eps E] [--size N] [--replay SCENE.off] [--json]
//          [--summary-json F] [--junit F]
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/fuzz_report.hpp"
#include "cli/input.hpp"
#include "cli/json.hpp"
#include "cli/progress.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/exit_codes.hpp"
#include "fuzz/differential.hpp"

#include <chrono>
#include <functional>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

namespace psp::cli {

namespace {

// Writes DIR/KIND-FAMILY-SEED.off and .json; returns the .off's path.
std::string write_finding(const std::string& dir, const std::string& kind, const fuzz::FuzzScene& s,
                          const Scene& minimal, const fuzz::Outcome& o, double eps) {
  make_directories(dir);
  const std::string base = dir + "/" + kind + "-" + s.family + "-" + std::to_string(s.seed);
  write_file_atomically(base + ".off", to_off(minimal, &s.window));
  JsonObject j = json_document("fuzz finding");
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
  return base + ".off";
}

// docs/schemas/fuzz-replay.schema.json
std::string replay_json(const std::string& file, const Scene& scene, const fuzz::Outcome& r, double eps) {
  JsonObject deg;
  for (const auto& [k, n] : r.degenerate) deg.add(k, n);
  JsonObject j = json_document("fuzz --replay");
  j.add("scene", input_name(file))
      .add("polygons", static_cast<long>(scene.polygons.size()))
      .add("eps", eps)
      .add("nodes", r.nodes)
      .add("exact_failure", r.exact_failure)
      .add("float_error", r.float_error)
      .add("float_tree_differs", r.float_tree_differs)
      .add("decisions", r.decisions)
      .add("differing_decisions", r.differing_decisions)
      .add("first_difference", r.first_difference)
      .add("degenerate", deg);
  return j.str();
}

int replay(const std::string& file, const fuzz::DiffOptions& o, bool json) {
  fuzz::FuzzScene s;
  s.scene = read_scene_input(file);
  s.window = default_window(s.scene);  // std::invalid_argument (no window): exit 2
  s.family = "replay";
  const fuzz::Outcome r = fuzz::run_scene(s, o);
  if (json) {
    std::cout << replay_json(file, s.scene, r, o.tolerance) << std::endl;
    return r.exact_failure.empty() ? kExitOk : kExitRejected;
  }
  std::cout << "scene " << input_name(file) << " (" << s.scene.polygons.size() << " polygons), eps " << o.tolerance << "\n"
            << "exact build: " << r.nodes << " nodes, "
            << (r.exact_failure.empty() ? "all checks pass" : "FAILURE: " + r.exact_failure) << "\n"
            << "float build: "
            << (r.float_error ? "threw" : r.float_tree_differs ? "differs" : "identical tree") << "; "
            << r.differing_decisions << " of " << r.decisions << " exact decisions not reproduced\n";
  if (!r.first_difference.empty()) std::cout << "first difference: " << r.first_difference << "\n";
  for (const auto& [k, n] : r.degenerate) std::cout << "degenerate: " << k << ": " << n << "\n";
  return r.exact_failure.empty() ? kExitOk : kExitRejected;
}

std::vector<std::string> chosen_families(const std::string& list) {
  std::vector<std::string> families;
  std::stringstream ss(list);
  std::string f;
  while (std::getline(ss, f, ','))
    if (!f.empty()) families.push_back(f);
  if (families.empty()) families = fuzz::family_names();
  for (const auto& f : families) {
    bool known = false;
    for (const auto& g : fuzz::family_names()) known = known || f == g;
    if (!known) throw UsageError("psp fuzz: unknown family '" + f + "'");
  }
  return families;
}

}  // namespace

int cmd_fuzz(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--query") return cmd_fuzz_query(argc, argv);
  const std::vector<OptionSpec> specs = {
      {"seconds", true, "how long to run (default 60)"},
      {"seed", true, "first seed (default 1); scene i uses seed + i"},
      {"family", true, "comma list of scene families (default: all)"},
      {"out", true, "where findings go (default fuzz-findings)"},
      {"eps", true, "the float build's sign tolerance (default 1e-9)"},
      {"size", true, "triangles per scene at most (default 4)"},
      {"max-scenes", true, "stop after this many scenes"},
      {"shard", true, "i/N: run scenes i-1, i-1+N, ... of the campaign (its seeds and families unchanged)"},
      {"no-certify", false, "do not certify and check every exact build"},
      {"replay", true, "rerun one reproducer scene (- : stdin) and print both answers"},
      {"json", false, "print the summary as one JSON object (docs/schemas/fuzz.schema.json)"},
      {"summary-json", true, "also write the summary JSON to FILE"},
      {"junit", true, "also write JUnit XML to FILE: a testcase per scene, exact failures as <failure>"},
      {"quiet", false, "no progress bar"},
      {"help", false, "this help"},
  };
  Args args("fuzz", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp fuzz [options]\nfamilies:";
    for (const auto& f : fuzz::family_names()) std::cout << ' ' << f;
    std::cout << "\n" << Args::usage(specs)
              << "Exit 1 when an exact build failed (a bug); float disagreements are findings.\n"
              << kExitCodesHelp;
    return kExitOk;
  }
  if (!args.positional().empty()) throw UsageError("psp fuzz: unexpected argument '" + args.positional()[0] + "'");
  fuzz::DiffOptions o;
  o.tolerance = args.get_double("eps", 1e-9);
  o.certify = !args.has("no-certify");
  const bool json = args.has("json");
  if (args.has("replay")) {
    if (args.has("summary-json") || args.has("junit"))
      throw UsageError("psp fuzz: --summary-json and --junit report campaigns, not --replay");
    return replay(args.get("replay"), o, json);
  }
  FuzzCampaign c;
  const double seconds = args.get_double("seconds", 60);
  c.seed = static_cast<std::uint64_t>(args.get_int("seed", 1, 0, INT64_MAX));
  c.size = static_cast<int>(args.get_int("size", 4, 1, 40));
  c.eps = o.tolerance;
  c.certify = o.certify;
  const long max_scenes = args.get_int("max-scenes", INT64_MAX, 1, INT64_MAX);
  c.out = args.get("out", "fuzz-findings");
  c.families = chosen_families(args.get("family", ""));
  std::map<std::string, int> written;  // kind/family -> reproducers written
  Progress progress("fuzz", !args.has("quiet"));
  const auto start = std::chrono::steady_clock::now();
  long bugs = 0;
  const auto [shard, shards] = args.has("shard") ? parse_shard("fuzz", args.get("shard")) : std::pair{1, 1};
  if (args.has("shard")) c.shard = std::to_string(shard) + "/" + std::to_string(shards);
  for (long i = shard - 1; i < max_scenes; i += shards) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed >= seconds) break;
    const std::string& family = c.families[static_cast<size_t>(i) % c.families.size()];
    const fuzz::FuzzScene s = fuzz::make_scene(family, c.seed + static_cast<std::uint64_t>(i), c.size);
    if (s.scene.polygons.empty()) continue;
    const auto scene_start = std::chrono::steady_clock::now();
    const fuzz::Outcome r = fuzz::run_scene(s, o);
    FamilyStats& st = c.stats[family];
    ++st.scenes;
    st.decisions += r.decisions;
    st.wrong_decisions += r.differing_decisions;
    st.float_errors += r.float_error;
    st.float_trees += r.float_tree_differs;
    st.float_trims += r.float_trim_differs;
    st.visibility += r.visibility_checked;
    for (const auto& [k, n] : r.degenerate) st.degenerate[k] += n > 0;
    FuzzSceneRecord rec;
    rec.family = family;
    rec.seed = s.seed;
    rec.nodes = r.nodes;
    rec.exact_failure = r.exact_failure;
    rec.float_differs = r.float_tree_differs || r.float_error;
    rec.first_difference = r.first_difference;
    auto record = [&](const std::string& kind, const std::function<bool(const fuzz::Outcome&)>& still) {
      if (written[kind + family]++ >= 3) return std::string();  // a few reproducers per kind and family
      const Scene minimal = fuzz::minimise(s.scene, s.window, [&](const Scene& smaller) {
        fuzz::FuzzScene t = s;
        t.scene = smaller;
        return still(fuzz::run_scene(t, o));
      });
      return write_finding(c.out, kind, s, minimal, r, o.tolerance);
    };
    if (!r.exact_failure.empty()) {
      ++st.exact_failures;
      ++bugs;
      std::cerr << "psp fuzz: EXACT BUILD FAILURE (" << family << ", seed " << s.seed << "): " << r.exact_failure << "\n";
      rec.reproducer = record("exact-failure", [](const fuzz::Outcome& x) { return !x.exact_failure.empty(); });
    }
    if (rec.float_differs)
      rec.float_reproducer =
          record("float-differs", [](const fuzz::Outcome& x) { return x.float_tree_differs || x.float_error; });
    rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - scene_start).count();
    c.scenes.push_back(std::move(rec));
    progress.update(elapsed / seconds, std::to_string(c.scenes.size()) + " scenes, " + std::to_string(bugs) + " bugs");
  }
  progress.finish();
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The reports for CI, each complete or absent (written atomically).
  if (args.has("summary-json")) write_file_atomically(args.get("summary-json"), fuzz_summary_json(c) + "\n");
  if (args.has("junit")) write_file_atomically(args.get("junit"), fuzz_junit(c));
  if (json) {
    std::cout << fuzz_summary_json(c) << std::endl;
    if (!args.has("quiet")) print_fuzz_table(stderr, c);  // for people reading the log
  } else {
    print_fuzz_table(stdout, c);
  }
  return bugs ? kExitRejected : kExitOk;
}

}  // namespace psp::cli
