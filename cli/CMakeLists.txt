add_library(psp_cli STATIC args.cpp progress.cpp scene_source.cpp cmd_gen.cpp cmd_build.cpp)
target_link_libraries(psp_cli PUBLIC psp_exact)
add_executable(psp main.cpp)
target_link_libraries(psp PRIVATE psp_cli)
