"""Dredging volumes per category, per reach piece, per template row and in total, by three methods.

Categories (after USACE EM 1110-2-1003 ch. 15), with z the bed's depth below CD (positive down) and d_k the
template depths of :mod:`riverdepth.dredge.template` (side slopes included)::

    required             t = max(0, d_req − z)                                bed above the required prism
    advance_maintenance  t = max(0, d_am − z) − max(0, d_req − z)             between d_req and d_am
    allowable_overdepth  t = max(0, d_ao − z) − max(0, d_am − z)              between d_am and d_ao
    non_pay              t = max(0, z_after − max(z_before, d_ao))            removed below d_ao (grid only)

and volume V = ∫∫ t dA over the footprint (m³). Methods, side by side:

- ``grid`` — the bed surface cell by cell: V = Σ cell_area · t(cell centre); the cells are the grid's own
  (the lattice of :mod:`riverdepth.dredge.pieces` aligned to the grid's transform, so footprint cells off the
  raster are still counted — as uncovered).
- ``tin`` — a Delaunay TIN of the accepted soundings' (x, y, depth_cd_m), linear in each triangle,
  evaluated on a lattice of ``lattice_m`` (default 1 m) over the footprint; outside the TIN's convex hull, or
  in a triangle with an edge longer than ``max_edge_m``, the footprint is uncovered.
- ``aea`` — average end area between surveyed cross-sections: per section the end area A_k of each
  category across the footprint (its profile = its soundings sorted by offset, linear between them,
  integrated exactly between the soundings' offsets and the template's toes), V = L·(A1 + A2)/2 with L the chainage between sections; the
  prismoidal formula V = L/6·(A1 + 4·Am + A2) (Am: the end area of the mean of the two profiles at equal
  offsets) is reported as its difference from AEA, ``prismoidal_correction_m3``. A piece covering part of
  an interval takes the integral of the linear (AEA) or quadratic (prismoidal) A(s) over its part.

  **AEA on bends.** Sections are perpendicular to the centreline and so not parallel: between two sections
  Δs apart on the centreline, the ground at offset n (left +) is Δs·(1 − κ·n) apart (κ > 0 turning left).
  With L = Δs the material on the inner bank (n·κ > 0) is over-counted and on the outer bank under-counted;
  for a template symmetric about the centreline on a uniform bed the two cancel, but an axis offset a
  gives V_aea = V_true / (1 − κ·a) for a uniform cross-section. AEA's ``area_m2`` is likewise L × width.

**Coverage is never silent.** Every row carries ``surveyed_share``, ``interpolated_share`` and
``uncovered_share`` of its footprint's area, and ``coverage_ok`` = surveyed + interpolated ≥
``coverage_min`` (default 0.95). Uncovered footprint contributes nothing to ``volume_m3`` — read the
volume with its uncovered share. Grid: coverage band 1 = surveyed, 2 = interpolated, NaN/off-raster =
uncovered. TIN: within ``near_m`` of a sounding = surveyed, elsewhere in the TIN = interpolated. AEA: the
part of an interval between sections no farther apart than ``max_gap_m`` (default 2 × the median
spacing) within ``near_m`` of either section = surveyed, the rest interpolated (scaled across by the share
of the footprint's width the two profiles cover); before the first section, after the last and in longer
intervals: uncovered.

**Uncertainty (95 %).** ``volume_low_m3``/``volume_high_m3``: the volumes recomputed with the bed shifted
down/up by its 95 % uncertainty U everywhere at once (grid: the ``uncertainty_m`` band, NaN taken as 0;
TIN/AEA: the soundings' ``tvu_m`` interpolated like the depths; without ``tvu_m`` NaN). The shift is taken
as fully correlated over the reach — a conservative bound (independent cell errors would largely average
out); it covers the survey's error, not the dredging's.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import ndimage
from scipy.spatial import Delaunay, QhullError, cKDTree

from .pieces import piece_lattice, reach_pieces
from .template import BAND_NAMES, Template

__all__ = ["CATEGORIES", "VOLUME_COLUMNS", "UNCERTAINTY_NOTE", "category_thickness", "grid_volumes", "tin_volumes",
           "aea_volumes", "non_pay_volumes", "section_profiles", "tidy_volumes"]

CATEGORIES = BAND_NAMES  # a category is the material down to its band's surface, below the one before
#: the columns of every volume table, in order
VOLUME_COLUMNS = ["level", "piece", "row", "from_chainage_m", "to_chainage_m", "method", "category", "volume_m3",
                  "volume_low_m3", "volume_high_m3", "prismoidal_correction_m3", "area_m2", "surveyed_share",
                  "interpolated_share", "uncovered_share", "coverage_ok"]
UNCERTAINTY_NOTE = ("volume_low_m3/volume_high_m3: volumes with the bed shifted by ± its 95 % uncertainty "
                    "everywhere at once (fully correlated: a conservative bound); grid: uncertainty_m band, "
                    "tin/aea: soundings' tvu_m (none without it)")


def category_thickness(depths: dict, bed) -> dict[str, np.ndarray]:
    """Thickness (m) of each category's material above the template at the bed depth ``bed`` (below CD).

    ``depths``: band → template depth (see :meth:`Template.depths`). NaN where the bed or template is NaN.
    """
    bed = np.asarray(bed, float)
    cum = {k: np.maximum(0.0, depths[k] - bed) for k in BAND_NAMES}  # NaN propagates
    return {"required": cum["required"], "advance_maintenance": cum["advance_maintenance"] - cum["required"],
            "allowable_overdepth": cum["allowable_overdepth"] - cum["advance_maintenance"]}


def _record(piece, method, category, volume, low, high, surveyed, interpolated, area, correction=np.nan):
    return {"piece": int(piece["piece"]), "row": int(piece["row"]), "from_chainage_m": float(piece["from_chainage_m"]),
            "to_chainage_m": float(piece["to_chainage_m"]), "method": method, "category": category,
            "volume_m3": float(volume), "volume_low_m3": float(low), "volume_high_m3": float(high),
            "prismoidal_correction_m3": float(correction), "area_m2": float(area),
            "surveyed_m2": float(surveyed), "interpolated_m2": float(interpolated)}


def _lattice_records(lat, method, bed, unc, surveyed, covered, categories=CATEGORIES, thickness=None):
    """Records of one piece's lattice: volumes of covered points, the ±U volumes, the coverage areas."""
    ca = lat.cell_area_m2
    th = thickness or category_thickness(lat.depths, bed)
    if unc is not None:
        lo = category_thickness(lat.depths, bed + unc)   # deeper bed: less material
        hi = category_thickness(lat.depths, bed - unc)
    out = []
    for k in categories:
        v = float(np.sum(th[k][covered])) * ca
        vl = float(np.sum(lo[k][covered])) * ca if unc is not None else np.nan
        vh = float(np.sum(hi[k][covered])) * ca if unc is not None else np.nan
        out.append((k, v, vl, vh, float(surveyed.sum()) * ca, float((covered & ~surveyed).sum()) * ca, lat.size * ca))
    return out


