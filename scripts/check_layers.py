#!/usr/bin/env python3
"""The layering rule of the library (docs/layout.md), checked on the includes.

  exact/core < exact/polyhedra < exact/tree < exact/certify < exact/query < exact/tools

A file of a layer includes only its own layer and those below it; the
independent checker (checker/) includes only exact/core and itself; no layer
of exact/ below tools includes the checker. Everything else (cli/, fuzz/,
bench/, tests/, python/, the public header psp/psp.hpp) sits above tools.

Usage: check_layers.py [ROOT]   exits 1 and names each offending line.
"""
import pathlib
import re
import sys

LAYERS = ["core", "polyhedra", "tree", "certify", "query", "tools"]
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]((?:exact|checker)/[^">]+)[">]')
SOURCES = (".hpp", ".cpp", ".cc", ".h", ".in")


def layer_of(path):
    """(kind, rank) of a repository-relative path or include target."""
    parts = pathlib.PurePosixPath(path).parts
    if parts[0] == "exact" and len(parts) > 2 and parts[1] in LAYERS:
        return "exact", LAYERS.index(parts[1])
    if parts[0] == "checker":
        return "checker", None
    return None, None


def violation(src, target):
    kind, rank = layer_of(src)
    tkind, trank = layer_of(target)
    if kind == "exact":
        if tkind == "exact" and trank > rank:
            return f"layer {LAYERS[rank]} includes the higher layer {LAYERS[trank]}"
        if tkind == "checker" and LAYERS[rank] != "tools":
            return f"layer {LAYERS[rank]} includes the checker (only tools may)"
        if tkind is None:
            return "includes a file outside the layers"
    if kind == "checker":
        if tkind == "exact" and LAYERS[trank] != "core":
            return f"the checker includes the solver's layer {LAYERS[trank]} (only core is shared)"
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    bad = 0
    files = 0
    for top in ("exact", "checker"):
        for f in sorted((root / top).rglob("*")):
            if f.suffix not in SOURCES or not f.is_file():
                continue
            rel = f.relative_to(root).as_posix()
            if top == "exact" and layer_of(rel)[0] is None:
                print(f"{rel}: a source of exact/ outside the layer folders {LAYERS}")
                bad += 1
                continue
            files += 1
            for n, line in enumerate(f.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(line)
                if m and (why := violation(rel, m.group(1))):
                    print(f"{rel}:{n}: {why}: {m.group(1)}")
                    bad += 1
    # The checker's target links core alone (its CMake says so), and the
    # system's threads (its facts checked on several threads: fact_pool.cpp).
    cmake = (root / "checker" / "CMakeLists.txt").read_text(encoding="utf-8")
    for m in re.finditer(r"target_link_libraries\(psp_checker\s+([^)]*)\)", cmake):
        libs = [w for w in m.group(1).split() if w not in ("PUBLIC", "PRIVATE", "INTERFACE")]
        if any(l not in ("psp_core", "psp::core", "Threads::Threads") for l in libs):
            print(f"checker/CMakeLists.txt: psp_checker links {libs}; only psp_core (and Threads::Threads) is allowed")
            bad += 1
    print(f"check_layers: {files} files, {bad} violation(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
