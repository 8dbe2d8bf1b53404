"""Products of a processed survey day in an output folder.

=================  ===================================================================================
``survey.gpkg``    layers soundings, track, centreline, stations, cross_sections, gauges, landmarks,
                   nearest_approach, contours, coverage, rejected; QGIS default styles (layer_styles),
                   layer descriptions, provenance metadata
``soundings.parquet`` the soundings layer as GeoParquet (what ``riverdepth grid`` and ``dredge`` read back)
``bed_surface.tif`` gridded depth below CD, bed elevation, uncertainty, distance, count, coverage
                   (+ ``bed_surface.qml``, its QGIS style)
``nearest_approach.csv``  closest approach of each pass to each gauge and landmark
``profile.csv/png`` depth below CD per pass and chainage bin
``figures/``       track chart, speed and heading, velocity vectors, water level, gauge tides, CD height,
                   cross-sections, bed map, bed strip (PNG)
``report.html``    the survey report, self-contained
``summary.json``   counts, passes, agreement, grid, IHO orders, provenance, timings
=================  ===================================================================================

:func:`write_products` writes them from a :class:`riverdepth.pipeline.SurveyResult`;
:mod:`riverdepth.products.redo` redoes the bed surface or the report from an existing output folder.
"""

from __future__ import annotations

import datetime as _dt
import json
import logging
import time
import uuid
from pathlib import Path

import pandas as pd

from .. import __version__
from ..flags import Flag
from ..io.atomic import atomic_write_text
from ..io.geoparquet import write_geoparquet
from ..io.gpkg import write_gpkg
from ..soundings.tvu import order_shares
from .dredge import DREDGE_DIR, dredge_products
from .figures import survey_figures
from .files import GRID_PRODUCTS, PRODUCTS
from .layers import (LAYER_DESCRIPTIONS, approach_summary, approach_table, layer_styles, soundings_frame,
                     soundings_layer, survey_layers, targets, write_approach_csv)
from .plots import plot_profile
from .provenance import gpkg_metadata, provenance, style_time
from .report import write_report
from .surface import bed_surface, tide_sigma_fallback, write_bed_surface

__all__ = ["write_products"]

log = logging.getLogger(__name__)


