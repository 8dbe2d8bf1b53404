"""Products of a processed survey day in an output folder: GeoPackage, profile CSV/PNG, summary.json."""

from __future__ import annotations

import json
from pathlib import Path

import geopandas as gpd
import numpy as np
import pandas as pd
import shapely

from . import __version__
from .errors import OutputExistsError
from .io.atomic import atomic_write_text
from .io.gpkg import write_gpkg
from .qc import Flag

__all__ = ["PRODUCTS", "check_outputs", "write_products", "sounding_columns"]

PRODUCTS = {"gpkg": "survey.gpkg", "profile_csv": "profile.csv", "profile_png": "profile.png", "summary": "summary.json"}

#: Fields of the `soundings` layer, in order (units in the names; README documents them).
sounding_columns = [
    "ping", "time", "pass", "pass_name", "chainage_m", "offset_m", "depth_raw_m", "depth_surface_m", "tide_m",
    "depth_cd_m", "bed_elevation_m", "cd_height_m", "water_surface_m", "transducer_height_m", "heading_deg",
    "roll_deg", "speed_ms", "squat_m", "heave_m", "qc_flags", "qc_flag_names", "line",
]


def check_outputs(outdir, *, overwrite: bool) -> None:
    """Refuse to replace existing products unless ``overwrite``."""
    outdir = Path(outdir)
    existing = [name for name in PRODUCTS.values() if (outdir / name).exists()]
    if existing and not overwrite:
        raise OutputExistsError(f"{outdir}: already holds {', '.join(existing)}; pass --overwrite to replace them "
                                "or choose another -o folder")


def _utc(t) -> pd.Series:
    return pd.Series(pd.to_datetime(np.asarray(t, "datetime64[ns]")).tz_localize("UTC"))


def _layers(result) -> dict[str, pd.DataFrame]:
    crs = result.crs
    s = result.soundings
    positioned = s.positioned.to_numpy()
    cols = {c: s[c].to_numpy() for c in sounding_columns}
    cols["time"] = _utc(s.time).to_numpy()
    frame = pd.DataFrame(cols)
    soundings = gpd.GeoDataFrame(frame[positioned].reset_index(drop=True),
                                 geometry=shapely.points(s.x.to_numpy()[positioned], s.y.to_numpy()[positioned]), crs=crs)
    rejected = frame.loc[~positioned, ["ping", "time", "line", "depth_raw_m", "qc_flags", "qc_flag_names"]].reset_index(drop=True)
    rejected["reason"] = "no GNSS position within gnss.max_gap_s of the ping"

    e = result.epochs
    tracks = []
    for p, grp in e[e["pass"] > 0].groupby("pass"):
        xy = grp[["x", "y"]].to_numpy()
        xy = xy[np.isfinite(xy).all(axis=1)]
        if len(xy) < 2:
            continue
        names = s.loc[s["pass"] == p, "pass_name"]
        tracks.append({"pass": int(p), "pass_name": names.iloc[0] if len(names) else str(p),
                       "start": _utc(grp.time.iloc[[0]]).iloc[0], "end": _utc(grp.time.iloc[[-1]]).iloc[0],
                       "epochs": int(len(grp)), "geometry": shapely.linestrings(xy)})
    track = gpd.GeoDataFrame(tracks, geometry="geometry", crs=crs) if tracks else gpd.GeoDataFrame(
        {"pass": [], "geometry": []}, geometry="geometry", crs=crs)

    cl = result.centreline
    centreline = gpd.GeoDataFrame({"name": [getattr(cl, "name", "centreline")], "length_m": [float(cl.length)],
                                   "source": [result.centreline_source]}, geometry=[cl.to_shapely()], crs=crs)
    st = cl.stations(1000.0)
    stations = gpd.GeoDataFrame({"label": st["label"], "chainage_m": st["chainage_m"]},
                                geometry=shapely.points(st["x"], st["y"]), crs=crs)
    layers = {"soundings": soundings, "track": track, "centreline": centreline, "stations": stations}
    if result.gauges:
        layers["gauges"] = gpd.GeoDataFrame(
            {"name": [g.name for g in result.gauges], "chainage_m": [g.chainage_m for g in result.gauges],
             "offset_m": [g.extra.get("offset_m", np.nan) for g in result.gauges],
             "datum": [g.datum for g in result.gauges], "events": [len(g.times) for g in result.gauges],
             "table": [Path(g.source).name for g in result.gauges]},
            geometry=gpd.points_from_xy([g.longitude_deg for g in result.gauges],
                                        [g.latitude_deg for g in result.gauges]), crs="EPSG:4326").to_crs(crs)
    layers["rejected"] = rejected
    return layers


def write_products(result, outdir, *, products=None) -> dict[str, Path]:
    """Write the chosen products (all by default) into ``outdir``; returns their paths."""
    from .plots import plot_profile

    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    chosen = set(products or PRODUCTS)
    paths = {}
    if "gpkg" in chosen:
        paths["gpkg"] = outdir / PRODUCTS["gpkg"]
        write_gpkg(paths["gpkg"], _layers(result))
    if "profile_csv" in chosen:
        paths["profile_csv"] = outdir / PRODUCTS["profile_csv"]
        prof = result.profile.rename(columns={"group": "pass"})
        atomic_write_text(paths["profile_csv"], prof.to_csv(index=False, float_format="%.3f"))
    if "profile_png" in chosen:
        paths["profile_png"] = outdir / PRODUCTS["profile_png"]
        plot_profile(result.profile, result.gauges, paths["profile_png"], cd_profile=result.cd_profile,
                     title=f"{result.summary.get('survey', '')}: depth below chart datum")
    if "summary" in chosen:
        paths["summary"] = outdir / PRODUCTS["summary"]
        summary = {"riverdepth_version": __version__, **result.summary,
                   "flag_meanings": {f.name: int(f) for f in Flag}, "products": {k: str(v) for k, v in paths.items()}}
        atomic_write_text(paths["summary"], json.dumps(summary, indent=2, default=str) + "\n")
    return paths
