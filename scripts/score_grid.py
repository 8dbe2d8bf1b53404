"""Score the gridded bed surface of a simulated day against the simulator's true bed.

    python scripts/score_grid.py [DEMO_FOLDER] [--cell 10] [--anisotropy 3]

Simulates the demo day into a temporary folder (or uses DEMO_FOLDER, a folder written by
``riverdepth demo``/``simulate`` with default SimConfig knobs for the river), processes it, grids the
soundings in channel coordinates (riverdepth.surface.grid) and the same soundings isotropically in x, y (same
cells, same neighbours, same variogram), and prints the RMS error against the true bed by distance from the
nearest sounding, inside the surveyed corridor and over every gridded cell, for depth below chart datum and
bed elevation; then the calibration of the uncertainty band (RMS error / RMS stated 1-σ) and the timings.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

BINS = [(0, 10), (10, 25), (25, 50), (50, 100), (100, 200)]
#: label → (coords, neighbours per pass)
VARIANTS = {"anisotropic (s, n)": ("channel", True), "isotropic (x, y)": ("xy", True),
            "isotropic, nearest 24": ("xy", False)}
LABEL = {"channel": "anisotropic (s, n)", "xy": "isotropic (x, y)", "xy-nearest": "isotropic, nearest 24"}


def rms_table(err, dist, sel) -> dict:
    out = {}
    e_all = err[sel & np.isfinite(err)]
    out["all"] = (float(np.sqrt(np.mean(e_all ** 2))) if e_all.size else float("nan"), int(e_all.size))
    for lo, hi in BINS:
        m = sel & np.isfinite(err) & (dist >= lo) & (dist < hi)
        out[f"{lo}-{hi} m"] = (float(np.sqrt(np.mean(err[m] ** 2))) if m.any() else float("nan"), int(m.sum()))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder", nargs="?", help="demo folder (default: simulate the demo day into a temp folder)")
    ap.add_argument("--cell", type=float, default=None, help="cell size, m (default: GridParams)")
    ap.add_argument("--anisotropy", type=float, default=None, help="along:across ratio (default: GridParams)")
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    args = ap.parse_args(argv)

    from riverdepth.surface.grid import COVERAGE_SURVEYED, GridParams, grid_soundings
    from riverdepth.pipeline import process
    from riverdepth.sim import River, SimConfig, simulate_day

    tmp = None
    if args.folder is None:
        tmp = tempfile.TemporaryDirectory(prefix="score_grid_")
        folder = Path(tmp.name)
        simulate_day(folder, SimConfig())
    else:
        folder = Path(args.folder)
    result = process(folder / "survey.toml")
    params = GridParams()
    if args.cell:
        params = replace(params, cell_m=args.cell)
    if args.anisotropy:
        params = replace(params, anisotropy=args.anisotropy)
    river = River(SimConfig())
    report = {"params": {"cell_m": params.cell_m, "anisotropy": params.anisotropy,
                         "corridor": f"{params.corridor_along_m:g} m along x {params.corridor_across_m:g} m across"}}
    grids = {}
    for coords, per_pass in VARIANTS.values():
        t0 = time.perf_counter()
        key = coords if per_pass else coords + "-nearest"
        grids[key] = grid_soundings(result.soundings, result.centreline, result.crs, params, coords=coords,
                                    per_pass=per_pass)
        report.setdefault("seconds", {})[key] = round(time.perf_counter() - t0, 2)
    g = grids["channel"]
    xs, ys = g.xy()
    gx, gy = np.meshgrid(xs, ys)
    on = np.isfinite(g.bands["depth_cd_m"])
    ts, tn = river.to_sn(gx[on], gy[on])
    truth = {"depth_cd_m": -river.bed_cd(ts, tn), "bed_elevation_m": river.bed_elevation_sn(ts, tn)}
    dist = g.bands["distance_m"][on]
    corridor = g.bands["coverage"][on] == COVERAGE_SURVEYED
    everywhere = np.ones(dist.size, bool)
    for name in ("depth_cd_m", "bed_elevation_m"):
        for coords, grid in grids.items():
            err = grid.bands[name][on].astype(float) - truth[name]
            report.setdefault(name, {})[coords] = {"surveyed corridor": rms_table(err, dist, corridor),
                                                    "all gridded cells": rms_table(err, dist, everywhere)}
    # calibration: stated 95 % uncertainty / 1.96 against the actual error
    err = g.bands["depth_cd_m"][on].astype(float) - truth["depth_cd_m"]
    sig = g.bands["uncertainty_m"][on].astype(float) / 1.96
    calib = {}
    for lo, hi in BINS:
        m = (dist >= lo) & (dist < hi) & np.isfinite(err) & np.isfinite(sig)
        if m.any():
            calib[f"{lo}-{hi} m"] = round(float(np.sqrt(np.mean(err[m] ** 2)) / np.sqrt(np.mean(sig[m] ** 2))), 2)
    report["uncertainty calibration (RMS error / RMS stated 1-sigma)"] = calib
    report["within stated 95 %"] = round(float(np.mean(np.abs(err) <= sig * 1.96)), 3)
    report["cells"] = g.stats["cells"]
    report["variogram"] = {"nugget": g.variogram.nugget, "slope": g.variogram.slope, "source": g.variogram.source}
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(f"cell {params.cell_m:g} m, anisotropy {params.anisotropy:g}, corridor {report['params']['corridor']}; "
          f"cells {g.stats['cells']}; grid time {report['seconds']} s")
    for name in ("depth_cd_m", "bed_elevation_m"):
        for where in ("surveyed corridor", "all gridded cells"):
            print(f"\n{name} RMS error vs the true bed, {where}:")
            keys = list(report[name]["channel"][where])
            print(f"  {'':22s}" + "".join(f"{k:>16s}" for k in keys))
            for coords in grids:
                row = report[name][coords][where]
                print(f"  {LABEL[coords]:22s}" + "".join(f"{row[k][0]:9.3f} ({row[k][1]:>5d})" for k in keys))
            a = report[name]["channel"][where]["all"][0]
            print("  ratio anisotropic / " + ", ".join(f"{LABEL[c]}: {a / report[name][c][where]['all'][0]:.3f}"
                                                       for c in grids if c != "channel"))
    print("\nuncertainty calibration (RMS error / RMS stated 1-sigma):", calib,
          f"; |error| within the stated 95 %: {report['within stated 95 %']:.1%}")
    print("variogram:", report["variogram"])
    if tmp:
        tmp.cleanup()
    return 0


if __name__ == "__main__":
    sys.exit(main())
