// psp: exact Plücker space partition trees. See README.md.
#include "cli/args.hpp"
#include "checker/report.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/limits.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/version.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

namespace {

const char* kUsage =
    "usage: psp COMMAND [options]   (psp COMMAND --help for its options; psp --version)\n"
    "\n"
    "  gen      write a random scene of SPEC §7 as OFF\n"
    "  build    build the exact PSP tree of a scene and print its statistics\n"
    "  experiment  the paper's Section 4 experiments: CSV, fits, plots\n"
    "  check    verify a tree and its certificate (or, --visible DIR, a visible answer; --pvs DIR, a PVS) independently\n"
    "  audit    report every wrong node of a tree that has no certificate\n"
    "  query    the oracle: leaf, stabbed polygons and the visible one of a line\n"
    "  render   pictures: the view from a point of the window, the scene, exports\n"
    "  fuzz     the differential fuzzer: exact against float builds\n"
    "  theorem  the paper's claims checked exactly (psp theorem --list)\n"
    "  tables   the tables of trims, arithmetic modes, fuzz families, theorems\n"
    "  visible  is a target visible from a source polygon: a witness line, or HIDDEN (SPEC §8)\n"
    "  pvs      every object's answer from a source or from view cells: the potentially visible set\n"
    "  mesh-info  a mesh file as psp reads it: faces, vertices, edges, objects, bounding box\n";

int run(const std::string& command, int argc, char** argv) {
  using namespace psp::cli;
  try {
    if (command == "gen") return cmd_gen(argc, argv);
    if (command == "build") return cmd_build(argc, argv);
    if (command == "experiment") return cmd_experiment(argc, argv);
    if (command == "audit") return cmd_audit(argc, argv);
    if (command == "query") return cmd_query(argc, argv);
    if (command == "render") return cmd_render(argc, argv);
    if (command == "fuzz") return cmd_fuzz(argc, argv);
    if (command == "theorem") return cmd_theorem(argc, argv);
    if (command == "tables") return cmd_tables(argc, argv);
    if (command == "visible") return cmd_visible(argc, argv);
    if (command == "pvs") return cmd_pvs(argc, argv);
    if (command == "mesh-info") return cmd_mesh_info(argc, argv);
    if (command == "check") return psp::check::main_with_args("psp check", argc, argv, 2);
    std::cerr << "psp: unknown command '" << command << "'\n" << kUsage;
    return psp::kExitUsage;
  } catch (...) {
    return exit_status_of_exception(command);  // 2, 3 or 4: never a verdict
  }
}

// A result nobody received is a failure: stdout is flushed and checked (a
// full disk, `> /dev/full`, a closed pipe), for both iostream and printf
// output, and a failed write turns a success into exit 4.
int check_stdout(const std::string& command, int rc) {
  errno = 0;
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return rc;
  const int err = errno;
  std::cerr << "psp " << command << ": error writing to standard output"
            << (err ? std::string(": ") + std::strerror(err) : std::string()) << '\n';
  return rc != 0 ? rc : psp::kExitInternal;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help")) {
    std::cout << kUsage;
    return check_stdout("help", argc < 2 ? psp::kExitUsage : psp::kExitOk);
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::cout << "psp " << psp::kVersion << '\n';
    return check_stdout("--version", psp::kExitOk);
  }
  psp::install_temporary_cleanup();  // SIGINT/SIGTERM remove half-written outputs
  const std::string command = argv[1];
  return check_stdout(command, run(command, argc, argv));
}
