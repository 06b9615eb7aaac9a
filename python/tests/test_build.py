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


def longest_pause(call):
    """Runs call() in a thread; returns (its duration, the longest pause of
    this thread meanwhile). Holding the GIL would pause us for the whole call."""
    ticks, result = [], []
    t = threading.Thread(target=lambda: result.append(call()))
    start = time.perf_counter()
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    end = time.perf_counter()
    ticks = [start] + ticks + [end]
    return end - start, max(b - a for a, b in zip(ticks, ticks[1:])), result[0]


def test_build_and_check_release_the_gil():
    scene = grid_scene(8)
    seconds, pause, tree = longest_pause(lambda: psp.build(scene, trim="cg", certify=True))
    assert seconds > 0.2, "the build is too quick to tell"
    assert pause < seconds / 2
    seconds, pause, verdict = longest_pause(lambda: psp.check(tree))
    assert verdict.verified and seconds > 0.2
    assert pause < seconds / 2


def test_version():
    assert psp.__version__ == psp._psp.version() and psp.__version__.count(".") == 2
    if HAVE_CLI:
        out = subprocess.run([CLI, "--version"], capture_output=True, text=True).stdout
        if out:  # `psp --version` is not in every build of the command line yet
            assert psp.__version__ in out
