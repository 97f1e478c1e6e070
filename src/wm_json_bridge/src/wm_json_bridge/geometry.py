"""Bounding-volume geometry: closed 2D polylines extruded along z (boxes: scd_common.boxes)."""

import math

import numpy as np

#: Two polyline points closer than this are the same point [m].
POINT_TOL_M = 1e-9


def polyline_problems(polyline):
    """Reasons why a bounding-volume polyline is invalid (empty list when it is valid).

    Valid: every coordinate finite, closed (last point equals the first), at least 3 distinct
    vertices, non-zero area and no self-intersection.
    """
    pts = [tuple(float(c) for c in p) for p in polyline]
    if not all(math.isfinite(c) for p in pts for c in p):
        return ["polyline has a non-finite coordinate (NaN or inf)"]
    if len(pts) < 4 or _dist(pts[0], pts[-1]) > POINT_TOL_M:
        return ["polyline is open: the last point must repeat the first"]
    ring = pts[:-1]
    if len({(round(x, 9), round(y, 9)) for x, y in ring}) < 3:
        return ["polyline needs at least 3 distinct vertices"]
    if abs(signed_area(ring)) <= 1e-12:
        return ["polyline encloses zero area"]
    if _self_intersects(ring):
        return ["polyline intersects itself"]
    return []


def signed_area(ring):
    """Shoelace area of a ring of (x, y) vertices [m^2], positive when counter-clockwise."""
    n = len(ring)
    return 0.5 * sum(
        ring[i][0] * ring[(i + 1) % n][1] - ring[(i + 1) % n][0] * ring[i][1] for i in range(n)
    )


def prism_corners(polyline, height):
    """(2N, 3) array of the prism's vertices in the local frame [m].

    The polyline is extruded along z from -height/2 to +height/2 (centred on the origin). The
    convex hull of these vertices contains the prism, so their transformed bounds are exact.
    """
    ring = np.asarray(polyline[:-1], dtype=float)
    half = float(height) / 2.0
    bottom = np.column_stack([ring, np.full(len(ring), -half)])
    top = np.column_stack([ring, np.full(len(ring), half)])
    return np.vstack([bottom, top])


def prism_volume(polyline, height):
    """Volume of the extruded polyline [m^3]."""
    return abs(signed_area([tuple(p) for p in polyline[:-1]])) * float(height)


def rectangle(length, width):
    """Closed polyline of a length x width rectangle centred on the origin [m]."""
    hx, hy = length / 2.0, width / 2.0
    return [[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy], [-hx, -hy]]


def _dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


def _self_intersects(ring):
    n = len(ring)
    edges = [(ring[i], ring[(i + 1) % n]) for i in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue  # neighbouring edges share a vertex by construction
            if _segments_intersect(*edges[i], *edges[j]):
                return True
    return False


def _segments_intersect(p1, p2, p3, p4):
    def orient(a, b, c):
        v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        return 0 if abs(v) < 1e-15 else (1 if v > 0 else -1)

    def on_segment(a, b, c):
        return min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= c[1] <= max(
            a[1], b[1]
        )

    o1, o2, o3, o4 = orient(p1, p2, p3), orient(p1, p2, p4), orient(p3, p4, p1), orient(p3, p4, p2)
    if o1 != o2 and o3 != o4:
        return True
    return (
        (o1 == 0 and on_segment(p1, p2, p3))
        or (o2 == 0 and on_segment(p1, p2, p4))
        or (o3 == 0 and on_segment(p3, p4, p1))
        or (o4 == 0 and on_segment(p3, p4, p2))
    )
