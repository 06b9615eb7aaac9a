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


def test_any_convex_source_polygon():
    scene = psp.load_scene(ROOT / "tests" / "data" / "hidden_square.off")
    under = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    assert not psp.visible(scene, 1, source=under).visible
    # The same square given as text, and facing down: nothing above is seen.
    assert not psp.visible(scene, 0, source="0,10,0;10,10,0;10,0,0;0,0,0").visible
    # Far beside the wall, lines pass beyond its edge to the square.
    far = [(195, 0, 0), (205, 0, 0), (205, Fraction(21, 2), 0), ("195", "21/2", 0)]
    a = psp.visible(scene, 1, source=far)
    assert a.visible
    p, q = a.witness
    assert p[2] == 0 and 195 < p[0] < 205 and 0 < p[1] < Fraction(21, 2)
    assert q[2] == 10
    with pytest.raises(ValueError):
        psp.visible(scene, 1, source=[(0, 0, 0), (4, 0, 0), (1, 1, 0), (0, 4, 0)])  # not convex
    with pytest.raises(ValueError):
        psp.visible(scene, 1, window="0,0,10,10,0", source=under)


def test_pvs_of_a_source_and_of_a_view_cell():
    scene = psp.load_scene(ROOT / "tests" / "data" / "hidden_square.off")
    under = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    entries = psp.pvs(scene, source=under)
    assert [e.object for e in entries] == [0, 1]
    assert [e.visible for e in entries] == [True, False]
    p, q = entries[0].answer.witness
    assert all(isinstance(c, Fraction) for c in p + q) and p[2] == 0 and q[2] == 5
    assert entries[0].source_face is None
    # Shards: the second of two holds face 1 only; threads change nothing.
    assert [e.object for e in psp.pvs(scene, source=under, shard=(1, 2))] == [1]
    assert [e.visible for e in psp.pvs(scene, source=under, jobs=2)] == [True, False]
    # A view cell under the wall sees the wall (first through its -x face), not the square.
    cell = psp.pvs(scene, cell=((1, 1, 1), (9, 9, 4)))
    assert [e.visible for e in cell] == [True, False]
    assert cell[0].source_face == 0 and cell[1].source_face is None
    with pytest.raises(ValueError):
        psp.pvs(scene, cell=((1, 1, 1), (9, 9, 1)))
    with pytest.raises(ValueError):
        psp.pvs(scene, source=under, shard=(2, 2))


def test_the_query_comments_of_a_file(tmp_path):
    # The wall and the square of hidden_square.off, with the query in comments:
    # the source under the square, the two faces one object each.
    text = (ROOT / "tests" / "data" / "hidden_square.off").read_text().replace(
        "OFF\n", "OFF\n# psp-source: 0,0,0;10,0,0;10,10,0;0,10,0\n# psp-objects: 1 1\n", 1)
    path = tmp_path / "query.off"
    path.write_text(text)
    scene = psp.load_scene(path)
    assert scene.source_hint == "0,0,0;10,0,0;10,10,0;0,10,0"
    assert scene.objects == [[0], [1]] and scene.object_names == ["object 0", "object 1"]
    assert not psp.visible(scene, 1).visible  # from the file's source
    assert [e.visible for e in psp.pvs(scene)] == [True, False]
    assert psp.load_scene(path, objects="ranges:0-1").objects == [[0, 1]]


def test_certified_answers_and_the_independent_checker(tmp_path):
    scene = psp.load_scene(ROOT / "tests" / "data" / "hidden_square.off")
    under = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    hidden = psp.visible(scene, 1, source=under, certify=True)
    assert not hidden.visible and set(hidden.files) == {"scene.off", "query.pspquery", "certificate.pspvcert"}
    verdict = psp.check_visible(hidden)
    assert verdict and verdict.answer == "HIDDEN", verdict.message
    seen = psp.visible(scene, 0, source=under, certify=True)
    assert seen.visible and psp.check_visible(seen.files).answer == "VISIBLE"
    # From a folder, as psp visible --certify writes it; a changed answer is refused.
    for name, text in hidden.files.items():
        (tmp_path / name).write_text(text)
    assert psp.check_visible(tmp_path).verified
    (tmp_path / "query.pspquery").write_text(hidden.files["query.pspquery"].replace("HIDDEN", "VISIBLE"))
    refused = psp.check_visible(tmp_path)
    assert not refused.verified and "REJECTED" in refused.message


