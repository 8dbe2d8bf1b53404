"""Centreline of a river polygon or of two bank lines: the medial line, spurs removed.

Algorithm (:func:`polygon_centreline`):

1. Islands are filled (the line runs down the middle of the whole river rather than round one side of
   an island) and the outline is densified every ``spacing`` metres (default: a tenth of the mean width
   ``2 · area / perimeter``). Of a MultiPolygon the largest part is used.
2. The Voronoi diagram of the boundary points (scipy) approximates the medial axis: its edges that lie
   inside the polygon form a graph (the skeleton), with spurs running into every bump of the banks.
3. The longest shortest path through the skeleton (two Dijkstra sweeps over its largest component) runs
   from one end of the river to the other and takes no spur. Near each end it runs into a corner of the
   end of the polygon (the skeleton forks about half a width from an end): it is cut back by 1.5 × the
   radius of the last inscribed circle and continued straight to the polygon's edge (for bank lines: to
   the middle of the line joining the banks' ends).
4. It is smoothed (Savitzky–Golay, window ``smooth_m``, default twice the mean width), resampled every
   5 m and simplified (Douglas–Peucker, 0.05 m) — as a line fitted to tracks.

Two bank lines (:func:`banks_centreline`) are joined into the polygon between them (the second bank turned
round if it is drawn the other way), whose centreline runs from the end where the first bank starts.
"""

from __future__ import annotations

import numpy as np
import shapely
from scipy.sparse import coo_matrix
from scipy.spatial import Voronoi

from ..errors import CentrelineError
from .fit import longest_path, smooth_resample

__all__ = ["polygon_centreline", "banks_centreline"]

_VERTEX_SPACING = 5.0   # m, resampling of the smoothed line (short chords: chainage is smooth across them)
_TOLERANCE = 0.05       # m, Douglas-Peucker simplification of the resampled line


def _as_polygon(polygon):
    if isinstance(polygon, (shapely.Polygon, shapely.MultiPolygon)):
        geom = polygon
    else:
        raise CentrelineError(f"river polygon: expected a shapely Polygon or MultiPolygon, got {type(polygon).__name__}")
    if geom.is_empty or geom.area <= 0:
        raise CentrelineError("river polygon: empty or zero area")
    if not geom.is_valid:
        geom = shapely.make_valid(geom)
    parts = [g for g in shapely.get_parts(geom) if isinstance(g, shapely.Polygon)]
    if not parts:
        raise CentrelineError("river polygon: no polygon left after repairing it")
    river = max(parts, key=lambda g: g.area)  # the river; detached pieces (ponds, docks) are left out
    return shapely.Polygon(river.exterior)  # islands filled: the line runs down the whole river, not round one side


def polygon_centreline(polygon, *, spacing: float | None = None, smooth_m: float | None = None, ends=None):
    """x, y of the medial line of ``polygon`` (see the module docstring); direction from the path's start.

    ``ends``: optional two points ``(x, y)`` where the river's ends are known (bank lines: the middles of
    the closing edges); the line then ends there, in that order, instead of being continued straight.
    """
    poly = _as_polygon(polygon)
    width = 2.0 * poly.area / poly.length
    spacing = float(spacing) if spacing else width / 10.0
    smooth_m = float(smooth_m) if smooth_m is not None else 2.0 * width
    if not spacing > 0:
        raise CentrelineError(f"river polygon: spacing = {spacing!r} m; use a positive number")
    dense = shapely.segmentize(poly, spacing)
    pts = np.unique(shapely.get_coordinates(dense.boundary), axis=0)
    if pts.shape[0] < 4:
        raise CentrelineError("river polygon: too few boundary points for a skeleton")
    vor = Voronoi(pts)
    ridges = np.asarray(vor.ridge_vertices, dtype=np.int64)
    ridges = ridges[(ridges >= 0).all(axis=1)]
    inside = shapely.contains_xy(poly, vor.vertices[:, 0], vor.vertices[:, 1])
    ridges = ridges[inside[ridges].all(axis=1)]
    va, vb = vor.vertices[ridges[:, 0]], vor.vertices[ridges[:, 1]]
    within = shapely.contains(poly, shapely.linestrings(np.stack([va, vb], axis=1)))
    ridges = ridges[within]
    if ridges.shape[0] < 2:
        raise CentrelineError("river polygon: no skeleton inside it (is it a river polygon in metres?)")
    used, edges = np.unique(ridges, return_inverse=True)
    edges = edges.reshape(-1, 2)
    xy = vor.vertices[used]
    w = np.hypot(*(xy[edges[:, 0]] - xy[edges[:, 1]]).T) + 1e-9
    n = used.size
    g = coo_matrix((np.concatenate((w, w)), (np.concatenate((edges[:, 0], edges[:, 1])),
                                             np.concatenate((edges[:, 1], edges[:, 0])))), shape=(n, n)).tocsr()
    path, _ = longest_path(g, w, edges[:, 0])  # the largest component by the length of its edges
    line = xy[path]
    if ends is not None:
        e0, e1 = (np.asarray(e, float) for e in ends)
        if np.hypot(*(line[0] - e1)) + np.hypot(*(line[-1] - e0)) < np.hypot(*(line[0] - e0)) + np.hypot(*(line[-1] - e1)):
            line = line[::-1]
    line = _trim_and_extend(line, poly, ends)
    x, y = smooth_resample(line[:, 0], line[:, 1], min(spacing, _VERTEX_SPACING), smooth_m)
    xy = shapely.get_coordinates(shapely.simplify(shapely.linestrings(x, y), _TOLERANCE, preserve_topology=True))
    return xy[:, 0], xy[:, 1]


