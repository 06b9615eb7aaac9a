# The exact library, one target per layer; each layer links only the layers
# below it (scripts/check_layers.py checks the includes say the same):
#
#   psp::core       numbers, Plücker primitives, scenes, windows, random scenes
#   psp::polyhedra  double description, LP, Gram matrices, emptiness
#   psp::tree       builder, engines, trims, visibility, queries, tree files
#   psp::certify    certificates of every decision of a build
#   psp::query      from-region visibility: visible, shaft culling, PVS (SPEC §8)
#   psp::tools      pipeline, experiment, audit, theorems, pictures (these may use the
#                   independent checker, psp::checker, which sits on core alone)
#
# CGAL is confined to two translation units (it is heavy to compile):
# polyhedra/lp_cgal.cpp (the LP second opinion) and core/disjoint_cgal.cpp.
add_subdirectory(core)
add_subdirectory(polyhedra)
add_subdirectory(tree)
add_subdirectory(certify)
add_subdirectory(query)
