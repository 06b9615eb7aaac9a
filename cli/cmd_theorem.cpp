// psp theorem --list | NAME... | all: the paper's claims checked exactly.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/json.hpp"
#include "cli/progress.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/tools/theorems.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

namespace psp::cli {

int cmd_theorem(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"list", false, "list the claims with their notes and verdicts, and exit"},
      {"scenes", true, "scenes per n, seeds SEED.. (default 10)"},
      {"max-n", true, "triangles per scene, 1..N (default 4)"},
      {"seed", true, "first seed (default 1)"},
      {"trials", true, "skeleton-lemma: random adversarial cones (default 50000)"},
      {"lines", true, "sampled lines per scene or polygon kind (default 400)"},
      {"out", true, "where counterexample files go (default theorem-output)"},
      {"json", false, "one JSON object for the run (docs/schemas/theorem.schema.json)"},
      {"quiet", false, "no progress on stderr"},
      {"help", false, "this help"},
  };
  Args args("theorem", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp theorem --list | NAME... | all [options]\n"
                 "Checks each claim exactly on generated instances and prints the counts it\n"
                 "verified, or a counterexample with a file the checker accepts. Exit 0 when\n"
                 "every verdict is the one its proof note proves, 1 otherwise.\n"
              << Args::usage(specs) << kExitCodesHelp;
    return kExitOk;
  }
  if (args.has("list") && args.has("json")) {  // docs/schemas/theorem-list.schema.json
    std::vector<std::string> list;
    for (const auto& t : theorems()) {
      JsonObject j;
      j.add("claim", t.name).add("statement", t.claim).add("note", t.note).add("expected_to_hold", t.expected_to_hold);
      list.push_back(j.str());
    }
    std::cout << json_document("theorem --list").raw("claims", json_array(list)).str() << std::endl;
    return kExitOk;
  }
  if (args.has("list")) {
    for (const auto& t : theorems())
      std::cout << t.name << "\n    " << t.claim << "\n    note: " << t.note
                << "\n    proven: " << (t.expected_to_hold ? "holds" : "FALSE (refuted by a counterexample)")
                << '\n';
    return kExitOk;
  }
  std::vector<std::string> names = args.positional();
  if (names.empty()) throw UsageError("psp theorem: name a claim, 'all' or --list");
  if (names.size() == 1 && names[0] == "all") {
    names.clear();
    for (const auto& t : theorems()) names.push_back(t.name);
  }
  TheoremOptions o;
  o.scenes = static_cast<int>(args.get_int("scenes", 10, 1, 100000));
  o.max_n = static_cast<int>(args.get_int("max-n", 4, 1, 40));
  o.seed = static_cast<std::uint64_t>(args.get_int("seed", 1, 0, INT64_MAX));
  o.trials = args.get_int("trials", 50000, 0, 1000000000);
  o.lines = static_cast<int>(args.get_int("lines", 400, 1, 10000000));
  o.out = args.get("out", "theorem-output");
  // Unknown names fail before any work.
  for (const auto& n : names) {
    bool known = false;
    for (const auto& t : theorems()) known = known || t.name == n;
    if (!known) throw UsageError("psp theorem: unknown claim '" + n + "' (psp theorem --list)");
  }
  int status = kExitOk;
  std::vector<std::string> claims;  // --json: one object per claim, printed at the end
  const auto run_start = std::chrono::steady_clock::now();
  for (const auto& n : names) {
    const TheoremInfo* info = nullptr;
    for (const auto& t : theorems())
      if (t.name == n) info = &t;
    Progress progress(n, !args.has("quiet"));
    o.progress = [&](double f, const std::string& what) { progress.update(f, what); };
    const auto start = std::chrono::steady_clock::now();
    const TheoremResult r = run_theorem(n, o);
    progress.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // A refuted claim counts as expected only with a counterexample the checker accepted.
    const bool as_proven = info->expected_to_hold ? r.holds : (r.holds || r.counterexample_verified);
    if (!as_proven) status = kExitRejected;
    if (args.has("json")) {
      JsonObject j;
      std::vector<std::string> lines;
      for (const auto& l : r.lines) lines.push_back(json_quote(l));
      j.add("claim", n)
          .add("holds", r.holds)
          .add("expected_to_hold", info->expected_to_hold)
          .add("as_proven", as_proven)
          .add("counterexample", r.counterexample)
          .add("note", info->note)
          .raw("details", json_array(lines))
          .add("seconds", seconds);
      claims.push_back(j.str());
    } else {
      std::printf("%s: %s  (%.1f s)\n", n.c_str(),
                  r.holds ? (info->expected_to_hold ? "HOLDS on every instance" : "no counterexample found this time")
                          : (info->expected_to_hold ? "FAILS -- a counterexample to a claim the code relies on"
                                                    : r.counterexample_verified
                                                          ? "REFUTED, as the note proves"
                                                          : "REFUTED, but the checker rejects the counterexample"),
                  seconds);
      for (const auto& l : r.lines) std::printf("  %s\n", l.c_str());
      std::printf("  note: %s\n", info->note.c_str());
    }
  }
  if (args.has("json")) {
    JsonObject doc = json_document("theorem");
    doc.add("as_proven", status == kExitOk)
        .add("seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count())
        .raw("claims", json_array(claims));
    std::cout << doc.str() << std::endl;
  }
  return status;
}

}  // namespace psp::cli
