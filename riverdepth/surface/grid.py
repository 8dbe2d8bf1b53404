"""Bed surface on a regular grid, interpolated in channel coordinates (chainage s, offset n).

River beds vary slowly along the river and quickly across it, so river-bathymetry practice interpolates in
(s, n) with a longer correlation along than across. Here:

1. **Soundings**: the accepted ones (no rejecting flag, a finite depth below chart datum), located on the
   centreline (``extend=True``: straight past its ends) and decimated to the median per pass and
   ``bin_m`` × ``bin_m`` (s, n) bin (the boat writes 5 pings a metre along a line; a stop piles up hundreds).
2. **Variogram**: power law, ``γ(h) = nugget + slope·h^1.5`` with the anisotropic distance
   ``h = sqrt((Δs/anisotropy)² + Δn²)``. The nugget comes from neighbouring bins of one pass (sounder
   noise), the slope from pairs of bins of different passes at the same chainage (or, with one pass, from
   lags along it). The exponent 1.5 (smoother than linear, as a river bed's cross-section is) keeps the
   estimate between two lines nearly linear across the river and the stated uncertainty near the lines
   small, growing towards the middle of the band.
3. **Ordinary kriging** at every grid cell from the ``neighbours`` nearest bins (anisotropic distance)
   *of each pass*, so a cell between two lines always sees both lines, not only the nearer one; at most
   ``max_neighbours`` in all. The kriging variance plus each bin's systematic (tide) uncertainty gives the
   per-cell uncertainty, reported at the 95 % level like IHO TVU.
4. **Extent**: the *surveyed corridor* is the cells whose centre has a sounding within the ellipse
   ``corridor_along_m`` along × ``corridor_across_m`` across; with ``extent = "band"`` (default) the band
   between the outermost lines (over a ``band_window_m`` window of chainage) is gridded too and marked
   *interpolated* in the coverage band. A river polygon, when given, clips both.

The grid itself is regular in the survey's projected CRS (north up, cells snapped to multiples of
``cell_m``), so it opens in any GIS; only the interpolation works in (s, n).

**Area surveys** (harbours, lakes: ``centreline=None``) have no channel: the same steps run in x, y with an
isotropic distance (anisotropy 1) and the survey lines in place of the passes — bins per line, the slope from
pairs of bins of different lines nearest each other (``isotropic``), the nearest bins *of each line*; the
surveyed corridor is a circle of ``corridor_across_m`` around a sounding and the band the convex hull of the
soundings (within ``max_interp_m`` of one). Cells have no chainage or offset (NaN).
"""

from __future__ import annotations

import logging
import time
from dataclasses import asdict, dataclass, field, replace

import contourpy
import geopandas as gpd
import numpy as np
import pandas as pd
import shapely
from affine import Affine
from rasterio.features import geometry_mask, shapes
from scipy.ndimage import maximum_filter1d, minimum_filter1d
from scipy.spatial import cKDTree

from ..config import ProductsSettings
from ..errors import ConfigError
from ..flags import HEIGHT_REJECTING
from ..interrupts import sigint_held
from ..soundings.tvu import K95
from .memory import check_grid_fits

__all__ = ["GridParams", "BedGrid", "GridFrame", "grid_frame", "check_surface_fits", "Variogram", "accepted_soundings",
           "decimate", "fit_variogram", "krige", "grid_soundings", "contour_lines", "coverage_polygons",
           "cross_section_lines", "sample_sections", "default_sections", "COVERAGE_SURVEYED", "COVERAGE_INTERPOLATED",
           "BANDS"]

log = logging.getLogger(__name__)

COVERAGE_SURVEYED = 1      # within the corridor ellipse of a sounding
COVERAGE_INTERPOLATED = 2  # between the passes, farther from soundings

#: bands of the GeoTIFF: name → (description, unit)
BANDS: dict[str, tuple[str, str]] = {
    "depth_cd_m": ("depth below chart datum (positive down)", "m"),
    "bed_elevation_m": ("bed elevation, ellipsoidal height (positive up)", "m"),
    "uncertainty_m": ("uncertainty of the gridded depth at 95 % (kriging ⊕ tide)", "m"),
    "distance_m": ("distance from the cell centre to the nearest accepted sounding", "m"),
    "soundings": ("accepted soundings inside the cell", "count"),
    "coverage": ("1 = surveyed corridor, 2 = interpolated between passes", "class"),
}


@dataclass(frozen=True)
class GridParams:
    """Knobs of :func:`grid_soundings`; those in ``[products]`` of survey.toml take its defaults."""

    cell_m: float = ProductsSettings.cell_m
    anisotropy: float = ProductsSettings.anisotropy    # along : across ratio of the variogram distance
    neighbours: int = 6              # nearest bins per pass
    max_neighbours: int = 24         # in all
    corridor_across_m: float = ProductsSettings.corridor_across_m
    corridor_along_m: float = ProductsSettings.corridor_along_m
    band_window_m: float = 100.0     # chainage window over which the outermost lines bound the band
    max_interp_m: float = 250.0      # no cell farther than this (anisotropic distance) from a sounding
    bin_m: float = 2.0
    extent: str = ProductsSettings.grid_extent   # "band" or "corridor"
    contour_interval_m: float = ProductsSettings.contour_interval_m

    def __post_init__(self):
        positive = ("cell_m", "anisotropy", "corridor_across_m", "corridor_along_m", "band_window_m",
                    "max_interp_m", "bin_m", "contour_interval_m")
        for name in positive:
            v = getattr(self, name)
            if not (isinstance(v, int | float) and np.isfinite(v) and v > 0):
                raise ConfigError(f"products.grid: {name} = {v!r}; expected a number > 0")
        if int(self.neighbours) < 1 or int(self.max_neighbours) < int(self.neighbours):
            raise ConfigError(f"products.grid: neighbours = {self.neighbours!r}, max_neighbours = "
                              f"{self.max_neighbours!r}; expected 1 ≤ neighbours ≤ max_neighbours")
        if self.extent not in ("band", "corridor"):
            raise ConfigError(f"products.grid_extent = {self.extent!r}; expected 'band' or 'corridor'")


