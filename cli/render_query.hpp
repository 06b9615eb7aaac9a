// psp render SCENE --what pvs|visible ...: the scene picture with
// from-region answers -- the source, the VISIBLE faces in colour, the HIDDEN
// ones pale, each witness line (docs/render.md).
#pragma once

#include "cli/args.hpp"

#include <string>
#include <vector>

namespace psp::cli {

// The options it adds to psp render's.
std::vector<OptionSpec> render_query_options();
int render_query(const Args& args, const std::string& what);

}  // namespace psp::cli
