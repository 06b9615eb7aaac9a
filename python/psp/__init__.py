"""psp-exact in Python: exact, certified Plücker-space partition trees.

Every coordinate is an exact rational. Values go in as ints, floats (the
exact binary value a float stores: 0.1 is Fraction(0.1), not 1/10), Fractions
or strings ("1/3", "0.1" = 1/10), and come out as fractions.Fraction.

    import psp
    scene = psp.load_scene("tests/data/vectors/random3.off")
    tree = psp.build(scene, psp.Window("0,0,64,64,-16"), trim="v", certify=True)
    tree.visible(lines)        # numpy (N, 2, 3) -> int64 polygon ids, -1: none
    psp.check(tree).verified   # the independent checker

docs/python.md has a tour; docs/api.md the C++ API this binds.
"""

import os as _os
from fractions import Fraction

from . import _psp
from ._psp import (  # noqa: F401  (re-exported)
    AuditIssue,
    BuildLimitExceeded,
    QueryLimitExceeded,
    CheckResult,
    Hit,
    InputError,
    QueryResult,
    Scene,
    Tree,
    View,
    VisibleAnswer,
    VisibleCheck,
    PvsCheck,
    Window,
    default_window,
)

__version__ = _psp.version()

__all__ = [
    "AuditIssue", "BuildLimitExceeded", "CheckResult", "Hit", "InputError", "QueryLimitExceeded", "QueryResult", "Scene", "Tree",
    "PvsCheck", "PvsEntry", "View", "VisibleAnswer", "VisibleCheck", "Window", "audit", "build", "check", "check_pvs", "check_visible", "default_window", "load_scene", "pvs", "render", "visible", "scene_from_arrays",
    "scene_from_off", "scene_from_polygons", "__version__",
]


# ------------------------------------------------------------- scenes ---

def load_scene(path, objects=None):
    """Reads an OFF, OBJ or PLY file (by extension). Raises InputError naming
    the file and line of a malformed, non-planar or non-convex face.
    objects: "faces", "groups", "components" or "ranges:A-B,C-D" groups the
    faces into objects for visible()/pvs() (scene.objects); None takes the
    file's "# psp-objects:" comment, else each face is its own object."""
    return _psp._load_scene(_os.fspath(path), objects or "")


def scene_from_off(text, name="scene.off"):
    """A scene from the text of an OFF file (`name` is used in errors)."""
    return _psp._scene_from_off(text, name)


def _from_off(path_or_text, name=None):
    """Scene.from_off(path_or_text): an OFF (or OBJ) file's path, or OFF text."""
    # Text when it holds a line break or starts as OFF does; else a path.
    if isinstance(path_or_text, str) and ("\n" in path_or_text or path_or_text.lstrip().startswith("OFF")):
        return scene_from_off(path_or_text, name or "scene.off")
    return load_scene(path_or_text)


Scene.from_off = staticmethod(_from_off)


def scene_from_arrays(vertices, faces, name="arrays"):
    """A scene from a vertex table and faces that index it.

    vertices: a (V, 3) numpy array (float or int: each entry is read as the
    exact number it stores) or rows of ints, floats, Fractions or strings.
    faces: an (F, k) integer array or a list of index lists (polygons of any
    size). Raises InputError("NAME: face K: ...") for a bad face."""
    return _psp._scene_from_arrays(vertices, faces, name)


def scene_from_polygons(polygons, name="polygons"):
    """A scene from polygons, each a sequence of (x, y, z) vertices in order."""
    return _psp._scene_from_polygons(polygons, name)


Scene.from_arrays = staticmethod(scene_from_arrays)
Scene.from_polygons = staticmethod(scene_from_polygons)


# --------------------------------------------------------------- trees ---

def _window(scene, window):
    if window is None:
        return default_window(scene)
    if isinstance(window, Window):
        return window
    if isinstance(window, str):
        return Window(window)
    return Window(*window)


def build(scene, window=None, trim="cg", arithmetic="filtered", certify=False, max_nodes=0, time_limit=0,
          source=None):
    """Builds the exact tree of the scene behind the window or source (SPEC §2-§6, §8).

    window: a Window, "x0,y0,x1,y1,z", five numbers. source: any convex
    planar polygon as a list of (x, y, z) points (ints, Fractions or exact
    strings) or "x,y,z;x,y,z;...": its edge lines are the header and the
    tree's lines cross it along its right-hand normal (a window's four
    corners give the window's tree). Neither: the file's '# psp-source:'
    comment (scene.source_hint), else default_window(scene); both: ValueError.
    The tree's .window is None for a source that is no window; .source its
    corners. trim: none, c, g, cg, v or cgv. arithmetic:
    filtered (exact, float filters first), exact, or double (the float build:
    not exact). certify: also write the certificate psp.check re-proves.
    max_nodes, time_limit (seconds): BuildLimitExceeded beyond them (0: none).
    The build runs without the GIL."""
    if source is None and window is None and scene.source_hint is not None:
        source = scene.source_hint  # the file's '# psp-source:' comment
    if source is not None:
        if window is not None:
            raise ValueError("give a source or a window, not both")
        return _psp._build_source(scene, _source_text(source), str(trim), str(arithmetic), bool(certify),
                                  int(max_nodes), float(time_limit))
    return _psp._build(scene, _window(scene, window), str(trim), str(arithmetic), bool(certify),
                       int(max_nodes), float(time_limit))