def _trim_and_extend(line: np.ndarray, poly, ends=None) -> np.ndarray:
    """Cut each end back where the skeleton forks into the corners, then continue it to the polygon edge.

    At an end, ``r`` is the largest distance to the banks over the last stretch of the path (the radius
    of the river's last inscribed circle, before the branches into the corners); the path is cut back by
    ``1.5 r`` and continued straight to the polygon's edge, or joined to the given ``ends`` point.
    """
    along = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(line, axis=0).T))))
    radius = shapely.distance(poly.boundary, shapely.points(line))
    total = along[-1]
    stretch = min(4.0 * float(np.median(radius)), total / 4.0)
    r0 = float(radius[along <= stretch].max())
    r1 = float(radius[along >= total - stretch].max())
    keep = (along >= min(1.5 * r0, total / 4.0)) & (along <= total - min(1.5 * r1, total / 4.0))
    core = line[keep]
    if core.shape[0] < 2:
        return line
    out = [core]
    for k, (end, prev, r) in enumerate(((0, min(5, core.shape[0] - 1), r0), (-1, max(-6, -core.shape[0]), r1))):
        if ends is not None:
            tip = np.asarray(ends[k], float)
        else:
            d = core[end] - core[prev]
            norm = np.hypot(*d)
            if norm == 0:
                continue
            ray = shapely.linestrings([core[end], core[end] + d / norm * (4.0 * r + 1.0)])
            pts = shapely.get_coordinates(shapely.intersection(ray, poly.exterior))
            if pts.shape[0] == 0:
                continue
            tip = pts[np.argmin(np.hypot(*(pts - core[end]).T))]
        out.insert(0 if end == 0 else len(out), tip[None, :])
    return np.concatenate(out)


def _coords(bank, which: str) -> np.ndarray:
    if isinstance(bank, shapely.LineString):
        xy = shapely.get_coordinates(bank)
    else:
        try:
            bx, by = bank
            xy = np.column_stack([np.asarray(bx, float), np.asarray(by, float)])
        except (TypeError, ValueError):
            raise CentrelineError(f"{which} bank: expected a shapely LineString or (x, y) arrays") from None
    if xy.shape[0] < 2 or not np.isfinite(xy).all():
        raise CentrelineError(f"{which} bank: needs at least 2 finite vertices, got {xy.shape[0]}")
    return xy


def banks_centreline(left, right, *, spacing: float | None = None, smooth_m: float | None = None):
    """x, y of the centreline between two bank lines, from the end where ``left`` starts."""
    a, b = _coords(left, "first"), _coords(right, "second")
    same = np.hypot(*(a[0] - b[0])) + np.hypot(*(a[-1] - b[-1]))
    flipped = np.hypot(*(a[0] - b[-1])) + np.hypot(*(a[-1] - b[0]))
    if flipped < same:
        b = b[::-1]
    poly = shapely.Polygon(np.concatenate((a, b[::-1])))
    return polygon_centreline(poly, spacing=spacing, smooth_m=smooth_m,
                              ends=(0.5 * (a[0] + b[0]), 0.5 * (a[-1] + b[-1])))
