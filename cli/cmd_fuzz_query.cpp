// psp fuzz --query [--seconds S] [--seed K] [--max-cases N] [--samples N] [--json] [--quiet]:
// the from-region query campaign (fuzz/query_fuzz.hpp); exit 1 on a finding.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/json.hpp"
#include "cli/progress.hpp"
#include "exact/core/exit_codes.hpp"
#include "fuzz/query_fuzz.hpp"

#include <iostream>

namespace psp::cli {

int cmd_fuzz_query(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"query", false, "the from-region query campaign (this one)"},
      {"seconds", true, "at most this long (default 60)"},
      {"seed", true, "the campaign's seed (default 1)"},
      {"max-cases", true, "stop after this many cases (default 200; 0: only --seconds)"},
      {"samples", true, "sampled segments per HIDDEN target (default 200)"},
      {"no-certify", false, "do not certify and check each answer (faster)"},
      {"json", false, "one JSON object on stdout (docs/schemas/fuzz-query.schema.json)"},
      {"quiet", false, "no progress on stderr"},
      {"help", false, "this help"},
  };
  Args args("fuzz", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp fuzz --query [--seconds S] [--seed K] [--max-cases N] [--samples N] [--json]\n"
                 "Random from-region queries (every aperture in random poses, random triangles from random\n"
                 "source polygons, walls piercing a target, polygons in the target's plane (ties), small terrains and cities)\n"
                 "answered by psp visible / pvs and checked\n"
                 "against known answers, exact ray shooting of witnesses and sampled clear segments, and\n"
                 "against the answers with shaft culling and early exit off. Exit 1 on any finding.\n"
              << Args::usage(specs) << kExitCodesHelp;
    return kExitOk;
  }
  fuzz::QueryFuzzOptions o;
  o.seconds = args.get_double("seconds", 60);
  if (!(o.seconds >= 0)) throw UsageError("psp fuzz: --seconds must be >= 0");
  o.seed = static_cast<std::uint64_t>(args.get_int("seed", 1, 0, INT64_MAX));
  o.max_cases = args.get_int("max-cases", 200, 0, 100000000);
  o.samples = static_cast<int>(args.get_int("samples", 200, 0, 1000000));
  o.certify = !args.has("no-certify");
  Progress progress("fuzz --query", !args.has("quiet") && !args.has("json"));
  const fuzz::QueryFuzzReport r = fuzz::query_fuzz(o, [&](long done, long total) {
    progress.update(total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 0,
                    std::to_string(done) + " cases");
  });
  progress.finish();
  if (args.has("json")) {
    JsonObject j = json_document("fuzz --query");
    std::string findings = "[";
    for (size_t i = 0; i < r.findings.size(); ++i) {
      JsonObject f;
      f.add("kind", r.findings[i].kind).add("what", r.findings[i].what);
      findings += (i ? ", " : "") + f.str();
    }
    findings += "]";
    j.add("seed", static_cast<long>(o.seed)).add("cases", r.cases).add("targets", r.targets)
        .add("visible", r.visible).add("hidden", r.hidden).add("known", r.known).add("samples", r.samples)
        .add("free_samples", r.free_samples).add("visible_sampled", r.visible_sampled)
        .add("certificates", r.certificates).add("cut_certificates", r.cut_certificates).add("tie_certificates", r.tie_certificates).add("certificate_bytes", r.certificate_bytes).add("seconds", r.seconds).raw("findings", findings);
    std::cout << j.str() << '\n';
  } else {
    std::cout << "fuzz --query: " << r.cases << " cases, " << r.targets << " targets (" << r.visible << " VISIBLE, "
               << r.hidden << " HIDDEN, " << r.known << " known by construction), " << r.samples
              << " sampled segments (confirming " << r.visible_sampled << " VISIBLE), " << r.certificates
              << " certificates checked (" << r.cut_certificates << " with cut targets, " << r.tie_certificates << " with ties), " << r.findings.size() << " findings, " << r.seconds << " s\n";
    for (const auto& f : r.findings) std::cout << "finding (" << f.kind << "): " << f.what << '\n';
  }
  return r.findings.empty() ? kExitOk : kExitRejected;
}

}  // namespace psp::cli
