"""CRS choice, coordinate transforms and positions as people write them.

Every projection in riverdepth goes through here: :class:`Projector` (WGS 84 lon/lat ↔ one CRS, transformers
built once), :func:`transform_xy` (x/y from one CRS to another) and :func:`grid_scale_factor` (the point
scale factor of a projected CRS). All use ``always_xy=True``: x/easting/longitude first.
:func:`parse_lat_lon` reads a ``"lat,lon"`` position.
"""

from __future__ import annotations

import re

import numpy as np
from pyproj import CRS, Proj, Transformer
from pyproj.exceptions import CRSError

from .errors import ConfigError

__all__ = ["WGS84", "utm_crs_for", "resolve_crs", "Projector", "transform_xy", "grid_scale_factor", "parse_lat_lon"]

#: WGS 84 geographic (EPSG:4326); with ``always_xy`` coordinates are (longitude, latitude) degrees
WGS84 = CRS.from_epsg(4326)


def utm_crs_for(lon, lat) -> CRS:
    """WGS 84 / UTM CRS of the zone holding the median of ``lon``/``lat`` (degrees)."""
    lon0 = float(np.nanmedian(lon))
    lat0 = float(np.nanmedian(lat))
    if not (np.isfinite(lon0) and np.isfinite(lat0)):
        raise ConfigError("cannot choose a UTM zone: no finite positions")
    zone = int(np.floor((lon0 + 180.0) / 6.0)) % 60 + 1
    return CRS.from_epsg((32600 if lat0 >= 0 else 32700) + zone)


def resolve_crs(spec: str | int | None, lon=None, lat=None, *, key: str = "survey.crs") -> CRS:
    """``"auto"``/``None`` → UTM zone of the data; otherwise any pyproj spec that is a projected metric CRS."""
    if spec is None or (isinstance(spec, str) and spec.lower() == "auto"):
        return utm_crs_for(lon, lat)
    try:
        crs = CRS.from_user_input(spec)
    except CRSError as exc:
        raise ConfigError(f"{key} = {spec!r} is not a CRS pyproj knows ({exc}); "
                          "use 'auto' or an EPSG code such as 'EPSG:32750'") from None
    if not crs.is_projected or crs.axis_info[0].unit_name not in ("metre", "meter"):
        raise ConfigError(f"{key} = {spec!r} is not a projected CRS in metres; use 'auto' or e.g. 'EPSG:32750'")
    return crs


class Projector:
    """Forward/inverse between WGS 84 lon/lat (degrees) and one projected CRS; transformers built once."""

    def __init__(self, crs: CRS):
        self.crs = CRS.from_user_input(crs)
        self._fwd = Transformer.from_crs("EPSG:4326", self.crs, always_xy=True)
        self._inv = Transformer.from_crs(self.crs, "EPSG:4326", always_xy=True)

    def forward(self, lon, lat):
        """lon/lat degrees → x, y metres (numpy arrays)."""
        x, y = self._fwd.transform(np.asarray(lon, float), np.asarray(lat, float))
        return np.asarray(x), np.asarray(y)

    def inverse(self, x, y):
        """x, y metres → lon, lat degrees."""
        lon, lat = self._inv.transform(np.asarray(x, float), np.asarray(y, float))
        return np.asarray(lon), np.asarray(lat)

    def grid_convergence_deg(self, lon, lat):
        """Meridian convergence (degrees): true azimuth = grid azimuth + convergence."""
        factors = Proj(self.crs).get_factors(np.asarray(lon, float), np.asarray(lat, float))
        return -np.asarray(factors.meridian_convergence)


def transform_xy(x, y, src_crs, dst_crs) -> tuple[np.ndarray, np.ndarray]:
    """``x``, ``y`` in ``src_crs`` → x, y in ``dst_crs`` (numpy arrays; lon/lat degrees for a geographic CRS).

    Builds one transformer (``always_xy=True``) for the call: transform a whole array at once.
    """
    t = Transformer.from_crs(CRS.from_user_input(src_crs), CRS.from_user_input(dst_crs), always_xy=True)
    xo, yo = t.transform(np.asarray(x, float), np.asarray(y, float))
    return np.asarray(xo), np.asarray(yo)


def grid_scale_factor(crs, x, y) -> tuple[np.ndarray, np.ndarray]:
    """Latitude (degrees) and point scale factor ``k`` of the projected ``crs`` at grid ``x``, ``y`` (metres).

    ``k = √(meridional scale · parallel scale)``, exact for conformal CRSs (UTM, RD). The latitude is on
    the CRS's own ellipsoid (the inverse projection, no datum shift).
    """
    proj = Proj(crs)
    lon, lat = proj(x, y, inverse=True)
    f = proj.get_factors(lon, lat)
    return np.asarray(lat), np.sqrt(np.asarray(f.meridional_scale) * np.asarray(f.parallel_scale))


#: ``LAT LON`` or ``LAT,LON``: decimal degrees, a comma or a space between them (``--at "-0.5 117.2"``)
_LAT_LON = re.compile(r"\s*([-+]?\d+(?:\.\d*)?)\s*[, ]\s*([-+]?\d+(?:\.\d*)?)\s*")


def parse_lat_lon(value, where: str, error: type[Exception] = ConfigError, *,
                  bad_format: str = "{where} = {value!r}: expected 'lat,lon' in degrees, e.g. '-0.98,117.32'",
                  out_of_range: str = "{where} = {value!r}: latitude {lat} / longitude {lon} out of range",
                  ) -> tuple[float, float]:
    """``(lon, lat)`` degrees from a ``(lon, lat)`` pair or a ``"lat,lon"`` string (as people write it).

    A string is two numbers, latitude first, with a comma between them (each anything ``float`` reads,
    spaces around it allowed: ``"-0.98, 117.32"``, ``"1e-3,117"``) or a comma or a space between plain
    decimals (``"-0.98 117.32"``). Latitude must be in [-90, 90] and longitude in [-180, 360].

    Raises ``error`` (the caller's class: ``ConfigError`` for a setting, ``CentrelineError``,
    ``TideError`` …) with the message ``bad_format`` or ``out_of_range``, formatted with ``where``,
    ``value``, ``lat`` and ``lon``. A pair that is not two numbers raises the ``TypeError``/``ValueError``
    of unpacking it.
    """
    if isinstance(value, str):
        m = _LAT_LON.fullmatch(value)
        if m:
            lat, lon = float(m.group(1)), float(m.group(2))
        else:
            try:
                lat, lon = (float(v) for v in value.split(","))
            except ValueError:
                raise error(bad_format.format(where=where, value=value)) from None
    else:
        lon, lat = (float(v) for v in value)
    if not (-90 <= lat <= 90 and -180 <= lon <= 360):
        raise error(out_of_range.format(where=where, value=value, lat=lat, lon=lon))
    return lon, lat
