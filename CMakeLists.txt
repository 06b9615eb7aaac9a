cmake_minimum_required(VERSION 3.16)
project(psp VERSION 0.11.0 DESCRIPTION "Exact, certified Plücker-space partition trees" LANGUAGES CXX)

# Release by default: the exact build is slow enough without -O0. Only when
# this is the top project: as a sub-project we never touch the parent's cache.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings on; fused multiply-add off because it breaks the error bounds of
# the floating-point filters (geogram's warning, see STYLE.md).
# -ffp-contract=off is also a usage requirement of psp::core, for consumers.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O2)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the Python module links the static layers
# The facet sets count bits in the double description's inner loop.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mpopcnt PSP_HAVE_POPCNT)
if(PSP_HAVE_POPCNT AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-mpopcnt)
endif()

option(PSP_WITH_CGAL "Build CGAL's exact LP as a second opinion on our simplex (--lp cgal)" ON)
option(PSP_WITH_CDD "Build the cddlib cross-check of the double description" ON)
option(PSP_WITH_PPL "Build the PPL cross-check of the double description" ON)
option(PSP_BUILD_TESTS "Build the Catch2 tests" ON)
option(PSP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

# The Python module (python/): on by default when pybind11 and a Python with
# its headers are found. Debian's /usr/bin/python3 first: a pyenv or venv
# python3 earlier on PATH usually lacks pybind11, numpy and pytest.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the psp module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(PSP_PYTHON_DEFAULT ON)
else()
  set(PSP_PYTHON_DEFAULT OFF)
endif()
option(PSP_WITH_PYTHON "Build the Python module psp (pybind11)" ${PSP_PYTHON_DEFAULT})
if(PSP_WITH_PYTHON AND NOT PSP_PYTHON_DEFAULT)
  message(FATAL_ERROR "PSP_WITH_PYTHON needs Python 3 with its headers and pybind11's CMake config "
                      "(Debian: apt-get install python3-dev pybind11-dev), or -DPSP_WITH_PYTHON=OFF")
elseif(PSP_WITH_PYTHON)
  message(STATUS "psp: the Python module is on (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
elseif(PSP_PYTHON_DEFAULT)
  message(STATUS "psp: the Python module is off (PSP_WITH_PYTHON=OFF)")
else()
  message(STATUS "psp: the Python module is off: no Python 3 headers or no pybind11 "
                 "(Debian: apt-get install python3-dev pybind11-dev)")
endif()

# The libFuzzer targets: coverage and sanitizers come from outside, in
# CMAKE_CXX_FLAGS (OSS-Fuzz's and ClusterFuzzLite's $CXXFLAGS: ASan, UBSan or
# MSan, -fsanitize=fuzzer-no-link), and only the targets link the engine
# ($LIB_FUZZING_ENGINE). fuzz/build.sh sets both.
set(PSP_FUZZING_ENGINE "-fsanitize=fuzzer" CACHE STRING "The fuzzing engine's link flags ($LIB_FUZZING_ENGINE)")

find_package(PkgConfig QUIET)
find_path(GMP_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)

# CGAL: the library's optional LP second opinion; the tests' exact 3-D oracle.
if(PSP_BUILD_TESTS AND NOT PSP_WITH_CGAL)
  message(FATAL_ERROR "the tests compare with CGAL's LP: use PSP_WITH_CGAL=ON, or PSP_BUILD_TESTS=OFF")
endif()
if(PSP_WITH_CGAL)
  find_package(CGAL REQUIRED)
endif()

# The version, for `psp --version`, the JSON outputs and the file headers.
configure_file(exact/core/version.hpp.in ${PROJECT_BINARY_DIR}/generated/exact/core/version.hpp @ONLY)

# The layers (exact/CMakeLists.txt), the checker on core alone, then the
# tools layer, the only part of the library that may use the checker.
add_subdirectory(exact)
add_subdirectory(checker)
add_subdirectory(exact/tools)
add_subdirectory(api)
if(PSP_WITH_CDD)
  add_subdirectory(reference)  # cddlib cross-checks for tests and benchmark
endif()
add_subdirectory(fuzz)
add_subdirectory(cli)
add_subdirectory(bench)

include(cmake/install.cmake)

if(PSP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After the tests: python/ registers its pytest run with them.
if(PSP_WITH_PYTHON)
  add_subdirectory(python)
endif()
