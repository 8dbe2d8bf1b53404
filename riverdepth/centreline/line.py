"""River centreline: chainage (distance along the river from the mouth) and offset of points.

Chainage: the river is a polyline P0..Pm from the mouth upstream. A point is projected onto its
nearest segment i; chainage ``L = l + (length of the segments before i)``, with ``l`` the distance from the
start of segment i to the foot of the perpendicular, clamped to the segment. The offset ``n`` is the signed
distance from the point to that foot, **positive to the left bank when facing upstream** (left of the
polyline's direction). Past the two ends the line is taken as continuing straight, so there the offset is
the perpendicular distance to the extended end segment and the point is flagged ``beyond``.

Distances are **grid** metres of the projected CRS by default. With ``distance="ground"`` chainage and
offset are true distances on the ground at the river's height: each segment's grid length is divided by
the combined factor ``k · R / (R + h)`` (``k`` the projection's point scale factor, integrated along the
segment by Simpson's rule; ``R`` the Gaussian mean radius of the ellipsoid; ``h`` the ellipsoidal height).
Offsets are scaled by the same local factor. :meth:`Centreline.describe` states which distance is used.

The nearest segment comes from :class:`riverdepth.centreline.index.SegmentIndex` (a grid pyramid over the
segments, vectorised, millions of points per second). Given a track (``time`` or ``track``), points that
would jump to another limb of a tight meander are kept on the limb the track is on
(:mod:`riverdepth.centreline.track`). All methods take scalars or arrays and return arrays, shapely-2 style.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import shapely
from pyproj import CRS

from ..config import CentrelineSettings as _FIT  # the fit's defaults are those of [centreline]
from ..config import ProductsSettings
from ..errors import CentrelineError
from ..geodesy import WGS84, Projector, grid_scale_factor, parse_lat_lon, resolve_crs, transform_xy
from ..io.vectors import read_line
from .fit import fit_tracks, reverse_report
from .index import SegmentIndex
from .skeleton import banks_centreline, polygon_centreline
from .track import continuous_segments

__all__ = ["Centreline", "DISTANCES"]

log = logging.getLogger(__name__)

#: accepted values of ``distance``
DISTANCES = ("grid", "ground")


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
    distance : {"grid", "ground"}
        Chainage and offsets in grid metres of ``crs`` (default) or in ground metres (see module docstring).
    height_m : float
        Ellipsoidal height of the river (m) for the height factor of ground distances (default 0).

    Raises
    ------
    CentrelineError
        Fewer than 2 distinct vertices, a non-finite vertex, or a closed or self-intersecting line.
    """

    def __init__(self, x, y, crs, *, name: str = "centreline", distance: str = "grid", height_m: float = 0.0):
        if crs is None or (isinstance(crs, str) and crs.lower() == "auto"):
            raise CentrelineError(f"{name}: crs = {crs!r}; give the projected CRS of x/y, e.g. 'EPSG:32750' "
                                  "('auto' is accepted only by from_lonlat and read)")
        if distance not in DISTANCES:
            raise CentrelineError(f"{name}: distance = {distance!r}; expected one of {', '.join(DISTANCES)}")
        height_m = float(height_m)
        if not (np.isfinite(height_m) and -1000.0 < height_m < 10000.0):
            raise CentrelineError(f"{name}: height_m = {height_m!r}; expected an ellipsoidal height in metres")
        self.crs: CRS = resolve_crs(crs, key=f"{name} crs")
        self.name = str(name)
        self.distance = distance
        self.height_m = height_m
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
        if x.size > 2 and x[0] == x[-1] and y[0] == y[-1]:
            raise CentrelineError(f"{name}: the line is closed (first vertex = last); a centreline runs "
                                  "from the mouth upstream and must not loop")
        if not shapely.is_simple(shapely.linestrings(x, y)):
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
        # public (grid or ground) metres per grid metre, per segment
        self._gf = _ground_per_grid(x, y, self.crs, height_m) if distance == "ground" else np.ones(self._dx.size)
        self._vc_grid = np.concatenate(([0.0], np.cumsum(self._seg_len)))
        vc = self._vc_grid if distance == "grid" else np.concatenate(([0.0], np.cumsum(self._seg_len * self._gf)))
        vc.flags.writeable = False
        self._vc = vc
        self._index = None  # SegmentIndex, built on first locate

    # --- constructors ------------------------------------------------------------------------------------

    @classmethod
    def from_lonlat(cls, lon, lat, crs, *, name: str = "centreline", **kwargs) -> "Centreline":
        """From WGS 84 ``lon``/``lat`` (degrees, mouth first); ``crs`` may be ``"auto"`` (UTM zone of the line).

        Other keywords (``distance``, ``height_m``) go to the constructor.
        """
        lon = np.asarray(lon, dtype=float)
        lat = np.asarray(lat, dtype=float)
        target = resolve_crs(crs, lon, lat, key=f"{name} crs")
        x, y = Projector(target).forward(lon, lat)
        return cls(x, y, target, name=name, **kwargs)

    @classmethod
    def read(cls, path, crs, *, layer: str | None = None, reverse: bool = False, mouth=None,
             **kwargs) -> "Centreline":
        """Read a centreline file and project it to ``crs`` (``"auto"``: the UTM zone of the line).

        ``path`` is a CSV of lat/lon (columns ``latitude_deg``/``longitude_deg``, ``lat``/``lon`` or
        ``latitude``/``longitude``, any case; rows from the mouth upstream), or a GeoPackage, GeoJSON or
        Shapefile (first LineString/MultiLineString layer, or ``layer``; any CRS). Parts that join end to
        end are merged. Orientation: the file's direction, turned round if ``reverse=True``; or, with
        ``mouth`` (``"lat,lon"`` or ``(lon, lat)``, degrees), chainage 0 at the end nearer that point.
        Other keywords (``distance``, ``height_m``) go to the constructor.
        See :func:`riverdepth.io.vectors.read_line` for the errors raised.
        """
        src = read_line(path, layer=layer)
        name = Path(path).stem if src.layer is None else src.layer
        x, y = src.x, src.y
        if crs is None or (isinstance(crs, str) and crs.lower() == "auto"):
            lon, lat = transform_xy(x, y, src.crs, WGS84)
            target = resolve_crs(crs, lon, lat, key=f"{src.source} crs")
        else:
            target = resolve_crs(crs, key=f"{src.source} crs")
        if not target.equals(src.crs):
            x, y = transform_xy(x, y, src.crs, target)
        if reverse:
            x, y = np.asarray(x)[::-1], np.asarray(y)[::-1]
        try:
            line = cls(x, y, target, name=name, **kwargs)
        except CentrelineError as exc:
            raise CentrelineError(f"{src.source}: {exc}") from None
        if mouth is not None:
            mouth_lon_lat = parse_lat_lon(mouth, f"{src.source}: mouth", CentrelineError)
            line = line.oriented(*Projector(target).forward(*mouth_lon_lat))
        return line

    @classmethod
    def fit(cls, x, y, crs, *, spacing: float = _FIT.fit_spacing_m, smooth_m: float = _FIT.fit_smooth_m,
            tolerance: float = 0.05, track=None, vertex_spacing: float = 5.0, name: str = "centreline",
            **kwargs) -> "Centreline":
        """Fit a centreline to survey tracks: time-ordered positions (metres, NaN gaps allowed).

        ``spacing``: chainage bin (m) in which the passes are averaged; ``smooth_m``: smoothing window (m)
        along the river — about twice the river width and shorter than its bends; ``tolerance`` (m): the
        iteration stops when the line moves less, and the result is simplified within it; the smoothed
        line is sampled every ``vertex_spacing`` m before that. ``track`` (optional, like ``x``) tells
        the separate tracks (files, days, vessels) concatenated in ``x``/``y`` apart: a new track starts
        where its value changes. The line runs the way the first long pass went. The algorithm is
        described in :mod:`riverdepth.centreline.fit`; the line carries ``fit_report`` (per pass, how far
        its points are from the line). Other keywords (``distance``, ``height_m``) go to the constructor.
        """
        return fit_tracks(cls, x, y, crs, spacing=float(spacing), smooth_m=float(smooth_m),
                          tolerance=float(tolerance), track=track, vertex_spacing=float(vertex_spacing),
                          name=name, **kwargs)

    @classmethod
    def from_polygon(cls, polygon, crs, *, spacing: float | None = None, smooth_m: float | None = None,
                     mouth=None, name: str = "centreline", **kwargs) -> "Centreline":
        """Centreline of a river polygon (shapely Polygon/MultiPolygon in ``crs``): its medial line, spurs removed.

        ``mouth``: ``(x, y)`` in ``crs``; chainage 0 is at the end nearer it (default: the line's own
        direction, arbitrary). See :func:`riverdepth.centreline.skeleton.polygon_centreline`.
        """
        x, y = polygon_centreline(polygon, spacing=spacing, smooth_m=smooth_m)
        line = cls(x, y, crs, name=name, **kwargs)
        return line if mouth is None else line.oriented(*mouth)

    @classmethod
    def from_banks(cls, left, right, crs, *, spacing: float | None = None, smooth_m: float | None = None,
                   name: str = "centreline", **kwargs) -> "Centreline":
        """Centreline between two bank lines (``(x, y)`` arrays or shapely LineStrings in ``crs``).

        The banks may be drawn in either direction; chainage 0 is at the end where the first bank starts.
        See :func:`riverdepth.centreline.skeleton.banks_centreline`.
        """
        x, y = banks_centreline(left, right, spacing=spacing, smooth_m=smooth_m)
        return cls(x, y, crs, name=name, **kwargs)

    # --- variants ------------------------------------------------------------------------------------------

    def _like(self, x, y, **changes) -> "Centreline":
        kw = {"name": self.name, "distance": self.distance, "height_m": self.height_m, **changes}
        line = type(self)(x, y, self.crs, **kw)
        if hasattr(self, "fit_report"):
            line.fit_report = self.fit_report
        return line

    def reversed(self) -> "Centreline":
        """The same line run the other way (chainage measured from the other end; offsets change sign)."""
        line = self._like(self._x[::-1], self._y[::-1])
        if hasattr(self, "fit_report"):
            line.fit_report = reverse_report(self.fit_report, self.length)
        return line

    def oriented(self, mouth_x: float, mouth_y: float) -> "Centreline":
        """This line with chainage 0 at the end nearer the point ``(mouth_x, mouth_y)`` (in :attr:`crs`)."""
        d0 = np.hypot(self._x[0] - mouth_x, self._y[0] - mouth_y)
        d1 = np.hypot(self._x[-1] - mouth_x, self._y[-1] - mouth_y)
        if not (np.isfinite(d0) and np.isfinite(d1)):
            raise CentrelineError(f"{self.name}: mouth = ({mouth_x!r}, {mouth_y!r}) is not a finite point")
        return self.reversed() if d1 < d0 else self

    def with_distance(self, distance: str, height_m: float | None = None) -> "Centreline":
        """The same line with chainage in ``"grid"`` or ``"ground"`` metres (``height_m`` for ground)."""
        line = self._like(self._x, self._y, distance=distance,
                          height_m=self.height_m if height_m is None else height_m)
        line._index = self._index  # same segments: the same index
        return line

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
        """Length of the line, metres (grid or ground, see :attr:`distance`)."""
        return float(self._vc[-1])

    @property
    def grid_length(self) -> float:
        """Length of the line in grid metres of :attr:`crs`."""
        return float(self._seg_len.sum())

    def describe(self) -> dict:
        """What the chainage means: distance kind, CRS, grid length, and for ground distance the factors used."""
        info = {"distance": self.distance, "crs": self.crs.to_string(), "grid_length_m": round(self.grid_length, 3),
                "vertices": int(self._x.size)}
        if self.distance == "ground":
            info["height_m"] = self.height_m
            info["ground_per_grid"] = [round(float(self._gf.min()), 9), round(float(self._gf.max()), 9)]
        return info

    def distance_note(self) -> str:
        """One line for products: ``"chainage in grid metres of EPSG:32750"`` or the ground equivalent."""
        if self.distance == "grid":
            return f"chainage in grid metres of {self.crs.to_string()}"
        return f"chainage in ground metres at ellipsoidal height {self.height_m:.1f} m ({self.crs.to_string()})"

    def __repr__(self) -> str:
        return (f"Centreline({self.name!r}, {self._x.size} vertices, length {self.length:.1f} m "
                f"({self.distance}), {self.crs.to_string()})")

    def __getstate__(self):
        state = self.__dict__.copy()
        state["_index"] = None  # rebuilt on demand
        return state

    def to_shapely(self) -> shapely.LineString:
        """The line as a shapely LineString in :attr:`crs` coordinates."""
        return shapely.linestrings(self._x, self._y)

    @property
    def index(self):
        """The :class:`~riverdepth.centreline.index.SegmentIndex` of the segments (built on first use)."""
        if self._index is None:
            self._index = SegmentIndex(self._x0, self._y0, self._dx, self._dy)
        return self._index

    # --- chainage and offset -----------------------------------------------------------------------------

    def locate(self, x, y, *, max_offset: float | None = None, extend: bool = False, time=None, track=None,
               max_speed: float = 10.0, tolerance: float = 25.0):
        """Chainage, offset and a ``beyond`` flag of points ``x``/``y`` (metres, any broadcastable shapes).

        Returns ``(chainage_m, offset_m, beyond)``. ``offset_m`` is positive to the left of the line's
        direction (left bank facing upstream). ``beyond`` is True where the foot of the perpendicular falls
        before the start or past the end of the line — then the chainage is clamped to ``[0, length]``
        (or, with ``extend=True``, measured along the end segment extended straight: < 0 or > length) and
        the offset is the perpendicular distance to the extended end segment — or where
        ``|offset| > max_offset``. NaN coordinates give NaN chainage and offset with ``beyond`` False.

        Without a track, each point takes its nearest segment; a point equidistant from several segments
        (e.g. on the bisector inside a bend) takes the lowest index, i.e. the smallest chainage.

        Along a track — ``time`` (datetime64 or seconds, like ``x``) and/or ``track`` (track ids like
        ``x``, or ``True`` for "one track, in the given order") — chainage may change between successive
        points by at most ``max_speed`` (m/s) × the time between them + ``tolerance`` (m); without
        ``time``, by at most twice the distance travelled + ``tolerance``. A run of points that jumps by more
        (to the other limb of a tight meander) is located again on the segments the track can have reached,
        continuing from the longest consistent run; see :func:`riverdepth.centreline.track.continuous_segments`.

        >>> line = Centreline([0, 100], [0, 0], "EPSG:32750")
        >>> line.locate([50, -10, np.nan], [5, 0, 0])
        (array([50.,  0., nan]), array([ 5.,  0., nan]), array([False,  True, False]))
        """
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        shape = x.shape
        px = x.ravel() - self._ox
        py = y.ravel() - self._oy
        finite = np.isfinite(px) & np.isfinite(py)
        every = bool(finite.all())
        chain = np.empty(px.size) if every else np.full(px.size, np.nan)
        offset = np.empty(px.size) if every else np.full(px.size, np.nan)
        beyond = np.zeros(px.size, bool)
        ok = np.arange(px.size) if every else np.flatnonzero(finite)
        if ok.size:
            qx, qy = (px, py) if every else (px[ok], py[ok])
            seg = self.index.nearest(qx, qy)
            if time is not None or (track is not None and track is not False):
                seg = continuous_segments(self, qx, qy, seg, ok, shape, time=time, track=track,
                                          max_speed=float(max_speed), tolerance=float(tolerance))
            step = 1 << 16  # in blocks that stay in the CPU cache
            for a in range(0, ok.size, step):
                c, n, b = self._project(qx[a:a + step], qy[a:a + step], seg[a:a + step], extend)
                if every:
                    chain[a:a + step], offset[a:a + step], beyond[a:a + step] = c, n, b
                else:
                    dest = ok[a:a + step]
                    chain[dest], offset[dest], beyond[dest] = c, n, b
        if max_offset is not None:
            beyond |= np.abs(offset) > float(max_offset)  # NaN compares False
        return chain.reshape(shape), offset.reshape(shape), beyond.reshape(shape)

    def _grid_chainage(self, px, py, seg):
        """Grid chainage (clamped to each segment) of local points on segments ``seg`` (for continuity)."""
        t = ((px - self._x0[seg]) * self._dx[seg] + (py - self._y0[seg]) * self._dy[seg]) / self._seg_len[seg] ** 2
        return self._vc_grid[seg] + np.clip(t, 0.0, 1.0) * self._seg_len[seg]

    def _project(self, px, py, seg, extend: bool):
        """Chainage, offset, beyond of local points ``px``/``py`` on segments ``seg``."""
        dx, dy, ln = self._dx[seg], self._dy[seg], self._seg_len[seg]
        rx, ry = px - self._x0[seg], py - self._y0[seg]
        t = (rx * dx + ry * dy) / (ln * ln)
        cross = dx * ry - dy * rx  # > 0: left of the segment direction
        nseg = self._dx.size
        beyond = ((seg == 0) & (t < 0)) | ((seg == nseg - 1) & (t > 1))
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
        if extend:
            tc = np.where(beyond, t, tc)
        if self.distance == "grid":
            return self._vc[seg] + tc * ln, offset, beyond
        gf = self._gf[seg]
        return self._vc[seg] + tc * ln * gf, offset * gf, beyond

    def point_at(self, chainage, offset=0.0, *, extend: bool = False):
        """Inverse of :meth:`locate`: x, y (metres) at ``chainage`` and left-positive ``offset``.

        At a vertex the segment starting there is used. Chainage outside ``[0, length]`` gives NaN, unless
        ``extend=True`` (the end segments are extended straight). NaN in → NaN out.
        """
        chainage, offset = np.broadcast_arrays(np.asarray(chainage, dtype=float), np.asarray(offset, dtype=float))
        seg, t, bad = self._segment_at(chainage, extend)
        ux, uy = self._dx[seg] / self._seg_len[seg], self._dy[seg] / self._seg_len[seg]
        n = offset / self._gf[seg]
        x = self._ox + self._x0[seg] + t * self._dx[seg] - n * uy
        y = self._oy + self._y0[seg] + t * self._dy[seg] + n * ux
        return np.where(bad, np.nan, x), np.where(bad, np.nan, y)

    def direction_at(self, chainage) -> np.ndarray:
        """Grid azimuth (degrees clockwise from grid north, [0, 360)) of the line at ``chainage``.

        At a vertex the segment starting there is used; outside ``[0, length]`` → NaN.
        """
        seg, _, bad = self._segment_at(np.asarray(chainage, dtype=float), False)
        az = np.degrees(np.arctan2(self._dx[seg], self._dy[seg])) % 360.0
        return np.where(bad, np.nan, az)

    def _segment_at(self, chainage: np.ndarray, extend: bool):
        """(segment index, parameter t along it, invalid mask) for chainages."""
        nseg = self._dx.size
        seg = np.clip(np.searchsorted(self._vc, chainage, side="right") - 1, 0, nseg - 1)
        t = (chainage - self._vc[seg]) / (self._seg_len[seg] * self._gf[seg])
        bad = ~np.isfinite(chainage)
        if not extend:
            # a tolerance of a few ulps of the length keeps L == length (and its rounding) valid
            eps = 4 * np.finfo(float).eps * max(self.length, 1.0)
            bad |= (chainage < -eps) | (chainage > self.length + eps)
        return seg, t, bad

    # --- stations and cross-sections -------------------------------------------------------------------------

    def _chainages(self, interval, at, what: str) -> np.ndarray:
        if at is not None:
            chain = np.atleast_1d(np.asarray(at, dtype=float))
            bad = ~np.isfinite(chain) | (chain < 0) | (chain > self.length * (1 + 1e-12))
            if bad.any():
                raise CentrelineError(f"{self.name}: {what} at chainage {float(chain[bad][0])!r} m; the line runs "
                                      f"from 0 to {self.length:.1f} m")
            return np.minimum(chain, self.length)
        interval = float(interval)
        if not (interval > 0 and np.isfinite(interval)):
            raise CentrelineError(f"{self.name}: {what} interval = {interval!r}; use a positive number of metres")
        # a post at the very end survives rounding: 40000 m / 1000 gives 41 posts, not 40
        count = int(np.floor(self.length / interval * (1 + 1e-12))) + 1
        return np.minimum(np.arange(count) * interval, self.length)

    def stations(self, interval: float = ProductsSettings.station_interval_m, *, at=None) -> dict[str, np.ndarray]:
        """Posts every ``interval`` metres from the mouth (or at the chainages ``at``): ``chainage_m``, ``x``,
        ``y``, ``azimuth_deg`` (direction of the line there) and ``label`` (``"km 0"``, ``"km 12.5"``)."""
        chain = self._chainages(interval, at, "station")
        x, y = self.point_at(chain)
        labels = np.array([f"km {c / 1000.0:g}" for c in chain])  # one per post, not per sounding
        return {"chainage_m": chain, "x": x, "y": y, "azimuth_deg": self.direction_at(chain), "label": labels}

    def sections(self, interval: float = 1000.0, *, at=None, width=None, polygon=None) -> dict[str, np.ndarray]:
        """Cross-section lines perpendicular to the line every ``interval`` metres (or at chainages ``at``).

        Each section runs from the right bank to the left bank (facing upstream) through the centreline
        point. Its extent: ``width`` (metres, total; a number, an array per section or a function of
        chainage) split evenly both sides; and/or clipped to ``polygon`` (a shapely (Multi)Polygon of the
        river in :attr:`crs`), keeping the piece through the centreline point. At a vertex the section is
        perpendicular to the bisector of the two segments. Returns ``chainage_m``, ``x``, ``y`` (centre),
        ``azimuth_deg`` (direction of the line), ``right_m``, ``left_m`` (extent each side, in
        :attr:`distance` metres; NaN where the centre is outside the polygon) and ``geometry`` (shapely
        LineStrings, empty where there is no section).
        """
        if width is None and polygon is None:
            raise CentrelineError(f"{self.name}: sections need a width (m) or a river polygon to clip to")
        chain = self._chainages(interval, at, "section")
        cx, cy = self.point_at(chain)
        seg, t, _ = self._segment_at(chain, False)
        ux, uy = self._dx[seg] / self._seg_len[seg], self._dy[seg] / self._seg_len[seg]
        at_vertex = (np.abs(t) < 1e-9) & (seg > 0)  # bisector with the segment before
        if at_vertex.any():
            p = seg[at_vertex] - 1
            bx, by = ux[at_vertex] + self._dx[p] / self._seg_len[p], uy[at_vertex] + self._dy[p] / self._seg_len[p]
            nb = np.hypot(bx, by)
            ok = nb > 1e-12
            ux[np.flatnonzero(at_vertex)[ok]] = bx[ok] / nb[ok]
            uy[np.flatnonzero(at_vertex)[ok]] = by[ok] / nb[ok]
        gf = self._gf[seg]
        if width is not None:
            w = np.asarray(width(chain) if callable(width) else width, dtype=float)
            half = np.broadcast_to(w, chain.shape) / 2.0 / gf  # grid metres
            if not (np.all(np.isfinite(half)) and np.all(half > 0)):
                raise CentrelineError(f"{self.name}: section width {width!r} must be positive metres")
        else:
            bx0, by0, bx1, by1 = shapely.bounds(polygon)
            half = np.full(chain.shape, 2.0 * float(np.hypot(bx1 - bx0, by1 - by0)) + 1.0)
        # left normal (-uy, ux); from right (-half) to left (+half)
        rx_, ry_ = cx + half * uy, cy - half * ux
        lx_, ly_ = cx - half * uy, cy + half * ux
        geoms = shapely.linestrings(np.stack([np.stack([rx_, ry_], -1), np.stack([lx_, ly_], -1)], 1))
        right, left = half * gf, half * gf
        if polygon is not None:
            geoms, right, left = _clip_sections(geoms, polygon, cx, cy, ux, uy, gf)
        return {"chainage_m": chain, "x": cx, "y": cy, "azimuth_deg": np.degrees(np.arctan2(ux, uy)) % 360.0,
                "right_m": right, "left_m": left, "geometry": geoms}


