"""The figures of a processed survey day (figures/*.png), each drawn by :mod:`riverdepth.products.plots`; a
figure that fails costs only itself (a warning)."""

from __future__ import annotations

import logging
import time
from pathlib import Path

import numpy as np
import pandas as pd

from ..geodesy import Projector
from . import plots
from .files import FIGURES, PRODUCTS
from ..surface.grid import sample_sections

__all__ = ["survey_figures", "grid_figures", "map_context", "run_figure"]

log = logging.getLogger(__name__)


def map_context(centreline, crs, *, x=None, y=None) -> tuple[float, str]:
    """Grid convergence (degrees, true north relative to grid north) mid-river (or, without a centreline, at the
    median of ``x``, ``y``) and a short CRS name."""
    proj = Projector(crs)
    if centreline is not None:
        x, y = centreline.x, centreline.y
    lon, lat = proj.inverse(np.nanmedian(x), np.nanmedian(y))
    return float(proj.grid_convergence_deg(lon, lat)), str(getattr(proj.crs, "name", "")).replace("WGS 84 / ", "")


def run_figure(paths: dict, fig_dir: Path, key: str, fn, *args, **kw) -> None:
    """Draw figure ``key`` (``fn(*args, **kw)`` writes fig_dir/FIGURES[key]); a failure costs that figure
    only (warned, with the reason)."""
    t0 = time.perf_counter()
    try:
        fn(*args, **kw)
        paths[key] = fig_dir / FIGURES[key]
    except Exception as exc:
        log.warning("figure %s not drawn: %s: %s", key, type(exc).__name__, exc)
    log.debug("figure %s: %.2f s", key, time.perf_counter() - t0)


def grid_figures(paths: dict, fig_dir: Path, grid, grid_layers, profiles, soundings, centreline, crs,
                 title: str) -> None:
    """The figures of the bed surface: cross-sections, bed map, bed strip (an area survey, ``centreline=None``:
    the bed map only)."""
    conv, crs_name = map_context(centreline, crs, x=soundings["x"].to_numpy(float), y=soundings["y"].to_numpy(float))
    f = fig_dir
    # only the columns drawn: a row selection of all ~40 columns of a million soundings costs ~0.5 s
    soundings = soundings[[c for c in ("x", "y", "accepted", "depth_cd_m", "chainage_m", "offset_m", "pass")
                           if c in soundings]]
    acc = soundings[soundings["accepted"].to_numpy().astype(bool)]
    if centreline is None:
        run_figure(paths, f, "bed_map", plots.plot_bed_map, grid, fig_dir / FIGURES["bed_map"], soundings=acc,
                   contours=grid_layers.get("contours"), convergence_deg=conv, crs_name=crs_name)
        return
    sections = grid_layers.get("cross_sections")
    near = sample_sections(soundings, sections["chainage_m"].to_numpy() if sections is not None and len(sections)
                           else [])
    run_figure(paths, f, "cross_sections", plots.plot_cross_sections, profiles, fig_dir / FIGURES["cross_sections"],
               soundings=near, title=f"{title}: cross-sections looking downstream")
    run_figure(paths, f, "bed_map", plots.plot_bed_map, grid, fig_dir / FIGURES["bed_map"], soundings=acc,
               contours=grid_layers.get("contours"), sections=sections, centreline=centreline, convergence_deg=conv,
               crs_name=crs_name)
    run_figure(paths, f, "bed_strip", plots.plot_bed_strip, grid, fig_dir / FIGURES["bed_strip"])


def survey_figures(result, outdir: Path, *, grid, grid_layers, profiles, approach, targets, stations_every) -> dict:
    """Every figure of figures/ for a processed day; returns key → path of those drawn."""
    fig_dir = outdir / PRODUCTS["figures"]
    fig_dir.mkdir(parents=True, exist_ok=True)
    paths: dict[str, Path] = {}
    cfg = result.config
    title = (result.summary or {}).get("survey", "")
    cl = result.centreline
    conv, crs_name = map_context(cl, result.crs, x=result.epochs.x.to_numpy(float), y=result.epochs.y.to_numpy(float))
    st = None
    if cl is not None:  # km posts: none in an area survey
        st = cl.stations(stations_every)
        st = pd.DataFrame({"x": st["x"], "y": st["y"], "chainage_m": st["chainage_m"]})
    gauges_xy = targets[targets.kind == "tide gauge"] if len(targets) else None
    marks = targets[targets.kind != "tide gauge"] if len(targets) else None
    stop, gap = cfg.qc.stop_speed_ms, cfg.gnss.max_gap_s
    f = fig_dir
    run_figure(paths, f, "track_chart", plots.plot_track_chart, result.epochs, f / FIGURES["track_chart"],
               centreline=cl, stations=st, gauges=gauges_xy, landmarks=marks, convergence_deg=conv,
               crs_name=crs_name, title=f"{title}: track chart", stop_speed=stop)
    run_figure(paths, f, "speed_heading", plots.plot_speed_heading, result.epochs, f / FIGURES["speed_heading"],
               stop_speed=stop, max_gap_s=gap, title=f"{title}: speed over ground and heading")
    run_figure(paths, f, "velocity_vectors", plots.plot_velocity_vectors, result.epochs, f / FIGURES["velocity_vectors"],
               centreline=cl, gauges=gauges_xy, stop_speed=stop, convergence_deg=conv, crs_name=crs_name,
               title=f"{title}: velocity over ground")
    heights = bool(np.isfinite(result.soundings.water_surface_m.to_numpy(float)).any())
    run_figure(paths, f, "water_level", plots.plot_water_level, result.soundings, f / FIGURES["water_level"],
               cd_profile=None if cl is None else result.cd_profile,  # an area survey's CD profile is by line
               max_gap_s=gap,
               title=f"{title}: " + ("GNSS water surface and modelled tide at the boat" if heights
                                     else "tide at the boat (no GNSS heights)"))
    if result.gauges:
        t = result.soundings["time"].to_numpy("datetime64[ns]")
        run_figure(paths, f, "gauge_tides", plots.plot_gauge_tides, result.tide,
                   result.tide.gauges if result.tide is not None else result.gauges, f / FIGURES["gauge_tides"],
                   start=np.nanmin(t), end=np.nanmax(t), approach=approach,
                   title=f"{title}: tide at the gauges and the boat's closest approach per pass")
    if cl is not None and result.cd_profile is not None and len(result.cd_profile):  # along the river
        run_figure(paths, f, "cd_height", plots.plot_cd_height, result.cd_profile, f / FIGURES["cd_height"],
                   gauges=result.gauges, title=f"{title}: chart datum height per pass")
    if grid is not None:
        grid_figures(paths, f, grid, grid_layers, profiles, result.soundings, cl, result.crs, title)
    return paths
