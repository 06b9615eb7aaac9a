find_package(Catch2 REQUIRED)
include(Catch)
find_package(CGAL REQUIRED)

add_executable(psp_tests
  main.cpp
  support.cpp
  cgal_oracle.cpp
  test_numbers.cpp
  test_plucker.cpp
  test_scene_io.cpp
  test_random_scene.cpp
  test_simplex.cpp
  test_tree.cpp
  test_oracle.cpp
  test_interval.cpp
  test_cone.cpp
  test_grassmann.cpp
  test_certify.cpp
  test_arith.cpp
  test_visibility.cpp
  test_theorems.cpp
)
target_link_libraries(psp_tests PRIVATE psp_exact psp_cli psp_checker psp_fuzz Catch2::Catch2 CGAL::CGAL)
# Our double description against cddlib's (GMP rationals). GMPRATIONAL
# changes cdd's types, so it is defined for the one file that includes cdd.
if(PSP_WITH_CDD)
  find_library(CDDGMP_LIBRARY cddgmp REQUIRED)
  find_path(CDD_INCLUDE_DIR cdd.h PATH_SUFFIXES cdd cddlib REQUIRED)  # /usr/include/cdd
  target_sources(psp_tests PRIVATE reference_cdd.cpp reference_dd_compare.cpp test_dd_reference.cpp)
  set_source_files_properties(reference_cdd.cpp PROPERTIES COMPILE_DEFINITIONS GMPRATIONAL)
  target_include_directories(psp_tests PRIVATE ${CDD_INCLUDE_DIR})
  target_link_libraries(psp_tests PRIVATE ${CDDGMP_LIBRARY})
endif()
target_compile_definitions(psp_tests PRIVATE
  PSP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# One CTest per test case, with a fixed seed so failures replay.
catch_discover_tests(psp_tests EXTRA_ARGS --rng-seed 20261214)

# The command line, end to end (exit codes, messages, nothing half-written).
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:psp> ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Every claim of `psp theorem` on a small budget, as the README runs it.
add_test(NAME theorem_all_small
  COMMAND psp theorem all --scenes 3 --max-n 4 --lines 100 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/theorem-output)

# A bounded differential fuzz campaign: 72 scenes of all families (about 30 s),
# exact against float builds; exits 1 on any exact-build failure (a bug), while
# float disagreements are findings written to the output directory.
add_test(NAME fuzz_campaign_bounded
  COMMAND psp fuzz --max-scenes 72 --seconds 600 --seed 1 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/fuzz-findings)