def _grid_values(grid, x, y, names):
    """Band values at the cells holding points x, y (NaN off the raster)."""
    t = grid.transform
    col = np.floor((x - t.c) / t.a)
    row = np.floor((y - t.f) / t.e)
    rows, cols = grid.shape
    ok = (col >= 0) & (col < cols) & (row >= 0) & (row < rows)
    r, c = row[ok].astype(np.int64), col[ok].astype(np.int64)
    out = {}
    for name in names:
        v = np.full(x.shape, np.nan)
        v[ok] = grid.bands[name][r, c]
        out[name] = v
    return out


def _grid_pieces(grid, centreline, template: Template, reach_m: float):
    """Each reach piece with its lattice on ``grid``'s own cells."""
    t = grid.transform
    for _, p in reach_pieces(template, reach_m).iterrows():
        yield p, piece_lattice(centreline, template, p, abs(t.a), origin=(t.c, t.f))


def grid_volumes(grid, centreline, template: Template, *, reach_m: float = 100.0,
                 coverage_min: float = 0.95) -> pd.DataFrame:
    """Volumes of the ``grid`` method (see the module docstring) as a tidy table (:data:`VOLUME_COLUMNS`)."""
    recs = []
    for p, lat in _grid_pieces(grid, centreline, template, reach_m):
        v = _grid_values(grid, lat.x, lat.y, ("depth_cd_m", "uncertainty_m", "coverage"))
        bed = v["depth_cd_m"]
        covered = np.isfinite(bed) & np.isin(v["coverage"], (1, 2))
        surveyed = covered & (v["coverage"] == 1)
        unc = np.nan_to_num(v["uncertainty_m"], nan=0.0)
        for k, vol, lo, hi, sa, ia, area in _lattice_records(lat, "grid", bed, unc, surveyed, covered):
            recs.append(_record(p, "grid", k, vol, lo, hi, sa, ia, area))
    return tidy_volumes(recs, coverage_min)


