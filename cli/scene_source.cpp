#include "cli/scene_source.hpp"

#include "cli/input.hpp"
#include "exact/core/random_scene.hpp"

#include <iostream>

namespace psp::cli {

std::vector<OptionSpec> scene_options() {
  return {
      {"random", true, "generate N random triangles (SPEC §7) instead of reading a file"},
      {"seed", true, "seed of --random (default 1)"},
      {"size", true, "box size S of --random (default 65536)"},
      {"window", true, "x0,y0,x1,y1,z (exact rationals); default: the scene's"},
      {"triangulate", false, "split non-convex faces (ear clipping) and non-planar ones (fans) into triangles"},
      {"skip-degenerate", false, "skip degenerate faces (collinear, < 3 distinct vertices) instead of failing"},
  };
}

std::vector<OptionSpec> mesh_options() {
  const auto all = scene_options();
  return {all.end() - 2, all.end()};
}

MeshOptions mesh_options_of(const Args& args) {
  MeshOptions o;
  o.triangulate = args.has("triangulate");
  o.skip_degenerate = args.has("skip-degenerate");
  return o;
}

Scene read_scene_file(const Args& args, const std::string& path, const MeshOptions& options,
                      MeshReport* report) {
  MeshReport r;
  Scene scene = is_stdin(path) ? mesh_scene(read_mesh(std::cin, input_name(path)), options, &r)
                                : read_mesh_scene(path, options, &r);
  const std::string note = describe(r);
  if (!note.empty() && !args.has("quiet")) std::cerr << "psp " << args.command() << ": " << input_name(path) << ": " << note << '\n';
  if (report) *report = std::move(r);
  return scene;
}

Scene load_scene(const Args& args) {
  const bool random = args.has("random");
  if (random && !args.positional().empty())
    throw UsageError("psp " + args.command() + ": give a scene file or --random, not both");
  if (random) {
    RandomSceneOptions o;
    o.triangles = static_cast<int>(args.get_int("random", 1, 0, 100000));
    o.seed = static_cast<std::uint64_t>(args.get_int("seed", 1, 0, INT64_MAX));
    o.size = args.get_int("size", 65536, 2, std::int64_t{1} << 40);
    return random_scene(o);
  }
  if (args.positional().empty())
    throw UsageError("psp " + args.command() + ": missing the scene file (or --random N)");
  return read_scene_file(args, args.positional()[0], mesh_options_of(args));
}

Window choose_window(const Args& args, const Scene& scene) {
  try {
    if (args.has("window")) return parse_window(args.get("window"));
    return default_window(scene);
  } catch (const std::invalid_argument& e) {
    throw UsageError("psp " + args.command() + ": " + e.what());
  }
}

std::string scene_off_with_header(const Scene& scene, const Source& source) { return to_off(scene, source); }

}  // namespace psp::cli
