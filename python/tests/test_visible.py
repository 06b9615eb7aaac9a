"""psp.visible: witnesses are exact segments that brute-force ray shooting
with Fractions confirms; a face behind a wall is HIDDEN, the wall VISIBLE."""
from fractions import Fraction

import pytest

import psp
from brute_force import first_hit
from conftest import ROOT


def test_every_witness_is_confirmed_by_exact_ray_shooting(random3, window3):
    for face in range(len(random3)):
        a = psp.visible(random3, face, window3)
        assert a.answer == ("VISIBLE" if a.visible else "HIDDEN")
        if not a.visible:
            assert a.witness is None
            continue
        p, q = a.witness
        assert all(isinstance(c, Fraction) for c in p + q)
        assert p[2] == window3.z and window3.x0 < p[0] < window3.x1 and window3.y0 < p[1] < window3.y1
        assert first_hit(random3.polygons, window3, p, q) == face == a.witness_face
        assert a.stats["cells"] >= 1


def test_a_wall_hides_what_is_behind_it():
    scene = psp.load_scene(ROOT / "tests" / "data" / "hidden_square.off")
    w = psp.Window("0,0,10,10,0")
    hidden = psp.visible(scene, 1, w)
    assert not hidden.visible and hidden.witness is None and hidden.stats["blocked"] >= 1
    assert psp.visible(scene, [0, 1], w).visible  # the object wall + square: the wall is seen
    assert psp.visible(scene, [1], w, early_exit=False).visible is False
    with pytest.raises(ValueError):
        psp.visible(scene, 7, w)
