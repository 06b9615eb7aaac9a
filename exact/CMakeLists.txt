# The exact library, in two parts:
#  psp_core  numbers, Plücker primitives, scenes and windows: all that the
#            independent checker (checker/) may share with the solver;
#  psp_exact everything else (LP, double description, trees, trims, ...).
# CGAL is confined to few translation units (it is heavy to compile):
# lp_cgal.cpp and disjoint_cgal.cpp.
add_library(psp_core
  numbers.cpp
  plucker.cpp
  scene.cpp
  window.cpp
  atomic_file.cpp
  json_read.cpp
)
target_include_directories(psp_core PUBLIC ${PROJECT_SOURCE_DIR} ${GMP_INCLUDE_DIR})
target_link_libraries(psp_core PUBLIC ${GMPXX_LIBRARY} ${GMP_LIBRARY})

add_library(psp_exact
  tree.cpp
  builder.cpp
  lp_cut.cpp
  lp_cgal.cpp
  random_scene.cpp
  disjoint_cgal.cpp
  ray_engine.cpp
  leaf_analysis.cpp
  gram.cpp
  trim.cpp
  pipeline.cpp
  experiment.cpp
  tree_io.cpp
  certify.cpp
  query.cpp
  simplex.cpp
  audit.cpp
  skeleton_lemma.cpp
  visibility.cpp
  theorems.cpp
)
target_link_libraries(psp_exact PUBLIC psp_core psp_checker)
find_package(CGAL REQUIRED)
target_link_libraries(psp_exact PRIVATE CGAL::CGAL)
