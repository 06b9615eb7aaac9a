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
)
target_link_libraries(psp_tests PRIVATE psp_exact psp_cli Catch2::Catch2 CGAL::CGAL)
target_compile_definitions(psp_tests PRIVATE
  PSP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# One CTest per test case, with a fixed seed so failures replay.
catch_discover_tests(psp_tests EXTRA_ARGS --rng-seed 20261214)

# The command line, end to end (exit codes, messages, nothing half-written).
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:psp> ${CMAKE_CURRENT_SOURCE_DIR}/data)
