# psp::core: what the independent checker may share with the solver.
add_library(psp_core
  numbers.cpp plucker.cpp scene.cpp window.cpp random_scene.cpp triangle_contact.cpp
  atomic_file.cpp json_read.cpp trims.cpp cpus.cpp
  # Mesh input (issue 12): readers, face test, triangulation, objects, edges.
  text_input.cpp face_check.cpp mesh.cpp mesh_off.cpp mesh_obj.cpp ply_header.cpp mesh_ply.cpp
  triangulate.cpp vertex_ids.cpp mesh_objects.cpp mesh_scene.cpp mesh_edges.cpp
  # Query scenes (issue 12): the query comments, city, terrain, apertures.
  query_hints.cpp query_scenes.cpp city_scene.cpp terrain_scene.cpp aperture_scenes.cpp source.cpp
  # The tree's header: a window or a source polygon (issue 12).
  header_line.cpp)
add_library(psp::core ALIAS psp_core)
target_include_directories(psp_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include/psp> ${GMP_INCLUDE_DIR})
# A usage requirement, not a build detail: fused multiply-add breaks the
# error bounds of the floating-point filters in the headers (STYLE.md).
target_compile_options(psp_core PUBLIC -ffp-contract=off)
target_compile_features(psp_core PUBLIC cxx_std_17)
target_link_libraries(psp_core PUBLIC ${GMPXX_LIBRARY} ${GMP_LIBRARY})
