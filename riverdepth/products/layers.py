"""The layers of survey.gpkg: soundings, track, centreline, stations, gauges, landmarks, nearest approach,
rejected pings (the grid's layers come from :mod:`riverdepth.products.surface`)."""

from __future__ import annotations

from pathlib import Path

import geopandas as gpd
import numpy as np
import pandas as pd
import shapely

from ..config import ProductsSettings
from ..geodesy import Projector
from ..io.atomic import atomic_write_text
from ..io.gpkg import as_stored
from ..utc import seconds_since
from .approach import gauge_targets, nearest_approach, read_landmarks
from .styles import load_style, style_names

__all__ = ["sounding_columns", "LAYER_DESCRIPTIONS", "soundings_frame", "soundings_layer", "targets", "approach_table",
           "survey_layers", "layer_styles", "approach_summary", "write_approach_csv", "pass_names", "utc_series",
           "iso_utc"]


#: Fields of the `soundings` layer, in order (units in the names; README documents them).
sounding_columns = [
    "ping", "time", "pass", "pass_name", "chainage_m", "offset_m", "depth_raw_m", "depth_surface_m", "tide_m",
    "tide_uncertainty_m", "depth_cd_m", "bed_elevation_m", "cd_height_m", "water_surface_m", "transducer_height_m",
    "transducer_draft_m", "heading_deg", "roll_deg", "speed_ms", "squat_m", "heave_m", "qc_flags", "qc_flag_names",
    "accepted", "tvu_m", "iho_order", "line", "survey_line", "line_kind",
]


LAYER_DESCRIPTIONS = {
    "soundings": "every positioned ping: depths (m, below CD positive down), heights (m, ellipsoidal), flags, TVU",
    "track": "the boat's track (reference point), one line per pass",
    "lines": "survey lines found in the track (cross-sections, long lines), with the planned line each followed",
    "centreline": "river centreline from the mouth upstream; chainage is measured along it",
    "stations": "km posts along the centreline",
    "cross_sections": "cross-section lines across the gridded bed surface, with depth statistics",
    "gauges": "tide gauges used, with chainage",
    "landmarks": "user landmarks (bridge piers, jetties ...)",
    "nearest_approach": "closest approach of each pass to each gauge and landmark (line landmark → boat)",
    "contours": "depth contours below chart datum of the gridded bed surface",
    "coverage": "surveyed corridor and the band interpolated between passes",
    "rejected": "pings that could not be positioned (attribute table)",
}


def utc_series(t) -> pd.Series:
    """Naive UTC ``datetime64`` → timezone-aware UTC timestamps (what GeoPackage datetime fields want)."""
    return pd.Series(pd.to_datetime(np.asarray(t, "datetime64[ns]")).tz_localize("UTC"))


def iso_utc(t) -> list[str]:
    """ISO 8601 UTC strings to the millisecond ('' for NaT); naive times are UTC."""
    ts = pd.to_datetime(pd.Series(t).reset_index(drop=True), utc=True)
    return ["" if pd.isna(v) else v.strftime("%Y-%m-%dT%H:%M:%S.%f")[:-3] + "Z" for v in ts]


def soundings_frame(soundings: pd.DataFrame) -> pd.DataFrame:
    """The attribute table of every ping, in :data:`sounding_columns` order, as the layers store it."""
    # the columns' own arrays (strings stay Arrow strings, times tz-aware: no object arrays), not copied
    cols = {c: soundings[c].array for c in sounding_columns if c in soundings}
    cols["time"] = utc_series(soundings["time"]).array
    cols["accepted"] = soundings["accepted"].to_numpy(bool).astype(np.int8)
    cols["tvu_m"] = np.round(soundings["tvu_m"].to_numpy(float), 4)
    return pd.DataFrame(cols, copy=False)


