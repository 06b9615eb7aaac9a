# The Python package `psp` (docs/python.md): the extension _psp plus
# psp/__init__.py, laid out in the build tree as build/python/psp/ so that
# PYTHONPATH=build/python imports it, and installed as
# P/lib/python3/dist-packages/psp. It binds the public API (psp::psp) only.
pybind11_add_module(_psp MODULE module.cpp errors.cpp convert.cpp arrays.cpp scene.cpp tree.cpp check.cpp render.cpp visible.cpp)
target_link_libraries(_psp PRIVATE psp::psp)
set_target_properties(_psp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/psp)
# Copied at configure time; CMake re-runs when the file changes.
configure_file(psp/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/psp/__init__.py COPYONLY)

set(PSP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the psp package, relative to the prefix")
install(TARGETS _psp LIBRARY DESTINATION ${PSP_PYTHON_INSTALL_DIR}/psp)
install(FILES psp/__init__.py DESTINATION ${PSP_PYTHON_INSTALL_DIR}/psp)

if(PSP_BUILD_TESTS)
  # pytest from the repository root (the tests read tests/data), against the
  # build tree's package; PSP_CLI lets the stats test compare with `psp build`.
  add_test(NAME python_module
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PSP_CLI=$<TARGET_FILE:psp>;PYTHONDONTWRITEBYTECODE=1")
endif()
