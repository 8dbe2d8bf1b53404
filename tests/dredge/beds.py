"""Synthetic beds for the dredge tests: analytic grids, soundings along lines and cross-sections."""

from __future__ import annotations

import numpy as np
import pandas as pd
from affine import Affine

from riverdepth.surface.grid import BedGrid, GridParams, Variogram


def analytic_grid(centreline, bed, bounds, cell=1.0, *, uncertainty=0.0, coverage=1.0, hole=None):
    """A BedGrid of ``bed(s, n)`` (depth below CD) on ``cell`` m cells over ``bounds`` (x0, y0, x1, y1).

    ``hole(s, n)`` → True where the grid is off (NaN, as outside the surveyed area)."""
    x0, y0, x1, y1 = (np.floor(b / cell) * cell for b in bounds)
    cols, rows = int(round((x1 - x0) / cell)), int(round((y1 - y0) / cell))
    t = Affine(cell, 0.0, x0, 0.0, -cell, y1)
    xs = x0 + (np.arange(cols) + 0.5) * cell
    ys = y1 - (np.arange(rows) + 0.5) * cell
    gx, gy = np.meshgrid(xs, ys)
    s, n, _ = centreline.locate(gx, gy, extend=True)
    z = np.asarray(bed(s, n), float) * np.ones_like(s)
    cov = np.full(z.shape, float(coverage))
    if hole is not None:
        off = hole(s, n)
        z[off], cov[off], s[off], n[off] = np.nan, np.nan, np.nan, np.nan
    bands = {"depth_cd_m": z, "bed_elevation_m": -z, "uncertainty_m": np.where(np.isfinite(z), uncertainty, np.nan),
             "distance_m": np.zeros_like(z), "soundings": np.ones_like(z), "coverage": cov}
    return BedGrid(centreline.crs, t, bands, s, n, GridParams(cell_m=cell), Variogram(0.0, 0.0))


def line_soundings(centreline, bed, s_range, offsets, step=1.0, tvu=None):
    """Soundings every ``step`` m along lines at constant ``offsets`` over chainage ``s_range``."""
    s = np.arange(s_range[0], s_range[1] + step / 2, step)
    frames = []
    for k, n0 in enumerate(offsets):
        n = np.full(s.size, float(n0))
        x, y = centreline.point_at(s, n, extend=True)
        df = pd.DataFrame({"x": x, "y": y, "chainage_m": s, "offset_m": n, "depth_cd_m": bed(s, n) * np.ones(s.size),
                           "pass": k + 1, "qc_flags": 0, "accepted": True})
        if tvu is not None:
            df["tvu_m"] = tvu
        frames.append(df)
    return pd.concat(frames, ignore_index=True)


def section_soundings(bed, chainages, n_range, step=1.0, tvu=None):
    """Cross-section soundings: line id, chainage_m, offset_m, depth_cd_m every ``step`` m across."""
    n = np.arange(n_range[0], n_range[1] + step / 2, step)
    frames = []
    for i, c in enumerate(chainages):
        s = np.full(n.size, float(c))
        df = pd.DataFrame({"line": f"XS{i:03d}", "chainage_m": s, "offset_m": n, "depth_cd_m": bed(s, n) * np.ones(n.size)})
        if tvu is not None:
            df["tvu_m"] = tvu
        frames.append(df)
    return pd.concat(frames, ignore_index=True)
