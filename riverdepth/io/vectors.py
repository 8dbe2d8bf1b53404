"""Vector data of a centreline: read one polyline, read survey tracks and point tables, write a centreline.

Reading a line (:func:`read_line`):

- CSV (``.csv``, ``.txt``): one vertex a row, in file order; columns ``latitude_deg``/``longitude_deg``,
  ``lat``/``lon`` or ``latitude``/``longitude`` (any case; other columns ignored; ``#`` lines are comments);
  WGS 84 degrees.
- anything GDAL reads through pyogrio (GeoPackage, GeoJSON, Shapefile, ...): the first layer holding
  LineString/MultiLineString geometries, or the named ``layer``; coordinates in the layer's own CRS.

All line features of the layer and the parts of a MultiLineString are joined end to end into one line (a
part may be turned round to join); the line keeps the direction of the first part. Parts that do not join,
or that branch, are an error rather than a guess.

Tracks (:func:`read_track`): RTKLIB ``.pos``, NMEA logs (GGA/GLL fixes), CSV of lat/lon with an optional
time column, or the points/lines of a GIS layer, each in file order. Point tables (:func:`read_points`):
CSV with lat/lon or x/y columns (their chainage: :func:`riverdepth.centreline.points.locate_points`).
:func:`write_centreline` writes GeoPackage (layers ``centreline``, ``stations``), GeoJSON or a CSV of
vertices, atomically.
"""

from __future__ import annotations

import csv
import logging
from dataclasses import dataclass
from pathlib import Path

import geopandas as gpd
import numpy as np
import pandas as pd
import pyogrio
import shapely
from pyogrio.errors import DataLayerError, DataSourceError
from pyproj import CRS

from ..errors import CentrelineError, InputFileError, InputFormatError
from ..geodesy import WGS84, Projector, transform_xy
from .atomic import atomic_path, atomic_write_text
from .nmea import read_nmea
from .ppk import read_pos

__all__ = ["VectorLine", "read_line", "LATLON_COLUMNS", "XY_COLUMNS", "TIME_COLUMNS", "Track", "read_track",
           "PointTable", "read_points", "write_centreline"]

log = logging.getLogger(__name__)

#: accepted (latitude, longitude) column pairs of a CSV, in order of preference (compared lower-case)
LATLON_COLUMNS: tuple[tuple[str, str], ...] = (
    ("latitude_deg", "longitude_deg"),
    ("lat", "lon"),
    ("latitude", "longitude"),
)
#: accepted projected (x, y) column pairs of a point table (compared lower-case)
XY_COLUMNS: tuple[tuple[str, str], ...] = (("x", "y"), ("x_m", "y_m"), ("easting", "northing"), ("e", "n"))
#: accepted time columns of a track or point table (compared lower-case)
TIME_COLUMNS: tuple[str, ...] = ("time", "time_utc", "timestamp", "datetime", "utc")
_CSV_SUFFIXES = (".csv", ".txt")
_OGR_SUFFIXES = (".gpkg", ".geojson", ".json", ".shp", ".fgb", ".gml", ".kml")


@dataclass(frozen=True)
class VectorLine:
    """One polyline as read: ``x``/``y`` in ``crs`` (lon/lat degrees for EPSG:4326), from ``path``/``layer``."""

    x: np.ndarray
    y: np.ndarray
    crs: CRS
    path: Path
    layer: str | None = None

    @property
    def source(self) -> str:
        """``path`` or ``path:layer`` for messages."""
        return f"{self.path}" if self.layer is None else f"{self.path}:{self.layer}"


