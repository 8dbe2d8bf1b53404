"""GeoPackage output: several layers into one file, written atomically (temp file + rename)."""

from __future__ import annotations

import pandas as pd
import pyogrio

from .atomic import atomic_path

__all__ = ["write_gpkg"]


def write_gpkg(path, layers: dict[str, pd.DataFrame]) -> None:
    """Write ``{layer name: GeoDataFrame or DataFrame}`` to ``path``; a plain DataFrame becomes an attribute table.

    GeoDataFrames carry their CRS; pyogrio creates the spatial index (GDAL's default for GPKG).
    """
    with atomic_path(path, suffix=".gpkg") as tmp:
        for name, frame in layers.items():
            pyogrio.write_dataframe(frame, tmp, layer=name, driver="GPKG")