def _accepted(soundings: pd.DataFrame) -> pd.DataFrame:
    ok = np.isfinite(soundings["x"].to_numpy(float)) & np.isfinite(soundings["y"].to_numpy(float))
    ok &= np.isfinite(soundings["depth_cd_m"].to_numpy(float))
    if "accepted" in soundings:
        ok &= soundings["accepted"].to_numpy(bool)
    return soundings[ok]


def tin_volumes(soundings: pd.DataFrame, centreline, template: Template, *, reach_m: float = 100.0,
                lattice_m: float = 1.0, near_m: float = 5.0, max_edge_m: float = np.inf,
                coverage_min: float = 0.95) -> pd.DataFrame:
    """Volumes of the ``tin`` method: a Delaunay TIN of the accepted ``soundings`` (columns x, y, depth_cd_m;
    optional accepted, tvu_m) evaluated every ``lattice_m`` m over the footprint (module docstring)."""
    acc = _accepted(soundings)
    if len(acc) < 3:
        raise ValueError(f"{len(acc)} accepted soundings with a position and a depth below CD; a TIN needs at least 3")
    px, py = acc["x"].to_numpy(float), acc["y"].to_numpy(float)
    ox, oy = float(np.mean(px)), float(np.mean(py))
    pts = np.column_stack([px - ox, py - oy])
    z = acc["depth_cd_m"].to_numpy(float)
    tvu = acc["tvu_m"].to_numpy(float) if "tvu_m" in acc else None
    pieces = reach_pieces(template, reach_m)
    lats = [piece_lattice(centreline, template, p, lattice_m) for _, p in pieces.iterrows()]
    # every piece's lattice at once: one point location and one nearest-sounding query for the whole footprint
    qx = np.concatenate([lat.x for lat in lats]) if lats else np.zeros(0)
    qy = np.concatenate([lat.y for lat in lats]) if lats else np.zeros(0)
    q = np.column_stack([qx - ox, qy - oy])
    tri, used, simplex, bary = _tin_at(pts, q)
    verts = tri.points[tri.simplices]
    usable = np.max(np.linalg.norm(verts - np.roll(verts, 1, axis=1), axis=2), axis=1) <= max_edge_m
    hit = simplex >= 0
    simplex[hit] = np.where(usable[simplex[hit]], simplex[hit], -1)
    z = z[used]
    tvu = tvu[used] if tvu is not None else None
    covered_all = simplex >= 0
    idx = tri.simplices[simplex[covered_all]]
    bed_all = np.full(q.shape[0], np.nan)
    bed_all[covered_all] = np.einsum("ki,ki->k", bary[covered_all], z[idx])
    unc_all = None
    if tvu is not None:
        unc_all = np.full(q.shape[0], np.nan)
        unc_all[covered_all] = np.einsum("ki,ki->k", bary[covered_all], tvu[idx])
    d, _ = cKDTree(pts).query(q, distance_upper_bound=near_m * (1 + 1e-9))
    surveyed_all = covered_all & (d <= near_m)
    recs = []
    ends = np.cumsum([0] + [lat.size for lat in lats])
    for (_, p), lat, a, b in zip(pieces.iterrows(), lats, ends[:-1], ends[1:]):
        unc = unc_all[a:b] if unc_all is not None else None
        for k, vol, lo, hi, sa, ia, area in _lattice_records(lat, "tin", bed_all[a:b], unc, surveyed_all[a:b],
                                                              covered_all[a:b]):
            recs.append(_record(p, "tin", k, vol, lo, hi, sa, ia, area))
    return tidy_volumes(recs, coverage_min)


