#include "cli/fuzz_report.hpp"

#include "cli/json.hpp"
#include "cli/junit.hpp"

namespace psp::cli {

namespace {

long degenerate(const FamilyStats& st, const char* kind) {
  auto it = st.degenerate.find(kind);
  return it == st.degenerate.end() ? 0L : it->second;
}

double percent(long part, long whole) {
  return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

}  // namespace

long FuzzCampaign::bugs() const {
  long n = 0;
  for (const auto& s : scenes) n += !s.exact_failure.empty();
  return n;
}

void print_fuzz_table(std::FILE* to, const FuzzCampaign& c) {
  std::fprintf(to, "%-19s %7s %11s %11s %8s %10s %9s %9s %9s %9s %6s %7s\n", "family", "scenes", "float_trees",
               "float_trims", "errors", "decisions%", "meets", "plane/ray", "ray/quad", "boundary", "CGV", "BUGS");
  for (const auto& f : c.families) {
    const auto it = c.stats.find(f);
    const FamilyStats st = it == c.stats.end() ? FamilyStats{} : it->second;
    std::fprintf(to, "%-19s %7ld %11ld %11ld %8ld %10.4f %9ld %9ld %9ld %9ld %6ld %7ld\n", f.c_str(), st.scenes,
                 st.float_trees, st.float_trims, st.float_errors, percent(st.wrong_decisions, st.decisions),
                 degenerate(st, "edge lines meeting"), degenerate(st, "hyperplane through a ray"),
                 degenerate(st, "ray on the quadric"), degenerate(st, "real line only on a boundary"),
                 st.visibility, st.exact_failures);
  }
  std::fprintf(to, "%zu scenes in %.0f s; float disagreements are findings (in %s/), exact-build failures are bugs: %ld\n",
               c.scenes.size(), c.seconds, c.out.c_str(), c.bugs());
}

std::string fuzz_summary_json(const FuzzCampaign& c) {
  std::vector<std::string> families, failures;
  for (const auto& f : c.families) {
    const auto it = c.stats.find(f);
    const FamilyStats st = it == c.stats.end() ? FamilyStats{} : it->second;
    JsonObject deg;
    for (const auto& [k, n] : st.degenerate) deg.add(k, n);
    JsonObject j;
    j.add("family", f)
        .add("scenes", st.scenes)
        .add("float_trees_differ", st.float_trees)
        .add("float_trims_differ", st.float_trims)
        .add("float_errors", st.float_errors)
        .add("decisions", st.decisions)
        .add("wrong_decisions", st.wrong_decisions)
        .add("visibility_checked", st.visibility)
        .add("exact_failures", st.exact_failures)
        .add("degenerate", deg);
    families.push_back(j.str());
  }
  for (const auto& s : c.scenes) {
    if (s.exact_failure.empty()) continue;
    JsonObject j;
    j.add("family", s.family).add("seed", static_cast<long long>(s.seed)).add("failure", s.exact_failure);
    if (s.reproducer.empty()) j.raw("reproducer", "null");
    else j.add("reproducer", s.reproducer);
    failures.push_back(j.str());
  }
  long float_differs = 0;
  for (const auto& s : c.scenes) float_differs += s.float_differs;
  JsonObject doc = json_document("fuzz");
  doc.add("seed", static_cast<long long>(c.seed))
      .add("size", c.size)
      .add("eps", c.eps)
      .add("certify", c.certify);
  if (c.shard.empty()) doc.raw("shard", "null");
  else doc.add("shard", c.shard);
  doc.add("seconds", c.seconds)
      .add("scenes", static_cast<long>(c.scenes.size()))
      .add("float_findings", float_differs)
      .add("bugs", c.bugs())
      .add("findings_dir", c.out)
      .raw("families", json_array(families))
      .raw("exact_failures", json_array(failures));
  return doc.str();
}

std::string fuzz_junit(const FuzzCampaign& c) {
  std::vector<JunitCase> cases;
  cases.reserve(c.scenes.size());
  for (const auto& s : c.scenes) {
    JunitCase k;
    k.suite = "psp.fuzz." + s.family;
    k.name = s.family + " seed " + std::to_string(s.seed);
    k.seconds = s.seconds;
    k.failed = !s.exact_failure.empty();
    if (k.failed) {
      k.failure_type = "exact-build-failure";
      k.failure_message = s.exact_failure;
      k.failure_text = "the exact build failed: " + s.exact_failure +
                       (s.reproducer.empty() ? "" : "\nreproducer: psp fuzz --replay " + s.reproducer);
    }
    if (s.float_differs)
      k.system_out = "finding (not a failure): the float build differs" +
                     (s.first_difference.empty() ? std::string() : ": " + s.first_difference) +
                     (s.float_reproducer.empty() ? "" : "\nreproducer: " + s.float_reproducer);
    cases.push_back(std::move(k));
  }
  return junit_xml("psp fuzz", cases);
}

}  // namespace psp::cli
