"""psp.build(scene, source=...): a tree whose header is any convex source
polygon (issue 12): the window's corners give the window's tree, a tilted
triangle's tree is certified and checked, and agrees with psp.visible and
with `psp build --source`."""
import json
import os
import pathlib
import subprocess
from fractions import Fraction

import pytest

import psp
from conftest import RANDOM3_WINDOW, VECTORS

CLI = os.environ.get("PSP_CLI") or str(pathlib.Path(__file__).resolve().parents[2] / "build" / "cli" / "psp")
HAVE_CLI = os.access(CLI, os.X_OK)
KEYS = ("leaves", "nodes", "height", "transparent_leaves")
# A triangle under the scene [0, 64]^3 in the tilted plane
# 256 x + 128 y + 4096 z = -65536, facing up.
TRIANGLE = [(0, 0, -16), (64, 0, -20), (0, 64, "-18")]


def test_the_window_corners_are_the_window(random3, window3):
    w = window3
    corners = [(w.x0, w.y0, w.z), (w.x1, w.y0, w.z), (w.x1, w.y1, w.z), (w.x0, w.y1, w.z)]
    a = psp.build(random3, window3, trim="cg")
    b = psp.build(random3, source=corners, trim="cg")
    assert a.text() == b.text()
    assert b.window == window3
    assert b.source == [tuple(Fraction(c) for c in p) for p in corners]


def test_a_tilted_source(random3):
    tree = psp.build(random3, source=TRIANGLE, trim="cgv", certify=True)
    assert tree.window is None
    assert tree.source[2] == (0, 64, Fraction(-18))
    assert tree.text().startswith("PSPTREE 1.2\n")
    assert "\nsource 3 0,0,-16 64,0,-20 0,64,-18\n" in tree.text()
    assert tree.certificate.startswith("PSPCERT 1.1\n")
    assert psp.check(tree).verified
    # Every face the CGV tree sees from a non-empty leaf is VISIBLE from the source.
    seen = {n for n in range(len(random3.polygons))
            if psp.visible(random3, n, source=TRIANGLE).visible}
    q = tree.query((10, 10, Fraction(-65536 - 2560 - 1280, 4096)), (11, 12, 70))
    assert q.in_tree and q.through_window
    if q.leaf_visible is not None and q.leaf_visible >= 0:
        assert q.leaf_visible in seen


def test_source_and_window_are_exclusive(random3, window3):
    with pytest.raises(ValueError, match="not both"):
        psp.build(random3, window3, source=TRIANGLE)
    with pytest.raises(ValueError, match="not convex"):
        psp.build(random3, source=[(0, 0, 0), (4, 0, 0), (1, 1, 0), (0, 4, 0)])


@pytest.mark.skipif(not HAVE_CLI, reason="no build/cli/psp (set PSP_CLI)")
@pytest.mark.parametrize("trim", ["none", "cg", "cgv"])
def test_stats_match_the_command_line(random3, trim):
    text = ";".join(",".join(str(c) for c in p) for p in TRIANGLE)
    out = subprocess.run([CLI, "build", str(VECTORS / "random3.off"), "--source", text,
                          "--trim", trim, "--json", "--quiet"], check=True, capture_output=True, text=True)
    cli = json.loads(out.stdout)
    assert cli["window"] is None and cli["source"] == text
    tree = psp.build(random3, source=TRIANGLE, trim=trim)
    assert {k: tree.stats[k] for k in KEYS} == {k: cli[k] for k in KEYS}
