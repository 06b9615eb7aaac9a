// psp audit SCENE TREE [--json]: a tree without certificates against the exact one.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/json.hpp"
#include "exact/tools/audit.hpp"

#include <fstream>
#include <iostream>

namespace psp::cli {

int cmd_audit(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"json", false, "one JSON object per wrong node, then a summary object"},
      {"help", false, "this help"},
  };
  Args args("audit", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp audit SCENE TREE [--json]\n"
                 "Builds the exact tree of SCENE in TREE's window and trim and reports every\n"
                 "node of TREE that is wrong, with the exact reason. Exit 0 when none is.\n"
              << Args::usage(specs);
    return 0;
  }
  if (args.positional().size() != 2) throw UsageError("psp audit: needs SCENE and TREE");
  const Scene scene = read_scene(args.positional()[0]);
  std::ifstream in(args.positional()[1]);
  if (!in) throw InputError(args.positional()[1], 0, "cannot open the tree file");
  check::TreeFile file;
  try {
    file = check::read_tree_file(in, args.positional()[1]);
  } catch (const check::MalformedFile& e) {
    std::cerr << "psp audit: " << e.what() << '\n';
    return 2;  // a malformed input, FILE:LINE: reason
  }
  const AuditReport r = audit_tree(scene, file);
  for (const auto& i : r.issues) {
    if (args.has("json")) {
      JsonObject j;
      j.add("node", i.node).add("path", i.path).add("kind", i.kind).add("detail", i.detail).add("proof", i.proof);
      std::cout << j.str() << '\n';
    } else {
      std::cout << "node " << i.node << " (" << (i.path.empty() ? "root" : i.path) << "): " << i.kind
                << ": " << i.detail << (i.proof.empty() ? "" : "\n    " + i.proof) << '\n';
    }
  }
  if (args.has("json")) {
    JsonObject s;
    s.add("wrong_nodes", static_cast<long>(r.issues.size()))
        .add("nodes_compared", r.nodes_compared)
        .add("seconds", r.seconds);
    std::cout << s.str() << '\n';
  } else {
    std::cout << (r.issues.empty() ? "CORRECT: " : "WRONG: ") << r.issues.size() << " wrong nodes, "
              << r.nodes_compared << " nodes compared with the exact tree\n";
  }
  return r.issues.empty() ? 0 : 1;
}

}  // namespace psp::cli