def _barycentric_transforms(tri) -> np.ndarray:
    """``tri.transform`` of a 2-D Delaunay in numpy: per triangle T⁻¹ (rows 0–1) and its third vertex r (row 2),
    so the weights of x are T⁻¹·(x − r) and 1 − their sum; NaN for a triangle too flat to invert (reciprocal
    condition number in the 1-norm < 1000·ε, as scipy's). scipy computes it with one LAPACK call per triangle,
    which OpenBLAS's threads slow from ~1 s to tens of seconds on a loaded machine."""
    v = tri.points[tri.simplices]
    r = v[:, 2]
    a, b = v[:, 0, 0] - r[:, 0], v[:, 1, 0] - r[:, 0]   # T = [[a, b], [c, d]]: columns v0 − r, v1 − r
    c, d = v[:, 0, 1] - r[:, 1], v[:, 1, 1] - r[:, 1]
    det = a * d - b * c
    out = np.empty((det.size, 3, 2))
    with np.errstate(invalid="ignore", divide="ignore"):
        rcond = np.abs(det) / (np.maximum(np.abs(a) + np.abs(c), np.abs(b) + np.abs(d))
                               * np.maximum(np.abs(a) + np.abs(b), np.abs(c) + np.abs(d)))
        out[:, 0, 0], out[:, 0, 1] = d / det, -b / det
        out[:, 1, 0], out[:, 1, 1] = -c / det, a / det
    out[:, 2] = r
    out[~(rcond >= 1000 * np.finfo(float).eps)] = np.nan
    return out


def _tin_at(pts, q, margin_m: float = 200.0, cell_m: float = 20.0):
    """The Delaunay TIN of the soundings ``pts`` (N, 2) as far as the points ``q`` need it: ``(tri, used,
    simplex, bary)`` — ``tri`` of the soundings ``pts[used]``, and per point of ``q`` its triangle in ``tri``
    (−1: none) and barycentric weights (:func:`_locate_in_tin`).

    A TIN of the whole day costs seconds where the template covers a few km of it, so first only the
    soundings in the ``cell_m`` cells within ``margin_m`` of ``q`` (the zone) are triangulated. A triangle of
    that TIN whose circumcircle lies in the zone has no sounding of the day inside it (all the zone's are in
    the TIN), so it is a triangle of the whole day's TIN too. That TIN is kept when every point of ``q``
    falls in such a triangle and qhull left no sounding out (no precision merging); else the whole day is
    triangulated."""
    n = pts.shape[0]
    if q.shape[0]:
        lo = pts.min(axis=0)
        k = int(np.ceil(margin_m / cell_m))
        shape = tuple(np.floor((pts.max(axis=0) - lo) / cell_m).astype(int) + 1)
        occ = np.zeros(shape, bool)
        qc = np.floor((q - lo) / cell_m).astype(np.int64)
        inq = (qc >= 0).all(axis=1) & (qc < np.array(shape)).all(axis=1)
        occ[qc[inq, 0], qc[inq, 1]] = True
        zone = occ.view(np.uint8)  # dilated by k cells each way: a square, so one axis at a time
        for axis in (0, 1):
            zone = ndimage.maximum_filter1d(zone, 2 * k + 1, axis=axis, mode="constant")
        zone = zone.astype(bool)
        pc = np.minimum(np.floor((pts - lo) / cell_m).astype(np.int64), np.array(shape) - 1)
        used = np.flatnonzero(zone[pc[:, 0], pc[:, 1]])
        try:
            tri = Delaunay(pts[used]) if 3 <= used.size < 0.8 * n else None
        except QhullError:  # e.g. the zone's soundings all on one line
            tri = None
        if tri is not None:
            simplex, bary = _locate_in_tin(tri, q)
            if not tri.coplanar.size and (simplex >= 0).all() and _circles_in(tri, np.unique(simplex), zone, lo,
                                                                               cell_m):
                return tri, used, simplex, bary
    tri = Delaunay(pts)
    return (tri, np.arange(n)) + _locate_in_tin(tri, q)


