# psp::psp, the public API (psp/psp.hpp): the one target a consumer links.
add_library(psp_api psp.cpp)
add_library(psp::psp ALIAS psp_api)
set_target_properties(psp_api PROPERTIES EXPORT_NAME psp OUTPUT_NAME psp)
target_include_directories(psp_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(psp_api PUBLIC psp_tools psp_checker)