def targets(result, settings: ProductsSettings) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """Gauges and landmarks as targets (name, kind, x, y) in the survey CRS, and the landmarks alone."""
    proj = Projector(result.crs)
    parts = [gauge_targets(result.gauges)]
    marks = None
    if settings.landmarks:
        marks = read_landmarks(settings.landmarks)
        parts.append(marks)
    tg = pd.concat(parts, ignore_index=True)
    if len(tg):
        tg["x"], tg["y"] = proj.forward(tg.longitude_deg.to_numpy(), tg.latitude_deg.to_numpy())
    else:
        tg["x"], tg["y"] = np.zeros(0), np.zeros(0)
    if marks is not None:
        marks = tg[tg.kind != "tide gauge"].reset_index(drop=True)
    return tg, marks


def pass_names(result) -> dict[int, str]:
    """Pass number → its name in summary.json (``"1 downstream"``)."""
    return {int(str(key).split()[0]): str(key) for key in (result.summary or {}).get("passes", {})}


def approach_table(result, targets: pd.DataFrame) -> pd.DataFrame:
    """Closest approach of each pass to each target."""
    return nearest_approach(targets, result.epochs, max_gap_s=result.config.gnss.max_gap_s,
                            centreline=result.centreline, pass_names=pass_names(result))


def soundings_layer(result, soundings: pd.DataFrame) -> gpd.GeoDataFrame:
    """The `soundings` layer: the positioned pings of :func:`soundings_frame` ``soundings``, points at the
    transducer (also written as soundings.parquet)."""
    s = result.soundings
    positioned = s["positioned"].to_numpy()
    # times as the layers store them (as_stored), once for survey.gpkg and soundings.parquet
    return gpd.GeoDataFrame(as_stored(soundings[positioned].reset_index(drop=True)),
                            geometry=shapely.points(s.x.to_numpy()[positioned], s.y.to_numpy()[positioned]),
                            crs=result.crs)


