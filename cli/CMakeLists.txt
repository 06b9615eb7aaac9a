add_library(psp_cli STATIC args.cpp limits.cpp progress.cpp scene_source.cpp cmd_gen.cpp cmd_build.cpp cmd_experiment.cpp cmd_audit.cpp cmd_query.cpp cmd_render.cpp cmd_fuzz.cpp cmd_theorem.cpp cmd_tables.cpp cmd_visible.cpp cmd_pvs.cpp cmd_fuzz_query.cpp shards.cpp render_query.cpp query_options.cpp visible_json.cpp)
target_sources(psp_cli PRIVATE cmd_mesh_info.cpp)  # issue 12: a mesh file as psp reads it
target_compile_definitions(psp_cli PRIVATE PSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(psp_cli PUBLIC Threads::Threads)
target_link_libraries(psp_cli PUBLIC psp_tools psp_fuzz)
add_executable(psp main.cpp)
target_link_libraries(psp PRIVATE psp_cli psp_checker)
# The machine contract (docs/exit-codes.md, docs/json-output.md): exit codes,
# `-` for standard input, the fuzz reports for CI.
target_sources(psp_cli PRIVATE exit_status.cpp fuzz_report.cpp input.cpp junit.cpp)