def visible(scene, target, window=None, source=None, early_exit=True, certify=False, time_limit=0):
    """Is `target` (a face index, or a list of them: an object) VISIBLE from
    the source (SPEC §8)? Returns a VisibleAnswer: .visible, .answer
    ("VISIBLE" / "HIDDEN"), .witness ((p, q) of Fractions: p strictly inside
    the source, q strictly inside a target face, the segment missing every
    other closed polygon, checked exactly), .witness_face, .stats.
    source: a convex planar polygon as a list of (x, y, z) points (ints,
    Fractions or exact strings; the lines leave it along its right-hand
    normal) or "x,y,z;x,y,z;..."; without it, the file's '# psp-source:'
    comment (scene.source_hint), else the window: a Window,
    "x0,y0,x1,y1,z", five numbers, or None for default_window(scene).
    certify: the answer also carries .files, the texts of psp visible
    --certify (the proof of HIDDEN, or the witness), which check_visible()
    verifies with the independent checker.
    time_limit: seconds (0: none); past it QueryLimitExceeded is raised.
    Ctrl-C stops the search too (KeyboardInterrupt); it runs without the GIL."""
    faces = [int(target)] if isinstance(target, int) else [int(f) for f in target]
    if source is None and window is None and scene.source_hint is not None:
        source = scene.source_hint  # the file's '# psp-source:' comment
    if certify and source is None:
        w = _window(scene, window)
        source, window = [(w.x0, w.y0, w.z), (w.x1, w.y0, w.z), (w.x1, w.y1, w.z), (w.x0, w.y1, w.z)], None
    if source is not None:
        if window is not None:
            raise ValueError("give a source or a window, not both")
        text = _source_text(source)
        answer = _psp._visible_source(scene, text, faces, bool(early_exit), bool(certify), float(time_limit))
        if certify:
            # The three texts psp visible --certify writes; check_visible() verifies them.
            answer_files = _psp._certificate_files(scene, text, faces, answer)
            return _Certified(answer, answer_files)
        return answer
    return _psp._visible(scene, _window(scene, window), faces, bool(early_exit), float(time_limit))


class _Certified:
    """A VisibleAnswer with its certificate: .files maps "scene.off",
    "query.pspquery" and "certificate.pspvcert" to their texts (write them
    into a folder for `psp check --visible DIR`, or give them to
    check_visible()). Every attribute of the answer is here too."""

    def __init__(self, answer, files):
        self._answer, self.files = answer, files

    def __getattr__(self, name):
        return getattr(self._answer, name)

    def __repr__(self):
        return "<psp.VisibleAnswer %s, certified>" % self._answer.answer


def check_visible(files_or_dir):
    """The independent checker's verdict (a VisibleCheck: .verified, .answer,
    .message) on a certified from-region answer: the .files of
    visible(..., certify=True), or a folder written by psp visible --certify."""
    if isinstance(files_or_dir, (str, _os.PathLike)):
        d = _os.fspath(files_or_dir)
        files = {}
        for name in ("scene.off", "query.pspquery", "certificate.pspvcert"):
            with open(_os.path.join(d, name)) as f:
                files[name] = f.read()
    else:
        files = getattr(files_or_dir, "files", files_or_dir)
    return _psp._check_visible(files["scene.off"], files["query.pspquery"], files["certificate.pspvcert"])