@dataclass(frozen=True)
class Variogram:
    """Power variogram γ(h) = nugget + slope·h^exponent (m², h in anisotropic metres; 0 < exponent < 2),
    and where it came from."""

    nugget: float
    slope: float
    source: str = ""
    exponent: float = 1.5

    def __call__(self, h):
        h = np.asarray(h, float)
        if self.exponent == 1.5:  # h·√h: several times faster than the general power, equal to round-off
            return self.nugget + self.slope * (h * np.sqrt(h))
        return self.nugget + self.slope * h ** self.exponent


@dataclass
class BedGrid:
    """A gridded bed surface: 2-D arrays (rows north → south) on ``transform`` in ``crs``; NaN off-grid."""

    crs: object
    transform: object                # affine.Affine of the upper-left corner
    bands: dict[str, np.ndarray]     # name → 2-D float array (see BANDS)
    chainage_m: np.ndarray           # (s, n) of each gridded cell centre (NaN elsewhere)
    offset_m: np.ndarray
    params: GridParams
    variogram: Variogram
    stats: dict = field(default_factory=dict)

    @property
    def shape(self) -> tuple[int, int]:
        return self.bands["depth_cd_m"].shape

    def xy(self) -> tuple[np.ndarray, np.ndarray]:
        """Cell-centre x (columns) and y (rows) coordinates, 1-D."""
        t = self.transform
        rows, cols = self.shape
        return t.c + t.a * (np.arange(cols) + 0.5), t.f + t.e * (np.arange(rows) + 0.5)

    def sample(self, name: str, x, y) -> np.ndarray:
        """Value of band ``name`` in the cell holding each point (NaN outside the grid)."""
        t = self.transform
        col = np.floor((np.asarray(x, float) - t.c) / t.a)
        row = np.floor((np.asarray(y, float) - t.f) / t.e)
        rows, cols = self.shape
        ok = np.isfinite(col) & np.isfinite(row) & (col >= 0) & (col < cols) & (row >= 0) & (row < rows)
        out = np.full(np.shape(col), np.nan)
        out[ok] = self.bands[name][row[ok].astype(int), col[ok].astype(int)]
        return out

    def summary(self) -> dict:
        """JSON-friendly description for summary.json."""
        return {"params": asdict(self.params), "variogram": asdict(self.variogram), **self.stats}


# --------------------------------------------------------------------------------------------- pieces


def decimate(s, n, group, values: dict[str, np.ndarray], bin_m: float, *, x=None, y=None) -> pd.DataFrame:
    """Median of each of ``values`` per (group, s bin, n bin); mean s, n (and x, y) and count per bin.

    Rows are sorted by group then chainage. NaN values are left out of their column's median.
    """
    df = pd.DataFrame({"group": np.asarray(group), "s": np.asarray(s, float), "n": np.asarray(n, float)})
    if x is not None:
        df["x"], df["y"] = np.asarray(x, float), np.asarray(y, float)
    for k, v in values.items():
        df[k] = np.asarray(v, float)
    df = df[np.isfinite(df.s) & np.isfinite(df.n)]
    df["bs"] = np.floor(df.s / bin_m).astype(np.int64)
    df["bn"] = np.floor(df.n / bin_m).astype(np.int64)
    agg = {"s": ("s", "mean"), "n": ("n", "mean"), "count": ("s", "size")}
    if x is not None:
        agg.update(x=("x", "mean"), y=("y", "mean"))
    agg.update({k: (k, "median") for k in values})
    out = df.groupby(["group", "bs", "bn"], sort=True).agg(**agg).reset_index()
    return out.drop(columns=["bs", "bn"]).sort_values(["group", "s"], kind="stable").reset_index(drop=True)


