# psp::tree: the PSP tree, its builder and engines, trims, the visibility
# map, queries and the tree file format.
add_library(psp_tree tree.cpp builder.cpp subtree_pool.cpp ray_engine.cpp lp_engine.cpp leaf_analysis.cpp trim.cpp
  visibility.cpp query.cpp tree_io.cpp)
add_library(psp::tree ALIAS psp_tree)
find_package(Threads REQUIRED)  # the parallel build's task pool
target_link_libraries(psp_tree PUBLIC psp_polyhedra Threads::Threads)
