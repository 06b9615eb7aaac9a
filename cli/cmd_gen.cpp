// psp gen --triangles N | --city N | --terrain N | --aperture NAME  [options] [-o FILE.off]
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/query_scenes.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/window.hpp"

#include <iostream>
#include <stdexcept>

namespace psp::cli {

namespace {

const char* kHelp =
    "usage: psp gen --triangles N [--seed K] [--size S] [-o FILE.off]\n"
    "       psp gen --city N [--seed K] [--box-faces 5|6|10|12] [--no-ground] [--view-cell I] [-o FILE.off]\n"
    "       psp gen --terrain N [--seed K] [-o FILE.off]\n"
    "       psp gen --aperture NAME [--k K] [--seed K] [--grid G] [--upright] [-o FILE.off]\n"
    "\n"
    "--triangles: SPEC §7's random scene, its window as '# psp-window:'.\n"
    "The others write a from-region query scene (SPEC §8, docs/query-scenes.md):\n"
    "the scene as OFF with the query in comments (docs/conventions.md):\n"
    "  # psp-source: x,y,z;x,y,z;...   the source polygon (lines leave it along its normal)\n"
    "  # psp-target: face K | object K | every face | every object\n"
    "  # psp-objects: C*R ...          objects as runs of consecutive faces\n"
    "  # psp-expected: visible|hidden|unknown: why    # psp-witness: p;q   (for people)\n"
    "--city N: N boxes on a street grid (N*faces polygons, +1 ground); the source is a\n"
    "  face of a street-level view cell, the target a box.\n"
    "--terrain N: a height field of 2 N^2 triangles, a source beside it, every face a target.\n"
    "--aperture NAME: an adversarial scene with its answer by construction; the small\n"
    "  quantity is 16*2^-K (K in 1..60, default 8); --seed jitters it (turns, mirrors,\n"
    "  moves, reorders) keeping the answer; --upright keeps the source a square facing\n"
    "  +z, and then the file's window is the source when every polygon is above it.\n"
    "  NAME is one of:\n";

int kinds(const Args& a) {
  return a.has("triangles") + a.has("city") + a.has("terrain") + a.has("aperture");
}

void only_with(const Args& a, const char* option, const char* kind) {
  if (a.has(option) && !a.has(kind))
    throw UsageError(std::string("psp gen: --") + option + " goes with --" + kind);
}

QueryScene query_scene(const Args& args, std::uint64_t seed) {
  try {
    if (args.has("city")) {
      CityOptions o;
      o.boxes = static_cast<int>(args.get_int("city", 100, 1, 1000000));
      o.seed = seed;
      o.box_faces = static_cast<int>(args.get_int("box-faces", 5, 5, 12));
      o.ground = !args.has("no-ground");
      o.view_cell = static_cast<int>(args.get_int("view-cell", 0, 0, 1 << 30));
      return city_scene(o);
    }
    if (args.has("terrain")) {
      TerrainOptions o;
      o.cells = static_cast<int>(args.get_int("terrain", 10, 1, 1000));
      o.seed = seed;
      return terrain_scene(o);
    }
    ApertureOptions o;
    o.name = args.get("aperture");
    o.k = static_cast<int>(args.get_int("k", 8, 1, 60));
    o.grid = static_cast<int>(args.get_int("grid", 4, 1, 48));
    o.seed = seed;
    o.upright = args.has("upright");
    return aperture_scene(o);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("psp gen: ") + e.what());
  }
}

}  // namespace

int cmd_gen(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"triangles", true, "SPEC §7's random scene of N triangles"},
      {"city", true, "a city of N boxes (1..1000000)"},
      {"terrain", true, "a terrain of N x N cells (2 N^2 triangles, N in 1..1000)"},
      {"aperture", true, "an adversarial aperture NAME (below)"},
      {"seed", true, "random seed K (default 1)"},
      {"size", true, "--triangles: box size S (default 65536): triangles in [0,S]^3"},
      {"box-faces", true, "--city: 5 or 6 quads, 10 or 12 triangles per box (default 5: no bottom)"},
      {"no-ground", false, "--city: no ground quad"},
      {"view-cell", true, "--city: which street-level view cell I (default 0)"},
      {"k", true, "--aperture: the small quantity is 16*2^-K (1..60, default 8)"},
      {"grid", true, "--aperture mesh-crack: G x G cells in the wall (1..48, default 4)"},
      {"upright", false, "--aperture: keep the source a square facing +z"},
      {"output", true, "write to FILE.off (default: stdout)"},
      {"help", false, "this help"},
  };
  Args args("gen", argc, argv, 2, specs, {{"o", "output"}, {"n", "triangles"}});
  if (args.has("help")) {
    std::cout << kHelp;
    for (const auto& a : apertures())
      std::cout << "    " << a.name << std::string(a.name.size() < 24 ? 24 - a.name.size() : 1, ' ')
                << to_string(a.expected) << ": " << a.summary << "\n";
    std::cout << "\n"
              << Args::usage(specs)
              << "The scene goes to stdout (so: psp gen -n 5 | psp build - ...); no --json.\n"
              << kExitCodesHelp;
    return kExitOk;
  }
  if (kinds(args) != 1)
    throw UsageError("psp gen: exactly one of --triangles N, --city N, --terrain N, --aperture NAME");
  if (!args.positional().empty())
    throw UsageError("psp gen: unexpected argument '" + args.positional()[0] + "'");
  only_with(args, "size", "triangles");
  for (const char* o : {"box-faces", "no-ground", "view-cell"}) only_with(args, o, "city");
  for (const char* o : {"k", "grid", "upright"}) only_with(args, o, "aperture");
  const auto seed = static_cast<std::uint64_t>(args.get_int("seed", 1, 0, INT64_MAX));
  std::string text;
  if (args.has("triangles")) {
    RandomSceneOptions o;
    o.triangles = static_cast<int>(args.get_int("triangles", 1, 0, 100000));
    o.seed = seed;
    o.size = args.get_int("size", 65536, 2, std::int64_t{1} << 40);
    Scene scene = random_scene(o);
    const Window w = spec_window(Int(static_cast<long>(o.size)));
    // OFF wants its header first: the provenance comment goes after it.
    text = to_off(scene, &w);
    text.insert(text.find('\n') + 1, "# " + scene.source + "\n");
  } else {
    const QueryScene q = query_scene(args, seed);
    const auto w = source_window(q);
    text = query_scene_off(q, w ? &*w : nullptr);
  }
  if (args.has("output")) write_file_atomically(args.get("output"), text);
  else std::cout << text;
  return kExitOk;
}

}  // namespace psp::cli
