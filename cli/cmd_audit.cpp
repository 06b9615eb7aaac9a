// psp audit SCENE TREE [--json]: a tree without certificates against the exact one.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/input.hpp"
#include "cli/json.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/tools/audit.hpp"

#include <iostream>

namespace psp::cli {

namespace {

// A tree of another scene's edge lines is wrong as a whole, as the
// checker says too (REJECTED): one issue at the root.
AuditReport audit_or_wrong_scene(const Scene& scene, const check::TreeFile& file) {
  try {
    return audit_tree(scene, file);
  } catch (const std::invalid_argument& e) {
    AuditReport r;
    r.issues.push_back({0, "", "wrong-lines", e.what(), ""});
    return r;
  }
}

}  // namespace

int cmd_audit(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"json", false, "one JSON object (docs/schemas/audit.schema.json)"},
      {"help", false, "this help"},
  };
  Args args("audit", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp audit SCENE TREE [--json]   (either may be -: stdin)\n"
                 "Builds the exact tree of SCENE in TREE's window and trim and reports every\n"
                 "node of TREE that is wrong, with the exact reason. Exit 0 when none is\n"
                 "(CORRECT), 1 when some are (WRONG).\n"
              << Args::usage(specs) << kExitCodesHelp;
    return kExitOk;
  }
  if (args.positional().size() != 2) throw UsageError("psp audit: needs SCENE and TREE");
  const std::string& scene_path = args.positional()[0];
  const std::string& tree_path = args.positional()[1];
  claim_stdin("audit", {{"the scene", scene_path}, {"the tree", tree_path}});
  const Scene scene = read_scene_input(scene_path);
  InputFile in(tree_path, "tree file");
  // A malformed tree (check::MalformedFile, FILE:LINE: reason) exits 2.
  const check::TreeFile file = check::read_tree_file(in.stream(), in.name());
  const AuditReport r = audit_or_wrong_scene(scene, file);
  if (args.has("json")) {
    std::vector<std::string> issues;
    for (const auto& i : r.issues) {
      JsonObject j;
      j.add("node", i.node).add("path", i.path).add("kind", i.kind).add("detail", i.detail).add("proof", i.proof);
      issues.push_back(j.str());
    }
    JsonObject s = json_document("audit");
    s.add("correct", r.issues.empty())
        .add("wrong_nodes", static_cast<long>(r.issues.size()))
        .add("nodes_compared", r.nodes_compared)
        .add("seconds", r.seconds)
        .raw("issues", json_array(issues));
    std::cout << s.str() << '\n';
  } else {
    for (const auto& i : r.issues)
      std::cout << "node " << i.node << " (" << (i.path.empty() ? "root" : i.path) << "): " << i.kind
                << ": " << i.detail << (i.proof.empty() ? "" : "\n    " + i.proof) << '\n';
    std::cout << (r.issues.empty() ? "CORRECT: " : "WRONG: ") << r.issues.size() << " wrong nodes, "
              << r.nodes_compared << " nodes compared with the exact tree\n";
  }
  return r.issues.empty() ? kExitOk : kExitRejected;
}

}  // namespace psp::cli