def _circles_in(tri, simplices, zone, lo, cell_m) -> bool:
    """Whether the circumcircle of each of ``simplices`` of ``tri`` lies in the ``zone`` cells (its bounding
    box's cells all in the zone; a summed-area table of the zone counts them)."""
    v = tri.points[tri.simplices[simplices]]
    a, b, c = v[:, 0], v[:, 1], v[:, 2]
    d = 2 * (a[:, 0] * (b[:, 1] - c[:, 1]) + b[:, 0] * (c[:, 1] - a[:, 1]) + c[:, 0] * (a[:, 1] - b[:, 1]))
    a2, b2, c2 = (a ** 2).sum(1), (b ** 2).sum(1), (c ** 2).sum(1)
    with np.errstate(invalid="ignore", divide="ignore"):
        cx = (a2 * (b[:, 1] - c[:, 1]) + b2 * (c[:, 1] - a[:, 1]) + c2 * (a[:, 1] - b[:, 1])) / d
        cy = (a2 * (c[:, 0] - b[:, 0]) + b2 * (a[:, 0] - c[:, 0]) + c2 * (b[:, 0] - a[:, 0])) / d
    r = np.hypot(a[:, 0] - cx, a[:, 1] - cy) * (1 + 1e-9) + 1e-9 * cell_m
    if not np.isfinite(r).all():
        return False
    i0, i1 = np.floor((cx - r - lo[0]) / cell_m).astype(np.int64), np.floor((cx + r - lo[0]) / cell_m).astype(np.int64)
    j0, j1 = np.floor((cy - r - lo[1]) / cell_m).astype(np.int64), np.floor((cy + r - lo[1]) / cell_m).astype(np.int64)
    if i0.min() < 0 or j0.min() < 0 or i1.max() >= zone.shape[0] or j1.max() >= zone.shape[1]:
        return False
    sat = np.zeros((zone.shape[0] + 1, zone.shape[1] + 1), np.int64)
    sat[1:, 1:] = zone.cumsum(0).cumsum(1)
    count = sat[i1 + 1, j1 + 1] - sat[i0, j1 + 1] - sat[i1 + 1, j0] + sat[i0, j0]
    return bool((count == (i1 - i0 + 1) * (j1 - j0 + 1)).all())


def _locate_in_tin(tri, q):
    """Containing triangle (−1: none) and barycentric weights of the points ``q`` (N, 2), in the TIN's own
    coordinates (scipy's ``find_simplex``, on the transforms of :func:`_barycentric_transforms` when scipy
    has not computed its own yet)."""
    if getattr(tri, "_transform", 0) is None:  # scipy's lazy cache of ``transform``, unset
        tri._transform = _barycentric_transforms(tri)
    simplex = tri.find_simplex(q)
    bary = np.zeros((q.shape[0], 3))
    hit = simplex >= 0
    t = tri.transform[simplex[hit]]
    b2 = np.einsum("kij,kj->ki", t[:, :2], q[hit] - t[:, 2])
    bary[hit] = np.column_stack([b2, 1.0 - b2.sum(axis=1)])
    return simplex, bary


