// psp visible SCENE [--source POLY | --source-face K | --window W]
//   (--target POLY | --target-face K[,K...] | --target-object NAME) [--json]:
// is the target visible from the source (SPEC §8), with a rational witness.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/json.hpp"
#include "cli/query_options.hpp"
#include "cli/scene_source.hpp"
#include "cli/visible_json.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/query/visible.hpp"

#include <iostream>

namespace psp::cli {

int cmd_visible(int argc, char** argv) {
  std::vector<OptionSpec> specs = scene_options();
  for (auto list : {source_options(), target_options()}) specs.insert(specs.end(), list.begin(), list.end());
  specs.insert(specs.end(), {
      {"json", false, "one JSON object on stdout"},
      {"all-cells", false, "no early exit: visit every cell (the answer is the same)"},
      {"no-split-emptiness", false, "test emptiness only at free cells (the answer is the same)"},
      {"no-shaft-culling", false, "give the search every occluder beyond the source (the answer is the same)"},
      {"no-back-faces", false, "keep the back faces of closed meshes as occluders (the answer is the same)"},
      {"help", false, "this help"},
  });
  Args args("visible", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp visible SCENE [--source x,y,z;x,y,z;... | --source-face K | --window x0,y0,x1,y1,z]\n"
                 "                   (--target POLY | --target-face K[,K...] | --target-object NAME) [--json]   (-: stdin)\n"
                 "VISIBLE when the lines crossing the source's interior along its normal (right-hand rule)\n"
                 "whose first hit lies in the target have interior in line space (SPEC §8), with a rational\n"
                 "witness p -> q (p in the source, q in a target face, the segment checked to miss every\n"
                 "other closed polygon); HIDDEN otherwise. Exit 0 for either answer. Without --source the\n"
                 "scene's '# psp-source:' comment, else the window (SPEC §2), is the source.\n"
              << Args::usage(specs) << kExitCodesHelp;
    return kExitOk;
  }
  Scene scene = load_query_scene(args);
  const Source source = choose_source(args, scene);
  const std::vector<int> target = choose_target(args, scene);
  const VisibleOptions o = visible_options_of(args);
  const VisibleAnswer a = visible_from(scene, source, target, o);
  const VisibleStats& s = a.stats;
  if (args.has("json")) {
    JsonObject j = json_document("visible");
    add_answer(j, a);
    j.add("source", to_string(source)).add("source_from", source_origin(args, scene)).raw("target", int_list(target));
    j.add("stats", stats_json(s));
    std::cout << j.str() << '\n';
  } else {
    std::cout << (a.visible ? "VISIBLE" : "HIDDEN");
    if (a.witness)
      std::cout << ": witness " << a.witness->first << " -> " << a.witness->second << " (face " << a.witness_face
                << ")";
    std::cout << "\n" << s.cells << " cells (" << s.blocked << " blocked, " << s.empty << " empty, " << s.free_cells
              << " free), " << s.splits << " splits; of " << s.occluders << " occluders " << s.behind_source
              << " behind the source, " << s.culled << " culled, " << s.back_faces << " back faces, " << s.occluders_in_play << " in play; "
              << s.seconds << " s\n";
  }
  return kExitOk;
}

}  // namespace psp::cli
