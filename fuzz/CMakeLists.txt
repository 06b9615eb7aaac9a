# The differential fuzzer's scene families and comparisons (psp fuzz).
add_library(psp_fuzz families.cpp differential.cpp certified.cpp attack.cpp canonical.cpp oracle_cases.cpp
  query_fuzz.cpp)
target_link_libraries(psp_fuzz PUBLIC psp_tools psp_checker)

# libFuzzer targets (clang): ./fuzz/build.sh, or -DPSP_BUILD_FUZZERS=ON.
if(PSP_BUILD_FUZZERS)
  foreach(target fuzz_scene_parser fuzz_tree_reader fuzz_checker)
    add_executable(${target} ${target}.cc)
    target_link_libraries(${target} PRIVATE psp_checker)
    if(target STREQUAL "fuzz_checker")
      target_link_libraries(${target} PRIVATE psp_fuzz)  # the oracle: the solver's tree
    endif()
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

# The adversarial campaign against the checker (issue 10).
add_executable(psp-attack attack_main.cpp)
target_link_libraries(psp-attack PRIVATE psp_fuzz)
