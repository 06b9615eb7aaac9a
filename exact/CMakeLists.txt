# The exact library. CGAL is confined to few translation units (it is heavy
# to compile): lp_cgal.cpp and disjoint_cgal.cpp.
add_library(psp_exact
  numbers.cpp
  plucker.cpp
  scene.cpp
  window.cpp
  tree.cpp
  builder.cpp
  lp_cut.cpp
  lp_cgal.cpp
  random_scene.cpp
  disjoint_cgal.cpp
  atomic_file.cpp
  json_read.cpp
  ray_engine.cpp
  leaf_analysis.cpp
  gram.cpp
  trim.cpp
  pipeline.cpp
  experiment.cpp
)
target_include_directories(psp_exact PUBLIC ${PROJECT_SOURCE_DIR} ${GMP_INCLUDE_DIR})
target_link_libraries(psp_exact PUBLIC ${GMPXX_LIBRARY} ${GMP_LIBRARY})
find_package(CGAL REQUIRED)
target_link_libraries(psp_exact PRIVATE CGAL::CGAL)