def section_profiles(cross_sections: pd.DataFrame, line_column: str = "line") -> list[dict]:
    """Per cross-section line (sorted by chainage): ``line``, ``chainage_m`` (median of its soundings),
    ``offset_m`` (sorted, duplicates averaged), ``depth_cd_m`` and ``tvu_m`` (or None)."""
    need = [line_column, "chainage_m", "offset_m", "depth_cd_m"]
    missing = [c for c in need if c not in cross_sections]
    if missing:
        raise ValueError(f"cross_sections: no column {', '.join(missing)}; expected {', '.join(need)} (optional tvu_m)")
    cs = cross_sections
    ok = np.ones(len(cs), bool)
    for c in need[1:]:
        ok &= np.isfinite(cs[c].to_numpy(float))
    if "accepted" in cs:
        ok &= cs["accepted"].to_numpy(bool)
    cs = cs[ok]
    has_tvu = "tvu_m" in cs
    cols = ["depth_cd_m", "tvu_m"] if has_tvu else ["depth_cd_m"]
    # one groupby for every line's duplicate offsets, then split by line (a groupby per line cost ~2 ms each)
    prof = cs.groupby([line_column, "offset_m"], sort=True)[cols].mean()
    codes = prof.index.codes[0]
    cuts = np.r_[0, np.flatnonzero(np.diff(codes)) + 1, codes.size]
    offsets = prof.index.get_level_values(1).to_numpy(float)
    values = {c: prof[c].to_numpy(float) for c in cols}
    key, labels = pd.factorize(cs[line_column], sort=True)
    order = np.argsort(key, kind="stable")
    ch = cs["chainage_m"].to_numpy(float)[order]
    ch_cuts = np.searchsorted(key[order], np.arange(labels.size + 1))
    out = []
    for a, b in zip(cuts[:-1], cuts[1:]):
        if b - a < 2:
            continue
        line = prof.index.levels[0][codes[a]]
        i = labels.get_loc(line)
        out.append({"line": line, "chainage_m": float(np.median(ch[ch_cuts[i]:ch_cuts[i + 1]])),
                    "offset_m": offsets[a:b], "depth_cd_m": values["depth_cd_m"][a:b],
                    "tvu_m": values["tvu_m"][a:b] if has_tvu else None})
    out.sort(key=lambda d: d["chainage_m"])
    return out


