# psp::query: from-region visibility (SPEC §8, issue 12) -- is a target
# visible from a source polygon, with a witness (visible), shaft culling
# (shaft), the potentially visible set of a source or a view cell (pvs).
find_package(Threads REQUIRED)
add_library(psp_query visible.cpp shaft.cpp pvs.cpp back_faces.cpp scene_geometry.cpp)
target_sources(psp_query PRIVATE visible_record.cpp visible_files.cpp pvs_cell_files.cpp pvs_certify.cpp)  # --certify (issue 12)
add_library(psp::query ALIAS psp_query)
target_link_libraries(psp_query PUBLIC psp_certify Threads::Threads)
