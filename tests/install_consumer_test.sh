#!/usr/bin/env bash
# The installed package as a consumer sees it (issue 11):
#  1. `cmake --install` writes the contract's files;
#  2. docs/api.md's first ```cpp block, built against the INSTALLED package
#     with find_package(psp CONFIG), runs from the repository root and verifies;
#  3. the same program built with pkg-config alone;
#  4. the consumer's compile line carries -ffp-contract=off (a usage requirement);
#  5. as add_subdirectory, psp leaves the parent's CMAKE_BUILD_TYPE alone;
#  6. when the build has the Python module, docs/python.md's first ```python
#     block runs from the repository root against the INSTALLED package and
#     verifies;
#  7. CGAL, cddlib and PPL are optional (cross-checks only).
# usage: install_consumer_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1; build=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "install_consumer_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
for f in lib/cmake/psp/pspConfig.cmake lib/cmake/psp/pspConfigVersion.cmake lib/cmake/psp/pspTargets.cmake \
         lib/pkgconfig/psp.pc include/psp/psp.hpp include/psp/exact/core/version.hpp \
         include/psp/exact/tree/tree.hpp include/psp/checker/checker.hpp bin/psp bin/psp-check; do
  [ -e "$tmp/prefix/$f" ] || fail "cmake --install did not write $f"
done
[ "$("$tmp/prefix/bin/psp" --version 2>/dev/null || true)" != "" ] || echo "note: psp --version not available yet"

mkdir -p "$tmp/consumer"
awk '/^```cpp$/{on=1; next} /^```$/{if(on){exit}} on' "$src/docs/api.md" >"$tmp/consumer/main.cpp"
[ -s "$tmp/consumer/main.cpp" ] || fail "docs/api.md has no \`\`\`cpp block"
cat >"$tmp/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(consumer CXX)
find_package(psp CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE psp::psp)
CMAKE
cmake -S "$tmp/consumer" -B "$tmp/consumer/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
cmake --build "$tmp/consumer/build" -j2 >/dev/null || fail "the consumer does not build against the installed package"
grep -q -- "-ffp-contract=off" "$tmp/consumer/build/compile_commands.json" ||
  fail "psp::psp does not carry -ffp-contract=off to its consumers"
out=$(cd "$src" && "$tmp/consumer/build/consumer") || fail "the consumer failed: $out"
echo "$out"
grep -q "^VERIFIED" <<<"$out" || fail "the consumer's tree was not VERIFIED"

# pkg-config alone (no CMake).
PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" pkg-config --exists psp || fail "pkg-config does not find psp"
# shellcheck disable=SC2046
c++ -O1 -o "$tmp/consumer/by_pkgconfig" "$tmp/consumer/main.cpp" \
  $(PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" pkg-config --cflags --libs psp) || fail "pkg-config build failed"
(cd "$src" && "$tmp/consumer/by_pkgconfig") | grep -q "^VERIFIED" || fail "the pkg-config consumer did not verify"

# The Python package, installed (docs/python.md), when the build has it.
if grep -q '^PSP_WITH_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
  site="$tmp/prefix/lib/python3/dist-packages"
  [ -f "$site/psp/__init__.py" ] && ls "$site"/psp/_psp*.so >/dev/null 2>&1 ||
    fail "cmake --install did not write the Python package into $site/psp"
  python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
  awk '/^```python$/{on=1; next} /^```$/{if(on){exit}} on' "$src/docs/python.md" >"$tmp/docs_python.py"
  [ -s "$tmp/docs_python.py" ] || fail "docs/python.md has no \`\`\`python block"
  # From the repository root, with nothing of the build tree on the path.
  out=$(cd "$src" && env -u PYTHONPATH PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 \
        "${python:-/usr/bin/python3}" "$tmp/docs_python.py" 2>&1) || fail "docs/python.md's script failed: $out"
  echo "$out"
  grep -q "^VERIFIED" <<<"$out" || fail "docs/python.md's script did not print VERIFIED"
  grep -q "psp $(sed -n 's/^CMAKE_PROJECT_VERSION:[A-Z]*=//p' "$build/CMakeCache.txt")" <<<"$out" ||
    fail "docs/python.md's script did not import the installed package's version"
else
  echo "note: the build has no Python module (PSP_WITH_PYTHON off): docs/python.md not run"
fi

# As a sub-project: configure only; the parent's cache keeps its (empty) build type.
mkdir -p "$tmp/parent"
cat >"$tmp/parent/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.16)
project(parent CXX)
set(PSP_BUILD_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory("$src" psp)
CMAKE
cmake -S "$tmp/parent" -B "$tmp/parent/build" >"$tmp/parent.log" 2>&1 || { cat "$tmp/parent.log"; fail "psp does not configure as a sub-project"; }
bt=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$tmp/parent/build/CMakeCache.txt")
[ -z "$bt" ] || fail "as a sub-project psp set the parent's CMAKE_BUILD_TYPE to '$bt'"

# Without CGAL, cddlib and PPL (only cross-checks): configures with CGAL made
# unfindable, and the layers up to the LP build.
cmake -S "$src" -B "$tmp/nocgal" -DPSP_WITH_CGAL=OFF -DPSP_WITH_CDD=OFF -DPSP_WITH_PPL=OFF \
  -DPSP_BUILD_TESTS=OFF -DCGAL_DIR=/nonexistent >"$tmp/nocgal.log" 2>&1 ||
  { cat "$tmp/nocgal.log"; fail "psp does not configure without CGAL"; }
cmake --build "$tmp/nocgal" -j2 --target psp_polyhedra >"$tmp/nocgal.log" 2>&1 ||
  { tail -20 "$tmp/nocgal.log"; fail "psp::polyhedra does not build without CGAL"; }
echo "install_consumer_test: ok"
