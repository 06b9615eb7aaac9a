# Cross-check adapters of our double description against cddlib (GMP
# rationals), shared by the tests and the benchmark. Optional: PSP_WITH_CDD.
# GMPRATIONAL changes cdd's types, so it is set only on the file that
# includes cdd's headers.
find_library(CDDGMP_LIBRARY cddgmp REQUIRED)
find_path(CDD_INCLUDE_DIR cdd.h PATH_SUFFIXES cdd cddlib REQUIRED)  # /usr/include/cdd
add_library(psp_reference_cdd STATIC reference_cdd.cpp reference_dd_compare.cpp)
set_source_files_properties(reference_cdd.cpp PROPERTIES COMPILE_DEFINITIONS GMPRATIONAL)
target_include_directories(psp_reference_cdd PRIVATE ${CDD_INCLUDE_DIR})
target_link_libraries(psp_reference_cdd PUBLIC psp_polyhedra ${CDDGMP_LIBRARY})
