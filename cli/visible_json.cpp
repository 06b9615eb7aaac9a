#include "cli/visible_json.hpp"

#include "cli/limits.hpp"

namespace psp::cli {

std::string point_json(const Point3& p) {
  return "[" + json_quote(to_string(p.x)) + ", " + json_quote(to_string(p.y)) + ", " + json_quote(to_string(p.z)) + "]";
}

std::string int_list(const std::vector<int>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

JsonObject stats_json(const VisibleStats& s) {
  JsonObject st;
  st.add("occluders", s.occluders).add("behind_source", s.behind_source).add("culled", s.culled).add("back_faces", s.back_faces)
      .add("back_face_retries", s.back_face_retries)
      .add("target_pieces", s.target_pieces)
      .add("occluders_in_play", s.occluders_in_play).add("cells", s.cells).add("splits", s.splits)
      .add("blocked", s.blocked).add("empty", s.empty).add("free_cells", s.free_cells)
      .add("emptiness_tests", s.emptiness_tests).add("seconds", s.seconds).add("seconds_cull", s.seconds_cull)
      .add("seconds_search", s.seconds_search).add("seconds_setup", s.seconds_setup);
  return st;
}

void add_answer(JsonObject& j, const VisibleAnswer& a) {
  j.add("answer", a.visible ? "VISIBLE" : "HIDDEN");
  if (a.witness) {
    JsonObject w;
    w.raw("p", point_json(a.witness->first)).raw("q", point_json(a.witness->second)).add("face", a.witness_face);
    j.add("witness", w);
  } else {
    j.raw("witness", "null");
  }
}

std::vector<OptionSpec> skip_options() {
  return {
      {"all-cells", false, "no early exit: visit every cell (the answers are the same)"},
      {"no-split-emptiness", false, "test emptiness only at free cells (the answers are the same)"},
      {"no-shaft-culling", false, "give the search every occluder beyond the source (the answers are the same)"},
      {"no-back-faces", false, "keep the back faces of closed meshes as occluders (the answers are the same)"},
  };
}

std::vector<OptionSpec> query_limit_options() {
  return {
      {"time-limit", true, "stop (exit 3) after SECONDS: nothing half-written"},
      {"max-memory", true, "cap the address space at MB megabytes; out of memory exits 3"},
  };
}

void arm_query_limits(const Args& args, Watchdog& watchdog) {
  const Limits limits = apply_limits(args);
  if (limits.seconds > 0)
    watchdog.arm(limits.budget.deadline, "psp " + args.command() + ": stopped at --time-limit " +
                                             args.get("time-limit") + " s\n");
}

VisibleOptions visible_options_of(const Args& args) {
  VisibleOptions o;
  o.early_exit = !args.has("all-cells");
  o.emptiness_on_split = !args.has("no-split-emptiness");
  o.shaft_culling = !args.has("no-shaft-culling");
  o.back_faces = !args.has("no-back-faces");
  return o;
}

}  // namespace psp::cli
