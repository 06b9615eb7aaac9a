// The JSON of a from-region answer, shared by psp visible and psp pvs
// (docs/schemas/visible.schema.json, pvs.schema.json).
#pragma once

#include "cli/args.hpp"
#include "cli/json.hpp"
#include "cli/limits.hpp"
#include "exact/query/visible.hpp"

#include <string>
#include <vector>

namespace psp::cli {

std::string point_json(const Point3& p);
std::string int_list(const std::vector<int>& v);
JsonObject stats_json(const VisibleStats& s);
// "answer" and "witness" ({"p", "q", "face"} or null).
void add_answer(JsonObject& j, const VisibleAnswer& a);
// The skips' off-switches (--all-cells, --no-split-emptiness,
// --no-shaft-culling, --no-back-faces), and the options they give.
std::vector<OptionSpec> skip_options();

// --time-limit SECONDS and --max-memory MB of a query command: the memory
// cap at once, the time limit by a watchdog (cli/limits.hpp) that stops the
// run with exit 3 and removes its temporaries. Armed until the returned
// watchdog is disarmed or destroyed.
std::vector<OptionSpec> query_limit_options();
void arm_query_limits(const Args& args, Watchdog& watchdog);
VisibleOptions visible_options_of(const Args& args);

}  // namespace psp::cli