def survey_layers(result, soundings: pd.DataFrame, *, stations_every: float, landmarks, approach, grid_layers,
                  snd: gpd.GeoDataFrame | None = None) -> dict:
    """Every layer of survey.gpkg, by name (see :data:`LAYER_DESCRIPTIONS`); ``snd``: the soundings layer when
    already made (:func:`soundings_layer`)."""
    crs = result.crs
    positioned = result.soundings["positioned"].to_numpy()
    snd = soundings_layer(result, soundings) if snd is None else snd
    rej_cols = [c for c in ("ping", "time", "line", "depth_raw_m", "qc_flags", "qc_flag_names") if c in soundings]
    rejected = soundings.loc[~positioned, rej_cols].reset_index(drop=True)
    rejected["reason"] = "no GNSS position within gnss.max_gap_s of the ping"

    e = result.epochs
    names = pass_names(result)
    tracks = []
    gap_s = result.config.gnss.max_gap_s
    for p, grp in e[e["pass"] > 0].groupby("pass"):
        grp = grp[np.isfinite(grp.x) & np.isfinite(grp.y)]
        if len(grp) < 2:
            continue
        t = grp.time.to_numpy("datetime64[ns]")
        sec = seconds_since(t, t[0])
        pieces = np.split(np.arange(len(grp)), np.flatnonzero(np.diff(sec) > max(gap_s, 10.0)) + 1)
        lines = [shapely.linestrings(grp[["x", "y"]].to_numpy()[i]) for i in pieces if i.size >= 2]
        length = float(sum(ln.length for ln in lines))
        tracks.append({"pass": int(p), "pass_name": names.get(int(p), str(p)),
                       "start": utc_series(t[[0]]).iloc[0], "end": utc_series(t[[-1]]).iloc[0], "epochs": int(len(grp)),
                       "length_m": round(length, 1), "gaps": len(lines) - 1,
                       "geometry": shapely.multilinestrings(lines) if len(lines) > 1 else lines[0]})
    track = gpd.GeoDataFrame(tracks, geometry="geometry", crs=crs) if tracks else gpd.GeoDataFrame(
        {"pass": []}, geometry=gpd.GeoSeries([], crs=crs), crs=crs)
    cl = result.centreline
    layers = {"soundings": snd, "track": track}
    if cl is not None:  # an area survey has no centreline and no km posts
        layers["centreline"] = gpd.GeoDataFrame(
            {"name": [getattr(cl, "name", "centreline")], "length_m": [round(float(cl.length), 1)],
             "source": [result.centreline_source]}, geometry=[cl.to_shapely()], crs=crs)
        st = cl.stations(stations_every)
        layers["stations"] = gpd.GeoDataFrame({"label": st["label"], "chainage_m": st["chainage_m"]},
                                              geometry=shapely.points(st["x"], st["y"]), crs=crs)
    if result.lines is not None and len(result.lines):
        tab = result.lines.copy()
        for c in ("start_time", "end_time"):
            if c in tab:
                tab[c] = utc_series(tab[c]).to_numpy()
        layers["lines"] = gpd.GeoDataFrame(tab, geometry="geometry", crs=crs)
    layers.update({k: v for k, v in grid_layers.items() if k == "cross_sections"})
    if result.gauges:
        layers["gauges"] = gpd.GeoDataFrame(
            {"name": [g.name for g in result.gauges], "chainage_m": [round(g.chainage_m, 1) for g in result.gauges],
             "offset_m": [g.extra.get("offset_m", np.nan) for g in result.gauges],
             "datum": [g.datum for g in result.gauges], "events": [len(g.times) for g in result.gauges],
             "table": [Path(g.source).name for g in result.gauges]},
            geometry=gpd.points_from_xy([g.longitude_deg for g in result.gauges],
                                        [g.latitude_deg for g in result.gauges]), crs="EPSG:4326").to_crs(crs)
    if landmarks is not None and len(landmarks):
        ls, ln = ((np.full(len(landmarks), np.nan),) * 2 if cl is None
                  else cl.locate(landmarks.x.to_numpy(), landmarks.y.to_numpy(), extend=True)[:2])
        layers["landmarks"] = gpd.GeoDataFrame(
            {"name": landmarks.name, "kind": landmarks.kind, "chainage_m": np.round(ls, 1), "offset_m": np.round(ln, 1)},
            geometry=shapely.points(landmarks.x, landmarks.y), crs=crs)
    if approach is not None and len(approach):
        a = approach.copy()
        a["time_utc"] = utc_series(a["time_utc"]).to_numpy()
        geom = shapely.linestrings(np.stack([a[["target_x", "target_y"]].to_numpy(),
                                             a[["boat_x", "boat_y"]].to_numpy()], axis=1))
        layers["nearest_approach"] = gpd.GeoDataFrame(a.drop(columns=["boat_x", "boat_y", "target_x", "target_y"]),
                                                      geometry=geom, crs=crs)
    layers.update({k: v for k, v in grid_layers.items() if k != "cross_sections"})
    layers["rejected"] = rejected
    return layers


def layer_styles(layers) -> dict[str, str]:
    """The QGIS default style of each layer that has one."""
    have = set(style_names())
    return {name: load_style(name) for name in layers if name in have}


def approach_summary(approach: pd.DataFrame) -> list[dict]:
    """The nearest-approach table as summary.json records."""
    keep = ["target", "kind", "pass_name", "time_utc", "distance_m", "at_pass_end", "side", "boat_chainage_m",
            "target_chainage_m"]
    a = approach[keep].copy()
    a["time_utc"] = iso_utc(a["time_utc"])
    return a.to_dict(orient="records")


def write_approach_csv(approach: pd.DataFrame, path: Path) -> None:
    a = approach.copy()
    a["time_utc"] = iso_utc(a["time_utc"])
    atomic_write_text(path, a.to_csv(index=False, float_format="%.3f"))
