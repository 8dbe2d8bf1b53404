"""River centreline: chainage (distance along the river from the mouth) and offset of points.

DESIGN.md "Chainage": the river is a polyline P0..Pm from the mouth upstream. A point is projected onto its
nearest segment i; chainage ``L = l + (length of the segments before i)``, with ``l`` the distance from the
start of segment i to the foot of the perpendicular, clamped to the segment. The offset ``n`` is the signed
distance from the point to that foot, **positive to the left bank when facing upstream** (left of the
polyline's direction). Past the two ends the line is taken as continuing straight, so there the offset is
the perpendicular distance to the extended end segment and the point is flagged ``beyond``.

All methods take scalars or arrays (broadcast together) and return arrays, shapely-2 style; coordinates are
metres in the centreline's projected CRS.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import shapely
from pyproj import CRS, Transformer

from .errors import CentrelineError
from .geodesy import Projector, resolve_crs

__all__ = ["Centreline"]

log = logging.getLogger(__name__)


class Centreline:
    """A river centreline polyline, vertices from the mouth upstream, in a projected metric CRS.

    Parameters
    ----------
    x, y : array_like
        Vertex coordinates (metres), mouth first. Consecutive duplicate vertices are dropped.
    crs : pyproj CRS spec
        Projected CRS in metres (e.g. ``"EPSG:32750"``).
    name : str
        Label used in products and messages.

    Raises
    ------
    CentrelineError
        Fewer than 2 distinct vertices, a non-finite vertex, or a closed or self-intersecting line.
    """

    def __init__(self, x, y, crs, *, name: str = "centreline"):
        if crs is None or (isinstance(crs, str) and crs.lower() == "auto"):
            raise CentrelineError(f"{name}: crs = {crs!r}; give the projected CRS of x/y, e.g. 'EPSG:32750' "
                                  "('auto' is accepted only by from_lonlat and read)")
        self.crs: CRS = resolve_crs(crs, key=f"{name} crs")
        self.name = str(name)
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        if x.ndim != 1 or x.shape != y.shape:
            raise CentrelineError(f"{name}: x and y must be 1-D arrays of equal length, got shapes "
                                  f"{x.shape} and {y.shape}")
        bad = ~(np.isfinite(x) & np.isfinite(y))
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise CentrelineError(f"{name}: vertex {k} is not finite (x={x[k]}, y={y[k]}); "
                                  f"{int(bad.sum())} of {x.size} vertices are NaN/inf")
        keep = np.ones(x.size, bool)
        keep[1:] = (np.diff(x) != 0) | (np.diff(y) != 0)
        if (~keep).any():
            log.debug("%s: dropped %d consecutive duplicate vertices", name, int((~keep).sum()))
        x, y = x[keep], y[keep]
        if x.size < 2:
            raise CentrelineError(f"{name}: {x.size} distinct vertex(es); a centreline needs at least 2")
        line = shapely.linestrings(x, y)
        if x.size > 2 and x[0] == x[-1] and y[0] == y[-1]:
            raise CentrelineError(f"{name}: the line is closed (first vertex = last); a centreline runs "
                                  "from the mouth upstream and must not loop")
        if not shapely.is_simple(line):
            raise CentrelineError(f"{name}: the line intersects itself{_crossing_note(x, y)}; "
                                  "fix the vertices (or fit with a larger smooth_m)")
        self._x, self._y = x, y
        self._x.flags.writeable = False
        self._y.flags.writeable = False
        # work relative to the first vertex: keeps float rounding at the micrometre level at UTM northings
        self._ox, self._oy = float(x[0]), float(y[0])
        self._x0 = x[:-1] - self._ox
        self._y0 = y[:-1] - self._oy
        self._dx = np.diff(x)
        self._dy = np.diff(y)
        self._seg_len = np.hypot(self._dx, self._dy)
        vc = np.concatenate(([0.0], np.cumsum(self._seg_len)))
        vc.flags.writeable = False
        self._vc = vc
        self._tree = None  # STRtree over segments, built on first locate

    # --- constructors ------------------------------------------------------------------------------------

    @classmethod
    def from_lonlat(cls, lon, lat, crs, *, name: str = "centreline") -> "Centreline":
        """From WGS 84 ``lon``/``lat`` (degrees, mouth first); ``crs`` may be ``"auto"`` (UTM zone of the line)."""
        lon = np.asarray(lon, dtype=float)
        lat = np.asarray(lat, dtype=float)
        target = resolve_crs(crs, lon, lat, key=f"{name} crs")
        x, y = Projector(target).forward(lon, lat)
        return cls(x, y, target, name=name)

    @classmethod
    def read(cls, path, crs, *, layer: str | None = None, reverse: bool = False) -> "Centreline":
        """Read a centreline file and project it to ``crs`` (``"auto"``: the UTM zone of the line).

        ``path`` is a CSV of lat/lon (columns ``latitude_deg``/``longitude_deg``, ``lat``/``lon`` or
        ``latitude``/``longitude``, any case; rows from the mouth upstream), or a GeoPackage, GeoJSON or
        Shapefile (first LineString/MultiLineString layer, or ``layer``; any CRS). Parts that join end to
        end are merged; the line keeps the file's direction unless ``reverse=True``.
        See :func:`riverdepth.io.vectors.read_line` for the errors raised.
        """
        from .io.vectors import read_line

        src = read_line(path, layer=layer)
        name = Path(path).stem if src.layer is None else src.layer
        x, y = src.x, src.y
        if crs is None or (isinstance(crs, str) and crs.lower() == "auto"):
            lon, lat = Transformer.from_crs(src.crs, "EPSG:4326", always_xy=True).transform(x, y)
            target = resolve_crs(crs, lon, lat, key=f"{src.source} crs")
        else:
            target = resolve_crs(crs, key=f"{src.source} crs")
        if not target.equals(src.crs):
            x, y = Transformer.from_crs(src.crs, target, always_xy=True).transform(x, y)
        if reverse:
            x, y = np.asarray(x)[::-1], np.asarray(y)[::-1]
        try:
            return cls(x, y, target, name=name)
        except CentrelineError as exc:
            raise CentrelineError(f"{src.source}: {exc}") from None

    @classmethod
    def fit(cls, x, y, crs, *, spacing: float = 50.0, smooth_m: float = 300.0,
            name: str = "centreline") -> "Centreline":
        """Fit a centreline to a survey track (time-ordered positions in metres, NaN gaps allowed).

        Algorithm (simple and robust, for a track of one or more passes along the river); ``h`` below is
        the pass hysteresis ``max(smooth_m, 4·spacing)``:

        1. Passes. Positions are projected on the track's main axis (first principal component) and the
           track is split into passes where that coordinate turns back by more than ``h`` from its running
           extreme (stops, jitter and small manoeuvres do not split a pass); the cut is at the extreme.
        2. First guess: the pass of largest along-axis extent, less ``h/2`` at an end where it turns into
           another pass, averaged in bins of ``spacing`` along the axis (a stop collapses into one bin),
           resampled every ``spacing`` metres of arc length and smoothed.
        3. Centring, done twice: every point is located on the current line (the line extended straight
           past its ends, so the line can grow) and the passes are split again along that chainage, so a
           turn is cut at its apex. Mean chainage and offset are taken per pass and chainage bin — a pass
           counts once per bin however long the boat stayed there — each pass is interpolated across its
           own gaps, and the passes present in a bin are averaged: the line lands midway between passes.
           The means are mapped back to x/y (the end bins reach the first and last point), resampled and
           smoothed. Points in a turn (within r of the apex chainage, r = half the distance between the
           two passes' median offsets, the radius of a U-turn across the river) are left out, since a turn
           crosses the river and centres nothing: the line ends about r short of a U-turn's apex.
           Where only one pass covers a stretch, the line follows that pass.

        Smoothing is a Savitzky–Golay filter (cubic) over a window of ``smooth_m`` metres of arc length: it
        removes the boat's weaving but keeps river bends (a moving average would cut bends inwards).
        The main axis assumes the river does not turn back by more than 90° from its overall direction over
        the surveyed reach; for a long winding reach, fit pieces or load a drawn centreline.

        Orientation: the line runs the way the boat travelled on the first long pass (the first whose
        along-axis extent is at least half the largest). A day that starts by going upstream thus gives a
        mouth→upstream line; otherwise call :meth:`reversed`.

        Raises :class:`CentrelineError` for a track too short or the fitted line unusable (self-crossing).
        """
        return _fit(cls, x, y, crs, spacing=float(spacing), smooth_m=float(smooth_m), name=name)

    def reversed(self) -> "Centreline":
        """The same line run the other way (chainage measured from the other end; offsets change sign)."""
        return type(self)(self._x[::-1], self._y[::-1], self.crs, name=self.name)

    # --- attributes --------------------------------------------------------------------------------------

    @property
    def x(self) -> np.ndarray:
        """Vertex x (easting), metres, mouth first (read-only)."""
        return self._x

    @property
    def y(self) -> np.ndarray:
        """Vertex y (northing), metres, mouth first (read-only)."""
        return self._y

    @property
    def vertex_chainage(self) -> np.ndarray:
        """Chainage of each vertex, metres (starts at 0, ends at :attr:`length`; read-only)."""
        return self._vc

    @property
    def length(self) -> float:
        """Length of the line, metres."""
        return float(self._vc[-1])

    def __repr__(self) -> str:
        return (f"Centreline({self.name!r}, {self._x.size} vertices, length {self.length:.1f} m, "
                f"{self.crs.to_string()})")

    def __getstate__(self):
        state = self.__dict__.copy()
        state["_tree"] = None  # rebuilt on demand
        return state

    def to_shapely(self) -> shapely.LineString:
        """The line as a shapely LineString in :attr:`crs` coordinates."""
        return shapely.linestrings(self._x, self._y)

    # --- chainage and offset -----------------------------------------------------------------------------

    def locate(self, x, y, *, max_offset: float | None = None, extend: bool = False):
        """Chainage, offset and a ``beyond`` flag of points ``x``/``y`` (metres, any broadcastable shapes).

        Returns ``(chainage_m, offset_m, beyond)``. ``offset_m`` is positive to the left of the line's
        direction (left bank facing upstream). ``beyond`` is True where the foot of the perpendicular falls
        before the start or past the end of the line — then the chainage is clamped to ``[0, length]``
        (or, with ``extend=True``, measured along the end segment extended straight: < 0 or > length) and
        the offset is the perpendicular distance to the extended end segment — or where
        ``|offset| > max_offset``. NaN coordinates give NaN chainage and offset with ``beyond`` False.

        The nearest segment comes from a shapely STRtree; a point equidistant from several segments (e.g.
        on the bisector inside a bend) takes the one with the lowest index, i.e. the smallest chainage.

        >>> line = Centreline([0, 100], [0, 0], "EPSG:32750")
        >>> line.locate([50, -10, np.nan], [5, 0, 0])
        (array([50.,  0., nan]), array([ 5.,  0., nan]), array([False,  True, False]))
        """
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        shape = x.shape
        px = x.ravel() - self._ox
        py = y.ravel() - self._oy
        chain = np.full(px.size, np.nan)
        offset = np.full(px.size, np.nan)
        beyond = np.zeros(px.size, bool)
        ok = np.flatnonzero(np.isfinite(px) & np.isfinite(py))
        if ok.size:
            seg = self._nearest_segment(px[ok], py[ok])
            c, n, b = self._project(px[ok], py[ok], seg, extend)
            chain[ok], offset[ok], beyond[ok] = c, n, b
        if max_offset is not None:
            beyond |= np.abs(offset) > float(max_offset)  # NaN compares False
        return chain.reshape(shape), offset.reshape(shape), beyond.reshape(shape)

    def _nearest_segment(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """Index of the nearest segment per point (lowest index on ties); local coordinates."""
        if self._tree is None:
            segs = shapely.linestrings(np.stack([np.stack([self._x0, self._y0], -1),
                                                 np.stack([self._x0 + self._dx, self._y0 + self._dy], -1)], 1))
            self._tree = shapely.STRtree(segs)
        inp, tree_idx = self._tree.query_nearest(shapely.points(px, py), all_matches=True)
        best = np.full(px.size, np.iinfo(np.int64).max, dtype=np.int64)
        np.minimum.at(best, inp, tree_idx)  # ties come in no order: keep the lowest segment index
        return best

    def _project(self, px, py, seg, extend: bool):
        """Chainage, offset, beyond of local points ``px``/``py`` on segments ``seg``."""
        x0, y0, dx, dy, ln = self._x0[seg], self._y0[seg], self._dx[seg], self._dy[seg], self._seg_len[seg]
        rx, ry = px - x0, py - y0
        t = (rx * dx + ry * dy) / (ln * ln)
        cross = dx * ry - dy * rx  # > 0: left of the segment direction
        nseg = self._dx.size
        before = (seg == 0) & (t < 0)
        after = (seg == nseg - 1) & (t > 1)
        beyond = before | after
        tc = np.clip(t, 0.0, 1.0)
        # inside a segment the offset is the perpendicular distance; at an inner vertex (the point lies in
        # the wedge outside a bend) it is the distance to the vertex, signed as for both adjacent segments
        offset = cross / ln
        wedge = (t != tc) & ~beyond
        if wedge.any():
            w = np.flatnonzero(wedge)
            nb = np.where(t[w] > 1, seg[w] + 1, seg[w] - 1)
            cross_nb = self._dx[nb] * (py[w] - self._y0[nb]) - self._dy[nb] * (px[w] - self._x0[nb])
            dist = np.hypot(rx[w] - tc[w] * dx[w], ry[w] - tc[w] * dy[w])
            offset[w] = np.sign(cross[w] + cross_nb) * dist
        chain = self._vc[seg] + (t if extend else tc) * ln
        if extend:
            inner = ~beyond
            chain[inner] = self._vc[seg[inner]] + tc[inner] * ln[inner]
        return chain, offset, beyond

    def point_at(self, chainage, offset=0.0, *, extend: bool = False):
        """Inverse of :meth:`locate`: x, y (metres) at ``chainage`` and left-positive ``offset``.

        At a vertex the segment starting there is used. Chainage outside ``[0, length]`` gives NaN, unless
        ``extend=True`` (the end segments are extended straight). NaN in → NaN out.
        """
        chainage, offset = np.broadcast_arrays(np.asarray(chainage, dtype=float), np.asarray(offset, dtype=float))
        seg, t, bad = self._segment_at(chainage, extend)
        ux, uy = self._dx[seg] / self._seg_len[seg], self._dy[seg] / self._seg_len[seg]
        x = self._ox + self._x0[seg] + t * self._dx[seg] - offset * uy
        y = self._oy + self._y0[seg] + t * self._dy[seg] + offset * ux
        return np.where(bad, np.nan, x), np.where(bad, np.nan, y)

    def direction_at(self, chainage) -> np.ndarray:
        """Grid azimuth (degrees clockwise from grid north, [0, 360)) of the line at ``chainage``.

        At a vertex the segment starting there is used; outside ``[0, length]`` → NaN.
        """
        seg, _, bad = self._segment_at(np.asarray(chainage, dtype=float), False)
        az = np.degrees(np.arctan2(self._dx[seg], self._dy[seg])) % 360.0
        az = np.where(bad, np.nan, az)
        return az

    def _segment_at(self, chainage: np.ndarray, extend: bool):
        """(segment index, parameter t along it, invalid mask) for chainages."""
        nseg = self._dx.size
        seg = np.clip(np.searchsorted(self._vc, chainage, side="right") - 1, 0, nseg - 1)
        t = (chainage - self._vc[seg]) / self._seg_len[seg]
        bad = ~np.isfinite(chainage)
        if not extend:
            # a tolerance of a few ulps of the length keeps L == length (and its rounding) valid
            eps = 4 * np.finfo(float).eps * max(self.length, 1.0)
            bad |= (chainage < -eps) | (chainage > self.length + eps)
        return seg, t, bad

    def stations(self, interval: float = 1000.0) -> dict[str, np.ndarray]:
        """Posts every ``interval`` metres from the mouth: ``chainage_m``, ``x``, ``y``, ``azimuth_deg``
        (direction of the line there) and ``label`` (``"km 0"``, ``"km 12"``, ``"km 12.5"``)."""
        interval = float(interval)
        if not (interval > 0 and np.isfinite(interval)):
            raise CentrelineError(f"{self.name}: station interval = {interval!r}; use a positive number of metres")
        # a post at the very end survives rounding: 40000 m / 1000 gives 41 posts, not 40
        count = int(np.floor(self.length / interval * (1 + 1e-12))) + 1
        chain = np.minimum(np.arange(count) * interval, self.length)
        x, y = self.point_at(chain)
        labels = np.array([f"km {c / 1000.0:g}" for c in chain])  # one per post, not per sounding
        return {"chainage_m": chain, "x": x, "y": y, "azimuth_deg": self.direction_at(chain), "label": labels}


def _crossing_note(x: np.ndarray, y: np.ndarray) -> str:
    """' (segments i and j cross near x=…, y=…)' for the first crossing of non-adjacent segments."""
    segs = shapely.linestrings(np.stack([np.stack([x[:-1], y[:-1]], -1), np.stack([x[1:], y[1:]], -1)], 1))
    a, b = shapely.STRtree(segs).query(segs, predicate="intersects")
    sel = b > a + 1
    if not sel.any():
        return ""
    order = np.lexsort((b[sel], a[sel]))
    i, j = int(a[sel][order[0]]), int(b[sel][order[0]])
    p = shapely.intersection(segs[i], segs[j])
    c = shapely.get_coordinates(p)[0]
    return f" (segments {i} and {j} cross near x={c[0]:.1f}, y={c[1]:.1f})"


# --- fitting -------------------------------------------------------------------------------------------------

def _smooth_resample(px: np.ndarray, py: np.ndarray, spacing: float, smooth_m: float):
    """Resample an ordered point sequence every ``spacing`` m of arc length and smooth it (Savitzky–Golay)."""
    from scipy.signal import savgol_filter

    step = np.hypot(np.diff(px), np.diff(py))
    keep = np.concatenate(([True], step > 0))
    px, py = px[keep], py[keep]
    s = np.concatenate(([0.0], np.cumsum(np.hypot(np.diff(px), np.diff(py)))))
    if s[-1] <= 0:
        return px, py
    n = max(int(np.ceil(s[-1] / spacing)) + 1, 2)
    si = np.linspace(0.0, s[-1], n)
    xi, yi = np.interp(si, s, px), np.interp(si, s, py)
    window = int(round(smooth_m / (s[-1] / (n - 1))))
    window += 1 - window % 2  # odd
    window = min(window, n - (1 - n % 2))
    if window >= 5:
        xi = savgol_filter(xi, window, 3, mode="interp")
        yi = savgol_filter(yi, window, 3, mode="interp")
    return xi, yi


def _split_passes(s: np.ndarray, hysteresis: float) -> np.ndarray:
    """Pass number of each sample of the along-axis coordinate ``s`` (no NaN), split at reversals.

    A reversal is confirmed once ``s`` has moved back ``hysteresis`` from its running extreme; the pass
    boundary is placed at that extreme. The loop runs over the samples where ``s`` enters a new step of
    hysteresis/8, not over every record.
    """
    q = np.floor(s / (hysteresis / 8.0)).astype(np.int64)
    change = np.flatnonzero(np.concatenate(([True], q[1:] != q[:-1])))
    qs = q[change].tolist()
    cuts = []
    direction, hi, lo, ext = 0, 0, 0, 0
    for k in range(1, len(qs)):  # per step of the quantised axis position
        if direction == 0:  # not yet moved a full hysteresis: track both extremes
            hi = k if qs[k] > qs[hi] else hi
            lo = k if qs[k] < qs[lo] else lo
            if qs[hi] - qs[lo] >= 8:
                direction = 1 if hi > lo else -1
                ext = max(hi, lo)
        elif direction * (qs[k] - qs[ext]) > 0:
            ext = k
        elif direction * (qs[ext] - qs[k]) >= 8:
            cuts.append((ext, direction))
            direction, ext = -direction, k
    bounds = np.append(change, s.size)
    cut_idx = []
    for e, d in cuts:  # place each cut at the extreme sample inside the extreme step
        a, b = bounds[e], bounds[e + 1]
        cut_idx.append(a + int(np.argmax(d * s[a:b])))
    return np.searchsorted(np.asarray(cut_idx, dtype=np.int64), np.arange(s.size), side="right")


def _turn_points(chain, off, pass_id, spacing: float, hyst: float) -> np.ndarray:
    """Mask of the points in the turns between passes (they cross the river and centre nothing).

    At a turn between passes a and b, at apex chainage L0, the points of a and b within r of L0 are
    turn points, with r = half the distance between the passes' median offsets (the turning radius of
    a U-turn from one side to the other), at least ``spacing`` and at most ``hyst``.
    """
    turn = np.zeros(chain.size, bool)
    for c in np.flatnonzero(np.diff(pass_id)) + 1:  # per turn
        a, b = pass_id[c - 1], pass_id[c]
        in_a, in_b = pass_id == a, pass_id == b
        r = np.clip(abs(np.median(off[in_a]) - np.median(off[in_b])) / 2.0, spacing, hyst)
        side = 1.0 if chain[c] > np.median(chain[in_a]) else -1.0  # apex is a maximum or a minimum
        turn |= (in_a | in_b) & (side * (chain - chain[c]) > -r)
    return turn


def _group_mean(keys: np.ndarray, *values: np.ndarray):
    """Unique ``keys`` and the mean of each of ``values`` per key."""
    uniq, inv = np.unique(keys, return_inverse=True)
    count = np.bincount(inv)
    return (uniq, *(np.bincount(inv, weights=v) / count for v in values))


def _fit(cls, x, y, crs, *, spacing: float, smooth_m: float, name: str) -> Centreline:
    if not (spacing > 0 and smooth_m >= 0):
        raise CentrelineError(f"fit: spacing = {spacing!r} m and smooth_m = {smooth_m!r} m; "
                              "use spacing > 0 and smooth_m >= 0")
    x = np.asarray(x, dtype=float).ravel()
    y = np.asarray(y, dtype=float).ravel()
    if x.shape != y.shape:
        raise CentrelineError(f"fit: x and y have {x.size} and {y.size} values; they must match")
    ok = np.isfinite(x) & np.isfinite(y)
    px, py = x[ok], y[ok]
    if px.size < 3:
        raise CentrelineError(f"fit: {px.size} finite positions of {x.size}; need a track of at least 3")
    cx, cy = px.mean(), py.mean()
    # main axis = first principal component of the track
    cov = np.cov(np.stack([px - cx, py - cy]))
    _, vecs = np.linalg.eigh(cov)
    ax, ay = vecs[:, -1]
    s = (px - cx) * ax + (py - cy) * ay
    hyst = max(smooth_m, 4.0 * spacing)
    if np.ptp(s) < 2 * spacing:
        raise CentrelineError(f"fit: the track spans only {np.ptp(s):.1f} m along its main axis; "
                              f"need at least 2·spacing = {2 * spacing:g} m")
    pass_id = _split_passes(s, hyst)
    npass = int(pass_id[-1]) + 1
    first = np.searchsorted(pass_id, np.arange(npass))
    last = np.searchsorted(pass_id, np.arange(npass), side="right") - 1
    extent = np.array([np.ptp(s[a:b + 1]) for a, b in zip(first, last)])  # per pass
    best = int(np.argmax(extent))
    lead = int(np.flatnonzero(extent >= 0.5 * extent[best])[0])
    log.debug("fit: %d passes, along-axis extents %s m", npass, np.round(extent, 1))

    # first guess: the longest pass, binned along the axis
    sel = pass_id == best
    sb = s[sel]
    lo, hi = sb.min(), sb.max()
    # leave out the half-turns at its ends (a turn crosses the river), keeping at least half the pass
    trim = min(hyst / 2.0, (hi - lo) / 4.0)
    keep = np.ones(sb.size, bool)
    if best > 0:
        keep &= np.abs(sb - sb[0]) > trim
    if best < npass - 1:
        keep &= np.abs(sb - sb[-1]) > trim
    sel = np.flatnonzero(sel)[keep]
    _, gx, gy = _group_mean(np.floor(s[sel] / spacing), px[sel], py[sel])
    if gx.size < 2:
        raise CentrelineError("fit: the longest pass covers fewer than 2 bins; use a smaller spacing")
    lx, ly = _smooth_resample(gx, gy, spacing, smooth_m)
    # orient along the lead pass's direction of travel
    lead_dir = s[last[lead]] - s[first[lead]]
    if ((lx[-1] - lx[0]) * ax + (ly[-1] - ly[0]) * ay) * lead_dir < 0:
        lx, ly = lx[::-1], ly[::-1]
    line = _provisional(cls, lx, ly, crs, name)

    for _ in range(2):
        chain, off, _b = line.locate(px, py, extend=True)
        pass_id = _split_passes(chain, hyst)  # along the river now: a turn is cut at its apex
        use = ~_turn_points(chain, off, pass_id, spacing, hyst)
        if use.sum() < 3:
            use[:] = True
        chain, off, pid = chain[use], off[use], pass_id[use]
        bins = np.floor(chain / spacing).astype(np.int64)
        b0 = int(bins.min())
        span = int(bins.max()) - b0 + 1
        # per (pass, bin) means: each pass counts once per bin however long the boat stayed there
        ukey, mc, mo = _group_mean(pid * span + (bins - b0), chain, off)
        upass, ubin = ukey // span, ukey % span
        # each pass is interpolated over its own gaps (NaN gaps, a bin skipped at speed), so a bin inside
        # the range of two passes always sees both and the line does not jump to one of them
        sum_c = np.zeros(span)
        sum_o = np.zeros(span)
        cnt = np.zeros(span)
        for k in np.unique(upass):  # per pass
            m = upass == k
            grid = np.arange(ubin[m][0], ubin[m][-1] + 1)
            sum_c[grid] += np.interp(grid, ubin[m], mc[m])
            sum_o[grid] += np.interp(grid, ubin[m], mo[m])
            cnt[grid] += 1
        used = cnt > 0
        bc, bo = sum_c[used] / cnt[used], sum_o[used] / cnt[used]
        bc[0], bc[-1] = chain.min(), chain.max()  # reach the first and last point, not the bin means
        if bc.size < 2:
            raise CentrelineError("fit: the track collapses to fewer than 2 chainage bins")
        nx, ny = line.point_at(bc, bo, extend=True)
        lx, ly = _smooth_resample(nx, ny, spacing, smooth_m)
        line = _provisional(cls, lx, ly, crs, name)
    return line


def _provisional(cls, lx, ly, crs, name) -> Centreline:
    try:
        return cls(lx, ly, crs, name=name)
    except CentrelineError as exc:
        raise CentrelineError(f"fit: the fitted line is not usable ({exc}); try a larger smooth_m or "
                              "fit each pass separately") from None