def write_products(result, outdir, *, products=None, shown=None, run_started: float | None = None) -> dict[str, Path]:
    """Write the chosen products (all by default) into ``outdir``; returns their paths.

    ``products``: names of :data:`riverdepth.products.files.PRODUCTS` (other names, handled elsewhere, are
    ignored). ``shown``: the folder the products will be in when ``outdir`` is a staging folder swapped in
    afterwards (:mod:`riverdepth.products.folder`): summary.json and the returned paths name that one.

    Timings (summary.json ``timings_s``): ``products`` is this call up to writing summary.json and report.html
    (which show it), ``products: NAME`` its parts; ``processing_time_s`` the whole run to the same moment:
    since ``run_started`` (a ``time.perf_counter()`` value; :func:`riverdepth.pipeline.process` passes its
    start), else the summary's ``processing_time_s`` plus this call.
    """
    t_start = time.perf_counter()
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    chosen = set(products or PRODUCTS) & set(PRODUCTS)
    settings = result.config.products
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
    soundings = soundings_frame(result.soundings)
    acc = soundings["accepted"].to_numpy().astype(bool)
    tvu = result.soundings["tvu_m"].to_numpy(float)
    summary["iho_s44"] = {"tvu": summary["tvu_components"],
                          "accepted_soundings": order_shares(tvu[acc], soundings["depth_cd_m"][acc])}
    tg, landmarks = targets(result, settings)
    approach = approach_table(result, tg)
    summary["nearest_approach"] = approach_summary(approach)
    lap("IHO shares and nearest approach", t0)

    grid, grid_layers, profiles = None, {}, pd.DataFrame()
    if chosen & GRID_PRODUCTS:
        t0 = time.perf_counter()
        grid, grid_layers, profiles = bed_surface(result.soundings, result.centreline, result.crs, settings,
                                                  tide_sigma_fallback(summary), summary)
        lap("bed surface", t0)  # kriging, contours, coverage, cross-sections
        if grid is not None:
            timings["products: bed surface: kriging"] = grid.stats.get("seconds")
    if "grid" in chosen and grid is not None:
        t0 = time.perf_counter()
        paths["grid"] = write_bed_surface(grid, outdir)
        lap("write grid", t0)
    dredge = result.config.dredge
    if result.template is not None and grid is not None:
        t0 = time.perf_counter()
        paths["dredge"] = outdir / DREDGE_DIR
        summary["dredge"] = dredge_products(result.template, grid, result.soundings, result.centreline,
                                            paths["dredge"], reach_m=dredge.reach_m,
                                            condition_reach_m=dredge.condition_reach_m,
                                            coverage_min=dredge.coverage_min, title=str(summary.get("survey", "")),
                                            style_time=style_time(summary),
                                            shown=None if shown is None else Path(shown) / DREDGE_DIR)
        lap("dredging", t0)
    prov = provenance(result)
    summary["provenance"] = prov
    run = {"run_id": uuid.uuid4().hex,
           "created_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
           "processing_time_s": summary.get("processing_time_s")}
    summary["run"] = {k: run[k] for k in ("run_id", "created_utc")}  # which run made this set (also in survey.gpkg)
    t0 = time.perf_counter()
    snd = soundings_layer(result, soundings) if chosen & {"gpkg", "parquet"} else None
    lap("soundings table", t0)  # the columns as stored, for the parquet and the GeoPackage
    if "parquet" in chosen:
        t0 = time.perf_counter()
        paths["parquet"] = outdir / PRODUCTS["parquet"]
        write_geoparquet(paths["parquet"], snd)
        lap("write parquet", t0)
    if "gpkg" in chosen:
        t0 = time.perf_counter()
        paths["gpkg"] = outdir / PRODUCTS["gpkg"]
        layers = survey_layers(result, soundings, stations_every=settings.station_interval_m, landmarks=landmarks,
                               approach=approach, grid_layers=grid_layers, snd=snd)
        write_gpkg(paths["gpkg"], layers, styles=layer_styles(layers), metadata=gpkg_metadata({**prov, **run}, summary),
                   descriptions=LAYER_DESCRIPTIONS, style_time=style_time(summary))
        lap("write gpkg", t0)
    if "approach" in chosen:
        paths["approach"] = outdir / PRODUCTS["approach"]
        write_approach_csv(approach, paths["approach"])
    if "profile_csv" in chosen:
        paths["profile_csv"] = outdir / PRODUCTS["profile_csv"]
        # an area survey's profiles run along each survey line, from its start
        prof = result.profile.rename(columns={"group": "survey_line", "chainage_m": "distance_along_m"} if result.area
                                     else {"group": "pass"})
        atomic_write_text(paths["profile_csv"], prof.to_csv(index=False, float_format="%.3f"))
    if "profile_png" in chosen:
        t0 = time.perf_counter()
        paths["profile_png"] = outdir / PRODUCTS["profile_png"]
        if result.area:
            plot_profile(result.profile, [], paths["profile_png"], cd_profile=result.cd_profile, along_lines=True,
                         title=f"{summary.get('survey', '')}: depth below chart datum along each survey line")
        else:
            plot_profile(result.profile, result.gauges, paths["profile_png"], cd_profile=result.cd_profile,
                         title=f"{summary.get('survey', '')}: depth below chart datum")
        lap("profile figure", t0)
    if "figures" in chosen:
        t0 = time.perf_counter()
        figs = survey_figures(result, outdir, grid=grid, grid_layers=grid_layers, profiles=profiles,
                              approach=approach, targets=tg, stations_every=settings.station_interval_m)
        paths["figures"] = outdir / PRODUCTS["figures"]
        summary["figures"] = {k: str(v.relative_to(outdir)) for k, v in figs.items()}
        lap("figures", t0)
    summary["flag_meanings"] = {f.name: int(f) for f in Flag}
    for key in ("report", "summary"):
        if key in chosen:
            paths[key] = outdir / PRODUCTS[key]
    if shown is not None:
        paths = {k: Path(shown) / v.relative_to(outdir) for k, v in paths.items()}
    summary["products"] = {k: str(v) for k, v in paths.items()}
    # the one moment the products stage and the whole run are timed to (the CLI prints the run's time)
    now = time.perf_counter()
    timings["products"] = round(now - t_start, 2)
    if run_started is not None:
        summary["processing_time_s"] = round(now - run_started, 2)
    elif summary.get("processing_time_s") is not None:
        summary["processing_time_s"] = round(summary["processing_time_s"] + now - t_start, 2)
    if "summary" in chosen:
        atomic_write_text(outdir / PRODUCTS["summary"], json.dumps(summary, indent=2, default=str) + "\n")
    if "report" in chosen:
        write_report(outdir, summary, outdir / PRODUCTS["report"])
    log.info("products in %.1f s: %s", timings["products"],
             {k: v for k, v in timings.items() if k.startswith("products")})
    return paths
