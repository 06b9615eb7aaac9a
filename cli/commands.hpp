// The subcommands of `psp`. Each returns the process exit code.
#pragma once

namespace psp::cli {

int cmd_gen(int argc, char** argv);
int cmd_build(int argc, char** argv);
int cmd_experiment(int argc, char** argv);
int cmd_audit(int argc, char** argv);
int cmd_query(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_fuzz(int argc, char** argv);
int cmd_fuzz_query(int argc, char** argv);  // psp fuzz --query
int cmd_theorem(int argc, char** argv);
int cmd_tables(int argc, char** argv);
int cmd_visible(int argc, char** argv);
int cmd_pvs(int argc, char** argv);
int cmd_mesh_info(int argc, char** argv);

}  // namespace psp::cli
