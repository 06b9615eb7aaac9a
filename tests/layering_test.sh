#!/usr/bin/env bash
# The layering rule (scripts/check_layers.py): the repository passes it, and
# a tree with one violation of each kind fails it, naming each one.
set -euo pipefail
root=$1
python3 "$root/scripts/check_layers.py" "$root"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp"/exact/{core,tree,tools} "$tmp/checker"
printf 'target_link_libraries(psp_checker PUBLIC psp_core)\n' >"$tmp/checker/CMakeLists.txt"
printf '#include "exact/tree/tree.hpp"\n' >"$tmp/exact/core/a.hpp"          # up a layer
printf '#include "checker/checker.hpp"\n' >"$tmp/exact/tree/b.cpp"          # checker below tools
printf '#include "exact/tree/tree.hpp"\n' >"$tmp/checker/c.cpp"             # checker on the solver
printf '#include "checker/checker.hpp"\n#include "exact/core/scene.hpp"\n' >"$tmp/exact/tools/ok.cpp"
printf '#include "exact/core/scene.hpp"\n' >"$tmp/checker/ok.cpp"
printf 'int x;\n' >"$tmp/exact/stray.cpp"                                   # outside the layers
if out=$(python3 "$root/scripts/check_layers.py" "$tmp"); then
  echo "layering_test: violations were not detected"; exit 1
fi
echo "$out"
for want in "exact/core/a.hpp:1" "exact/tree/b.cpp:1" "checker/c.cpp:1" "exact/stray.cpp" "4 violation(s)"; do
  grep -qF "$want" <<<"$out" || { echo "layering_test: missing report $want"; exit 1; }
done
echo "layering_test: ok"
