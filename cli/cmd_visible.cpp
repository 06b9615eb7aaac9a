// psp visible SCENE [--source POLY | --source-face K | --window W]
//   (--target POLY | --target-face K[,K...] | --target-object NAME) [--json]:
// is the target visible from the source (SPEC §8), with a rational witness;
// --certify DIR writes the proof for `psp check --visible DIR`.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/json.hpp"
#include "cli/limits.hpp"
#include "cli/query_options.hpp"
#include "cli/scene_source.hpp"
#include "cli/visible_json.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/query/visible.hpp"
#include "exact/query/visible_files.hpp"

#include <iostream>

namespace psp::cli {

int cmd_visible(int argc, char** argv) {
  std::vector<OptionSpec> specs = scene_options();
  for (auto list : {source_options(), target_options()}) specs.insert(specs.end(), list.begin(), list.end());
  specs.insert(specs.end(), {
      {"json", false, "one JSON object on stdout"},
      {"certify", true, "DIR: write the scene, the query and the answer's proof there (psp check --visible DIR)"},
  });
  const auto skips = skip_options(), limits = query_limit_options();
  specs.insert(specs.end(), skips.begin(), skips.end());
  specs.insert(specs.end(), limits.begin(), limits.end());
  specs.push_back({"help", false, "this help"});
  Args args("visible", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp visible SCENE [--source x,y,z;x,y,z;... | --source-face K | --window x0,y0,x1,y1,z]\n"
                 "                   (--target POLY | --target-face K[,K...] | --target-object NAME) [--json]   (-: stdin)\n"
                 "VISIBLE when the lines crossing the source's interior along its normal (right-hand rule)\n"
                 "whose first hit lies in the target have interior in line space (SPEC §8), with a rational\n"
                 "witness p -> q (p in the source, q in a target face, the segment checked to miss every\n"
                 "other closed polygon); HIDDEN otherwise. Exit 0 for either answer. Without --source the\n"
                 "scene's '# psp-source:' comment, else the window (SPEC §2), is the source.\n"
                 "--certify DIR writes the answer's proof (docs/visible-certificate-format.md), atomically;\n"
                 "a proof with a fact that could not be made is not written (exit 1).\n"
              << Args::usage(specs) << kExitCodesHelp;
    return kExitOk;
  }
  Watchdog watchdog;
  arm_query_limits(args, watchdog);
  Scene scene = load_query_scene(args);
  const Source source = choose_source(args, scene);
  const std::vector<int> target = choose_target(args, scene);
  VisibleOptions o = visible_options_of(args);
  const std::string cert_dir = args.get("certify");
  o.certify = !cert_dir.empty();
  const VisibleAnswer a = visible_from(scene, source, target, o);
  watchdog.disarm();  // answered: from here on only the output is written
  const VisibleStats& s = a.stats;
  // Like build --certify: a proof with a missing fact is no proof, and is not written.
  const bool written = o.certify && a.uncertified == 0;
  if (written) write_visible_certificate(cert_dir, visible_certificate_files(scene, source, target, a));
  if (args.has("json")) {
    JsonObject j = json_document("visible");
    add_answer(j, a);
    j.add("source", to_string(source)).add("source_from", source_origin(args, scene)).raw("target", int_list(target));
    j.add("stats", stats_json(s));
    if (o.certify) {
      JsonObject c;
      c.add("dir", cert_dir).add("written", written).add("uncertified", a.uncertified);
      j.add("certificate", c);
    }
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
    if (written) std::cout << "certify " << cert_dir << "/: written\n";
  }
  if (o.certify && !written) {
    std::cout.flush();
    std::cerr << "psp visible: " << a.uncertified << " fact(s) could not be certified; nothing written to " << cert_dir
              << "/\n";
    return kExitRejected;
  }
  return kExitOk;
}

}  // namespace psp::cli
