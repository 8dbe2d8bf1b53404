"""Products of a processed survey day in an output folder.

=================  ===================================================================================
``survey.gpkg``    layers soundings, track, centreline, stations, cross_sections, gauges, landmarks,
                   nearest_approach, contours, coverage, rejected; QGIS default styles (layer_styles),
                   layer descriptions, provenance metadata
``bed_surface.tif`` gridded depth below CD, bed elevation, uncertainty, distance, count, coverage
                   (+ ``bed_surface.qml``, its QGIS style)
``nearest_approach.csv``  closest approach of each pass to each gauge and landmark
``profile.csv/png`` depth below CD per pass and chainage bin
``figures/``       track chart, speed and heading, velocity vectors, water level, gauge tides, CD height,
                   cross-sections, bed map, bed strip (PNG)
``report.html``    the survey report, self-contained
``summary.json``   counts, passes, agreement, grid, IHO orders, provenance, timings
=================  ===================================================================================

``write_products`` writes them from a :class:`riverdepth.pipeline.SurveyResult`; ``regrid`` and
``rereport`` redo the bed surface or the report from an existing output folder (survey.gpkg +
summary.json), for ``riverdepth grid`` and ``riverdepth report``.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import logging
import platform
import time
from dataclasses import replace
from pathlib import Path

import geopandas as gpd
import numpy as np
import pandas as pd
import shapely

from .. import __version__
from ..errors import InputFileError, OutputExistsError
from ..io.atomic import atomic_write_text
from ..io.gpkg import replace_layers, write_gpkg
from ..soundings.qc import REJECTING, Flag
from ..utc import seconds_since

__all__ = ["PRODUCTS", "FIGURES", "check_outputs", "write_products", "sounding_columns", "regrid", "rereport",
           "grid_params", "LAYER_DESCRIPTIONS"]

log = logging.getLogger(__name__)

PRODUCTS = {"gpkg": "survey.gpkg", "grid": "bed_surface.tif", "approach": "nearest_approach.csv",
            "profile_csv": "profile.csv", "profile_png": "profile.png", "figures": "figures",
            "report": "report.html", "summary": "summary.json"}

#: figure key → file name in figures/ (plus profile.png at the top level)
FIGURES = {"track_chart": "track_chart.png", "speed_heading": "speed_heading.png",
           "velocity_vectors": "velocity_vectors.png", "water_level": "water_level.png",
           "gauge_tides": "gauge_tides.png", "cd_height": "cd_height.png", "cross_sections": "cross_sections.png",
           "bed_map": "bed_map.png", "bed_strip": "bed_strip.png"}

#: Fields of the `soundings` layer, in order (units in the names; README documents them).
sounding_columns = [
    "ping", "time", "pass", "pass_name", "chainage_m", "offset_m", "depth_raw_m", "depth_surface_m", "tide_m",
    "tide_uncertainty_m", "depth_cd_m", "bed_elevation_m", "cd_height_m", "water_surface_m", "transducer_height_m",
    "transducer_draft_m", "heading_deg", "roll_deg", "speed_ms", "squat_m", "heave_m", "qc_flags", "qc_flag_names",
    "accepted", "tvu_m", "iho_order", "line",
]

LAYER_DESCRIPTIONS = {
    "soundings": "every positioned ping: depths (m, below CD positive down), heights (m, ellipsoidal), flags, TVU",
    "track": "the boat's track (reference point), one line per pass",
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


def check_outputs(outdir, *, overwrite: bool) -> None:
    """Refuse to replace existing products unless ``overwrite``."""
    outdir = Path(outdir)
    existing = [name for name in PRODUCTS.values() if (outdir / name).exists()]
    if existing and not overwrite:
        raise OutputExistsError(f"{outdir}: already holds {', '.join(existing)}; pass --overwrite to replace them "
                                "or choose another -o folder")


def _utc(t) -> pd.Series:
    return pd.Series(pd.to_datetime(np.asarray(t, "datetime64[ns]")).tz_localize("UTC"))


def _iso(t) -> list[str]:
    """ISO 8601 UTC strings to the millisecond ('' for NaT); naive times are UTC."""
    ts = pd.to_datetime(pd.Series(t).reset_index(drop=True), utc=True)
    return ["" if pd.isna(v) else v.strftime("%Y-%m-%dT%H:%M:%S.%f")[:-3] + "Z" for v in ts]


def _settings(cfg) -> dict:
    """The [products] settings of the survey config (defaults when the section is absent)."""
    try:
        return dict(cfg["products"])
    except (KeyError, TypeError):
        return {}


def grid_params(settings: dict):
    """:class:`riverdepth.products.grid.GridParams` from [products] settings (missing keys keep their defaults)."""
    from .grid import GridParams

    p = GridParams()
    mapping = {"cell_m": "cell_m", "anisotropy": "anisotropy", "corridor_across_m": "corridor_across_m",
               "corridor_along_m": "corridor_along_m", "grid_extent": "extent",
               "contour_interval_m": "contour_interval_m"}
    changes = {field: settings[key] for key, field in mapping.items() if settings.get(key) is not None}
    return replace(p, **changes) if changes else p


# ------------------------------------------------------------------------------------------- uncertainty


def _tide_sigma_fallback(summary: dict) -> tuple[float | None, str]:
    from ..soundings.tvu import tide_sigma_from_pass_agreement

    ag = (summary or {}).get("cd_height_pass_agreement") or {}
    sigma = tide_sigma_from_pass_agreement(ag.get("per_5km"))
    if sigma is None:
        return None, "not estimated (no tide uncertainty from the tide stage and only one pass)"
    return sigma, f"{sigma:.3f} m (1σ) from the CD-height pass-to-pass disagreement (RMS / √2)"


def sounding_tvu(result) -> tuple[np.ndarray, dict]:
    """Estimated TVU (95 %) of every sounding and a description of its components.

    Uses the soundings' ``tvu_m`` when the pipeline provides it; otherwise :func:`riverdepth.soundings.tvu.estimate_tvu`
    from the sounder (0.03 m + 0.1 % of depth), the GNSS ``sdu`` of the .pos files and the tide uncertainty
    (``tide_uncertainty_m``, else the pass-agreement estimate).
    """
    from ..soundings.tvu import estimate_tvu, gnss_sigma_at

    s = result.soundings
    depth = s["depth_cd_m"].to_numpy(float)
    if "tvu_m" in s and np.isfinite(s["tvu_m"].to_numpy(float)).any():
        return s["tvu_m"].to_numpy(float), result.summary.get("tvu_components", {"source": "tvu_m of the pipeline"})
    info = {"source": "riverdepth.soundings.tvu.estimate_tvu", "sounder": "0.03 m ⊕ 0.1 % of depth (1σ)",
            "k": 1.96}
    gnss = None
    try:
        gnss = gnss_sigma_at(result.config, s["time"].to_numpy())
    except Exception as exc:  # a missing .pos only loses a component; say so
        log.warning("TVU: GNSS height uncertainty not available (%s)", exc)
    if gnss is not None:
        info["gnss"] = f"sdu of the .pos solutions, median {np.nanmedian(gnss):.3f} m (1σ)"
    else:
        info["gnss"] = "not available (no .pos file): left out"
    tide = s["tide_uncertainty_m"].to_numpy(float).copy() if "tide_uncertainty_m" in s else np.full(len(s), np.nan)
    fallback, note = _tide_sigma_fallback(result.summary)
    if np.isfinite(tide).any():
        info["tide"] = f"tide_uncertainty_m of the tide stage, median {np.nanmedian(tide):.3f} m (1σ)"
        if fallback is not None:
            tide[~np.isfinite(tide)] = fallback
    elif fallback is not None:
        tide[:] = fallback
        info["tide"] = note
    else:
        tide = None
        info["tide"] = note + ": left out"
    return estimate_tvu(depth, gnss_sigma_m=gnss, tide_sigma_m=tide), info


# ------------------------------------------------------------------------------------------- layers


def _soundings_frame(result, tvu) -> pd.DataFrame:
    from ..soundings.tvu import best_order

    s = result.soundings
    flags = s["qc_flags"].to_numpy().astype(np.int64)
    accepted = s["accepted"].to_numpy(bool) if "accepted" in s else (flags & int(REJECTING)) == 0
    extra = {"accepted": accepted.astype(np.int8), "tvu_m": np.round(tvu, 4),
             "iho_order": best_order(tvu, s["depth_cd_m"].to_numpy(float))}
    cols = {}
    for c in sounding_columns:
        if c in extra:
            cols[c] = extra[c]
        elif c in s:
            cols[c] = s[c].to_numpy()
    cols["time"] = _utc(s["time"]).to_numpy()
    extra_accepted = cols["accepted"].astype(bool) & s["positioned"].to_numpy()
    cols["accepted"] = extra_accepted.astype(np.int8)
    return pd.DataFrame(cols)


def _targets(result, settings) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """Gauges and landmarks as targets (name, kind, x, y) in the survey CRS, and the landmarks alone."""
    from .approach import gauge_targets, read_landmarks
    from ..geodesy import Projector

    proj = Projector(result.crs)
    parts = [gauge_targets(result.gauges)]
    marks = None
    if settings.get("landmarks"):
        marks = read_landmarks(settings["landmarks"])
        parts.append(marks)
    tg = pd.concat(parts, ignore_index=True)
    if len(tg):
        tg["x"], tg["y"] = proj.forward(tg.longitude_deg.to_numpy(), tg.latitude_deg.to_numpy())
    else:
        tg["x"], tg["y"] = np.zeros(0), np.zeros(0)
    if marks is not None:
        marks = tg[tg.kind != "tide gauge"].reset_index(drop=True)
    return tg, marks


def _pass_names(result) -> dict[int, str]:
    names = {}
    for key in (result.summary or {}).get("passes", {}):
        try:
            names[int(str(key).split()[0])] = str(key)
        except ValueError:
            pass
    return names


def _approach(result, targets) -> pd.DataFrame:
    from .approach import nearest_approach

    return nearest_approach(targets, result.epochs, max_gap_s=result.config["gnss"]["max_gap_s"],
                            centreline=result.centreline, pass_names=_pass_names(result))


def _layers(result, soundings: pd.DataFrame, *, stations_every: float, landmarks, approach, grid_layers) -> dict:
    crs = result.crs
    s = result.soundings
    positioned = s["positioned"].to_numpy()
    snd = gpd.GeoDataFrame(soundings[positioned].reset_index(drop=True),
                           geometry=shapely.points(s.x.to_numpy()[positioned], s.y.to_numpy()[positioned]), crs=crs)
    rej_cols = [c for c in ("ping", "time", "line", "depth_raw_m", "qc_flags", "qc_flag_names") if c in soundings]
    rejected = soundings.loc[~positioned, rej_cols].reset_index(drop=True)
    rejected["reason"] = "no GNSS position within gnss.max_gap_s of the ping"

    e = result.epochs
    names = _pass_names(result)
    tracks = []
    gap_s = result.config["gnss"]["max_gap_s"]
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
                       "start": _utc(t[[0]]).iloc[0], "end": _utc(t[[-1]]).iloc[0], "epochs": int(len(grp)),
                       "length_m": round(length, 1), "gaps": len(lines) - 1,
                       "geometry": shapely.multilinestrings(lines) if len(lines) > 1 else lines[0]})
    track = gpd.GeoDataFrame(tracks, geometry="geometry", crs=crs) if tracks else gpd.GeoDataFrame(
        {"pass": []}, geometry=gpd.GeoSeries([], crs=crs), crs=crs)
    cl = result.centreline
    centreline = gpd.GeoDataFrame({"name": [getattr(cl, "name", "centreline")], "length_m": [round(float(cl.length), 1)],
                                   "source": [result.centreline_source]}, geometry=[cl.to_shapely()], crs=crs)
    st = cl.stations(stations_every)
    stations = gpd.GeoDataFrame({"label": st["label"], "chainage_m": st["chainage_m"]},
                                geometry=shapely.points(st["x"], st["y"]), crs=crs)
    layers = {"soundings": snd, "track": track, "centreline": centreline, "stations": stations}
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
        ls, ln, _ = cl.locate(landmarks.x.to_numpy(), landmarks.y.to_numpy(), extend=True)
        layers["landmarks"] = gpd.GeoDataFrame(
            {"name": landmarks.name, "kind": landmarks.kind, "chainage_m": np.round(ls, 1), "offset_m": np.round(ln, 1)},
            geometry=shapely.points(landmarks.x, landmarks.y), crs=crs)
    if approach is not None and len(approach):
        a = approach.copy()
        a["time_utc"] = _utc(a["time_utc"]).to_numpy()
        geom = shapely.linestrings(np.stack([a[["target_x", "target_y"]].to_numpy(),
                                             a[["boat_x", "boat_y"]].to_numpy()], axis=1))
        layers["nearest_approach"] = gpd.GeoDataFrame(a.drop(columns=["boat_x", "boat_y", "target_x", "target_y"]),
                                                      geometry=geom, crs=crs)
    layers.update({k: v for k, v in grid_layers.items() if k != "cross_sections"})
    layers["rejected"] = rejected
    return layers


def _styles(layers) -> dict[str, str]:
    from .styles import load_style, style_names

    have = set(style_names())
    return {name: load_style(name) for name in layers if name in have}


# ------------------------------------------------------------------------------------------- provenance


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def input_hashes(cfg) -> dict[str, str]:
    """SHA-256 of every input file named in the config (the files of a directory such as the tide tables)."""
    out = {}
    for section, keys in cfg.sections.items():
        if section == "truth":
            continue
        for key, value in keys.items():
            if not isinstance(value, Path) or not value.exists():
                continue
            files = sorted(p for p in value.rglob("*") if p.is_file()) if value.is_dir() else [value]
            for f in files:
                label = f"{section}.{key}" + (f"/{f.relative_to(value)}" if value.is_dir() else "")
                out[label] = _sha256(f)
    if cfg.path and Path(cfg.path).exists():
        out["survey.toml"] = _sha256(Path(cfg.path))
    return out


def _provenance(result) -> dict:
    import pyogrio
    import rasterio

    cfg = result.config
    return {  # nothing that changes from run to run: the same inputs give the same summary.json
        "riverdepth_version": __version__,
        "config_file": str(cfg.path),
        "config": cfg.as_dict(),
        "input_sha256": input_hashes(cfg),
        "crs": result.crs.to_string(),
        "software": {"python": platform.python_version(), "numpy": np.__version__, "pandas": pd.__version__,
                     "gdal": pyogrio.__gdal_version_string__, "rasterio": rasterio.__version__},
    }


def _style_time(summary: dict) -> str:
    """A deterministic update_time for layer_styles: the end of the survey (UTC)."""
    end = str((summary.get("time_span") or {}).get("end") or "")
    return (end[:19] + "Z") if len(end) >= 19 else "1970-01-01T00:00:00Z"


def _gpkg_metadata(prov: dict, summary: dict) -> dict:
    """The provenance document stored in survey.gpkg (GeoPackage metadata extension, JSON)."""
    span = summary.get("time_span", {})
    return {"title": str(summary.get("survey", "survey")), **prov,
            "time_span_utc": [span.get("start"), span.get("end")]}


# ------------------------------------------------------------------------------------------- grid


def _grid(soundings, centreline, crs, settings, tide_sigma, summary_out: dict):
    """The bed surface and its vector layers; (None, {}) with the reason in ``summary_out`` when impossible."""
    from .grid import contour_lines, coverage_polygons, cross_section_lines, default_sections, grid_soundings

    params = grid_params(settings)
    polygon = _river_polygon(settings.get("river_polygon"), crs) if settings.get("river_polygon") else None
    try:
        grid = grid_soundings(soundings, centreline, crs, params, river_polygon=polygon, tide_sigma_m=tide_sigma)
    except ValueError as exc:
        log.warning("bed surface not gridded: %s", exc)
        summary_out["grid"] = {"error": str(exc)}
        return None, {}, pd.DataFrame()
    chainages = settings.get("cross_sections_m") or default_sections(grid)
    sections, profiles = cross_section_lines(grid, centreline, chainages)
    layers = {"cross_sections": sections, "contours": contour_lines(grid), "coverage": coverage_polygons(grid)}
    summary_out["grid"] = {**{k: v for k, v in grid.summary().items() if k != "seconds"},
                           "cross_sections_m": [float(c) for c in chainages], "tide_sigma_fallback_m": tide_sigma}
    summary_out.setdefault("timings_s", {})["products: kriging"] = grid.stats.get("seconds")
    return grid, layers, profiles


def _river_polygon(path, crs):
    import pyogrio

    try:
        frame = pyogrio.read_dataframe(path)
    except Exception as exc:
        raise InputFileError(f"{path}: cannot read products.river_polygon ({exc}); expected a GeoPackage, GeoJSON "
                             "or Shapefile of polygons") from None
    frame = frame[frame.geometry.geom_type.isin(["Polygon", "MultiPolygon"])]
    if frame.empty:
        raise InputFileError(f"{path}: products.river_polygon holds no polygon")
    if frame.crs is None:
        raise InputFileError(f"{path}: products.river_polygon has no CRS; save it with one")
    return shapely.union_all(frame.to_crs(crs).geometry.to_numpy())


def _write_grid(grid, outdir: Path) -> Path:
    from .grid import BANDS
    from ..io.raster import write_geotiff
    from .styles import load_style

    path = outdir / PRODUCTS["grid"]
    write_geotiff(path, grid.bands, transform=grid.transform, crs=grid.crs,
                  descriptions={k: f"{k}: {v[0]}" for k, v in BANDS.items()}, units={k: v[1] for k, v in BANDS.items()},
                  tags={"RIVERDEPTH_VERSION": __version__, "METHOD": "ordinary kriging in channel coordinates "
                        f"(anisotropy {grid.params.anisotropy:g}), power variogram", "CELL_M": grid.params.cell_m},
                  qml=load_style("bed_surface"))
    return path


# ------------------------------------------------------------------------------------------- figures


def _map_context(centreline, crs) -> tuple[float, str]:
    """Grid convergence (degrees, true north relative to grid north) mid-river and a short CRS name."""
    from ..geodesy import Projector

    proj = Projector(crs)
    lon, lat = proj.inverse(np.nanmedian(centreline.x), np.nanmedian(centreline.y))
    return float(proj.grid_convergence_deg(lon, lat)), str(getattr(proj.crs, "name", "")).replace("WGS 84 / ", "")


def _run_figure(paths: dict, fig_dir: Path, key: str, fn, *args, **kw) -> None:
    """Draw figure ``key`` (``fn(*args, **kw)`` writes fig_dir/FIGURES[key]); a failure costs that figure
    only (warned, with the reason)."""
    t0 = time.perf_counter()
    try:
        fn(*args, **kw)
        paths[key] = fig_dir / FIGURES[key]
    except Exception as exc:
        log.warning("figure %s not drawn: %s: %s", key, type(exc).__name__, exc)
    log.debug("figure %s: %.2f s", key, time.perf_counter() - t0)


def _grid_figures(paths: dict, fig_dir: Path, grid, grid_layers, profiles, soundings, centreline, crs,
                  title: str) -> None:
    from . import plots
    from .grid import sample_sections

    conv, crs_name = _map_context(centreline, crs)
    f = fig_dir
    sections = grid_layers.get("cross_sections")
    near = sample_sections(soundings, sections["chainage_m"].to_numpy() if sections is not None and len(sections)
                           else [])
    _run_figure(paths, f, "cross_sections", plots.plot_cross_sections, profiles, fig_dir / FIGURES["cross_sections"],
                soundings=near, title=f"{title}: cross-sections looking downstream")
    acc = soundings[soundings["accepted"].to_numpy().astype(bool)]
    _run_figure(paths, f, "bed_map", plots.plot_bed_map, grid, fig_dir / FIGURES["bed_map"], soundings=acc,
                contours=grid_layers.get("contours"), sections=sections, centreline=centreline, convergence_deg=conv,
                crs_name=crs_name)
    _run_figure(paths, f, "bed_strip", plots.plot_bed_strip, grid, fig_dir / FIGURES["bed_strip"])


def _figures(result, outdir: Path, *, grid, grid_layers, profiles, approach, targets, stations_every) -> dict:
    from . import plots

    fig_dir = outdir / PRODUCTS["figures"]
    fig_dir.mkdir(parents=True, exist_ok=True)
    paths: dict[str, Path] = {}
    cfg = result.config
    title = (result.summary or {}).get("survey", "")
    cl = result.centreline
    conv, crs_name = _map_context(cl, result.crs)
    st = cl.stations(stations_every)
    st = pd.DataFrame({"x": st["x"], "y": st["y"], "chainage_m": st["chainage_m"]})
    gauges_xy = targets[targets.kind == "tide gauge"] if len(targets) else None
    marks = targets[targets.kind != "tide gauge"] if len(targets) else None
    stop, gap = cfg["qc"]["stop_speed_ms"], cfg["gnss"]["max_gap_s"]
    f = fig_dir
    _run_figure(paths, f, "track_chart", plots.plot_track_chart, result.epochs, f / FIGURES["track_chart"],
                centreline=cl, stations=st, gauges=gauges_xy, landmarks=marks, convergence_deg=conv,
                crs_name=crs_name, title=f"{title}: track chart", stop_speed=stop)
    _run_figure(paths, f, "speed_heading", plots.plot_speed_heading, result.epochs, f / FIGURES["speed_heading"],
                stop_speed=stop, max_gap_s=gap, title=f"{title}: speed over ground and heading")
    _run_figure(paths, f, "velocity_vectors", plots.plot_velocity_vectors, result.epochs, f / FIGURES["velocity_vectors"],
                centreline=cl, gauges=gauges_xy, stop_speed=stop, convergence_deg=conv, crs_name=crs_name,
                title=f"{title}: velocity over ground")
    _run_figure(paths, f, "water_level", plots.plot_water_level, result.soundings, f / FIGURES["water_level"],
                cd_profile=result.cd_profile, max_gap_s=gap, title=f"{title}: GNSS water surface and modelled tide at the boat")
    if result.gauges:
        t = result.soundings["time"].to_numpy("datetime64[ns]")
        _run_figure(paths, f, "gauge_tides", plots.plot_gauge_tides, result.tide,
                    result.tide.gauges if result.tide is not None else result.gauges, f / FIGURES["gauge_tides"],
                    start=np.nanmin(t), end=np.nanmax(t), approach=approach,
                    title=f"{title}: tide at the gauges and the boat's closest approach per pass")
    if result.cd_profile is not None and len(result.cd_profile):
        _run_figure(paths, f, "cd_height", plots.plot_cd_height, result.cd_profile, f / FIGURES["cd_height"],
                    gauges=result.gauges, title=f"{title}: chart datum height per pass")
    if grid is not None:
        _grid_figures(paths, f, grid, grid_layers, profiles, result.soundings, cl, result.crs, title)
    return paths


# ------------------------------------------------------------------------------------------- main


def write_products(result, outdir, *, products=None) -> dict[str, Path]:
    """Write the chosen products (all by default) into ``outdir``; returns their paths.

    ``products``: names of :data:`PRODUCTS` (other names, handled elsewhere, are ignored).
    """
    from .plots import plot_profile

    t_start = time.perf_counter()
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    chosen = set(products or PRODUCTS) & set(PRODUCTS)
    settings = _settings(result.config)
    stations_every = float(settings.get("station_interval_m") or 1000.0)
    # the products' own entries go into the result's summary too (notebooks, the CLI's closing lines)
    summary = {"riverdepth_version": __version__, **(result.summary or {})}
    if result.summary is None:
        result.summary = {}
    result.summary.clear()
    result.summary.update(summary)
    summary = result.summary
    timings = summary.setdefault("timings_s", {})
    paths: dict[str, Path] = {}

    def lap(name, t0):
        timings[f"products: {name}"] = round(time.perf_counter() - t0, 2)

    t0 = time.perf_counter()
    tvu, tvu_info = sounding_tvu(result)
    soundings = _soundings_frame(result, tvu)
    from ..soundings.tvu import order_shares

    acc = soundings["accepted"].to_numpy().astype(bool)
    summary["iho_s44"] = {"tvu": tvu_info, "accepted_soundings": order_shares(tvu[acc], soundings["depth_cd_m"][acc])}
    targets, landmarks = _targets(result, settings)
    approach = _approach(result, targets)
    summary["nearest_approach"] = _approach_summary(approach)
    lap("tvu and nearest approach", t0)

    grid, grid_layers, profiles = None, {}, pd.DataFrame()
    if chosen & {"gpkg", "grid", "figures", "report"}:
        t0 = time.perf_counter()
        tide_sigma, _ = _tide_sigma_fallback(result.summary)
        acc_frame = result.soundings.assign(tide_uncertainty_m=result.soundings.get("tide_uncertainty_m", np.nan))
        grid, grid_layers, profiles = _grid(acc_frame, result.centreline, result.crs, settings, tide_sigma, summary)
        lap("grid and its vectors", t0)
    if "grid" in chosen and grid is not None:
        t0 = time.perf_counter()
        paths["grid"] = _write_grid(grid, outdir)
        lap("write grid", t0)
    prov = _provenance(result)
    summary["provenance"] = prov
    run = {"created_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
           "processing_time_s": summary.get("processing_time_s")}
    if "gpkg" in chosen:
        t0 = time.perf_counter()
        paths["gpkg"] = outdir / PRODUCTS["gpkg"]
        layers = _layers(result, soundings, stations_every=stations_every, landmarks=landmarks, approach=approach,
                         grid_layers=grid_layers)
        write_gpkg(paths["gpkg"], layers, styles=_styles(layers), metadata=_gpkg_metadata({**prov, **run}, summary),
                   descriptions=LAYER_DESCRIPTIONS, style_time=_style_time(summary))
        lap("write gpkg", t0)
    if "approach" in chosen:
        paths["approach"] = outdir / PRODUCTS["approach"]
        _write_approach_csv(approach, paths["approach"])
    if "profile_csv" in chosen:
        paths["profile_csv"] = outdir / PRODUCTS["profile_csv"]
        prof = result.profile.rename(columns={"group": "pass"})
        atomic_write_text(paths["profile_csv"], prof.to_csv(index=False, float_format="%.3f"))
    if "profile_png" in chosen:
        t0 = time.perf_counter()
        paths["profile_png"] = outdir / PRODUCTS["profile_png"]
        plot_profile(result.profile, result.gauges, paths["profile_png"], cd_profile=result.cd_profile,
                     title=f"{result.summary.get('survey', '')}: depth below chart datum")
        lap("profile figure", t0)
    if "figures" in chosen:
        t0 = time.perf_counter()
        figs = _figures(result, outdir, grid=grid, grid_layers=grid_layers, profiles=profiles, approach=approach,
                        targets=targets, stations_every=stations_every)
        paths["figures"] = outdir / PRODUCTS["figures"]
        summary["figures"] = {k: str(v.relative_to(outdir)) for k, v in figs.items()}
        lap("figures", t0)
    timings["products: total"] = round(time.perf_counter() - t_start, 2)
    summary["flag_meanings"] = {f.name: int(f) for f in Flag}
    if "report" in chosen:
        paths["report"] = outdir / PRODUCTS["report"]
    if "summary" in chosen:
        paths["summary"] = outdir / PRODUCTS["summary"]
    summary["products"] = {k: str(v) for k, v in paths.items()}
    if "summary" in chosen:
        atomic_write_text(paths["summary"], json.dumps(summary, indent=2, default=str) + "\n")
    if "report" in chosen:
        from .report import write_report

        write_report(outdir, summary, paths["report"])
    log.info("products in %.1f s: %s", timings["products: total"],
             {k: v for k, v in timings.items() if k.startswith("products")})
    return paths


def _approach_summary(approach: pd.DataFrame) -> list[dict]:
    keep = ["target", "kind", "pass_name", "time_utc", "distance_m", "at_pass_end", "side", "boat_chainage_m",
            "target_chainage_m"]
    a = approach[keep].copy()
    a["time_utc"] = _iso(a["time_utc"])
    return a.to_dict(orient="records")


def _write_approach_csv(approach: pd.DataFrame, path: Path) -> None:
    a = approach.copy()
    a["time_utc"] = _iso(a["time_utc"])
    atomic_write_text(path, a.to_csv(index=False, float_format="%.3f"))


# ------------------------------------------------------------------------------------------- redo from a folder


def _read_back(outdir: Path):
    """Soundings, centreline and summary of an output folder (for riverdepth grid / report)."""
    import pyogrio

    from ..centreline.line import Centreline

    gpkg, summ = outdir / PRODUCTS["gpkg"], outdir / PRODUCTS["summary"]
    for p in (gpkg, summ):
        if not p.exists():
            raise InputFileError(f"{p}: missing; run `riverdepth process SURVEY_TOML -o {outdir}` first")
    summary = json.loads(summ.read_text(encoding="utf-8"))
    snd = pyogrio.read_dataframe(gpkg, layer="soundings")
    snd["x"], snd["y"] = snd.geometry.x.to_numpy(), snd.geometry.y.to_numpy()
    cl_frame = pyogrio.read_dataframe(gpkg, layer="centreline")
    line = cl_frame.geometry.iloc[0]
    xy = np.asarray(line.coords)
    centreline = Centreline(xy[:, 0], xy[:, 1], cl_frame.crs, name=str(cl_frame["name"].iloc[0]))
    return pd.DataFrame(snd.drop(columns="geometry")), centreline, cl_frame.crs, summary


def regrid(outdir, *, overrides: dict | None = None) -> dict:
    """Redo the bed surface of an output folder: bed_surface.tif (+ .qml), the contours, coverage and
    cross_sections layers of survey.gpkg, the grid figures and summary.json's ``grid`` entry.

    ``overrides``: [products] settings to change (e.g. ``{"cell_m": 5}``). Returns the new grid summary.
    Run :func:`rereport` afterwards to refresh report.html.
    """
    from ..errors import InputFormatError

    outdir = Path(outdir)
    soundings, centreline, crs, summary = _read_back(outdir)
    settings = dict((summary.get("provenance", {}).get("config", {}) or {}).get("products") or {})
    settings.update({k: v for k, v in (overrides or {}).items() if v is not None})
    tide_sigma = (summary.get("grid") or {}).get("tide_sigma_fallback_m")
    if tide_sigma is None:
        tide_sigma, _ = _tide_sigma_fallback(summary)
    t0 = time.perf_counter()
    grid, layers, profiles = _grid(soundings, centreline, crs, settings, tide_sigma, summary)
    if grid is None:
        raise InputFormatError(f"{outdir / PRODUCTS['gpkg']}: {summary['grid']['error']}")
    _write_grid(grid, outdir)
    replace_layers(outdir / PRODUCTS["gpkg"], layers, styles=_styles(layers), descriptions=LAYER_DESCRIPTIONS,
                   style_time=_style_time(summary))
    fig_dir = outdir / PRODUCTS["figures"]
    fig_dir.mkdir(parents=True, exist_ok=True)
    figs: dict[str, Path] = {}
    _grid_figures(figs, fig_dir, grid, layers, profiles, soundings, centreline, crs, str(summary.get("survey", "")))
    summary.setdefault("figures", {}).update({k: str(Path(v).relative_to(outdir)) for k, v in figs.items()})
    summary.setdefault("timings_s", {})["products: regrid"] = round(time.perf_counter() - t0, 2)
    if overrides:
        summary["grid"]["overrides"] = {k: v for k, v in overrides.items() if v is not None}
    atomic_write_text(outdir / PRODUCTS["summary"], json.dumps(summary, indent=2, default=str) + "\n")
    return summary["grid"]


def rereport(outdir) -> Path:
    """Redo report.html of an output folder from its summary.json, figures and nearest_approach.csv."""
    from .report import write_report

    outdir = Path(outdir)
    summ = outdir / PRODUCTS["summary"]
    if not summ.exists():
        raise InputFileError(f"{summ}: missing; run `riverdepth process SURVEY_TOML -o {outdir}` first")
    summary = json.loads(summ.read_text(encoding="utf-8"))
    path = outdir / PRODUCTS["report"]
    write_report(outdir, summary, path)
    return path