def read_line(path, *, layer: str | None = None) -> VectorLine:
    """Read the one polyline in ``path`` (see module docstring for formats).

    Raises :class:`InputFileError` when the file is missing or unreadable, :class:`InputFormatError` when
    its content is not an accepted format (naming the accepted columns or layers), and
    :class:`CentrelineError` when it holds no line or parts that do not join end to end.
    """
    path = Path(path)
    if not path.exists():
        raise InputFileError(f"{path}: no such file (expected a centreline CSV, GeoPackage, GeoJSON or Shapefile)")
    if path.suffix.lower() in _CSV_SUFFIXES:
        return _read_csv(path)
    return _read_ogr(path, layer)


# --- CSV -------------------------------------------------------------------------------------------------

def _read_csv(path: Path) -> VectorLine:
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            lines = [(i, ln) for i, ln in enumerate(fh, 1) if ln.strip() and not ln.lstrip().startswith("#")]
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read ({exc})") from None
    accepted = ", ".join(f"{a}/{b}" for a, b in LATLON_COLUMNS)
    if not lines:
        raise CentrelineError(f"{path}: empty file, no line (expected a header with {accepted} and one row a vertex)")
    rows = list(csv.reader(ln for _, ln in lines))
    header = [h.strip().lower() for h in rows[0]]
    for lat_name, lon_name in LATLON_COLUMNS:
        if lat_name in header and lon_name in header:
            ilat, ilon = header.index(lat_name), header.index(lon_name)
            break
    else:
        raise InputFormatError(f"{path}: no latitude/longitude columns in header {rows[0]}; "
                               f"accepted column pairs (any case): {accepted}")
    lat = np.empty(len(rows) - 1)
    lon = np.empty(len(rows) - 1)
    for k, ((lineno, _), row) in enumerate(zip(lines[1:], rows[1:])):  # per vertex: a few hundred rows
        for arr, col, lo, hi in ((lat, ilat, -90.0, 90.0), (lon, ilon, -180.0, 360.0)):
            text = row[col].strip() if col < len(row) else ""
            try:
                value = float(text)
            except ValueError:
                value = np.nan
            if not (lo <= value <= hi):
                raise InputFormatError(f"{path}:{lineno}: {header[col]} = {text!r} is not a number "
                                       f"in [{lo:g}, {hi:g}] degrees")
            arr[k] = value
    return VectorLine(x=lon, y=lat, crs=WGS84, path=path)


# --- GDAL vector formats -----------------------------------------------------------------------------------

def _is_line_type(geometry_type) -> bool:
    return isinstance(geometry_type, str) and "linestring" in geometry_type.lower()


def _read_ogr(path: Path, layer: str | None) -> VectorLine:
    try:
        layers = pyogrio.list_layers(path)
    except DataSourceError as exc:
        raise InputFormatError(f"{path}: not a vector file GDAL can read ({exc}); accepted: a CSV of "
                               "lat/lon, GeoPackage, GeoJSON, Shapefile") from None
    names = [str(n) for n, _ in layers]
    if layer is not None:
        if layer not in names:
            raise CentrelineError(f"{path}: no layer {layer!r}; layers: {names}")
        candidates = [layer]
    else:
        # declared line layers first, then layers of unknown/mixed type (GeoJSON often reports those)
        candidates = [str(n) for n, t in layers if _is_line_type(t)]
        candidates += [str(n) for n, t in layers if not _is_line_type(t) and (t is None or "unknown" in str(t).lower()
                                                                            or "geometry" in str(t).lower())]
    for name in candidates:
        try:
            meta, _, wkb, _ = pyogrio.raw.read(path, layer=name, columns=[], force_2d=True)
        except (DataLayerError, DataSourceError) as exc:
            raise InputFormatError(f"{path}: cannot read layer {name!r} ({exc})") from None
        geoms = shapely.from_wkb(wkb) if wkb is not None else np.array([])
        kinds = shapely.get_type_id(geoms)
        is_line = np.isin(kinds, (1, 5)) & ~shapely.is_empty(geoms)  # LineString, MultiLineString
        if not is_line.any():
            continue
        if (~is_line & (kinds >= 0)).any():
            log.warning("%s:%s: %d non-line features ignored", path, name, int((~is_line & (kinds >= 0)).sum()))
        if meta.get("crs") is None:
            raise InputFormatError(f"{path}:{name}: the layer has no CRS (e.g. a Shapefile without .prj); "
                                   "save it with its CRS")
        x, y = _join_parts(geoms[is_line], f"{path}:{name}")
        return VectorLine(x=x, y=y, crs=CRS.from_user_input(meta["crs"]), path=path, layer=name)
    kinds = {str(n): str(t) for n, t in layers}
    raise CentrelineError(f"{path}: no LineString or MultiLineString geometry found "
                          f"(layers and their geometry types: {kinds})")


