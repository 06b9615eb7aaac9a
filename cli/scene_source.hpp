// Where a command's scene comes from: a file, or --random N --seed K.
#pragma once

#include "cli/args.hpp"
#include "exact/core/mesh_scene.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"

#include <vector>

namespace psp::cli {

// The options every scene-taking command accepts (mesh_options too).
std::vector<OptionSpec> scene_options();

// --triangulate and --skip-degenerate: how a scene file's faces are taken.
std::vector<OptionSpec> mesh_options();
MeshOptions mesh_options_of(const Args& args);

// Reads a scene file (`-`: standard input) with the mesh options of args;
// a note on what was skipped or triangulated goes to stderr (unless --quiet).
Scene read_scene_file(const Args& args, const std::string& path, const MeshOptions& options,
                      MeshReport* report = nullptr);

// Reads the scene named by the first positional argument (`-`: standard
// input), or generates the --random one. Throws UsageError when neither or
// both are given.
Scene load_scene(const Args& args);

// --window if given, else the scene's default (exact/core/window.hpp).
Window choose_window(const Args& args, const Scene& scene);

// The OFF text of a scene with the tree's header as its comment: SPEC §2's
// "# psp-window:" for a window (as always), else "# psp-source:" with the
// source's corners, so that the file alone gives the same tree again.
std::string scene_off_with_header(const Scene& scene, const Source& source);

}  // namespace psp::cli