def fit_variogram(points: pd.DataFrame, value: str, anisotropy: float, bin_m: float, *,
                  exponent: float = 1.5, isotropic: bool = False, max_lag_m: float = 250.0) -> Variogram:
    """Power variogram of decimated ``points`` (columns group, s, n, ``value``); see module docstring.

    ``isotropic`` (an area survey, (s, n) = (x, y)): the slope from each bin and the nearest bin of another
    group (line) at most ``max_lag_m`` away, instead of bins of other passes at the same chainage.
    """
    s, n, z, g = (points[c].to_numpy() for c in ("s", "n", value, "group"))
    ok = np.isfinite(z)
    s, n, z, g = s[ok], n[ok], z[ok], g[ok]
    if z.size < 2:
        return Variogram(0.01, 1e-3, "default (fewer than 2 soundings)", exponent)
    # nugget: consecutive bins of one pass, a bin or two apart
    same = g[1:] == g[:-1]
    ds, dn = np.diff(s), np.diff(n)
    close = same & (np.abs(ds) <= 2.5 * bin_m) & (np.abs(dn) <= 2.5 * bin_m)
    dz = np.diff(z)
    nugget = float(0.5 * np.mean(dz[close] ** 2)) if close.sum() >= 10 else 0.01  # includes the tiny h term
    nugget = max(nugget, 1e-6)
    groups = np.unique(g)
    if isotropic:
        return _isotropic_slope(s, n, z, g, nugget, bin_m, max_lag_m, exponent)
    # slope: pairs of different passes at (about) the same chainage
    pairs_h, pairs_g = [], []
    for a in groups:
        ia, ib = np.flatnonzero(g == a), np.flatnonzero(g > a)
        if not ib.size:
            continue
        order = ib[np.argsort(s[ib], kind="stable")]
        cand = order[_nearest_sorted(s[order], s[ia])]
        ok = (np.abs(s[cand] - s[ia]) <= bin_m) & (np.abs(n[cand] - n[ia]) > 5 * bin_m)
        pairs_h.append(np.hypot((s[cand] - s[ia])[ok] / anisotropy, (n[cand] - n[ia])[ok]))
        pairs_g.append(0.5 * (z[cand] - z[ia])[ok] ** 2)
    h = np.concatenate(pairs_h) if pairs_h else np.zeros(0)
    gam = np.concatenate(pairs_g) if pairs_g else np.zeros(0)
    source = f"across, {h.size} pairs of bins of different passes"
    if h.size < 20:  # one pass (or passes that never share a chainage): lags along the line
        lag = 100.0 * anisotropy
        hh, gg = [], []
        for a in groups:
            i = np.flatnonzero(g == a)
            j = np.searchsorted(s[i], s[i] + lag)
            ok = j < i.size
            hh.append(np.hypot((s[i][j[ok]] - s[i][ok]) / anisotropy, n[i][j[ok]] - n[i][ok]))
            gg.append(0.5 * (z[i][j[ok]] - z[i][ok]) ** 2)
        h, gam = np.concatenate(hh), np.concatenate(gg)
        source = f"along, {h.size} pairs {lag:.0f} m apart"
    if h.size < 5 or not (h.mean() > 0):
        return Variogram(nugget, 1e-4, "nugget fitted; slope default (too few pairs)", exponent)
    slope = max(float((gam.mean() - nugget) / np.mean(h ** exponent)), 1e-8)
    return Variogram(nugget, slope, source, exponent)


def _isotropic_slope(x, y, z, g, nugget: float, bin_m: float, max_lag_m: float, exponent: float) -> Variogram:
    """The power variogram's slope in x, y: each bin paired with the nearest bin of a later group (line),
    between 5 bins and ``max_lag_m`` apart; each pair once."""
    hh, gg = [], []
    for a in np.unique(g):  # per line: a few dozen
        ia, ib = np.flatnonzero(g == a), np.flatnonzero(g > a)
        if not ib.size:
            continue
        d, j = _query(cKDTree(np.column_stack([x[ib], y[ib]])), np.column_stack([x[ia], y[ia]]))
        ok = (d > 5 * bin_m) & (d <= max_lag_m)
        hh.append(d[ok])
        gg.append(0.5 * (z[ib[j[ok]]] - z[ia[ok]]) ** 2)
    h = np.concatenate(hh) if hh else np.zeros(0)
    gam = np.concatenate(gg) if gg else np.zeros(0)
    if h.size < 5:
        return Variogram(nugget, 1e-4, "nugget fitted; slope default (too few pairs of lines)", exponent)
    slope = max(float((gam.mean() - nugget) / np.mean(h ** exponent)), 1e-8)
    return Variogram(nugget, slope, f"isotropic, {h.size} pairs of bins of different lines", exponent)


