add_executable(psp_bench psp_bench.cpp query_bench.cpp threads_bench.cpp)
target_link_libraries(psp_bench PRIVATE psp_tools psp_fuzz)
target_compile_definitions(psp_bench PRIVATE PSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# cddlib and PPL timings beside ours (the "dd" section), with the cdd
# adapter and comparison of reference/ (which the tests use too).
if(PSP_WITH_CDD AND PSP_WITH_PPL)
  find_library(PPL_LIBRARY ppl REQUIRED)
  find_path(PPL_INCLUDE_DIR ppl.hh REQUIRED)
  find_path(CDD_INCLUDE_DIR cdd.h PATH_SUFFIXES cdd cddlib REQUIRED)  # /usr/include/cdd
  add_library(psp_reference_dd STATIC reference_dd_bench.cpp)
  set_source_files_properties(reference_dd_bench.cpp PROPERTIES COMPILE_DEFINITIONS GMPRATIONAL)
  target_include_directories(psp_reference_dd PRIVATE ${CDD_INCLUDE_DIR} ${PPL_INCLUDE_DIR})
  target_link_libraries(psp_reference_dd PUBLIC psp_tools psp_reference_cdd ${PPL_LIBRARY}
    ${GMPXX_LIBRARY} ${GMP_LIBRARY})
  target_link_libraries(psp_bench PRIVATE psp_reference_dd)
  target_compile_definitions(psp_bench PRIVATE PSP_BENCH_REFERENCE_DD)
endif()
# The fixed-width integer choice (docs/fixed-width.md): GMP, WideInt and
# Boost.Multiprecision's checked fixed ints on the DD step's arithmetic.
find_package(Boost QUIET)
if(Boost_FOUND AND TARGET Boost::headers)
  add_executable(wide_int_bench wide_int_bench.cpp)
  target_link_libraries(wide_int_bench PRIVATE psp_core Boost::headers)
endif()
