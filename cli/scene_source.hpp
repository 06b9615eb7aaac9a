// Where a command's scene comes from: a file, or --random N --seed K.
#pragma once

#include "cli/args.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/window.hpp"

#include <vector>

namespace psp::cli {

// The options every scene-taking command accepts.
std::vector<OptionSpec> scene_options();

// Reads the scene named by the first positional argument (`-`: standard
// input), or generates the --random one. Throws UsageError when neither or
// both are given.
Scene load_scene(const Args& args);

// --window if given, else the scene's default (exact/core/window.hpp).
Window choose_window(const Args& args, const Scene& scene);

}  // namespace psp::cli
