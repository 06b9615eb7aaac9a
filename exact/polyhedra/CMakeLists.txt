# psp::polyhedra: cones in Plücker space (double description), LP cut tests,
# Gram matrices and the emptiness test. CGAL's exact LP is an optional
# second opinion on our simplex (PSP_WITH_CGAL, the only CGAL use of the
# library).
add_library(psp_polyhedra gram.cpp simplex.cpp lp_cut.cpp)
add_library(psp::polyhedra ALIAS psp_polyhedra)
target_link_libraries(psp_polyhedra PUBLIC psp_core)
if(PSP_WITH_CGAL)
  target_sources(psp_polyhedra PRIVATE lp_cgal.cpp)
  target_link_libraries(psp_polyhedra PRIVATE CGAL::CGAL)
else()
  target_sources(psp_polyhedra PRIVATE lp_cgal_missing.cpp)
endif()
