"""CRS choice and coordinate transforms (WGS 84 geographic <-> projected metric CRS)."""

from __future__ import annotations

import numpy as np
from pyproj import CRS, Transformer
from pyproj.exceptions import CRSError

from .errors import ConfigError

__all__ = ["utm_crs_for", "resolve_crs", "Projector"]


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
        from pyproj import Proj

        factors = Proj(self.crs).get_factors(np.asarray(lon, float), np.asarray(lat, float))
        return -np.asarray(factors.meridian_convergence)