def _nearest_sorted(sorted_values: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Index of the nearest element of the sorted 1-D ``sorted_values`` to each of ``q``."""
    j = np.clip(np.searchsorted(sorted_values, q), 0, sorted_values.size - 1)
    i = np.clip(j - 1, 0, sorted_values.size - 1)
    return np.where(np.abs(sorted_values[i] - q) < np.abs(sorted_values[j] - q), i, j)


def _query(tree, points, **kw):
    """``tree.query(points, **kw)`` with Ctrl-C held until its threads are done (:func:`sigint_held`)."""
    with sigint_held():
        return tree.query(points, **kw)


def krige(points, values, groups, query, variogram: Variogram, *, neighbours: int = 8, max_neighbours: int = 24,
          radius: float = np.inf, chunk: int = 1024, workers: int = -1):
    """Ordinary kriging of ``values`` (N, k) at points ``points`` (N, 2) to ``query`` (M, 2).

    Neighbours: the ``neighbours`` nearest points of each group (pass), at most ``max_neighbours`` in all,
    none farther than ``radius``. Returns ``(estimate (M, k), variance (M,), weights (M, K), index (M, K))``;
    a query with no neighbour within ``radius`` gets NaN; a neighbour beyond it weighs 0 and its value is not
    read (in ``index`` it may be any point of its group). Coordinates are whatever metric the variogram
    expects (scaled channel coordinates, or plain x, y for isotropic kriging). ``workers``: threads of the
    neighbour search (cKDTree; -1 all cores).

    Cost: per query the K × K system, built from the K(K-1)/2 neighbour pairs (γ is symmetric) in chunks of
    ``chunk`` queries that stay in the CPU cache, and solved batched (LAPACK per system).
    """
    points = np.asarray(points, float)
    query = np.asarray(query, float)
    values = np.asarray(values, float)
    squeeze = values.ndim == 1
    values = values[:, None] if squeeze else values
    groups = np.asarray(groups)
    m = query.shape[0]
    idx_parts, dist_parts = [], []
    bound = radius * (1 + 1e-9) if np.isfinite(radius) else np.inf  # prunes the search: beyond it, unused
    for grp in np.unique(groups):
        sel = np.flatnonzero(groups == grp)
        k = min(int(neighbours), sel.size)
        d, i = _query(cKDTree(points[sel]), query, k=k, distance_upper_bound=bound, workers=workers)
        d, i = d.reshape(m, k), i.reshape(m, k)
        idx_parts.append(sel[np.minimum(i, sel.size - 1)])
        dist_parts.append(d)
    idx = np.concatenate(idx_parts, axis=1)
    dist = np.concatenate(dist_parts, axis=1)
    if idx.shape[1] > max_neighbours:
        keep = np.argpartition(dist, max_neighbours - 1, axis=1)[:, :max_neighbours]
        idx = np.take_along_axis(idx, keep, axis=1)
        dist = np.take_along_axis(dist, keep, axis=1)
    use = dist <= radius
    kk = idx.shape[1]
    est = np.full((m, values.shape[1]), np.nan)
    var = np.full(m, np.nan)
    weights = np.zeros((m, kk))
    iu, ju = np.triu_indices(kk, 1)
    diag = np.arange(kk)
    for a in range(0, m, chunk):
        b = min(a + chunk, m)
        ii, uu = idx[a:b], use[a:b]
        has = uu.any(axis=1)
        px, py = points[ii, 0], points[ii, 1]                 # (c, K)
        dx, dy = px[:, iu] - px[:, ju], py[:, iu] - py[:, ju]
        g = variogram(np.sqrt(dx * dx + dy * dy))             # (c, K(K-1)/2)
        A = np.empty((b - a, kk + 1, kk + 1))
        A[:, iu, ju] = g
        A[:, ju, iu] = g
        A[:, diag, diag] = 0.0
        A[:, :kk, kk] = A[:, kk, :kk] = 1.0
        A[:, kk, kk] = 0.0
        rhs = np.ones((b - a, kk + 1))
        rhs[:, :kk] = variogram(np.hypot(px - query[a:b, None, 0], py - query[a:b, None, 1]))
        # neighbours beyond the radius (and rows without any) get weight 0 through an identity row
        off = ~uu | ~has[:, None]
        if off.any():
            A[:, :kk, :][off] = 0.0
            A[:, :, :kk].transpose(0, 2, 1)[off] = 0.0
            r, c = np.nonzero(off)
            A[r, c, c] = 1.0
            rhs[:, :kk][off] = 0.0
            A[~has, kk, kk] = 1.0   # no neighbour at all: keep the system regular, answer discarded
        sol = np.linalg.solve(A, rhs[..., None])[..., 0]
        w = sol[:, :kk]
        weights[a:b] = w
        est[a:b] = np.einsum("ck,ckv->cv", w, np.where(uu[..., None], values[ii], 0.0))
        var[a:b] = np.maximum((sol * rhs).sum(1), 0.0)
        est[a:b][~has] = np.nan
        var[a:b][~has] = np.nan
    return (est[:, 0] if squeeze else est), var, weights, idx


def _envelope(s, n, bin_along: float, pad_along: float, pad_across: float):
    """(s, n) envelope of the points: per chainage bin the offset range, widened along and across.

    Returns bin-edge chainages and the low/high offsets per bin (NaN where the bin is empty).
    """
    s0 = np.floor((np.nanmin(s) - pad_along) / bin_along) * bin_along
    nb = int(np.ceil((np.nanmax(s) + pad_along - s0) / bin_along)) + 1
    b = np.clip(((s - s0) / bin_along).astype(np.int64), 0, nb - 1)
    lo = np.full(nb, np.inf)
    hi = np.full(nb, -np.inf)
    np.minimum.at(lo, b, n)
    np.maximum.at(hi, b, n)
    w = 2 * int(np.ceil(pad_along / bin_along)) + 1
    lo = minimum_filter1d(lo, w, mode="constant", cval=np.inf) - pad_across
    hi = maximum_filter1d(hi, w, mode="constant", cval=-np.inf) + pad_across
    empty = ~np.isfinite(lo)
    lo[empty], hi[empty] = np.nan, np.nan
    return s0 + bin_along * np.arange(nb), lo, hi


def _band(s, n, cs, cn, window: float, bin_along: float = 10.0) -> np.ndarray:
    """Cells (cs, cn) between the lowest and highest offset of the points within ±window of chainage."""
    edges, lo, hi = _envelope(s, n, bin_along, window, 0.0)
    b = np.clip(((cs - edges[0]) / bin_along).astype(np.int64), 0, edges.size - 1)
    with np.errstate(invalid="ignore"):
        return (cn >= lo[b]) & (cn <= hi[b])


def _envelope_polygon(centreline, s, n, pad_along: float, pad_across: float, cell: float):
    """The (s, n) envelope of the points (see :func:`_envelope`) as a polygon in x, y, widened by a cell."""
    bin_along = max(cell, 25.0)
    edges, lo, hi = _envelope(s, n, bin_along, pad_along, pad_across + cell)
    ok = np.isfinite(lo)
    polys = []
    for run in np.split(np.arange(edges.size), np.flatnonzero(np.diff(ok.astype(int))) + 1):
        if not ok[run[0]]:
            continue
        ss = np.r_[edges[run], edges[run[-1]] + bin_along]
        lo_r, hi_r = np.r_[lo[run], lo[run[-1]]], np.r_[hi[run], hi[run[-1]]]
        xl, yl = centreline.point_at(ss, hi_r, extend=True)
        xr, yr = centreline.point_at(ss[::-1], lo_r[::-1], extend=True)
        ring = np.column_stack([np.r_[xl, xr], np.r_[yl, yr]])
        ring = ring[np.isfinite(ring).all(axis=1)]
        if len(ring) >= 3:
            polys.append(shapely.make_valid(shapely.Polygon(ring)))
    if not polys:
        return None
    return shapely.union_all(polys).buffer(cell)


@dataclass(frozen=True)
class GridFrame:
    """The raster a bed surface is computed on: the soundings' envelope and the north-up cells around it."""

    envelope: object                 # shapely (Multi)Polygon in the CRS: the (s, n) envelope, clipped
    transform: Affine                # of the upper-left corner; cell size transform.a
    rows: int
    cols: int

    @property
    def envelope_cells(self) -> float:
        return float(self.envelope.area) / self.transform.a ** 2


def grid_frame(centreline, s, n, params: GridParams, river_polygon=None) -> GridFrame:
    """The envelope of points at chainage ``s``, offset ``n`` (padded by the corridor, clipped by
    ``river_polygon``) and the cells snapped to ``params.cell_m`` over it; nothing of cell size allocated.
    ``centreline=None`` (an area survey): ``s``, ``n`` are x, y and the envelope is their convex hull widened by
    the corridor across. Raises :class:`ValueError` when the envelope does not overlap the river polygon."""
    cell = float(params.cell_m)
    if centreline is None:
        hull = shapely.convex_hull(shapely.multipoints(np.column_stack([s, n])))
        envelope = hull.buffer(params.corridor_across_m + cell)
    else:
        envelope = _envelope_polygon(centreline, s, n, params.corridor_along_m, params.corridor_across_m, cell)
    if envelope is not None and river_polygon is not None:
        envelope = envelope.intersection(river_polygon)
    if envelope is None or envelope.is_empty:
        raise ValueError("the soundings' corridor does not overlap the river polygon; check products.river_polygon")
    bx0, by0, bx1, by1 = envelope.bounds
    x0, x1 = np.floor(bx0 / cell) * cell - cell, np.ceil(bx1 / cell) * cell + cell
    y0, y1 = np.floor(by0 / cell) * cell - cell, np.ceil(by1 / cell) * cell + cell
    cols, rows = int(round((x1 - x0) / cell)), int(round((y1 - y0) / cell))
    return GridFrame(envelope, Affine(cell, 0.0, x0, 0.0, -cell, y1), rows, cols)


def check_surface_fits(centreline, s, n, params: GridParams, what: str, river_polygon=None) -> None:
    """Refuse (:class:`riverdepth.errors.ResourceError`) before any work a bed surface of ``params`` over
    points at ``s``, ``n`` that would not fit in memory (:func:`riverdepth.surface.memory.check_grid_fits`);
    ``what`` names the setting in the message."""
    ok = np.isfinite(s) & np.isfinite(n)
    if ok.sum() < 3:
        return  # too few points for a surface: grid_soundings says so
    try:
        frame = grid_frame(centreline, np.asarray(s)[ok], np.asarray(n)[ok], params, river_polygon)
    except ValueError:
        return  # grid_soundings says so
    check_grid_fits(frame.rows, frame.cols, frame.envelope_cells, float(params.cell_m), what)


# --------------------------------------------------------------------------------------------- main


def accepted_soundings(soundings: pd.DataFrame) -> pd.DataFrame:
    """Soundings usable for the surface: accepted by the pipeline (column ``accepted``, see
    :func:`riverdepth.flags.rejecting_flags`), positioned, with a finite depth below CD."""
    if "accepted" not in soundings:
        raise ValueError("the soundings have no 'accepted' column; give the soundings of a processed survey "
                         "(riverdepth.process(...).soundings or the soundings layer of survey.gpkg)")
    ok = soundings["accepted"].to_numpy(bool) & np.isfinite(soundings["depth_cd_m"].to_numpy(float))
    ok &= np.isfinite(soundings["x"].to_numpy(float)) & np.isfinite(soundings["y"].to_numpy(float))
    return soundings[ok]


_GRID_COLUMNS = ("accepted", "x", "y", "depth_cd_m", "bed_elevation_m", "qc_flags", "pass", "survey_line",
                 "tide_uncertainty_m")


def grid_soundings(soundings: pd.DataFrame, centreline, crs, params: GridParams = GridParams(), *,
                   river_polygon=None, tide_sigma_m: float | None = None, coords: str = "channel",
                   per_pass: bool = True, cell_setting: str | None = None) -> BedGrid:
    """Grid the accepted ``soundings`` (columns x, y, depth_cd_m, bed_elevation_m, pass, qc_flags; optional
    tide_uncertainty_m) onto a regular grid in ``crs`` (see module docstring).

    ``river_polygon``: a shapely (Multi)Polygon in ``crs`` clipping the grid. ``tide_sigma_m``: 1-σ tide
    uncertainty for soundings without their own ``tide_uncertainty_m``. ``coords="xy"`` interpolates
    isotropically in x, y instead (same cells, same variogram; for comparison); ``per_pass=False`` takes the
    ``max_neighbours`` nearest bins whatever their pass, as common isotropic gridding does. ``centreline=None``
    (an area survey): isotropic in x, y, the survey lines (column ``survey_line``) in place of the passes.
    ``cell_setting`` names the cell size and where it was set (default ``"products.cell_m = 10"``) in the
    message of the :class:`riverdepth.errors.ResourceError` raised, before anything of cell size is allocated,
    when the grid would not fit in memory.

    Raises :class:`ValueError` when no sounding is usable.
    """
    if coords not in ("channel", "xy"):
        raise ValueError(f"coords = {coords!r}; expected 'channel' or 'xy'")
    t0 = time.perf_counter()
    p = params
    # the columns used, before the row selection (of a million soundings with ~40 columns: 0.5 s → 0.05 s)
    acc = accepted_soundings(soundings[[c for c in _GRID_COLUMNS if c in soundings]])
    if len(acc) < 3:
        raise ValueError(f"{len(acc)} accepted soundings with a depth below chart datum; the bed surface needs "
                         "at least 3")
    x, y = acc["x"].to_numpy(float), acc["y"].to_numpy(float)
    area = centreline is None
    if area:  # (s, n) = x, y about the soundings' mean: isotropic, the survey lines as the groups
        coords, ox, oy = "xy", float(np.mean(x)), float(np.mean(y))
        s, n = x - ox, y - oy
        p = replace(p, anisotropy=1.0)
        group = acc["survey_line" if "survey_line" in acc else "pass"].to_numpy()
    else:
        s, n, _ = centreline.locate(x, y, extend=True)
        group = acc["pass"].to_numpy()
    sys_sigma = np.full(len(acc), np.nan)
    if "tide_uncertainty_m" in acc:
        sys_sigma = acc["tide_uncertainty_m"].to_numpy(float).copy()
    if tide_sigma_m is not None:
        sys_sigma[~np.isfinite(sys_sigma)] = tide_sigma_m
    bed = acc["bed_elevation_m"].to_numpy(float).copy() if "bed_elevation_m" in acc else np.full(len(acc), np.nan)
    # a bed elevation needs a good GNSS height: float/DGPS/single fixes and dead reckoning give none
    bed[(acc["qc_flags"].to_numpy().astype(np.int64) & int(HEIGHT_REJECTING)) != 0] = np.nan
    pts = decimate(s, n, group, {"depth_cd_m": acc["depth_cd_m"].to_numpy(float), "bed_elevation_m": bed,
                                 "sys_sigma": sys_sigma}, p.bin_m, x=x, y=y)
    vario = fit_variogram(pts, "depth_cd_m", p.anisotropy, p.bin_m, isotropic=area, max_lag_m=p.max_interp_m)
    ps, pn = pts.s.to_numpy(), pts.n.to_numpy()

    # regular grid over the envelope of the soundings

    cell = float(p.cell_m)
    frame = grid_frame(None, pts.x.to_numpy(), pts.y.to_numpy(), p, river_polygon) if area else \
        grid_frame(centreline, ps, pn, p, river_polygon)
    check_grid_fits(frame.rows, frame.cols, frame.envelope_cells, cell, cell_setting or f"products.cell_m = {cell:g}")
    envelope, transform, rows, cols = frame.envelope, frame.transform, frame.rows, frame.cols
    x0, y1 = transform.c, transform.f
    cand = ~geometry_mask([envelope], out_shape=(rows, cols), transform=transform, all_touched=True)
    if river_polygon is not None:
        cand &= ~geometry_mask([river_polygon], out_shape=(rows, cols), transform=transform, all_touched=False)
    r_idx, c_idx = np.nonzero(cand)
    cx, cy = x0 + (c_idx + 0.5) * cell, y1 - (r_idx + 0.5) * cell
    cs, cn = (cx - ox, cy - oy) if area else centreline.locate(cx, cy, extend=True)[:2]

    # surveyed corridor (ellipse; a circle in an area survey) and the band between the lines
    k_c = 1.0 if area else p.corridor_across_m / p.corridor_along_m
    d_corr, _ = _query(cKDTree(np.column_stack([ps * k_c, pn])), np.column_stack([cs * k_c, cn]),
                                                               distance_upper_bound=p.corridor_across_m * 1.0001,
                                                               workers=-1)
    corridor = d_corr <= p.corridor_across_m
    scaled_pts = np.column_stack([ps / p.anisotropy, pn])
    scaled_q = np.column_stack([cs / p.anisotropy, cn])
    d_any, _ = _query(cKDTree(scaled_pts), scaled_q, distance_upper_bound=p.max_interp_m * 1.0001, workers=-1)
    inside = corridor.copy()
    if p.extent == "band":
        if area:  # inside the soundings' convex hull
            hull = shapely.convex_hull(shapely.multipoints(np.column_stack([pts.x, pts.y])))
            between = shapely.contains_xy(hull, cx, cy)
        else:
            between = _band(ps, pn, cs, cn, p.band_window_m)
        inside |= between & (d_any <= p.max_interp_m)
    sel = np.flatnonzero(inside)
    coverage = np.where(corridor[sel], COVERAGE_SURVEYED, COVERAGE_INTERPOLATED)

    # interpolation
    if coords == "channel":
        P, Q = scaled_pts, scaled_q[sel]
    elif area:
        P, Q = np.column_stack([ps, pn]), np.column_stack([cs[sel], cn[sel]])
    else:
        ox, oy = float(np.mean(pts.x)), float(np.mean(pts.y))
        P = np.column_stack([pts.x.to_numpy() - ox, pts.y.to_numpy() - oy])
        Q = np.column_stack([cx[sel] - ox, cy[sel] - oy])
    vals = pts[["depth_cd_m", "bed_elevation_m"]].to_numpy()
    groups = pts.group.to_numpy() if per_pass else np.zeros(len(pts), int)
    kw = {"neighbours": p.neighbours if per_pass else p.max_neighbours, "max_neighbours": p.max_neighbours,
          "radius": 2.0 * p.max_interp_m}
    est, var, w, idx = krige(P, vals, groups, Q, vario, **kw)
    bed_ok = np.isfinite(vals[:, 1])
    redo = np.flatnonzero(np.isnan(est[:, 1]) & np.isfinite(est[:, 0]))
    if redo.size and bed_ok.sum() >= 3:  # a neighbour without a bed elevation (no GNSS height): krige it apart
        est[redo, 1] = krige(P[bed_ok], vals[bed_ok, 1], groups[bed_ok], Q[redo], vario, **kw)[0]
    sys2 = np.einsum("ck,ck->c", w, np.nan_to_num(pts.sys_sigma.to_numpy()[idx]) ** 2)

    unc = K95 * np.sqrt(var + np.maximum(sys2, 0.0))
    dist, _ = _query(cKDTree(np.column_stack([pts.x, pts.y])), np.column_stack([cx[sel], cy[sel]]), workers=-1)

    shape = (rows, cols)
    bands = {name: np.full(shape, np.nan, dtype=np.float32) for name in BANDS}
    rr, cc = r_idx[sel], c_idx[sel]
    bands["depth_cd_m"][rr, cc] = est[:, 0]
    bands["bed_elevation_m"][rr, cc] = est[:, 1]
    bands["uncertainty_m"][rr, cc] = unc
    bands["distance_m"][rr, cc] = dist
    bands["coverage"][rr, cc] = coverage
    col = np.clip(np.floor((x - x0) / cell).astype(np.int64), 0, cols - 1)
    row = np.clip(np.floor((y1 - y) / cell).astype(np.int64), 0, rows - 1)
    count = np.bincount(row * cols + col, minlength=rows * cols).reshape(shape).astype(np.float32)
    gridded = np.isfinite(bands["depth_cd_m"])
    bands["soundings"][gridded] = count[gridded]
    chain = np.full(shape, np.nan)
    off = np.full(shape, np.nan)
    if not area:  # an area survey's cells have no chainage or offset
        chain[rr, cc], off[rr, cc] = cs[sel], cn[sel]
    n_surv, n_int = int((coverage == COVERAGE_SURVEYED).sum()), int((coverage == COVERAGE_INTERPOLATED).sum())
    stats = {
        "coords": coords,
        "neighbours": ("per survey line" if area else "per pass") if per_pass else "nearest",
        "soundings_used": int(len(acc)),
        "decimated_points": int(len(pts)),
        "cells": {"surveyed": n_surv, "interpolated": n_int},
        "area_km2": {"surveyed": round(n_surv * cell * cell / 1e6, 4), "interpolated": round(n_int * cell * cell / 1e6, 4)},
        "shape": [rows, cols],
        "seconds": round(time.perf_counter() - t0, 2),
    }
    if area:
        stats["area_survey"] = True
    log.info("bed surface: %d × %d cells of %g m, %d surveyed and %d interpolated, from %d soundings (%d bins) "
             "in %.1f s", rows, cols, cell, n_surv, n_int, len(acc), len(pts), stats["seconds"])
    return BedGrid(crs, transform, bands, chain, off, p, vario, stats)


# --------------------------------------------------------------------------------------------- vectors


def contour_lines(grid: BedGrid, interval: float | None = None):
    """Depth contours (below CD) of the grid every ``interval`` m as a GeoDataFrame (``depth_m``, ``length_m``)."""
    interval = float(interval or grid.params.contour_interval_m)
    z = grid.bands["depth_cd_m"].astype(float)
    xs, ys = grid.xy()
    rows = []
    if np.isfinite(z).sum() >= 4:
        lo, hi = np.nanmin(z), np.nanmax(z)
        levels = np.arange(np.ceil(lo / interval) * interval, hi + 1e-9, interval)
        gen = contourpy.contour_generator(xs, ys, np.ma.masked_invalid(z), line_type=contourpy.LineType.Separate)
        for level in levels:
            for seg in gen.lines(float(level)):
                if len(seg) >= 2:
                    rows.append({"depth_m": round(float(level), 3), "geometry": shapely.LineString(seg)})
    out = gpd.GeoDataFrame(rows, geometry="geometry", crs=grid.crs) if rows else gpd.GeoDataFrame(
        {"depth_m": np.zeros(0)}, geometry=gpd.GeoSeries([], crs=grid.crs), crs=grid.crs)
    out["length_m"] = out.geometry.length.round(1)
    return out


def coverage_polygons(grid: BedGrid):
    """Polygons of the surveyed corridor and of the interpolated band (``kind``, ``area_m2``)."""
    cov = np.nan_to_num(grid.bands["coverage"]).astype(np.uint8)
    parts: dict[int, list] = {COVERAGE_SURVEYED: [], COVERAGE_INTERPOLATED: []}
    for geom, value in shapes(cov, mask=cov > 0, transform=grid.transform):
        parts[int(value)].append(shapely.geometry.shape(geom))
    rows = []
    cell = grid.params.cell_m
    for value, kind in ((COVERAGE_SURVEYED, "surveyed"), (COVERAGE_INTERPOLATED, "interpolated")):
        if parts[value]:
            geom = shapely.union_all(parts[value]).simplify(cell / 4)
            rows.append({"kind": kind, "area_m2": round(float(geom.area), 1), "cells": int((cov == value).sum()),
                         "geometry": geom})
    if not rows:
        return gpd.GeoDataFrame({"kind": [], "area_m2": [], "cells": []}, geometry=gpd.GeoSeries([], crs=grid.crs),
                                crs=grid.crs)
    return gpd.GeoDataFrame(rows, geometry="geometry", crs=grid.crs)


def default_sections(grid: BedGrid, count: int = 6) -> list[float]:
    """``count`` chainages (m, rounded to 100 m) spread evenly over the gridded reach, each moved to the nearest
    chainage where the gridded surface is at least 80 % as wide as usual (not in a gap of one line)."""
    on = np.isfinite(grid.chainage_m) & np.isfinite(grid.bands["depth_cd_m"])
    s, n = grid.chainage_m[on], grid.offset_m[on]
    if s.size == 0:
        return []
    c = np.round(s / 100.0) * 100.0  # candidate chainages every 100 m, judged as cross_section_lines sees them
    near = np.abs(s - c) <= grid.params.cell_m
    frame = pd.DataFrame({"c": c[near], "n": n[near]}).groupby("c").n.agg(["min", "max"])
    width = (frame["max"] - frame["min"]).to_numpy()
    good = frame.index.to_numpy()[width >= 0.8 * np.median(width)] if width.size else np.zeros(0)
    lo, hi = np.percentile(s, [3, 97])
    targets = np.linspace(lo, hi, count)
    if good.size:
        targets = good[np.abs(good[None, :] - targets[:, None]).argmin(axis=1)]
    return sorted({float(np.round(v / 100.0) * 100.0) for v in targets})


def cross_section_lines(grid: BedGrid, centreline, chainages, *, step: float | None = None):
    """Cross-sections at ``chainages`` (m): lines across the gridded surface and their sampled profiles.

    Returns ``(lines GeoDataFrame, profiles DataFrame)``. Each line runs perpendicular to the centreline
    (left bank → right bank facing upstream, i.e. from the highest offset to the lowest) over the gridded
    offsets at that chainage; profiles hold ``chainage_m, offset_m, x, y, depth_cd_m, uncertainty_m,
    bed_elevation_m, coverage`` every ``step`` m (default half a cell).
    """
    step = float(step or grid.params.cell_m / 2)
    rows, profs = [], []
    on = np.isfinite(grid.chainage_m)  # the gridded cells, once (not the whole raster per section)
    s_all, n_all = grid.chainage_m[on], grid.offset_m[on]
    for ch in chainages:
        near = np.abs(s_all - ch) <= grid.params.cell_m
        if not near.any():
            continue
        n_lo, n_hi = float(np.nanmin(n_all[near])), float(np.nanmax(n_all[near]))
        nn = np.arange(n_hi, n_lo - 1e-9, -step)
        xx, yy = centreline.point_at(np.full(nn.size, float(ch)), nn, extend=True)
        prof = pd.DataFrame({"chainage_m": float(ch), "offset_m": nn, "x": xx, "y": yy,
                             **{b: grid.sample(b, xx, yy) for b in ("depth_cd_m", "uncertainty_m",
                                                                    "bed_elevation_m", "coverage")}})
        got = prof[np.isfinite(prof.depth_cd_m)]
        if len(got) < 2:
            continue
        profs.append(prof)
        deepest = got.loc[got.depth_cd_m.idxmax()]
        rows.append({"label": f"XS {ch / 1000:.1f} km", "chainage_m": float(ch), "offset_from_m": n_hi,
                     "offset_to_m": n_lo, "min_depth_cd_m": round(float(got.depth_cd_m.min()), 3),
                     "max_depth_cd_m": round(float(got.depth_cd_m.max()), 3),
                     "mean_depth_cd_m": round(float(got.depth_cd_m.mean()), 3),
                     "thalweg_offset_m": round(float(deepest.offset_m), 1),
                     "geometry": shapely.LineString(np.column_stack([xx, yy]))})
    lines = gpd.GeoDataFrame(rows, geometry="geometry", crs=grid.crs) if rows else gpd.GeoDataFrame(
        {"label": [], "chainage_m": []}, geometry=gpd.GeoSeries([], crs=grid.crs), crs=grid.crs)
    profiles = pd.concat(profs, ignore_index=True) if profs else pd.DataFrame(
        columns=["chainage_m", "offset_m", "x", "y", "depth_cd_m", "uncertainty_m", "bed_elevation_m", "coverage"])
    return lines, profiles


def sample_sections(soundings: pd.DataFrame, chainages, half_width_m: float = 5.0) -> pd.DataFrame:
    """Accepted soundings within ``half_width_m`` of chainage of each section (column ``section_m`` added)."""
    acc = accepted_soundings(soundings)
    s = acc["chainage_m"].to_numpy(float)
    parts = []
    for ch in chainages:
        sel = np.abs(s - ch) <= half_width_m
        if sel.any():
            parts.append(acc[sel].assign(section_m=float(ch)))
    return pd.concat(parts, ignore_index=True) if parts else acc.iloc[:0].assign(section_m=np.zeros(0))
