"""psp.build: its statistics against `psp build --json` (or the shared
vectors' expectations), options, limits, the GIL, the version."""
import json
import os
import pathlib
import subprocess
import threading
import time

import pytest

import psp
from conftest import RANDOM3_WINDOW, VECTORS

EXPECTED = json.loads((VECTORS / "expected.json").read_text())
CLI = os.environ.get("PSP_CLI") or str(pathlib.Path(__file__).resolve().parents[2] / "build" / "cli" / "psp")
HAVE_CLI = os.access(CLI, os.X_OK)
KEYS = ("leaves", "nodes", "height", "transparent_leaves")


@pytest.mark.parametrize("name", ["one_above", "mesh2", "tetra", "random3"])
@pytest.mark.parametrize("trim", ["none", "C", "G", "CG"])
def test_stats_match_the_shared_vectors(name, trim):
    v = EXPECTED[name]
    w = v["window"]
    scene = psp.load_scene(VECTORS / v["file"])
    tree = psp.build(scene, psp.Window(w["x0"], w["y0"], w["x1"], w["y1"], w["z"]), trim=trim)
    want = v["untrimmed" if trim == "none" else trim]
    assert {k: tree.stats[k] for k in want} == want
    assert tree.trim == trim


@pytest.mark.skipif(not HAVE_CLI, reason="no build/cli/psp (set PSP_CLI)")
@pytest.mark.parametrize("trim", ["none", "c", "g", "cg", "v", "cgv"])
def test_stats_match_the_command_line(random3, window3, trim):
    out = subprocess.run([CLI, "build", str(VECTORS / "random3.off"), "--window", RANDOM3_WINDOW,
                          "--trim", trim, "--json", "--quiet"], check=True, capture_output=True, text=True)
    cli = json.loads(out.stdout)
    tree = psp.build(random3, window3, trim=trim)
    assert {k: tree.stats[k] for k in KEYS} == {k: cli[k] for k in KEYS}


def test_options(random3, window3):
    exact = psp.build(random3, window3, trim="cg", arithmetic="exact")
    assert exact.stats == psp.build(random3, RANDOM3_WINDOW, trim="cg").stats
    assert exact.certificate == "" and exact.seconds > 0 and exact.window == window3
    assert psp.build(random3).window == psp.default_window(random3)
    with pytest.raises(ValueError, match="unknown trim"):
        psp.build(random3, trim="q")
    with pytest.raises(ValueError, match="certificate needs exact"):
        psp.build(random3, arithmetic="double", certify=True)
    with pytest.raises(psp.BuildLimitExceeded, match="more than the limit of 5"):
        psp.build(random3, window3, trim="none", max_nodes=5)


def grid_scene(n):
    """n disjoint triangles, one per cell of a 3-wide grid, at rising heights."""
    polys = []
    for k in range(n):
        x, y, z = 20 * (k % 3), 20 * (k // 3), 10 + 7 * k
        polys.append([(x + 1, y + 2, z), (x + 17, y + 5, z + 3 * (k % 4)), (x + 6, y + 16, z + 11 - k)])
    return psp.scene_from_polygons(polys)


def ran_alongside(call):
    """Runs call() in a worker thread while this thread does Python work, and
    returns (seconds inside the call, the span of time this thread ran while
    the worker was inside it, the call's result). Were the GIL held for the
    whole call, this thread could run only at its edges (one switch interval,
    5 ms), never across it."""
    state, stamps, result = {"in": False}, [], []

    def work():
        state["t0"] = time.perf_counter()
        state["in"] = True
        result.append(call())
        state["in"] = False
        state["t1"] = time.perf_counter()

    worker = threading.Thread(target=work)
    worker.start()
    while worker.is_alive():
        if state["in"]:
            stamps.append(time.perf_counter())
        sum(range(200))
    worker.join()
    span = stamps[-1] - stamps[0] if stamps else 0.0
    return state["t1"] - state["t0"], span, result[0]


def test_build_and_check_release_the_gil():
    scene = grid_scene(8)
    seconds, span, tree = ran_alongside(lambda: psp.build(scene, trim="cg", certify=True))
    if seconds < 0.2:
        pytest.skip("the build is too quick here to tell")
    assert span > seconds / 2, "Python could not run while psp.build worked: it holds the GIL"
    seconds, span, verdict = ran_alongside(lambda: psp.check(tree))
    assert verdict.verified
    if seconds >= 0.2:
        assert span > seconds / 2, "Python could not run while psp.check worked: it holds the GIL"


def test_version():
    assert psp.__version__ == psp._psp.version() and psp.__version__.count(".") == 2
    if HAVE_CLI:
        out = subprocess.run([CLI, "--version"], capture_output=True, text=True).stdout
        if out:  # `psp --version` is not in every build of the command line yet
            assert psp.__version__ in out
