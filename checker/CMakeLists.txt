# The independent checker: it links psp_core (numbers, Plücker primitives,
# the scene parser) and nothing of the solver.
add_library(psp_checker checker.cpp cone_check.cpp linalg.cpp report.cpp rules.cpp separation.cpp structure.cpp)
target_link_libraries(psp_checker PUBLIC psp_core)
add_executable(psp-check main.cpp)
target_link_libraries(psp-check PRIVATE psp_checker)