def _join_parts(geoms, where: str) -> tuple[np.ndarray, np.ndarray]:
    """Chain all LineString parts end to end; keep the first part's direction."""
    parts = [np.asarray(shapely.get_coordinates(p)) for g in geoms for p in shapely.get_parts(g)]
    parts = [p for p in parts if len(p) >= 1]
    if len(parts) == 1:
        return parts[0][:, 0].copy(), parts[0][:, 1].copy()
    scale = max(float(np.abs(np.concatenate(parts)).max()), 1.0)
    tol = 1e-9 * scale  # ~1 cm in degrees, ~1 cm at UTM northings: joins exact and round-tripped ends
    chain = [parts[0]]
    rest = list(range(1, len(parts)))
    while rest:
        head, tail = chain[0][0], chain[-1][-1]
        hits = []  # (remaining index, attach at tail?, reverse part?)
        for j in rest:
            p = parts[j]
            for at_tail, end in ((True, tail), (False, head)):
                for rev, pend in ((False, p[0] if at_tail else p[-1]), (True, p[-1] if at_tail else p[0])):
                    if np.hypot(*(pend - end)) <= tol:
                        hits.append((j, at_tail, rev))
        if not hits:
            gaps = min(min(np.hypot(*(parts[j][k] - e)) for k in (0, -1) for e in (head, tail)) for j in rest)
            raise CentrelineError(f"{where}: {len(parts)} line parts do not join end to end "
                                  f"({len(rest)} left over; smallest gap {gaps:.6g} in the layer's CRS units); "
                                  "save the centreline as one LineString")
        ends = {(h[1]) for h in hits}
        if len({h[0] for h in hits}) > len(ends):
            raise CentrelineError(f"{where}: line parts branch (several parts meet at one end); "
                                  "save the centreline as one unbranched LineString")
        j, at_tail, rev = hits[0]
        p = parts[j][::-1] if rev else parts[j]
        if at_tail:
            chain.append(p[1:])
        else:
            chain.insert(0, p[:-1])
        rest.remove(j)
    xy = np.concatenate(chain)
    return xy[:, 0].copy(), xy[:, 1].copy()


# --- survey tracks ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Track:
    """One survey track as read: WGS 84 ``lon``/``lat`` degrees (NaN where unusable) and UTC ``time`` (NaT if none)."""

    lon: np.ndarray
    lat: np.ndarray
    time: np.ndarray
    path: Path
    kind: str

    def __len__(self) -> int:
        return int(self.lon.size)


