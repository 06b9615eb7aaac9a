// The options of the from-region commands (psp visible, psp pvs): where the
// source, the target and the objects come from (SPEC §8, docs/cli.md).
#pragma once

#include "cli/args.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"

#include <string>
#include <vector>

namespace psp::cli {

// --source, --source-face, --objects (and, for visible, the target's).
std::vector<OptionSpec> source_options();
// --source and --source-face alone: the header of psp build and psp query
// (with --window from scene_options(); choose_source picks one).
std::vector<OptionSpec> header_options();
std::vector<OptionSpec> target_options();

// The scene with the objects of --objects (a mesh file's faces, groups,
// components or ranges) or of its "# psp-objects:" comment.
Scene load_query_scene(const Args& args);

// --source POLY ("x,y,z;x,y,z;..." or a one-face OFF/OBJ/PLY file),
// --source-face K, the scene's "# psp-source:" comment, or else the window
// (--window, or the scene's default) as SPEC §2's source. UsageError when
// more than one is given or the polygon is not a convex planar one.
Source choose_source(const Args& args, const Scene& scene);
// Where the source came from, for people: "--source", "psp-source comment", "window ...".
std::string source_origin(const Args& args, const Scene& scene);

// --target POLY (appended to the scene as one more polygon), --target-face
// K[,K...], --target-object NAME|K, or the scene's "# psp-target: face K |
// object K" comment. UsageError when none or more than one is given.
std::vector<int> choose_target(const Args& args, Scene& scene);

}  // namespace psp::cli
