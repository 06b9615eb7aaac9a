"""Exact ray shooting with Fractions, independent of the library: the first
polygon a directed line p -> q crosses (strictly inside) after it passes
through the window's interior upwards (SPEC §2, §5), or None."""
from fractions import Fraction


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def crossing(polygon, p, d):
    """t where p + t d crosses the convex polygon's interior, or None
    (parallel to its plane, outside, or through its boundary)."""
    v = polygon
    n = _cross(_sub(v[1], v[0]), _sub(v[2], v[0]))
    nd = _dot(n, d)
    if nd == 0:
        return None
    t = _dot(n, _sub(v[0], p)) / nd
    x = (p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2])
    signs = {(_dot(_cross(_sub(v[(i + 1) % len(v)], v[i]), _sub(x, v[i])), n) > 0) -
             (_dot(_cross(_sub(v[(i + 1) % len(v)], v[i]), _sub(x, v[i])), n) < 0) for i in range(len(v))}
    return t if signs == {1} or signs == {-1} else None


def first_hit(polygons, window, p, q):
    p = tuple(Fraction(c) for c in p)
    q = tuple(Fraction(c) for c in q)
    d = _sub(q, p)
    if d[2] <= 0:
        return None  # not towards +z: not through the window
    tw = (window.z - p[2]) / d[2]
    x, y = p[0] + tw * d[0], p[1] + tw * d[1]
    if not (window.x0 < x < window.x1 and window.y0 < y < window.y1):
        return None
    best = None
    for k, poly in enumerate(polygons):
        t = crossing(poly, p, d)
        if t is not None and t > tw and (best is None or t < best[0]):
            best = (t, k)
    return None if best is None else best[1]
