# psp::tools: what the command line runs on top of the library: the build
# pipeline, the paper's experiment, audits of foreign trees and theorem
# checks, and the pictures (views, scene pictures, exports). The one layer of
# exact/ that may use the independent checker.
add_library(psp_tools pipeline.cpp experiment.cpp audit.cpp theorems.cpp skeleton_lemma.cpp
  ray_shoot.cpp tree_file.cpp
  # pictures/: what the library computes, drawn (docs/render.md)
  pictures/image_io.cpp pictures/palette.cpp pictures/canvas.cpp pictures/render.cpp
  pictures/scene_picture.cpp pictures/export.cpp)
add_library(psp::tools ALIAS psp_tools)
# zlib deflates the PNG pictures (no libpng: image_io.cpp writes the chunks).
find_package(ZLIB REQUIRED)
target_link_libraries(psp_tools PUBLIC psp_query psp_certify psp_checker)
target_link_libraries(psp_tools PRIVATE ZLIB::ZLIB)
