"""Reach pieces and the point lattices over them that the volume and condition methods integrate on.

A **piece** is one template row cut at multiples of ``reach_m`` of chainage: rows
``piece, row, from_chainage_m, to_chainage_m``. Every method reports per piece, then sums per row and in
total, so the three methods' rows line up.

A **lattice** is a regular x, y grid of points (step ``step_m``, aligned to an origin so the pieces share one
lattice) over a piece: each point is located on the centreline (chainage s, offset n) and kept when its
chainage is in the piece (``from ≤ s < to``) and it lies in the row's
footprint. Each point stands for ``step_m²`` of plan area, so the x, y partition of the plane by
:meth:`Centreline.locate` is integrated exactly, bends included (no (s, n) Jacobian to approximate).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .template import Template

__all__ = ["reach_pieces", "Lattice", "piece_lattice", "piece_outline", "OUTLINE_STEP_M"]

#: the chainage step (m) at which outlines follow the centreline
OUTLINE_STEP_M = 5.0


def reach_pieces(template: Template, reach_m: float) -> pd.DataFrame:
    """Each template row cut at multiples of ``reach_m`` (m): ``piece, row, from_chainage_m, to_chainage_m``."""
    reach_m = float(reach_m)
    if not (np.isfinite(reach_m) and reach_m > 0):
        raise ValueError(f"reach_m = {reach_m!r}; expected a chainage step > 0 m")
    out = []
    for r, (f, t) in enumerate(zip(template.col("from_chainage_m"), template.col("to_chainage_m"))):
        cuts = np.arange(np.floor(f / reach_m) + 1, np.ceil(t / reach_m)) * reach_m
        edges = np.r_[f, cuts[(cuts > f) & (cuts < t)], t]
        for a, b in zip(edges[:-1], edges[1:]):
            out.append((r, float(a), float(b)))
    df = pd.DataFrame(out, columns=["row", "from_chainage_m", "to_chainage_m"])
    df.insert(0, "piece", np.arange(len(df)))
    return df


def piece_outline(centreline, template: Template, row: int, s0: float, s1: float, half=None):
    """The x, y ring of the band ``|n − a| ≤ half`` (default the footprint) of ``row`` over chainage [s0, s1],
    following the centreline every ≤ :data:`OUTLINE_STEP_M` m: left edge upstream, right edge back."""
    a = float(template.col("axis_offset_m")[row])
    h = float(template.footprint_half_m()[row] if half is None else half)
    k = max(int(np.ceil((s1 - s0) / OUTLINE_STEP_M)), 1)
    s = np.linspace(s0, s1, k + 1)
    xl, yl = centreline.point_at(s, np.full(s.size, a + h), extend=True)
    xr, yr = centreline.point_at(s[::-1], np.full(s.size, a - h), extend=True)
    return np.column_stack([np.r_[xl, xr], np.r_[yl, yr]])


@dataclass
class Lattice:
    """Points of one piece: x, y, chainage s, offset n, and the template depths per band there."""

    x: np.ndarray
    y: np.ndarray
    s: np.ndarray
    n: np.ndarray
    depths: dict
    cell_area_m2: float

    @property
    def size(self) -> int:
        return int(self.x.size)


def piece_lattice(centreline, template: Template, piece, step_m: float, origin=(0.0, 0.0), *,
                  half=None) -> Lattice:
    """The lattice points (centres of ``step_m`` cells aligned to ``origin``) of one ``piece`` (a row of
    :func:`reach_pieces`) in the row's footprint (or in ``|n − a| ≤ half``)."""
    row, s0, s1 = int(piece["row"]), float(piece["from_chainage_m"]), float(piece["to_chainage_m"])
    ring = piece_outline(centreline, template, row, s0, s1, half)
    ring = ring[np.isfinite(ring).all(axis=1)]
    step = float(step_m)
    ox, oy = float(origin[0]), float(origin[1])
    pad = 2 * step
    i0, i1 = np.floor((ring[:, 0].min() - pad - ox) / step), np.ceil((ring[:, 0].max() + pad - ox) / step)
    j0, j1 = np.floor((ring[:, 1].min() - pad - oy) / step), np.ceil((ring[:, 1].max() + pad - oy) / step)
    gx = ox + (np.arange(i0, i1) + 0.5) * step
    gy = oy + (np.arange(j0, j1) + 0.5) * step
    xx, yy = (v.ravel() for v in np.meshgrid(gx, gy))
    s, n, _ = centreline.locate(xx, yy, extend=True)
    keep = (s >= s0) & (s < s1)
    a = float(template.col("axis_offset_m")[row])
    h = float(template.footprint_half_m()[row] if half is None else half)
    keep &= np.abs(n - a) <= h
    xx, yy, s, n = xx[keep], yy[keep], s[keep], n[keep]
    return Lattice(xx, yy, s, n, template.depths(s, n, row=row), step * step)
