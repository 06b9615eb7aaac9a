# The differential fuzzer's scene families and comparisons (psp fuzz).
add_library(psp_fuzz families.cpp differential.cpp)
target_link_libraries(psp_fuzz PUBLIC psp_exact psp_checker)

# libFuzzer targets (clang): ./fuzz/build.sh, or -DPSP_BUILD_FUZZERS=ON.
if(PSP_BUILD_FUZZERS)
  foreach(target fuzz_scene_parser fuzz_tree_reader fuzz_checker)
    add_executable(${target} ${target}.cc)
    target_link_libraries(${target} PRIVATE psp_checker)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
