"""Queries: the batch equals the per-line answers, and both equal an exact
ray shooting written here with Fractions (brute_force.py)."""
import random
from fractions import Fraction

import numpy as np
import pytest

import psp
from brute_force import first_hit


def random_lines(polygons, window, count, seed):
    """Float lines from below the window through it: half aimed at a random
    point of a random polygon, half at a random point of the scene's box;
    every tenth reversed (downwards) and every tenth moved off the window."""
    rng = random.Random(seed)
    x0, y0, x1, y1, z = (float(c) for c in (window.x0, window.y0, window.x1, window.y1, window.z))
    out = []
    for i in range(count):
        w = (rng.uniform(x0, x1), rng.uniform(y0, y1), z)
        if i % 2:
            a, b, c = (rng.random() for _ in range(3))
            poly = rng.choice(polygons)
            q = tuple(float(sum(wt * v[j] for wt, v in zip((a, b, c), poly)) / (a + b + c)) for j in range(3))
        else:
            q = (rng.uniform(-8, 72), rng.uniform(-8, 72), rng.uniform(0, 64))
        s = rng.uniform(0.1, 2.0)
        p = tuple(wc - s * (qc - wc) for wc, qc in zip(w, q))
        if i % 10 == 7:
            p, q = q, p  # downwards: not through the window
        elif i % 10 == 9:
            p = (p[0] + 200, p[1], p[2])  # misses the window
        out.append((p, q))
    return np.array(out, dtype=np.float64)


@pytest.fixture(scope="module")
def lines(random3, window3):
    return random_lines(random3.polygons, window3, 400, seed=11)


def test_batch_equals_queries_equals_brute_force(vtree, random3, window3, lines):
    batch = vtree.visible(lines)
    assert batch.dtype == np.int64 and batch.shape == (len(lines),)
    single = [vtree.query(p, q).visible for p, q in lines]
    brute = [first_hit(random3.polygons, window3, p, q) for p, q in lines]
    assert [None if v < 0 else int(v) for v in batch] == single == brute
    # The comparison means something: lines see each polygon, and some see nothing.
    assert set(batch.tolist()) == {-1, 0, 1, 2}


def test_batch_shapes_and_types_agree(vtree, lines):
    expected = vtree.visible(lines)
    assert (vtree.visible(lines.reshape(-1, 6)) == expected).all()
    as_fractions = [[[Fraction(c) for c in pt] for pt in line] for line in lines[:40]]
    assert (vtree.visible(as_fractions) == expected[:40]).all()
    assert (vtree.visible(np.array(as_fractions, dtype=object)) == expected[:40]).all()
    assert vtree.visible(np.zeros((0, 2, 3))).shape == (0,)
    with pytest.raises(ValueError, match=r"shape \(N, 2, 3\) or \(N, 6\)"):
        vtree.visible(np.zeros((3, 5)))
    with pytest.raises(ValueError, match=r"lines\[1\]: .*coincide"):
        vtree.visible(np.array([[[0, 0, -20], [1, 1, 1]], [[1, 1, 1], [1, 1, 1]]], dtype=float))
    with pytest.raises(ValueError, match="not a finite number"):
        vtree.visible(np.array([[[0, 0, np.nan], [1, 1, 1]]]))


def test_v_leaves_claim_what_the_lines_see(vtree, lines):
    located = 0
    for p, q in lines:
        r = vtree.query(p, q)
        if r.leaf is not None and not r.on_boundary:
            located += 1
            assert r.leaf_visible == (-1 if r.visible is None else r.visible)
    assert located > 300


def test_one_query(vtree, random3, window3):
    # From below the window through polygon 1's centroid (36, 55, 8), and on.
    r_p, r_q = (36, 40, -16), (36, 70, 32)
    r = vtree.query(r_p, r_q)
    assert r.in_tree and r.through_window and r.leaf is not None and r.path
    assert all(isinstance(h, psp.Hit) and type(h.t) is Fraction and h.direction in (1, -1) for h in r.stabbed)
    ts = {h.polygon: h.t for h in r.stabbed}
    assert 1 in ts and r.visible == min(ts, key=ts.get) == first_hit(random3.polygons, window3, r_p, r_q)
    # Reversed, it is outside the window: no leaf, nothing visible, but it still stabs polygon 1.
    out = vtree.query(r_q, r_p)
    assert out.leaf is None and not out.in_tree and out.visible is None
    assert [h.polygon for h in out.stabbed] == sorted(ts) and all(h.direction == -d for h, d in
                                                              zip(out.stabbed, [x.direction for x in r.stabbed]))
    with pytest.raises(ValueError, match="coincide"):
        vtree.query((1, 1, 1), (1, 1, 1))


# Four tilted triangles stacked over the window (disjoint: their z ranges
# differ), offset so that each is seen from somewhere: most lines cross
# several, so the first hit is a real choice.
STACK = [
    [(0, 0, 10), (40, 0, 12), (0, 40, 11)],
    [(64, 0, 20), (64, 40, 22), (24, 0, 21)],
    [(-10, -10, 30), (80, -10, 33), (-10, 80, 31)],
    [(64, 64, 5), (20, 64, 6), (64, 20, 7)],
]


@pytest.mark.parametrize("trim", ["v", "cgv", "cg"])
def test_first_hits_among_stacked_polygons(trim):
    scene = psp.scene_from_polygons(STACK)
    window = psp.Window("0,0,64,64,-16")
    tree = psp.build(scene, window, trim=trim)
    lines = random_lines(scene.polygons, window, 300, seed=5)
    batch = tree.visible(lines)
    brute = [first_hit(scene.polygons, window, p, q) for p, q in lines]
    assert [None if v < 0 else int(v) for v in batch] == brute
    assert set(batch.tolist()) == {-1, 0, 1, 2, 3}
    crossing_several = sum(len(tree.query(p, q).stabbed) >= 2 for p, q in lines)
    assert crossing_several > 50
