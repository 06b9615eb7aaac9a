"""Rationals cross the boundary exactly, in both directions."""
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import psp

TINY = Fraction(1, 3**40)
HUGE = Fraction(-(2**200) - 1, 7**90)


def test_fraction_round_trips_through_a_window():
    w = psp.Window(TINY, HUGE, 1, 2, Fraction(-1, 3))
    assert (w.x0, w.y0, w.x1, w.y1, w.z) == (TINY, HUGE, 1, 2, Fraction(-1, 3))
    assert all(type(c) is Fraction for c in (w.x0, w.y0, w.x1, w.y1, w.z))
    # And through the window's text form and parser.
    assert psp.Window(str(w)) == w


def test_fraction_round_trips_through_a_scene():
    tri = [(TINY, 0, 0), (1, HUGE, 0), (0, 1, Fraction(5, 3))]
    scene = psp.scene_from_polygons([tri])
    assert scene.polygons == [[tuple(Fraction(c) for c in v) for v in tri]]


def test_a_float_is_its_exact_binary_value():
    scene = psp.scene_from_arrays(np.array([[0.1, 0.0, 0.0], [1.0, 0.1, 0.0], [0.0, 1.0, 0.3]]), [[0, 1, 2]])
    v = scene.polygons[0]
    assert v[0][0] == Fraction(0.1) and v[0][0] != Fraction(1, 10)
    assert v[2][2] == Fraction(0.3)
    # The same through a window's constructor and float32 arrays (widened exactly).
    assert psp.Window(0.1, 0, 1, 1, 0).x0 == Fraction(0.1)
    s32 = psp.scene_from_arrays(np.array([[0.1, 0, 0], [1, 0.1, 0], [0, 1, 0.3]], dtype=np.float32), [[0, 1, 2]])
    assert s32.polygons[0][0][0] == Fraction(float(np.float32(0.1)))


def test_strings_and_decimals_are_exact_decimals():
    scene = psp.scene_from_polygons([[("1/3", "0.1", 0), (1, Decimal("0.1"), 0), (0, 1, "2.5e-3")]])
    v = scene.polygons[0]
    assert v[0] == (Fraction(1, 3), Fraction(1, 10), 0)
    assert v[1][1] == Fraction(1, 10)
    assert v[2][2] == Fraction(1, 400)


def test_large_integers_are_exact():
    big = 2**62 + 1  # not a double
    scene = psp.scene_from_arrays(np.array([[big, 0, 0], [0, big, 0], [0, 0, big]], dtype=np.int64), [[0, 1, 2]])
    assert scene.polygons[0][0][0] == big
    s = psp.scene_from_polygons([[(2**300, 0, 0), (0, 1, 0), (0, 0, -(2**300))]])
    assert s.polygons[0][2][2] == -(2**300)


@pytest.mark.parametrize("bad", [float("inf"), float("nan"), "1/0", "abc"])
def test_non_numbers_are_refused(bad):
    with pytest.raises(ValueError):
        psp.Window(bad, 0, 1, 1, 0)


def test_unsupported_types_say_what_to_give():
    with pytest.raises(TypeError, match="exact rational"):
        psp.Window(object(), 0, 1, 1, 0)
