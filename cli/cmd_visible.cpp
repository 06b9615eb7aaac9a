// psp visible SCENE --target-face K[,K...] [--window x0,y0,x1,y1,z] [--json]:
// is the target visible from the window (SPEC §8), with a rational witness.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/json.hpp"
#include "cli/scene_source.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/tools/visible.hpp"

#include <iostream>
#include <sstream>

namespace psp::cli {

namespace {

std::vector<int> face_list(const std::string& text, size_t polygons) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    char* end = nullptr;
    const long k = std::strtol(part.c_str(), &end, 10);
    if (part.empty() || *end || k < 0 || static_cast<size_t>(k) >= polygons)
      throw UsageError("psp visible: --target-face '" + part + "': want a face index in 0.." +
                       std::to_string(polygons ? polygons - 1 : 0));
    out.push_back(static_cast<int>(k));
  }
  if (out.empty()) throw UsageError("psp visible: --target-face needs at least one face");
  return out;
}

std::string point_json(const Point3& p) {
  return "[" + json_quote(to_string(p.x)) + ", " + json_quote(to_string(p.y)) + ", " + json_quote(to_string(p.z)) + "]";
}

}  // namespace

int cmd_visible(int argc, char** argv) {
  std::vector<OptionSpec> specs = scene_options();
  specs.insert(specs.end(), {
      {"target-face", true, "K or K,L,...: the target, one face or an object of several (face indices)"},
      {"json", false, "one JSON object on stdout"},
      {"all-cells", false, "no early exit: visit every cell (the answer is the same)"},
      {"no-split-emptiness", false, "test emptiness only at free cells (the answer is the same)"},
      {"help", false, "this help"},
  });
  Args args("visible", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp visible SCENE --target-face K[,K...] [--window x0,y0,x1,y1,z] [--json]   (-: stdin)\n"
                 "VISIBLE when the lines crossing the window's interior upwards whose first hit lies in\n"
                 "the target have interior in line space (SPEC §8), with a rational witness p -> q\n"
                 "(p in the window, q in a target face, the segment checked to miss every other closed\n"
                 "polygon); HIDDEN otherwise. Exit 0 for either answer.\n"
              << Args::usage(specs) << kExitCodesHelp;
    return kExitOk;
  }
  if (!args.has("target-face")) throw UsageError("psp visible: give --target-face K");
  const Scene scene = load_scene(args);
  const Window window = choose_window(args, scene);
  const std::vector<int> target = face_list(args.get("target-face"), scene.polygons.size());
  VisibleOptions o;
  o.early_exit = !args.has("all-cells");
  o.emptiness_on_split = !args.has("no-split-emptiness");
  const VisibleAnswer a = visible_from_window(scene, window, target, o);
  const VisibleStats& s = a.stats;
  if (args.has("json")) {
    JsonObject j = json_document("visible");
    JsonObject st;
    st.add("occluders", s.occluders).add("occluders_in_play", s.occluders_in_play).add("cells", s.cells)
        .add("splits", s.splits).add("blocked", s.blocked).add("empty", s.empty).add("free_cells", s.free_cells)
        .add("emptiness_tests", s.emptiness_tests).add("seconds", s.seconds);
    j.add("answer", a.visible ? "VISIBLE" : "HIDDEN");
    if (a.witness) {
      JsonObject w;
      w.raw("p", point_json(a.witness->first)).raw("q", point_json(a.witness->second)).add("face", a.witness_face);
      j.add("witness", w);
    } else {
      j.raw("witness", "null");
    }
    j.add("window", to_string(window)).add("stats", st);
    std::cout << j.str() << '\n';
  } else {
    std::cout << (a.visible ? "VISIBLE" : "HIDDEN");
    if (a.witness)
      std::cout << ": witness " << a.witness->first << " -> " << a.witness->second << " (face " << a.witness_face
                << ")";
    std::cout << "\n" << s.cells << " cells (" << s.blocked << " blocked, " << s.empty << " empty, " << s.free_cells
              << " free), " << s.splits << " splits, " << s.occluders_in_play << " of " << s.occluders
              << " occluders in play, " << s.seconds << " s\n";
  }
  return kExitOk;
}

}  // namespace psp::cli
