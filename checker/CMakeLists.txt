# The independent checker: it links psp_core (numbers, Plücker primitives,
# the scene parser) and nothing of the solver.
add_library(psp_checker checker.cpp fact_pool.cpp cone_check.cpp header.cpp linalg.cpp extreme_rays.cpp report.cpp rules.cpp separation.cpp structure.cpp)
# psp check --visible DIR: from-region answers (issue 12).
target_sources(psp_checker PRIVATE visible_check.cpp visible_geometry.cpp visible_leaves.cpp segment_filter.cpp)
# psp check --pvs DIR: a certified PVS, object by object.
target_sources(psp_checker PRIVATE pvs_check.cpp)
# ... and of view cells: DIR/cells/C/cell.pspcell and each face's files.
target_sources(psp_checker PRIVATE pvs_cells_check.cpp cell_file.cpp)
find_package(Threads REQUIRED)  # the facts' arithmetic on several threads (fact_pool.cpp)
target_link_libraries(psp_checker PUBLIC psp_core Threads::Threads)
add_executable(psp-check main.cpp)
target_link_libraries(psp-check PRIVATE psp_checker)