def read_track(path) -> Track:
    """Positions of one track file in time (file) order; the format is told by the suffix.

    ``.pos``: RTKLIB solution; ``.csv``: lat/lon columns as for a centreline CSV, optional time column
    (:data:`TIME_COLUMNS`, ISO 8601, naive = UTC); GeoPackage/GeoJSON/Shapefile: the points (or line
    vertices) of the first layer, reprojected to WGS 84; anything else: an NMEA 0183 log (GGA/GLL fixes).
    """
    path = Path(path)
    if not path.exists():
        raise InputFileError(f"{path}: no such track file (expected RTKLIB .pos, NMEA, CSV of lat/lon, GeoPackage)")
    suffix = path.suffix.lower()
    if suffix == ".pos":
        sol = read_pos(path)
        return Track(np.asarray(sol.lon, float), np.asarray(sol.lat, float), np.asarray(sol.time, "datetime64[ns]"),
                     path, "RTKLIB .pos")
    if suffix in _CSV_SUFFIXES:
        table = read_points(path)
        if table.kind != "latlon":
            raise InputFormatError(f"{path}: a track CSV needs latitude/longitude columns "
                                   f"({', '.join(f'{a}/{b}' for a, b in LATLON_COLUMNS)}), found {list(table.frame.columns)}")
        return Track(table.x, table.y, table.time, path, "CSV")
    if suffix in _OGR_SUFFIXES:
        return _read_ogr_track(path)
    fixes = read_nmea(path).fixes
    if len(fixes.lat) == 0:
        raise InputFormatError(f"{path}: no GGA/GLL position fixes; a track is an RTKLIB .pos, an NMEA log with "
                               "fixes, a CSV of lat/lon or a GeoPackage/GeoJSON of points")
    return Track(np.asarray(fixes.lon, float), np.asarray(fixes.lat, float), np.asarray(fixes.time, "datetime64[ns]"),
                 path, "NMEA")


def _read_ogr_track(path: Path) -> Track:
    try:
        meta, _, wkb, _ = pyogrio.raw.read(path, columns=[], force_2d=True)
    except (DataLayerError, DataSourceError) as exc:
        raise InputFormatError(f"{path}: not a vector file GDAL can read ({exc})") from None
    geoms = shapely.from_wkb(wkb) if wkb is not None else np.array([])
    xy = shapely.get_coordinates(geoms[~shapely.is_empty(geoms)]) if len(geoms) else np.zeros((0, 2))
    if xy.shape[0] == 0:
        raise InputFormatError(f"{path}: no points or lines in the first layer")
    if meta.get("crs") is None:
        raise InputFormatError(f"{path}: the layer has no CRS; save it with its CRS")
    lon, lat = transform_xy(xy[:, 0], xy[:, 1], meta["crs"], WGS84)
    return Track(lon, lat, np.full(xy.shape[0], np.datetime64("NaT"), "datetime64[ns]"),
                 path, "GIS layer")


# --- point tables ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PointTable:
    """A CSV of points: the ``frame`` as read, coordinates ``x``/``y`` (lon/lat for ``kind == "latlon"``,
    projected for ``"xy"``), the column names used, and ``time`` (NaT without a time column)."""

    frame: object
    kind: str
    columns: tuple[str, str]
    x: np.ndarray
    y: np.ndarray
    time: np.ndarray
    time_column: str | None
    path: Path


