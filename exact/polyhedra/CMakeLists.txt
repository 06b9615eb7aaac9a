# psp::polyhedra: cones in Plücker space (double description), LP cut tests,
# Gram matrices and the emptiness test.
add_library(psp_polyhedra gram.cpp simplex.cpp lp_cut.cpp lp_cgal.cpp)
add_library(psp::polyhedra ALIAS psp_polyhedra)
target_link_libraries(psp_polyhedra PUBLIC psp_core)
target_link_libraries(psp_polyhedra PRIVATE CGAL::CGAL)