def _positive_integral(x, f) -> float:
    """∫ max(0, f) dx of the piecewise-linear f through (x, f) — exact, sign changes inside intervals included."""
    f0, f1, dx = f[:-1], f[1:], np.diff(x)
    both = (f0 >= 0) & (f1 >= 0)
    cross = (f0 > 0) != (f1 > 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        pos = np.maximum(f0, f1)
        part = np.where(cross & ~both, 0.5 * dx * pos * pos / (np.abs(f0) + np.abs(f1)), 0.0)
    return float(np.sum(np.where(both, 0.5 * (f0 + f1) * dx, part)))


def _end_areas(template: Template, row: int, secs, shift: float = 0.0):
    """End areas (m²) per category across the footprint of ``row`` for the mean profile of ``secs`` (one
    section, or two for the prismoid's middle), the bed shifted by ``shift``·tvu; and the covered share of the
    footprint's width (where every profile has soundings). Integrated exactly: the thickness is linear between
    the soundings' offsets and the template's toes."""
    a = float(template.col("axis_offset_m")[row])
    h = float(template.footprint_half_m()[row])
    b = float(template.col("bottom_width_m")[row]) / 2
    c_lo = max([a - h] + [float(s["offset_m"][0]) for s in secs])
    c_hi = min([a + h] + [float(s["offset_m"][-1]) for s in secs])
    if not c_hi > c_lo:
        return {k: 0.0 for k in CATEGORIES}, 0.0
    nn = np.unique(np.concatenate([s["offset_m"] for s in secs] + [np.array([a - b, a + b, c_lo, c_hi])]))
    nn = nn[(nn >= c_lo) & (nn <= c_hi)]
    z = np.mean([np.interp(nn, s["offset_m"], s["depth_cd_m"]) for s in secs], axis=0)
    if shift:
        z = z + shift * np.mean([np.interp(nn, s["offset_m"], s["tvu_m"]) for s in secs], axis=0)
    d = template.depths(np.zeros(nn.size), nn, row=row)
    cum = {k: _positive_integral(nn, d[k] - z) for k in BAND_NAMES}
    areas = {"required": cum["required"], "advance_maintenance": cum["advance_maintenance"] - cum["required"],
             "allowable_overdepth": cum["allowable_overdepth"] - cum["advance_maintenance"]}
    return areas, (c_hi - c_lo) / (2 * h)


def aea_volumes(cross_sections: pd.DataFrame, template: Template, *, reach_m: float = 100.0, line_column: str = "line",
                max_gap_m: float | None = None, near_m: float = 5.0,
                coverage_min: float = 0.95) -> pd.DataFrame:
    """Volumes of the ``aea`` method from cross-section soundings (columns ``line_column``, chainage_m, offset_m,
    depth_cd_m; optional tvu_m, accepted): average end area plus the prismoidal correction (module docstring)."""
    secs = section_profiles(cross_sections, line_column)
    sc = np.array([s["chainage_m"] for s in secs])
    if max_gap_m is None:
        max_gap_m = 2.0 * float(np.median(np.diff(sc))) if sc.size >= 2 else 0.0
    has_tvu = bool(secs) and secs[0]["tvu_m"] is not None
    pieces = reach_pieces(template, reach_m)
    half = template.footprint_half_m()
    areas: dict[tuple, dict] = {}   # (row, section i, or (i, i + 1) for a middle) → variant → (areas, share)
    variants = {"mid": 0.0, "low": 1.0, "high": -1.0} if has_tvu else {"mid": 0.0}

    def areas_of(r, which):
        key = (r, which)
        if key not in areas:
            group = [secs[i] for i in (which if isinstance(which, tuple) else (which,))]
            areas[key] = {v: _end_areas(template, r, group, sh) for v, sh in variants.items()}
        return areas[key]

    recs = []
    for _, p in pieces.iterrows():
        r, p0, p1 = int(p["row"]), float(p["from_chainage_m"]), float(p["to_chainage_m"])
        width = 2 * half[r]
        vol = {(v, k): 0.0 for v in ("mid", "low", "high", "prism") for k in CATEGORIES}
        surveyed = interpolated = 0.0
        for i in range(sc.size - 1):
            s1, s2 = sc[i], sc[i + 1]
            L = s2 - s1
            lo, hi = max(p0, s1), min(p1, s2)
            if hi <= lo or L <= 0 or L > max_gap_m:
                continue
            t0, t1 = (lo - s1) / L, (hi - s1) / L
            a1, a2, am = areas_of(r, i), areas_of(r, i + 1), areas_of(r, (i, i + 1))
            for v in a1:
                for k in CATEGORIES:
                    A1, A2 = a1[v][0][k], a2[v][0][k]
                    vol[(v, k)] += L * (A1 * (t1 - t0) + (A2 - A1) * (t1 ** 2 - t0 ** 2) / 2)
                    if v == "mid":
                        Am = am[v][0][k]
                        c1, c2 = -3 * A1 + 4 * Am - A2, 2 * A1 - 4 * Am + 2 * A2
                        vol[("prism", k)] += L * (A1 * (t1 - t0) + c1 * (t1 ** 2 - t0 ** 2) / 2
                                                  + c2 * (t1 ** 3 - t0 ** 3) / 3)
            share = 0.5 * (a1["mid"][1] + a2["mid"][1])
            near = _overlap(lo, hi, s1, min(s1 + near_m, s2)) + _overlap(lo, hi, max(s2 - near_m, s1 + near_m), s2)
            surveyed += near * width * share
            interpolated += (hi - lo - near) * width * share
        for k in CATEGORIES:
            low = vol[("low", k)] if has_tvu else np.nan
            high = vol[("high", k)] if has_tvu else np.nan
            recs.append(_record(p, "aea", k, vol[("mid", k)], low, high, surveyed, interpolated, (p1 - p0) * width,
                                vol[("prism", k)] - vol[("mid", k)]))
    return tidy_volumes(recs, coverage_min)


def _overlap(a0, a1, b0, b1) -> float:
    return max(0.0, min(a1, b1) - max(a0, b0))


def non_pay_volumes(before, after, centreline, template: Template, *, reach_m: float = 100.0,
                    coverage_min: float = 0.95) -> pd.DataFrame:
    """Non-pay volume (grid method): material removed below the allowable-overdepth surface between a
    ``before`` and an ``after`` bed grid, t = max(0, z_after − max(z_before, d_ao)), on the ``after`` grid's
    cells (``before`` sampled at their centres). Surveyed where both grids are surveyed, uncovered where either
    is missing. The ±U range combines the two grids' uncertainties in quadrature (independent surveys)."""
    recs = []
    for p, lat in _grid_pieces(after, centreline, template, reach_m):
        va = _grid_values(after, lat.x, lat.y, ("depth_cd_m", "uncertainty_m", "coverage"))
        vb = _grid_values(before, lat.x, lat.y, ("depth_cd_m", "uncertainty_m", "coverage"))
        covered = (np.isfinite(va["depth_cd_m"]) & np.isfinite(vb["depth_cd_m"]) & np.isin(va["coverage"], (1, 2))
                   & np.isin(vb["coverage"], (1, 2)))
        surveyed = covered & (va["coverage"] == 1) & (vb["coverage"] == 1)
        u = np.hypot(np.nan_to_num(va["uncertainty_m"]), np.nan_to_num(vb["uncertainty_m"]))
        d_ao = lat.depths["allowable_overdepth"]

        floor = np.maximum(vb["depth_cd_m"], d_ao)  # removed below d_ao and below the before-surface
        ca = lat.cell_area_m2
        vol, lo, hi = (float(np.sum(np.maximum(0.0, va["depth_cd_m"] + sh - floor)[covered])) * ca
                       for sh in (0.0, -u, u))
        recs.append(_record(p, "grid", "non_pay", vol, lo, hi, surveyed.sum() * ca, (covered & ~surveyed).sum() * ca,
                            lat.size * ca))
    return tidy_volumes(recs, coverage_min)


def tidy_volumes(records, coverage_min: float = 0.95) -> pd.DataFrame:
    """Per-piece records → the tidy table: ``level`` reach (one piece), row (a template row) and total
    (``row`` = −1), with the coverage shares of the footprint area and ``coverage_ok``."""
    df = pd.DataFrame(records)
    if df.empty:
        return pd.DataFrame(columns=VOLUME_COLUMNS)
    sums = ["volume_m3", "volume_low_m3", "volume_high_m3", "prismoidal_correction_m3", "area_m2", "surveyed_m2",
            "interpolated_m2"]

    def agg(keys):
        g = df.groupby(keys, sort=False)
        out = g[sums].sum()
        nan = g[sums].agg(lambda c: c.isna().any())
        out = out.mask(nan.astype(bool))
        out["from_chainage_m"] = g["from_chainage_m"].min()
        out["to_chainage_m"] = g["to_chainage_m"].max()
        return out.reset_index()

    reach = df.assign(level="reach")
    rows = agg(["row", "method", "category"]).assign(level="row", piece=-1)
    total = agg(["method", "category"]).assign(level="total", piece=-1, row=-1)
    out = pd.concat([reach, rows, total], ignore_index=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        area = out["area_m2"].to_numpy(float)
        out["surveyed_share"] = np.where(area > 0, out["surveyed_m2"] / area, np.nan)
        out["interpolated_share"] = np.where(area > 0, out["interpolated_m2"] / area, np.nan)
    out["uncovered_share"] = 1.0 - out["surveyed_share"] - out["interpolated_share"]
    out["coverage_ok"] = (out["surveyed_share"] + out["interpolated_share"]) >= coverage_min - 1e-12
    return out[VOLUME_COLUMNS].reset_index(drop=True)
