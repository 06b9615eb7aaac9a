// psp build SCENE.off | --random N --seed K  [--window ...] [--json]
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/json.hpp"
#include "cli/progress.hpp"
#include "cli/scene_source.hpp"
#include "exact/builder.hpp"
#include "exact/lp_cut.hpp"

#include <cstdio>
#include <iostream>

namespace psp::cli {

int cmd_build(int argc, char** argv) {
  std::vector<OptionSpec> specs = scene_options();
  specs.insert(specs.end(), {
      {"json", false, "print one JSON object on stdout"},
      {"lp", true, "exact LP backend of the cut test: simplex (default) or cgal"},
      {"builder", true, "depth-first (default) or fig4 (the paper's insertion, literally)"},
      {"no-witness-reuse", false, "solve every LP (do not decide cuts from known points)"},
      {"quiet", false, "no progress on stderr"},
      {"help", false, "this help"},
  });
  Args args("build", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp build SCENE.off|--random N [--seed K] [options]\n"
              << Args::usage(specs);
    return 0;
  }
  if (args.positional().size() > 1)
    throw UsageError("psp build: unexpected argument '" + args.positional()[1] + "'");
  const Scene scene = load_scene(args);
  const Window window = choose_window(args, scene);
  LpBackend backend;
  try {
    backend = parse_lp_backend(args.get("lp", "simplex"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("psp build: ") + e.what());
  }
  const std::string builder = args.get("builder", "depth-first");
  if (builder != "depth-first" && builder != "fig4")
    throw UsageError("psp build: --builder must be depth-first or fig4");

  PspTree tree = empty_tree(scene, window);
  LpEngine engine(backend, !args.has("no-witness-reuse"));
  Progress progress("build", !args.has("quiet"));
  BuildTiming timing;
  if (builder == "fig4") {
    timing = build_sequential(tree, engine);
  } else {
    timing = build_depth_first(tree, engine, [&](long nodes, double fraction) {
      progress.update(fraction, std::to_string(nodes) + " nodes");
    });
  }
  progress.finish();
  const TreeStats st = tree.stats();

  if (args.has("json")) {
    JsonObject j;
    j.add("scene", scene.source)
        .add("window", to_string(window))
        .add("faces", static_cast<long>(scene.polygons.size()))
        .add("lines_inserted", static_cast<long>(tree.lines.size()))
        .add("leaves", st.leaves)
        .add("transparent_leaves", st.transparent_leaves)
        .add("nodes", st.nodes)
        .add("height", st.height)
        .add("build_seconds", timing.seconds)
        .add("lp_backend", to_string(backend))
        .add("builder", builder)
        .add("cut_tests", engine.cut_tests)
        .add("lp_calls", engine.lp_solves)
        .add("cuts_decided_by_witnesses", engine.decided_by_witnesses);
    std::cout << j.str() << std::endl;
  } else {
    std::printf("scene   %s (%zu faces, %zu edge lines)\n", scene.source.c_str(),
                scene.polygons.size(), tree.lines.size());
    std::printf("window  %s\n", to_string(window).c_str());
    std::printf("tree    %ld nodes, %ld leaves (%ld transparent), height %d\n", st.nodes,
                st.leaves, st.transparent_leaves, st.height);
    std::printf("build   %.3f s, %ld cut tests, %ld exact LP solves (%s)\n", timing.seconds,
                engine.cut_tests, engine.lp_solves, to_string(backend).c_str());
  }
  return 0;
}

}  // namespace psp::cli