def _clip_sections(geoms, polygon, cx, cy, ux, uy, gf):
    """Clip section lines to ``polygon``, keeping the piece through each centre point."""
    pieces = shapely.intersection(geoms, polygon)
    centre = shapely.points(cx, cy)
    out = np.empty(len(geoms), dtype=object)
    right = np.full(len(geoms), np.nan)
    left = np.full(len(geoms), np.nan)
    for i, piece in enumerate(pieces):  # per section: a few hundred per river
        parts = shapely.get_parts(piece)
        parts = parts[shapely.get_type_id(parts) == 1] if parts.size else parts
        hit = parts[shapely.dwithin(parts, centre[i], 1e-6)] if parts.size else parts
        if hit.size == 0:
            out[i] = shapely.LineString()
            continue
        seg = hit[0]
        xy = shapely.get_coordinates(seg)
        along = (xy[:, 0] - cx[i]) * -uy[i] + (xy[:, 1] - cy[i]) * ux[i]  # left-positive
        right[i], left[i] = -along.min() * gf[i], along.max() * gf[i]
        out[i] = seg
    return out, right, left


def _ground_per_grid(x, y, crs: CRS, height_m: float) -> np.ndarray:
    """Ground metres per grid metre of each segment: 1 / (k · R/(R+h)), k by Simpson's rule along it."""
    xm, ym = 0.5 * (x[:-1] + x[1:]), 0.5 * (y[:-1] + y[1:])
    lat, k = grid_scale_factor(crs, np.concatenate((x, xm)), np.concatenate((y, ym)))
    ell = crs.ellipsoid
    a, e2 = ell.semi_major_metre, 1.0 - (ell.semi_minor_metre / ell.semi_major_metre) ** 2
    s2 = np.sin(np.radians(lat)) ** 2
    radius = a * np.sqrt(1.0 - e2) / (1.0 - e2 * s2)  # Gaussian mean radius sqrt(M·N)
    inv = (radius + height_m) / (radius * k)  # ground per grid at each sample
    nv = x.size
    return (inv[:nv - 1] + 4.0 * inv[nv:] + inv[1:nv]) / 6.0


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