def read_points(path) -> PointTable:
    """Read a CSV of points with lat/lon (:data:`LATLON_COLUMNS`) or x/y (:data:`XY_COLUMNS`) columns, any case.

    Lines starting with ``#`` are comments. A time column (:data:`TIME_COLUMNS`) is parsed as UTC when
    present. A non-numeric or out-of-range coordinate names its line.
    """
    path = Path(path)
    if not path.exists():
        raise InputFileError(f"{path}: no such points file")
    try:
        frame = pd.read_csv(path, comment="#", skipinitialspace=True)
    except (OSError, UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise InputFormatError(f"{path}: not a readable CSV ({exc})") from None
    lower = {str(c).strip().lower(): c for c in frame.columns}
    pair, kind = None, None
    for a, b in LATLON_COLUMNS:
        if a in lower and b in lower:
            pair, kind = (lower[a], lower[b]), "latlon"
            break
    else:
        for a, b in XY_COLUMNS:
            if a in lower and b in lower:
                pair, kind = (lower[a], lower[b]), "xy"
                break
    if pair is None:
        accepted = ", ".join(f"{a}/{b}" for a, b in LATLON_COLUMNS + XY_COLUMNS)
        raise InputFormatError(f"{path}: no coordinate columns in header {list(frame.columns)}; accepted pairs "
                               f"(any case): {accepted}")
    first_col, second_col = pair  # latlon: (lat, lon); xy: (x, y)
    values = {}
    for col in pair:
        v = pd.to_numeric(frame[col], errors="coerce").to_numpy(float)
        bad = ~np.isfinite(v)
        if kind == "latlon":
            lo, hi = (-90.0, 90.0) if col == first_col else (-180.0, 360.0)
            bad |= (v < lo) | (v > hi)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            if kind == "latlon":
                want = "a number in [-90, 90] degrees" if col == first_col else "a number in [-180, 360] degrees"
            else:
                want = "a finite number of metres"
            raise InputFormatError(f"{path}: row {k + 1} of the data: {col} = {str(frame[col].iloc[k])!r} is not {want}")
        values[col] = v
    tcol = next((lower[c] for c in TIME_COLUMNS if c in lower), None)
    if tcol is not None:
        t = pd.to_datetime(frame[tcol], utc=True, errors="coerce", format="ISO8601")
        time = t.dt.tz_convert(None).to_numpy("datetime64[ns]")
    else:
        time = np.full(len(frame), np.datetime64("NaT"), "datetime64[ns]")
    if kind == "latlon":
        x, y = values[second_col], values[first_col]  # lon, lat
        columns = (second_col, first_col)
    else:
        x, y = values[first_col], values[second_col]
        columns = (first_col, second_col)
    return PointTable(frame, kind, columns, x, y, time, tcol, path)


# --- writing a centreline ----------------------------------------------------------------------------------------

def write_centreline(path, line, *, stations: float | None = 1000.0, attributes: dict | None = None) -> Path:
    """Write ``line`` (a :class:`~riverdepth.centreline.line.Centreline`) to ``path``, atomically.

    ``.gpkg``: layer ``centreline`` (with ``length_m``, ``distance``, ``chainage`` (what it means) and
    ``attributes`` as fields) and, with ``stations`` (metres), layer ``stations`` (km posts);
    ``.geojson``: the line only; ``.csv``: one vertex a row, ``latitude_deg,longitude_deg,chainage_m`` from the mouth (the
    format :func:`read_line` reads back).
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in _CSV_SUFFIXES:
        lon, lat = Projector(line.crs).inverse(line.x, line.y)
        rows = [f"# riverdepth centreline {line.name}: {line.distance_note()}", "latitude_deg,longitude_deg,chainage_m"]
        rows += [f"{a:.9f},{b:.9f},{c:.3f}" for a, b, c in zip(lat.tolist(), lon.tolist(), line.vertex_chainage.tolist())]
        atomic_write_text(path, "\n".join(rows) + "\n")
        return path
    drivers = {".gpkg": "GPKG", ".geojson": "GeoJSON", ".json": "GeoJSON"}
    if suffix not in drivers:
        raise InputFormatError(f"{path}: cannot write a centreline as {suffix or 'a file without suffix'}; "
                               "use .gpkg, .geojson or .csv")
    fields = {"name": [line.name], "length_m": [float(line.length)], "distance": [line.distance],
              "chainage": [line.distance_note()]}
    for key, value in (attributes or {}).items():
        fields[key] = [value]
    layers = {"centreline": gpd.GeoDataFrame(fields, geometry=[line.to_shapely()], crs=line.crs)}
    if stations and suffix == ".gpkg":
        st = line.stations(stations)
        layers["stations"] = gpd.GeoDataFrame({"label": st["label"], "chainage_m": st["chainage_m"],
                                               "azimuth_deg": st["azimuth_deg"]},
                                              geometry=shapely.points(st["x"], st["y"]), crs=line.crs)
    with atomic_path(path, suffix=suffix) as tmp:
        for name, frame in layers.items():
            pyogrio.write_dataframe(frame, tmp, layer=name, driver=drivers[suffix])
    return path
