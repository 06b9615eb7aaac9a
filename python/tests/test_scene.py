"""Scenes from files, OFF text, arrays and polygons; errors name the problem."""
from fractions import Fraction

import numpy as np
import pytest

import psp
from conftest import VECTORS


def test_files_and_texts_give_the_same_scene(random3):
    assert len(random3) == 3
    text = (VECTORS / "random3.off").read_text()
    from_text = psp.Scene.from_off(text)
    from_path = psp.Scene.from_off(str(VECTORS / "random3.off"))
    assert from_text.polygons == random3.polygons == from_path.polygons
    assert random3.polygons[0] == [(20, 36, 64), (27, 23, 64), (25, 0, 0)]
    assert all(type(c) is Fraction for v in random3.polygons[0] for c in v)


def test_arrays_and_lists_give_the_same_scene(random3):
    vertices = [v for poly in random3.polygons for v in poly]
    faces = [[0, 1, 2], [3, 4, 5], [6, 7, 8]]
    a = psp.scene_from_arrays(np.array(vertices, dtype=float), np.array(faces))
    b = psp.scene_from_arrays(vertices, faces)
    assert a.polygons == b.polygons == random3.polygons
    # Shared vertices and polygons of any size: a unit cube's six squares.
    cube = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], dtype=np.int32)
    quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    assert len(psp.scene_from_arrays(cube, quads)) == 6


def test_a_non_convex_face_is_an_input_error():
    square = np.array([[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=float)
    with pytest.raises(psp.InputError, match="face 1: .*not convex") as e:
        psp.scene_from_arrays(square, [[0, 1, 2, 3], [0, 2, 1, 3]])
    assert isinstance(e.value, ValueError)


def test_a_non_planar_face_is_an_input_error():
    v = [[0, 0, 1], [1, 0, 1], [1, 1, 2], [0, 1, 1]]
    with pytest.raises(psp.InputError, match="face 0: .*not planar"):
        psp.scene_from_arrays(v, [[0, 1, 2, 3]])


def test_bad_indices_and_degenerate_faces_are_input_errors():
    v = [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
    with pytest.raises(psp.InputError, match="face 0: vertex index 3 out of range"):
        psp.scene_from_arrays(v, [[0, 1, 3]])
    with pytest.raises(psp.InputError, match="face 0: vertex index -1 out of range"):
        psp.scene_from_arrays(v, np.array([[0, 1, -1]]))
    with pytest.raises(psp.InputError, match="collinear"):
        psp.scene_from_arrays(v, [[0, 1, 2]])
    with pytest.raises(psp.InputError, match="polygon 0: .*coincide"):
        psp.scene_from_polygons([[(0, 0, 0), (0, 0, 0), (1, 1, 0)]])


def test_file_errors_name_the_file_and_line(tmp_path):
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n1 x 0\n3 0 1 2\n")
    with pytest.raises(psp.InputError, match=r"bad\.off:5: ") as e:
        psp.load_scene(bad)
    assert e.value.file.endswith("bad.off") and e.value.line == 5
    with pytest.raises(psp.InputError, match=r"scene\.off:6: .*collinear"):
        psp.Scene.from_off("OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n")


def test_windows(random3):
    w = psp.Window("0,0,64,64,-16")
    assert (w.x0, w.y0, w.x1, w.y1, w.z) == (0, 0, 64, 64, -16)
    assert w == psp.Window(0, 0, 64, 64, Fraction(-16)) and w != psp.Window(0, 0, 64, 65, -16)
    assert psp.default_window(random3) == psp.Window("20,0,62,60,-16")
    with pytest.raises(ValueError, match="x0 < x1"):
        psp.Window(1, 0, 1, 1, 0)
    with pytest.raises(ValueError, match="five values"):
        psp.Window("0,0,1,1")
