"""GeoTIFF output (rasterio), written atomically: tiled, compressed, with overviews and statistics so that a
GIS opens it quickly, band names and units, nodata set, and an optional QGIS style file beside it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import rasterio
from rasterio.enums import Resampling

from .atomic import atomic_path, atomic_write_text

__all__ = ["write_geotiff", "read_geotiff", "NODATA"]

#: nodata of the float32 bands (depths can be negative: drying heights)
NODATA = -9999.0


def write_geotiff(path, bands: dict[str, np.ndarray], *, transform, crs, descriptions: dict[str, str] | None = None,
                  units: dict[str, str] | None = None, tags: dict[str, str] | None = None, qml: str | None = None,
                  overviews: bool = True, blocksize: int = 256) -> None:
    """Write ``{name: 2-D array}`` (NaN = no data) as one float32 GeoTIFF at ``path``.

    Bands keep the order of ``bands``; each gets its name as description (or ``descriptions[name]``), its
    unit, and min/max/mean/std statistics. Tiles of ``blocksize`` px, DEFLATE with the floating-point
    predictor, internal overviews (averaged) down to about one tile; tiles without data are left out (sparse).
    ``qml``: QGIS style text written next to the raster as ``<stem>.qml``, which QGIS loads as the layer's
    default style.
    """
    names = list(bands)
    arrays = [np.asarray(bands[k], dtype=np.float32) for k in names]
    shape = arrays[0].shape
    for k, a in zip(names, arrays):
        if a.shape != shape:
            raise ValueError(f"band {k!r} has shape {a.shape}; all bands must be {shape}")
    rows, cols = shape
    profile = {"driver": "GTiff", "width": cols, "height": rows, "count": len(names), "dtype": "float32",
               "crs": crs, "transform": transform, "nodata": NODATA, "compress": "deflate", "predictor": 3,
               "zlevel": 4, "interleave": "band", "BIGTIFF": "IF_SAFER", "num_threads": "all_cpus",
               # tiles all nodata are not written (read back as nodata): a bed surface's bounding box is mostly
               # empty, and its write about halves
               "SPARSE_OK": True}
    profile.update(tiled=True, blockxsize=blocksize, blockysize=blocksize)  # tiles may overhang a small raster
    with atomic_path(path, suffix=".tif") as tmp:
        with rasterio.open(tmp, "w", **profile) as dst:
            for i, (name, a) in enumerate(zip(names, arrays), start=1):
                out = np.where(np.isfinite(a), a, NODATA).astype(np.float32)
                dst.write(out, i)
                dst.set_band_description(i, (descriptions or {}).get(name, name))
                if units and name in units:
                    dst.set_band_unit(i, units[name])
                valid = a[np.isfinite(a)]
                if valid.size:
                    dst.update_tags(i, STATISTICS_MINIMUM=f"{valid.min():.6g}", STATISTICS_MAXIMUM=f"{valid.max():.6g}",
                                    STATISTICS_MEAN=f"{valid.mean():.6g}", STATISTICS_STDDEV=f"{valid.std():.6g}",
                                    STATISTICS_VALID_PERCENT=f"{100.0 * valid.size / a.size:.4g}")
                dst.update_tags(i, NAME=name)
            if tags:
                dst.update_tags(**{k: str(v) for k, v in tags.items()})
            if overviews:
                factors, f = [], 2
                while max(rows, cols) / f >= blocksize / 2 and f <= 256:
                    factors.append(f)
                    f *= 2
                if factors:
                    dst.build_overviews(factors, Resampling.average)
                    dst.update_tags(ns="rio_overview", resampling="average")
    if qml is not None:
        atomic_write_text(Path(path).with_suffix(".qml"), qml)


def read_geotiff(path) -> tuple[dict[str, np.ndarray], object, object]:
    """``(bands, transform, crs)`` of a GeoTIFF written by :func:`write_geotiff`: each band by its ``NAME``
    tag (else its description), nodata as NaN."""
    with rasterio.open(path) as src:
        bands = {}
        for i in range(1, src.count + 1):
            name = src.tags(i).get("NAME") or src.descriptions[i - 1] or f"band{i}"
            a = src.read(i).astype(float)
            if src.nodata is not None:
                a[a == src.nodata] = np.nan
            bands[name] = a
        return bands, src.transform, src.crs
