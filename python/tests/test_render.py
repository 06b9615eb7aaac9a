"""psp.render: every pixel's answer is the tree's query of that pixel's ray,
and (off boundaries) exact ray shooting written here with Fractions; the
picture files are what they claim to be."""
from fractions import Fraction

import pytest

import psp
from brute_force import first_hit


def test_every_pixel_is_the_query_of_its_ray_and_exact_ray_shooting(random3, vtree):
    view = psp.render(vtree, size=(24, 16), fov=Fraction(3, 2))
    assert (view.width, view.height) == (24, 16)
    visible, leaf, boundary = view.visible, view.leaf, view.on_boundary
    assert visible.shape == (16, 24) and leaf.shape == (16, 24)
    eye = view.eye
    w = vtree.window
    assert eye == ((w.x0 + w.x1) / 2, (w.y0 + w.y1) / 2, w.z)
    below = tuple(c for c in eye)
    polys = random3.polygons
    compared = 0
    for j in range(view.height):
        for i in range(view.width):
            d = view.direction(i, j)
            assert d[2] == 1
            # The ray from the eye, as a line from below the window through it.
            p = (below[0] - d[0], below[1] - d[1], below[2] - d[2])
            q = (below[0] + d[0], below[1] + d[1], below[2] + d[2])
            r = vtree.query(p, q)
            if not boundary[j, i]:
                assert visible[j, i] == (-1 if r.visible is None else r.visible)
                expected = first_hit(polys, w, p, q)
                assert visible[j, i] == (-1 if expected is None else expected)
                assert leaf[j, i] == r.leaf
                compared += 1
    assert compared > view.width * view.height * 0.9
    assert len(set(visible.flatten().tolist())) >= 2, "the view should see more than one answer"
    assert sorted(set(int(v) for v in visible.flatten() if v >= 0)) == view.polygons_seen


def test_pictures_are_png_and_svg(vtree, tmp_path):
    view = psp.render(vtree, size=(32, 32))
    png = view.png()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert "<svg" in view.svg()
    view.save(str(tmp_path / "v.png"))
    assert (tmp_path / "v.png").read_bytes() == png
    view.save(str(tmp_path / "v.svg"))
    assert (tmp_path / "v.svg").read_text().startswith("<")
    with pytest.raises(ValueError):
        view.save(str(tmp_path / "v.jpg"))
    assert not (tmp_path / "v.jpg").exists()


def test_an_eye_outside_the_window_is_refused(vtree):
    w = vtree.window
    with pytest.raises(ValueError):
        psp.render(vtree, eye=(w.x1 + 1, w.y0, w.z))
    with pytest.raises(ValueError):
        psp.render(vtree, eye=(w.x0, (w.y0 + w.y1) / 2, w.z))  # on the boundary