def pvs(scene, source=None, cell=None, window=None, jobs=1, shard=None, certify=None, time_limit=0):
    """The potentially visible set (SPEC §8): a list of PvsEntry, one per
    object of the scene (each face unless the scene was read with objects),
    each with .object, .faces, .answer (a VisibleAnswer: .visible, .witness
    as Fractions, ...) and .source_face (with a view cell: which of its six
    faces, -x +x -y +y -z +z, saw it; else None).
    source: as for visible(); cell: (lo, hi), two corners of a box whose
    faces look out (VISIBLE iff from one of them); neither: the window.
    jobs: threads; shard: (i, n) answers objects i, i+n, ... (0 <= i < n).
    certify: a directory: every object's proof is written there as it is
    answered, as `psp pvs --certify DIR` does (a cell as cell 0 of --cells);
    check_pvs(DIR) verifies it. Each entry's .certified then says whether
    its files were written (False: a fact could not be certified).
    time_limit: seconds for the whole PVS (0: none); past it
    QueryLimitExceeded is raised (proofs already written stay valid).
    Ctrl-C stops it too (KeyboardInterrupt)."""
    i, n = (0, 1) if shard is None else (int(shard[0]), int(shard[1]))
    certify_dir = "" if certify is None else _os.fspath(certify)
    if certify is not None and not certify_dir:
        raise ValueError("certify: give the directory to write the proofs into")
    if cell is not None:
        if source is not None or window is not None:
            raise ValueError("give a cell or a source, not both")
        lo, hi = cell
        rows = _psp._pvs_cell(scene, lo, hi, int(jobs), i, n, certify_dir, float(time_limit))
    else:
        if source is None and window is None and scene.source_hint is not None:
            source = scene.source_hint  # the file's '# psp-source:' comment
        if source is None:
            w = _window(scene, window)
            source = [(w.x0, w.y0, w.z), (w.x1, w.y0, w.z), (w.x1, w.y1, w.z), (w.x0, w.y1, w.z)]
        elif window is not None:
            raise ValueError("give a source or a window, not both")
        rows = _psp._pvs_source(scene, _source_text(source), int(jobs), i, n, certify_dir, float(time_limit))
    return [PvsEntry(*row) for row in rows]


def check_pvs(directory, time_limit=0):
    """The independent checker's verdict (a PvsCheck: .verified, .message,
    .visible, .hidden, .rejected as (file, why) pairs) on a certified PVS
    directory: pvs(..., certify=DIR) or `psp pvs --certify DIR`, with or
    without --cells. time_limit: seconds, 0 for none."""
    return _psp._check_pvs(_os.fspath(directory), float(time_limit))


class PvsEntry:
    """One object's answer in a PVS (see pvs())."""

    __slots__ = ("object", "faces", "answer", "source_face", "certified")

    def __init__(self, obj, faces, answer, source_face, certified=None):
        self.object, self.faces, self.answer, self.source_face = obj, list(faces), answer, source_face
        self.certified = certified

    @property
    def visible(self):
        return self.answer.visible

    def __repr__(self):
        return "<psp.PvsEntry object=%d %s>" % (self.object, self.answer.answer)


def _source_text(source):
    if isinstance(source, str):
        return source
    points = []
    for p in source:
        if len(p) != 3:
            raise ValueError("a source point needs three coordinates, got %r" % (p,))
        points.append(",".join(c if isinstance(c, str) else str(Fraction(c)) for c in p))
    return ";".join(points)


def render(tree, eye=None, size=(256, 256), fov=1):
    """The view from a point of the window or source (a View): a pinhole
    camera at `eye` (default: the centre; strictly inside the tree's window
    or source) looking towards +z (a source: along its normal), `size` = (width, height) pixels, `fov` the half-width of the
    image plane one unit ahead (1: 90 degrees; a Fraction is exact). Every
    pixel's ray is answered exactly by the tree: View.visible, View.leaf
    ((H, W) arrays), View.save("view.png" or "view.svg"). docs/render.md."""
    width, height = size
    return _psp._render(tree, eye, int(width), int(height), fov)


# ---------------------------------------------- the independent checker ---

def check(tree_or_scene, tree_text=None, certificate_text=""):
    """The independent checker's verdict (a CheckResult).

    check(tree): a built Tree with its own certificate (build(..., certify=True)).
    check(scene, tree_text, certificate_text): texts in the documented formats;
    without a certificate only the tree's consistency is checked."""
    if isinstance(tree_or_scene, Tree):
        if tree_text is not None:
            raise TypeError("check(tree) takes no texts; use check(scene, tree_text, certificate_text)")
        return _psp._check_tree(tree_or_scene)
    if not isinstance(tree_or_scene, Scene) or tree_text is None:
        raise TypeError("use check(tree) or check(scene, tree_text, certificate_text)")
    return _psp._check_texts(tree_or_scene, tree_text, certificate_text)


def audit(scene, tree_text):
    """Compares a tree text without a certificate (e.g. from a float build)
    with the exact tree: a list of AuditIssue(node, path, kind, detail, proof),
    empty when the tree is right. Raises InputError for a malformed text."""
    if isinstance(tree_text, Tree):
        tree_text = tree_text.text()
    return _psp._audit(scene, tree_text)
