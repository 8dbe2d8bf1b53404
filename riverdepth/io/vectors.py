"""Read one polyline (vertices in order) from a CSV of lat/lon or from a GIS vector file.

Formats:

- CSV (``.csv``, ``.txt``): one vertex a row, in file order; columns ``latitude_deg``/``longitude_deg``,
  ``lat``/``lon`` or ``latitude``/``longitude`` (any case; other columns ignored; ``#`` lines are comments);
  WGS 84 degrees.
- anything GDAL reads through pyogrio (GeoPackage, GeoJSON, Shapefile, ...): the first layer holding
  LineString/MultiLineString geometries, or the named ``layer``; coordinates in the layer's own CRS.

All line features of the layer and the parts of a MultiLineString are joined end to end into one line (a
part may be turned round to join); the line keeps the direction of the first part. Parts that do not join,
or that branch, are an error rather than a guess.
"""

from __future__ import annotations

import csv
import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely
from pyproj import CRS

from ..errors import CentrelineError, InputFileError, InputFormatError

__all__ = ["VectorLine", "read_line", "LATLON_COLUMNS"]

log = logging.getLogger(__name__)

#: accepted (latitude, longitude) column pairs of a CSV, in order of preference (compared lower-case)
LATLON_COLUMNS: tuple[tuple[str, str], ...] = (
    ("latitude_deg", "longitude_deg"),
    ("lat", "lon"),
    ("latitude", "longitude"),
)
_CSV_SUFFIXES = (".csv", ".txt")
_WGS84 = CRS.from_epsg(4326)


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
    return VectorLine(x=lon, y=lat, crs=_WGS84, path=path)


# --- GDAL vector formats -----------------------------------------------------------------------------------

def _is_line_type(geometry_type) -> bool:
    return isinstance(geometry_type, str) and "linestring" in geometry_type.lower()


def _read_ogr(path: Path, layer: str | None) -> VectorLine:
    import pyogrio
    from pyogrio.errors import DataLayerError, DataSourceError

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
