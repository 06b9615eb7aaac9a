// psp gen --triangles N --seed K [--size S] [-o FILE.off]
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/window.hpp"

#include <iostream>

namespace psp::cli {

int cmd_gen(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"triangles", true, "number of triangles N"},
      {"seed", true, "random seed K (default 1)"},
      {"size", true, "box size S (default 65536): triangles in [0,S]^3"},
      {"output", true, "write to FILE.off (default: stdout)"},
      {"help", false, "this help"},
  };
  Args args("gen", argc, argv, 2, specs, {{"o", "output"}, {"n", "triangles"}});
  if (args.has("help")) {
    std::cout << "usage: psp gen --triangles N [--seed K] [--size S] [-o FILE.off]\n"
              << Args::usage(specs)
              << "The scene goes to stdout (so: psp gen -n 5 | psp build - ...); no --json.\n"
              << kExitCodesHelp;
    return kExitOk;
  }
  if (!args.has("triangles")) throw UsageError("psp gen: --triangles N is required");
  if (!args.positional().empty())
    throw UsageError("psp gen: unexpected argument '" + args.positional()[0] + "'");
  RandomSceneOptions o;
  o.triangles = static_cast<int>(args.get_int("triangles", 1, 0, 100000));
  o.seed = static_cast<std::uint64_t>(args.get_int("seed", 1, 0, INT64_MAX));
  o.size = args.get_int("size", 65536, 2, std::int64_t{1} << 40);
  Scene scene = random_scene(o);
  const Window w = spec_window(Int(static_cast<long>(o.size)));
  // OFF wants its header first: the provenance comment goes after it.
  std::string text = to_off(scene, &w);
  text.insert(text.find('\n') + 1, "# " + scene.source + "\n");
  if (args.has("output")) write_file_atomically(args.get("output"), text);
  else std::cout << text;
  return kExitOk;
}

}  // namespace psp::cli
