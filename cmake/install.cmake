# `cmake --install build --prefix P` (docs/install.md):
#   P/include/psp/...                 psp.hpp and the layers' headers
#   P/lib/libpsp*.a                   the layers and the checker
#   P/lib/cmake/psp/pspConfig.cmake   find_package(psp CONFIG): psp::psp, psp::checker
#   P/lib/pkgconfig/psp.pc            pkg-config --cflags --libs psp
#   P/bin/psp, P/bin/psp-check        the command line and the checker alone
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PSP_INSTALL_TARGETS psp_core psp_polyhedra psp_tree psp_certify psp_query psp_tools psp_checker psp_api)
foreach(t psp_core psp_polyhedra psp_tree psp_certify psp_query psp_tools psp_checker)
  string(REPLACE "psp_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${PSP_INSTALL_TARGETS} EXPORT pspTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS psp psp-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Headers keep their folders, so that the layers' own includes
# ("exact/core/scene.hpp") resolve against P/include/psp.
install(DIRECTORY exact checker DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psp
  FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/exact/core/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psp/exact/core)
install(FILES api/psp/psp.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/psp)

set(PSP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/psp)
install(EXPORT pspTargets NAMESPACE psp:: DESTINATION ${PSP_CMAKE_DIR})
configure_package_config_file(cmake/pspConfig.cmake.in ${PROJECT_BINARY_DIR}/pspConfig.cmake
  INSTALL_DESTINATION ${PSP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pspConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pspConfig.cmake ${PROJECT_BINARY_DIR}/pspConfigVersion.cmake
  DESTINATION ${PSP_CMAKE_DIR})

configure_file(cmake/psp.pc.in ${PROJECT_BINARY_DIR}/psp.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/psp.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
