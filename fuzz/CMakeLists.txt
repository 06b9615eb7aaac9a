# The differential fuzzer's scene families and comparisons (psp fuzz).
add_library(psp_fuzz families.cpp differential.cpp certified.cpp attack.cpp canonical.cpp oracle_cases.cpp
  query_fuzz.cpp)
target_link_libraries(psp_fuzz PUBLIC psp_tools psp_checker)

# libFuzzer targets (clang): ./fuzz/build.sh, or -DPSP_BUILD_FUZZERS=ON with
# the sanitizers in CMAKE_CXX_FLAGS and the engine in PSP_FUZZING_ENGINE.
if(PSP_BUILD_FUZZERS)
  separate_arguments(psp_fuzzing_engine UNIX_COMMAND "${PSP_FUZZING_ENGINE}")
  foreach(target fuzz_scene_parser fuzz_tree_reader fuzz_checker fuzz_differential)
    add_executable(${target} ${target}.cc)
    target_link_libraries(${target} PRIVATE psp_checker)
    if(target STREQUAL "fuzz_checker" OR target STREQUAL "fuzz_differential")
      target_link_libraries(${target} PRIVATE psp_fuzz)  # the solver: the oracle, or the comparison
    endif()
    target_link_options(${target} PRIVATE ${psp_fuzzing_engine})
  endforeach()
endif()

# The adversarial campaign against the checker (issue 10).
add_executable(psp-attack attack_main.cpp)
target_link_libraries(psp-attack PRIVATE psp_fuzz)