def test_a_certified_pvs_is_verified_and_a_tampered_one_refused(tmp_path):
    scene = psp.load_scene(ROOT / "tests" / "data" / "hidden_square.off")
    under = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    one = tmp_path / "source"
    entries = psp.pvs(scene, source=under, certify=one)
    assert [e.visible for e in entries] == [True, False] and all(e.certified for e in entries)
    assert sorted(p.name for p in (one / "objects").iterdir()) == [
        "0.pspquery", "0.pspvcert", "1.pspquery", "1.pspvcert"]
    verdict = psp.check_pvs(one)
    assert verdict and (verdict.visible, verdict.hidden) == (1, 1), verdict.message
    # Uncertified PVS: no .certified, nothing written.
    assert psp.pvs(scene, source=under)[0].certified is None
    # A view cell: cell 0 of the --cells layout; the HIDDEN square needs all six faces.
    cells = tmp_path / "cell"
    seen = psp.pvs(scene, cell=((1, 1, 1), (9, 9, 4)), certify=str(cells))
    assert [e.visible for e in seen] == [True, False]
    faces = sorted(p.name for p in (cells / "cells" / "0" / "objects").iterdir() if p.name.startswith("1."))
    assert len(faces) == 12
    assert psp.check_pvs(cells).verified
    # The checker is independent: a proof claimed for the wrong answer is refused, naming the file.
    q = one / "objects" / "1.pspquery"
    q.write_text(q.read_text().replace("HIDDEN", "VISIBLE"))
    refused = psp.check_pvs(one)
    assert not refused and refused.rejected and "1.pspquery" in refused.rejected[0][0] + refused.message
    # Another scene's PVS is not overwritten.
    other = psp.scene_from_polygons([[(0, 0, 5), (10, 0, 5), (0, 10, 5)]])
    with pytest.raises(ValueError):
        psp.pvs(other, source=under, certify=one)
    with pytest.raises(ValueError):
        psp.pvs(scene, source=under, certify="")


def test_a_time_limit_stops_visible_and_pvs(tmp_path):
    scene = psp.load_scene(ROOT / "tests" / "data" / "hidden_square.off")
    under = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    # A deadline already gone by the search's first cell stops it: no answer.
    with pytest.raises(psp.QueryLimitExceeded):
        psp.visible(scene, 1, source=under, time_limit=1e-12)
    with pytest.raises(psp.QueryLimitExceeded):
        psp.visible(scene, 1, window="0,0,10,10,0", time_limit=1e-12)
    with pytest.raises(psp.QueryLimitExceeded):
        psp.pvs(scene, source=under, time_limit=1e-12, jobs=2)
    with pytest.raises(psp.QueryLimitExceeded):
        psp.pvs(scene, cell=((1, 1, 1), (9, 9, 4)), time_limit=1e-12)
    # A generous one changes nothing.
    assert not psp.visible(scene, 1, source=under, time_limit=60).visible
    assert [e.visible for e in psp.pvs(scene, source=under, time_limit=60)] == [True, False]
    for bad in (-1, float("nan"), float("inf")):
        with pytest.raises(ValueError):
            psp.visible(scene, 1, source=under, time_limit=bad)


def test_ctrl_c_interrupts_a_long_pvs(tmp_path):
    # A 1,000-box city's PVS runs for many seconds; SIGINT after 0.3 s must
    # raise KeyboardInterrupt within a second or so, not after the PVS.
    import signal
    import subprocess
    import sys
    import time
    city = tmp_path / "city.off"
    subprocess.run([__import__("os").environ.get("PSP_CLI", "psp"), "gen", "--city", "1000", "-o", str(city)],
                   check=True)
    script = ("import psp, sys, time\n"
              "s = psp.load_scene(sys.argv[1])\n"
              "print('ready', flush=True)\n"
              "t = time.monotonic()\n"
              "try:\n"
              "    psp.pvs(s)\n"
              "    print('finished')\n"
              "except KeyboardInterrupt:\n"
              "    print('interrupted %.3f' % (time.monotonic() - t))\n")
    p = subprocess.Popen([sys.executable, "-c", script, str(city)], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.3)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert out.startswith("interrupted"), out
    assert time.monotonic() - sent < 10
