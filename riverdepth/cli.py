"""The ``riverdepth`` command: one function per subcommand, shared options defined once; option defaults
come from the survey.toml schema (:mod:`riverdepth.config`)."""

from __future__ import annotations

import argparse
import datetime as dt
import json
import logging
import os
import sys
import time
from pathlib import Path

# before numpy loads: the work's LAPACK calls are small (a triangle, a kriged cell), where OpenBLAS's threads
# only cost, 10-30x on a loaded machine (measured for the TIN's per-triangle transforms); a user's value stands
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from . import __version__
from .config import CentrelineSettings, DredgeSettings, ProductsSettings, TideSettings, choices
from .errors import CentrelineError, OutputExistsError, RiverdepthError
from .io.atomic import atomic_write_text, check_writable, os_error_reason
from .products.files import PRODUCTS, check_outputs

# The commands import their stages (pandas, scipy, GDAL, matplotlib …) when they run, so that `riverdepth --help`,
# a wrong option and the start of every command do not wait for all of them.

log = logging.getLogger("riverdepth")

EPILOG = """\
typical day:
  riverdepth demo                                  simulate a survey day into demo-survey/ and process it
  riverdepth inspect raw/sounder.log               what is in a raw log before you process it
  riverdepth process survey.toml -o out/           reduce the day to chart datum; open out/survey.gpkg in QGIS
  riverdepth grid out/ --cell 5                    redo the bed surface (bed_surface.tif, contours) at 5 m cells
  riverdepth report out/                           redo out/report.html (open it in a browser)
  riverdepth dredge out/ --template template.csv   dredge volumes, shoals, channel condition (out/dredge/)
  riverdepth windows out/ --tide tide_tables/ ...  transit windows and under-keel clearance of a vessel
  riverdepth change march/out april/out -o change/ deposition and erosion between two surveys
  riverdepth centreline fit raw/*.pos -o cl.gpkg   fit a centreline to the tracks
  riverdepth chainage cl.gpkg --points pts.csv     chainage and offset of points

errors are one line; add --debug for the full traceback.
"""


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    p.add_argument("-q", "--quiet", action="store_true", help="only errors; no progress bar")
    p.add_argument("--debug", action="store_true", help="show Python tracebacks on errors")


def _summary_lines(summary: dict) -> list[str]:
    p = summary["pings"]
    lines = [f"pings: {p['total']} — {p['usable']} usable (of which {p['usable_qualified']} carry qualifying flags), "
             f"{p['rejected']} rejected (of which {p['rejected_layer']} not positioned: layer 'rejected')"]
    gnss = (summary.get("inputs", {}).get("gnss") or {}).values()
    blind = sum(int(g.get("epochs_without_precision") or 0) for g in gnss)
    if blind:
        lines.append(f"GNSS: {blind} epochs report no precision (no satellite count or HDOP): GNSS_STD not judged "
                     "there; the TVU takes the fix class's typical error")
    flagged = {k: v for k, v in p["per_flag"].items() if v}
    if flagged:
        lines.append("flags: " + ", ".join(f"{k} {v}" for k, v in flagged.items()))
    for name, info in summary.get("passes", {}).items():
        km = info.get("chainage_km")
        where = f", km {km[0]:.1f}–{km[1]:.1f}" if km else ""
        lines.append(f"pass {name}: {info['start'][11:19]}–{info['end'][11:19]} UTC{where}")
    for what, why in (summary.get("not_produced") or {}).items():
        lines.append(f"not produced: {what} — {why}")
    ag = summary.get("cd_height_pass_agreement")
    if ag and ag["per_5km"]:
        worst = max(abs(r["mean_m"]) for r in ag["per_5km"])
        lines.append(f"CD height from GNSS, pass-to-pass difference: worst 5-km mean {worst:.3f} m")
    tr = summary.get("truth")
    if tr:
        b, d = tr["bed_elevation"], tr["depth_cd"]
        lines.append(f"vs truth: bed elevation RMS {b['rms_m']:.3f} m, depth below CD RMS {d['rms_m']:.3f} m, "
                     f"tide at boat RMS {tr['tide_at_boat']['rms_m']:.3f} m")
        cov = tr.get("tvu_coverage") or {}
        if cov.get("n"):
            lines.append(f"vs truth: {cov['share_within_tvu']:.1%} of the accepted soundings lie within their stated "
                         "95 % TVU")
    return lines


def _run_time(summary: dict, t0: float) -> float:
    """The processing time summary.json states (one figure for the file and the console); else since t0."""
    t = summary.get("processing_time_s")
    return float(t) if t is not None else time.perf_counter() - t0


def cmd_process(args) -> int:
    from .pipeline import process
    t0 = time.perf_counter()
    result = process(args.config, args.output, overwrite=args.overwrite, progress=not args.quiet,
                     products=args.products)
    if not args.quiet:
        for line in _summary_lines(result.summary):
            print(line)
        written = ", ".join(Path(v).name for v in (result.summary.get("products") or {}).values())
        print(f"wrote {args.output}/ ({written or 'nothing'}) in {_run_time(result.summary, t0):.1f} s")
        print(f"next: open {Path(args.output) / 'report.html'} in a browser, {Path(args.output) / 'survey.gpkg'} and "
              f"{Path(args.output) / 'bed_surface.tif'} in QGIS")
    return 0


def cmd_grid(args) -> int:
    from .products.redo import regrid
    overrides = {"cell_m": args.cell, "anisotropy": args.anisotropy, "corridor_across_m": args.corridor_across,
                 "corridor_along_m": args.corridor_along, "grid_extent": args.extent,
                 "contour_interval_m": args.contour_interval, "cross_sections_m": args.sections}
    t0 = time.perf_counter()
    g = regrid(args.folder, overrides=overrides)
    if not args.quiet:
        c, a = g["cells"], g["area_km2"]
        print(f"bed surface: {g['shape'][0]} × {g['shape'][1]} cells of {g['params']['cell_m']:g} m; surveyed "
              f"{c['surveyed']:,} cells ({a['surveyed']:.3f} km²), interpolated {c['interpolated']:,} "
              f"({a['interpolated']:.3f} km²) in {time.perf_counter() - t0:.1f} s")
        print(f"wrote {Path(args.folder) / 'bed_surface.tif'}, layers contours/coverage/cross_sections of survey.gpkg, "
              f"grid figures; next: riverdepth report {args.folder}")
    return 0


def cmd_report(args) -> int:
    from .products.redo import rereport
    path = rereport(args.folder)
    if not args.quiet:
        print(f"wrote {path} — open it in a browser")
    return 0


def cmd_dredge(args) -> int:
    from .products.redo import redredge
    t0 = time.perf_counter()
    d = redredge(args.folder, args.template, dest=args.output, after=args.after, reach_m=args.reach,
                 coverage_min=args.coverage_min)
    if not args.quiet:
        folder = Path(args.output) if args.output else Path(args.folder) / "dredge"
        for method, cats in d["volumes"].items():
            for cat in ("required", "non_pay"):
                v = cats.get(cat)
                if v is None:
                    continue
                covered = (v.get("surveyed_share") or 0) + (v.get("interpolated_share") or 0)
                print(f"{method}: {cat.replace('_', '-')} {v.get('volume_m3') or 0:,.0f} m³ (95 %: "
                      f"{v.get('volume_low_m3') or 0:,.0f} – {v.get('volume_high_m3') or 0:,.0f}), footprint "
                      f"{covered:.1%} covered")
        sh = d["shoals"]
        print(f"{sh['count']} shoals; least controlling depth {d['condition']['least_controlling_depth_m']} m below CD")
        print(f"wrote {folder}/ (volumes.csv, shoals.csv, condition.csv, dredge.gpkg, figures/) in "
              f"{time.perf_counter() - t0:.1f} s")
    return 0


def cmd_windows(args) -> int:
    from .products.windows import windows_products
    out = windows_products(args.folder, args.tide, args.output, draft_m=args.draft, ukc=args.ukc, speed_ms=args.speed,
                           squat_coefficient=args.squat_coefficient, direction=args.direction, start=args.start,
                           end=args.end, step=args.step, width_share=args.width_share, template=args.template,
                           channel_width_m=args.channel_width, axis_offset_m=args.axis_offset, reach_m=args.reach,
                           route_km=args.route, uncovered=args.uncovered, coverage_min=args.coverage_min,
                           hours=args.hours, depart=args.depart, beyond=args.beyond)
    if args.quiet:
        return 0
    r, v, w, d = out["route"], out["vessel"], out["windows"], out["max_draft"]
    print(f"route: {args.direction}stream km {r['from_chainage_m'] / 1000:.3f} → {r['to_chainage_m'] / 1000:.3f} "
          f"({r['duration_h']:.2f} h at {v['speed_ms']:g} m/s), {r['reaches_used']} of {r['reaches']} reaches of "
          f"{r['reach_m']:g} m; channel {r['channel']}, depth over {r['width_share']:.0%} of its width; least "
          f"controlling depth {r['least_controlling_depth_m']:.2f} m below CD at km "
          f"{r['least_controlling_chainage_m'] / 1000:.3f}")
    share = f" ({v['required_ukc']})" if "%" in v["required_ukc"] else ""
    print(f"vessel: draft {v['draft_m']:.2f} m + squat {v['squat_m']:.2f} m + required UKC {v['required_ukc_m']:.2f} m"
          f"{share} = {v['needs_m']:.2f} m of water over the bed")
    print(f"{w['count']} window(s) of start times (UTC) from {args.start} to {args.end}, {w['hours']:.1f} h in all:")
    shown = w["list"][:40]
    for x in shown:
        print(f"  {x['start_utc']} – {x['end_utc']}  {x['duration_h']:5.2f} h   best start {x['best_start_utc'][11:16]}: "
              f"least margin {x['least_margin_m']:+.2f} m at km {x['least_margin_chainage_m'] / 1000:.3f}")
    if len(w["list"]) > len(shown):
        print(f"  … and {len(w['list']) - len(shown)} more in windows.csv")
    if d["per_day"]:
        print(f"deepest draft with a {d['hours']:g}-h window: " + ", ".join(
            f"{x['date']} {x['max_draft_m']:.2f} m" for x in d["per_day"]) +
            f"; over the period {d['period_m']:.2f} m ({d['period_date']})")
    folder = Path(args.output)
    print(f"wrote {folder}/ (windows.csv, ukc.csv, max_draft.csv, route.csv, windows.json, figures/) in "
          f"{out['processing_time_s']:.1f} s")
    print(f"next: open {folder / 'figures' / 'windows_timeline.png'}; check the route's coverage in "
          f"{folder / 'route.csv'}; --depart ISO draws the UKC along the route for your own start time")
    return 0


def _range(v: dict) -> str:
    return f"{v['volume_m3'] or 0:,.0f} m³ (95 %: {v['low_m3'] or 0:,.0f} – {v['high_m3'] or 0:,.0f})"


def _resolution_arg(text: str):
    """--resolution: 'cell' (None), 'auto' (from the before surface) or ALONG,ACROSS in m, both > 0."""
    import numpy as np
    if text.strip().lower() in ("cell", "auto"):
        return None if text.strip().lower() == "cell" else "auto"
    try:
        along, across = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected ALONG,ACROSS in m (e.g. 120,40) or 'cell'") from None
    if not (along > 0 and across > 0 and np.isfinite(along) and np.isfinite(across)):
        raise argparse.ArgumentTypeError(f"{text!r}: both σ must be > 0 m (or 'cell')")
    return along, across


def cmd_change(args) -> int:
    from .products.change import compare_folders
    t0 = time.perf_counter()
    s = compare_folders(args.before, args.after, args.output, template=args.template, reach_m=args.reach,
                        reference=args.reference, resolution=args.resolution)
    if not args.quiet:
        o = s["overlap"]
        how = "the after surface resampled onto the before grid" if s["grid"]["resampled"] else "the same grid cells"
        print(f"overlap: {o['compared_area_m2'] / 1e6:.3f} km² ({o['before_share']:.1%} of the before surface, "
              f"{o['after_share']:.1%} of the after surface), km {o['chainage_m'][0] / 1000:.2f}–"
              f"{o['chainage_m'][1] / 1000:.2f}; {how}")
        for key, what in (("surveyed", "surveyed on both days"), ("template_surveyed", "inside the template, surveyed"),
                          ("compared", "whole overlap (interpolated cells included: less reliable)"),
                          ("template_compared", "inside the template, whole overlap")):
            v = s["volumes"].get(key)
            if v:
                share = f", {v['template_share']:.1%} of its footprint compared" if "template_share" in v else ""
                print(f"{what}: deposition {_range(v['deposition'])}, erosion {_range(v['erosion'])}, net "
                      f"{_range(v['net'])}{share}")
        de, cv = s["deposition_erosion"], s["volumes"].get("compared")
        if cv and de["resolution_across_m"]:
            print(f"deposition and erosion split at {de['resolution_along_m']:g} m along × "
                  f"{de['resolution_across_m']:g} m across (what the surfaces resolve; cell by cell, noise included: "
                  f"{cv['cell_deposition_m3'] or 0:,.0f} m³ and {cv['cell_erosion_m3'] or 0:,.0f} m³)")
        sig = s["significant_areas"]
        print(f"significant change (|change| > its 95 % uncertainty): {sig['deposition']} area(s) of deposition, "
              f"{sig['erosion']} of erosion")
        for key, what in (("separation_models", "CD separation models"), ("bed_surfaces", "CD heights in the bed "
                                                                                             "surfaces")):
            dc = s["datum_check"][key]
            print(f"chart datum, {what}: " + (f"agree at {dc['bins'] - dc['disagreeing_bins']} of {dc['bins']} bins "
                                              f"(largest difference {dc['max_abs_difference_m']:.3f} m)"
                                              if dc["checked"] else f"not checked ({dc['why']})"))
        out = Path(args.output)
        print(f"wrote {out}/ (change.tif, change_volumes.csv, change_profile.csv, change.gpkg, change_summary.json, "
              f"figures/) in {time.perf_counter() - t0:.1f} s")
        print(f"next: look at {out / 'figures' / 'change_map.png'} and {out / 'figures' / 'change_profile.png'}; open "
              f"{out / 'change.gpkg'} and {out / 'change.tif'} in QGIS; per 100 m: {out / 'change_volumes.csv'}")
    return 0


def cmd_demo(args) -> int:
    from .pipeline import process
    from .sim import SimConfig, simulate_day
    folder = Path(args.folder)
    out = folder / "out"
    if (folder / "survey.toml").exists() and not args.overwrite:
        raise RiverdepthError(f"{folder}: already holds a survey; pass --overwrite to regenerate it or give another folder")
    check_outputs(out, overwrite=True)
    t0 = time.perf_counter()
    if not args.quiet:
        print(f"simulating a survey day into {folder}/ …", flush=True)
    simulate_day(folder, SimConfig.messy(seed=args.seed) if args.messy else SimConfig.demo(seed=args.seed))
    t1 = time.perf_counter()
    result = process(folder / "survey.toml", out, overwrite=True, progress=not args.quiet)
    if not args.quiet:
        for line in _summary_lines(result.summary):
            print(line)
        print(f"simulated in {t1 - t0:.1f} s, processed in {_run_time(result.summary, t1):.1f} s")
        print(f"raw logs, tide tables and survey.toml: {folder}/   products: {out}/")
        print(f"look: {out / 'report.html'} in a browser; {out / 'survey.gpkg'} and {out / 'bed_surface.tif'} in QGIS")
        print(f"next: riverdepth inspect {folder / 'raw' / 'sounder.log'}   |   "
              f"riverdepth process {folder / 'survey.toml'} -o out/")
    return 0


def cmd_inspect(args) -> int:
    from .io.inspect import format_report, inspect_log
    if args.date is not None:
        try:
            dt.date.fromisoformat(args.date)
        except ValueError:
            raise RiverdepthError(f"inspect --date {args.date!r}: expected YYYY-MM-DD") from None
    reports = [inspect_log(path, date=args.date) for path in args.logs]
    if args.json:
        print(json.dumps(reports[0] if len(reports) == 1 else reports, indent=2, default=str))
    else:
        print("\n\n".join(format_report(r) for r in reports))
    return 0


def cmd_simulate(args) -> int:
    from .sim import SimConfig, simulate_day
    folder = Path(args.folder)
    if (folder / "survey.toml").exists() and not args.overwrite:
        raise RiverdepthError(f"{folder}: already holds a survey; pass --overwrite to regenerate it")
    if args.messy and args.dredging_survey:
        raise RiverdepthError("--messy and --dredging-survey: give one (the messy day is the long day down and up)")
    make = SimConfig.messy if args.messy else SimConfig.dredging_survey if args.dredging_survey else SimConfig.demo
    config = make(seed=args.seed, after_days=args.after_days, after_tide_phase_h=args.tide_phase_h)
    sim = simulate_day(folder, config)
    if not args.quiet:
        later = sim.stats.get("later_day")
        if later:
            tot = later["totals_m3"]
            print(f"{config.after_days:g} days after day 0, starting {sim.stats['start_utc']} "
                  f"({later['tide_phase']['later_in_m2_cycle_h']:.2f} h later in the M2 cycle): deposited "
                  f"{tot['deposition_m3']:,.0f} m³, eroded {tot['erosion_m3']:,.0f} m³ over km "
                  f"{later['reach_m'][0] / 1000:g}–{later['reach_m'][1] / 1000:g} (truth/deposition.csv, .tif)")
        print(f"wrote {folder}/ — next: riverdepth process {folder / 'survey.toml'} -o out/")
    return 0


def _tide_source(args):
    from .centreline.line import Centreline
    from .tide import load_tide_source
    line = Centreline.read(args.centreline, "auto") if args.centreline else None
    return load_tide_source(args.source, centreline=line, beyond=args.beyond), line


def cmd_tide_level(args) -> int:
    from .tide.query import level_at, resolve_place
    src, line = _tide_source(args)
    info = level_at(src, resolve_place(src, args.chainage_km, args.at, centreline=line), args.time)
    if args.json:
        print(json.dumps(info, indent=2, ensure_ascii=False))
    if info["level_m"] is None:
        why = ("beyond the end gauges and --beyond refuse" if "BEYOND_GAUGES" in info["flags"] else
               f"the source covers {' .. '.join(str(t)[:16] for t in src.span)} UTC")
        raise RiverdepthError(f"{args.source}: no tide at {info['place']}, {info['time_utc']} "
                              f"({', '.join(info['flags'])}): {why}")
    if not args.json:
        gauge = info.get("gauge_a") or info.get("gauge")
        between = (f" between {info['gauge_a']} and {info['gauge_b']} (w {info['w']:.4f});" if info.get("gauge_b")
                   and info["gauge_a"] != info["gauge_b"] else "" if info["place"] == f"gauge {gauge}" else f" gauge {gauge};")
        print(f"{info['place']}, {info['time_utc']}:{between} flags {', '.join(info['flags'])}; "
              f"uncertainty ±{info['uncertainty_m']:.3f} m (1 σ); m above {info['datum'] or 'the datum'}:")
        print(f"{info['level_m']:.3f}")
    return 0


def cmd_tide_series(args) -> int:
    import numpy as np

    from .io.tides import write_series_csv
    from .tide.query import parse_step, resolve_place, series_between
    src, line = _tide_source(args)
    place = resolve_place(src, args.chainage_km, args.at, centreline=line)
    t, level, _ = series_between(src, place, args.start, args.end, parse_step(args.step))
    if args.output:
        if Path(args.output).exists() and not args.overwrite:
            raise OutputExistsError(f"{args.output}: exists; pass --overwrite to replace it")
        write_series_csv(args.output, t, level, header_comment=f"riverdepth tide series {args.source}: {place.text}")
        if not args.quiet:
            print(f"wrote {args.output}: {t.size} rows, {int(np.isnan(level).sum())} without a level")
    else:
        print("time,level_m")
        for a, b in zip(np.datetime_as_string(t, unit="s").tolist(), level.tolist()):
            print(f"{a}Z,{b:.4f}" if b == b else f"{a}Z,")
    return 0


def cmd_tide_plot(args) -> int:
    from .products.plots import plot_tide_day
    from .tide.query import resolve_place
    src, line = _tide_source(args)
    places = [resolve_place(src, km, None, centreline=line) for km in args.chainage_km or []]
    if args.at:
        places.append(resolve_place(src, None, args.at, centreline=line))
    if Path(args.output).exists() and not args.overwrite:
        raise OutputExistsError(f"{args.output}: exists; pass --overwrite to replace it")
    path = plot_tide_day(src, args.output, date=args.date, places=places)
    if not args.quiet:
        print(f"wrote {path}")
    return 0


def _line_options(q) -> None:
    """Options shared by `centreline fit` and `chainage`: CRS, orientation, grid or ground distance."""
    q.add_argument("--crs", default="auto", help="projected CRS to work in, e.g. EPSG:32750 (default: UTM zone of the data)")
    q.add_argument("--mouth", metavar="LAT,LON", help="chainage 0 at the end nearer this point "
                                                     "(write --mouth=-0.98,117.3 for a negative latitude)")
    q.add_argument("--reverse", action="store_true", help="turn the line round (chainage from the other end)")
    q.add_argument("--distance", choices=choices("centreline", "distance"), default=CentrelineSettings.distance,
                   help="chainage in grid metres of the CRS (default) or true ground metres (scale factor, height)")
    q.add_argument("--height", type=float, default=0.0, metavar="M",
                   help="ellipsoidal height of the river for --distance ground (default 0)")


def _oriented(line, args):
    from .geodesy import Projector, parse_lat_lon
    if args.mouth:
        return line.oriented(*Projector(line.crs).forward(*parse_lat_lon(args.mouth, "--mouth", CentrelineError)))
    return line.reversed() if args.reverse else line


def cmd_centreline_fit(args) -> int:
    import numpy as np

    from .centreline.line import Centreline
    from .geodesy import Projector, resolve_crs
    from .io.vectors import read_track, write_centreline
    out = Path(args.output)
    if out.exists() and not args.overwrite:
        raise OutputExistsError(f"{out}: exists; pass --overwrite to replace it")
    tracks = [read_track(path) for path in args.tracks]
    lon = np.concatenate([t.lon for t in tracks])
    lat = np.concatenate([t.lat for t in tracks])
    crs = resolve_crs(args.crs, lon, lat, key="--crs")
    x, y = Projector(crs).forward(lon, lat)
    line = Centreline.fit(x, y, crs, spacing=args.spacing, smooth_m=args.smooth, tolerance=args.tolerance,
                          track=np.concatenate([np.full(len(t), k) for k, t in enumerate(tracks)]),
                          name=out.stem, distance=args.distance, height_m=args.height)
    line = _oriented(line, args)
    rep = line.fit_report
    write_centreline(out, line, stations=args.stations,
                     attributes={"source": f"fitted from {len(tracks)} track(s)",
                                 "p95_offset_of_points_m": rep["offset_of_points_m"]["p95_abs"]})
    if args.json:
        print(json.dumps(rep, indent=2))
    elif not args.quiet:
        print(f"centreline: {line.x.size} vertices, {line.length / 1000:.3f} km ({line.distance_note()}), from "
              f"{len(tracks)} track(s), {rep['points']} positions, {len(rep['passes'])} passes")
        for ps in rep["passes"]:
            print(f"pass {ps['pass']} (track {ps['track']}, {ps['direction']}, km "
                  f"{ps['chainage_m'][0] / 1000:.2f}–{ps['chainage_m'][1] / 1000:.2f}, {ps['points']} points): "
                  f"offset from the line median {ps['median_offset_m']:+.1f} m, rms {ps['rms_offset_m']:.1f} m, "
                  f"max {ps['max_abs_offset_m']:.1f} m")
        state = "converged" if rep["converged"] else "NOT converged"
        print(f"{state} after {rep['iterations']} iterations (last shift {rep['last_shift_m']:.3f} m, tolerance "
              f"{rep['tolerance_m']:g} m); wrote {out}")
    return 0


def cmd_chainage(args) -> int:
    from .centreline.line import Centreline
    from .centreline.points import locate_points
    from .io.vectors import read_points
    line = Centreline.read(args.centreline, args.crs, layer=args.layer, distance=args.distance, height_m=args.height)
    line = _oriented(line, args)
    table = read_points(args.points)
    frame = locate_points(line, table, xy_crs=args.xy_crs, track=args.track, max_offset=args.max_offset)
    text = frame.to_csv(index=False)
    if args.output:
        if Path(args.output).exists() and not args.overwrite:
            raise OutputExistsError(f"{args.output}: exists; pass --overwrite to replace it")
        atomic_write_text(args.output, text)
    else:
        sys.stdout.write(text)
    if not args.quiet:
        print(f"{len(frame)} points, {int(frame.beyond.sum())} beyond the ends or max offset; {line.distance_note()}"
              + (f"; wrote {args.output}" if args.output else ""), file=sys.stderr)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="riverdepth", formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG,
        description="River bathymetry survey processor: echo-sounder and GNSS logs → depths below chart datum "
                    "by chainage, GeoPackage layers and profiles.")
    parser.add_argument("--version", action="version", version=f"riverdepth {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("process", help="process a survey day described by survey.toml",
                       description="Read the raw logs named in SURVEY_TOML, position and tide-correct every ping, "
                                   "and write survey.gpkg, soundings.parquet, bed_surface.tif, nearest_approach.csv, "
                                   "profile.csv, profile.png, figures/, report.html and summary.json.")
    p.add_argument("config", metavar="SURVEY_TOML", help="survey configuration (see README, 'survey.toml')")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder (created if missing)")
    p.add_argument("--overwrite", action="store_true", help="replace existing products in DIR")
    p.add_argument("--products", nargs="+", metavar="NAME",
                   choices=list(PRODUCTS),
                   help="write only these products (default: all): gpkg (survey.gpkg), parquet (soundings.parquet, the "
                        "soundings layer as GeoParquet), grid (bed_surface.tif), "
                        "approach (nearest_approach.csv), profile_csv, profile_png, figures (figures/*.png), "
                        "report (report.html, needs summary and figures), summary (summary.json)")
    _common(p)
    p.set_defaults(func=cmd_process)

    p = sub.add_parser("demo", help="simulate a realistic survey day and process it",
                       description="Write a simulated survey day (raw NMEA and RTKLIB logs, tide tables, survey.toml "
                                   "and the simulator's truth) into FOLDER, then process it into FOLDER/out.")
    p.add_argument("folder", nargs="?", default="demo-survey", metavar="FOLDER", help="default: demo-survey")
    p.add_argument("--seed", type=int, default=2026, help="simulation seed (default 2026)")
    p.add_argument("--messy", action="store_true",
                   help="a messy day: fish and weed spikes, float fixes, a 30-min single-point base outage, the "
                        "sounder clock stepping back 2 s, duplicated stamps, binary garbage and a truncated last "
                        "line in the sounder log (truth/truth.json lists every injection)")
    p.add_argument("--overwrite", action="store_true", help="regenerate FOLDER if it already holds a survey")
    _common(p)
    p.set_defaults(func=cmd_demo)

    p = sub.add_parser("inspect", help="report what is in raw logs (NMEA 0183 or RTKLIB .pos)",
                       description="Counts per sentence type, time span, checksum failures, unparseable lines and "
                                   "time anomalies of each LOG.")
    p.add_argument("logs", nargs="+", metavar="LOG")
    p.add_argument("--json", action="store_true", help="machine-readable JSON instead of a table")
    p.add_argument("--date", metavar="YYYY-MM-DD",
                   help="UTC date for time-only sentences (GGA, GLL) of a log without RMC or ZDA")
    _common(p)
    p.set_defaults(func=cmd_inspect)

    p = sub.add_parser("grid", help="redo the bed surface of an output folder (other cell size, anisotropy, ...)",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       description="Grid the accepted soundings of FOLDER/survey.gpkg again, in channel coordinates, "
                                   "and replace FOLDER/bed_surface.tif, the contours, coverage and cross_sections "
                                   "layers of survey.gpkg, the grid figures and the grid entry of summary.json. "
                                   "Unset options keep the survey's [products] settings.",
                       epilog="example:\n  riverdepth grid out/ --cell 5 --sections 12000 12500 13000\n"
                              "  riverdepth report out/            # then refresh the report")
    p.add_argument("folder", metavar="FOLDER", help="output folder of `riverdepth process`")
    d = ProductsSettings  # defaults of [products]; unset options keep the survey's own settings
    p.add_argument("--cell", type=float, metavar="M", help=f"cell size, m (default {d.cell_m:g})")
    p.add_argument("--anisotropy", type=float, metavar="RATIO",
                   help=f"along:across ratio of the variogram (default {d.anisotropy:g})")
    p.add_argument("--corridor-across", type=float, metavar="M",
                   help=f"surveyed corridor half-width across, m ({d.corridor_across_m:g})")
    p.add_argument("--corridor-along", type=float, metavar="M",
                   help=f"surveyed corridor reach along, m ({d.corridor_along_m:g})")
    p.add_argument("--extent", choices=choices("products", "grid_extent"), help="grid the band between passes too, or only the "
                                                                  f"surveyed corridor (default {d.grid_extent})")
    p.add_argument("--contour-interval", type=float, metavar="M",
                   help=f"contour interval, m (default {d.contour_interval_m:g})")
    p.add_argument("--sections", type=float, nargs="+", metavar="CHAINAGE_M", help="cross-section chainages, m")
    _common(p)
    p.set_defaults(func=cmd_grid)

    p = sub.add_parser("dredge", help="dredge volumes, shoals and channel condition against a channel template",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       description="Compare the bed surface and soundings of FOLDER (an output folder of `riverdepth "
                                   "process`) with a channel template: volumes per category (required, advance "
                                   "maintenance, allowable overdepth) per reach and in total by three methods (grid, "
                                   "TIN, average end area of the cross-section lines), each with its 95 % range and "
                                   "the share of its footprint surveyed, interpolated and not covered; shoals; "
                                   "controlling depth per channel quarter. Writes FOLDER/dredge/ (or -o DIR) and "
                                   "updates FOLDER's summary.json and report.html. With --after, FOLDER is the "
                                   "pre-dredge survey and the non-pay volume (removed below the allowable overdepth) "
                                   "is added.",
                       epilog="template.csv columns: from_chainage_m, to_chainage_m, axis_offset_m (+ left of the "
                              "centreline), bottom_width_m,\n  required_depth_m (below CD), side_slope (horizontal "
                              "per 1 vertical), advance_maintenance_m, allowable_overdepth_m\n"
                              "template.gpkg: polygons of the channel bottom between the toes, in the survey's "
                              "CRS or another,\n  with fields required_depth_m, side_slope, advance_maintenance_m, "
                              "allowable_overdepth_m\n\nexamples:\n"
                              "  riverdepth dredge demo-survey/out --template demo-survey/template.csv\n"
                              "  riverdepth dredge before/out --template template.csv --after after/out -o "
                              "payment/")
    p.add_argument("folder", metavar="FOLDER", help="output folder of `riverdepth process`")
    p.add_argument("--template", required=True, metavar="CSV|GPKG", help="channel template (see below)")
    p.add_argument("--after", metavar="FOLDER", help="output folder of the post-dredge survey: adds the non-pay "
                                                     "volume")
    p.add_argument("-o", "--output", metavar="DIR", help="write the dredging products here instead of FOLDER/dredge "
                                                         "(FOLDER is then left as it is)")
    p.add_argument("--reach", type=float, metavar="M",
                   help=f"chainage length of the volume rows (default {DredgeSettings.reach_m:g} m)")
    p.add_argument("--coverage-min", type=float, metavar="SHARE",
                   help=f"warn about rows less covered than this (default {DredgeSettings.coverage_min:g})")
    _common(p)
    p.set_defaults(func=cmd_dredge)

    p = sub.add_parser("change", help="deposition and erosion between two surveys of the same reach",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       description="Compare the bed surfaces of two output folders of `riverdepth process` (BEFORE "
                                   "the earlier survey, AFTER the later one, in one CRS) on the before survey's grid "
                                   "(the after surface resampled where the grids differ; only the overlap counts): "
                                   "change = after bed level − before bed level (+ deposition, − erosion) with its 95 "
                                   "% uncertainty; deposition, erosion and net volumes per reach of chainage, per "
                                   "template row and in total with their 95 % ranges, the compared area and coverage "
                                   "(deposition and erosion split at the scale the surfaces resolve, 120 m along × 40 "
                                   "m across by default, so that the surfaces' noise does not count as both); "
                                   "a change profile, a map, change.tif and change.gpkg for QGIS. Checks that both "
                                   "surveys stand on the same chart datum (their CD separation models agree within "
                                   "their uncertainty) and are of the same river; warns when not. BEFORE and AFTER "
                                   "are only read.",
                       epilog="examples:\n"
                              "  riverdepth change march/out april/out -o change-march-april/\n"
                              "  riverdepth change before/out after/out --template template.csv -o change/\n"
                              "  riverdepth change before/out after/out --reach 250 -o change-250m/\n"
                              "  riverdepth change before/out after/out --reference ellipsoid -o change-ppk/   "
                              "tide-free (PPK days)\n"
                              "  riverdepth change before/out after/out --resolution 60,20 -o change-fine/     "
                              "dense lines: a finer split\n\n"
                              "then open change/figures/change_map.png, change/change_volumes.csv (per reach: "
                              "deposition_m3, erosion_m3,\nnet_m3, their _low/_high 95 % range, compared_area_m2, "
                              "surveyed_share) and change/change.gpkg in QGIS.")
    p.add_argument("before", metavar="BEFORE_OUT", help="output folder of the earlier survey")
    p.add_argument("after", metavar="AFTER_OUT", help="output folder of the later survey")
    p.add_argument("--template", metavar="CSV|GPKG", help="channel template: volumes inside its footprint per row too "
                                                          "(as for `riverdepth dredge`)")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="folder for the change products (written "
                                                                        "whole; other files in it are kept)")
    p.add_argument("--reach", type=float, default=DredgeSettings.reach_m, metavar="M",
                   help=f"chainage length of the volume rows (default {DredgeSettings.reach_m:g} m)")
    p.add_argument("--reference", choices=("cd", "ellipsoid"), default="cd",
                   help="cd: the change of depth below chart datum (default); ellipsoid: of the bed elevation from "
                        "PPK heights, which no tide reduction touches (cells with good heights on both days)")
    p.add_argument("--resolution", type=_resolution_arg, default="auto", metavar="ALONG,ACROSS|cell",
                   help="σ (m) along and across the river at which each row's change is split into deposition and "
                        "erosion (default: anisotropy × 2 corridor_across_m, 2 corridor_across_m of the before "
                        "surface: 120,40); finer where dense lines resolve more; 'cell': cell by cell, noise included")
    _common(p)
    p.set_defaults(func=cmd_change)

    _windows_parser(sub)

    p = sub.add_parser("report", help="redo report.html of an output folder",
                       description="Write FOLDER/report.html again from FOLDER/summary.json, FOLDER/figures and "
                                   "FOLDER/nearest_approach.csv (e.g. after `riverdepth grid`).")
    p.add_argument("folder", metavar="FOLDER", help="output folder of `riverdepth process`")
    _common(p)
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("simulate", help="only write a simulated survey day (no processing)",
                       description="Write the demo's simulated survey day (raw logs, tide tables, survey.toml, plan, "
                                   "template and truth) into FOLDER without processing it; with --after-days the "
                                   "same river N days later: the bed silted (the dredged channel infilling, shoals "
                                   "on the inner bends, erosion on the outer bends), surveyed at another tide phase "
                                   "on the same lines, with truth/deposition.csv (volumes per 100 m) and "
                                   "truth/deposition.tif (the thickness change).",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       epilog="examples:\n"
                              "  riverdepth simulate day0                      # the demo day (as riverdepth demo)\n"
                              "  riverdepth simulate day30 --after-days 30     # a month later, 3 h later in the tide\n"
                              "  riverdepth simulate day30 --after-days 30 --tide-phase-h 6 --seed 7\n"
                              "  riverdepth process day30/survey.toml -o day30/out\n"
                              "  riverdepth simulate before --dredging-survey  # km 10-15 alone: a 7-h day, not 15.6 h\n"
                              "  riverdepth simulate after --dredging-survey --after-days 30")
    p.add_argument("folder", metavar="FOLDER")
    p.add_argument("--seed", type=int, default=2026, help="simulation seed (default 2026)")
    p.add_argument("--messy", action="store_true", help="the messy day (as riverdepth demo --messy)")
    p.add_argument("--dredging-survey", action="store_true",
                   help="the demo's dredging survey of km 10-15 alone (SimConfig.dredging_survey(): ~7 h)")
    p.add_argument("--after-days", type=float, default=0.0, metavar="N",
                   help="the same river N days after day 0 (default 0: day 0 itself)")
    p.add_argument("--tide-phase-h", type=float, default=3.0, metavar="H",
                   help="with --after-days: start H hours later in the M2 tidal cycle than day 0 (default 3)")
    p.add_argument("--overwrite", action="store_true", help="regenerate FOLDER if it already holds a survey")
    _common(p)
    p.set_defaults(func=cmd_simulate)

    tide = sub.add_parser(
        "tide", help="water level at a place and time from tide tables, series, harmonics, ...",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Water level (m above chart datum) from a tide SOURCE: a tide-table directory (gauges.csv, "
                    "each gauge a table, series, harmonic constants, shape-aware table, secondary port or "
                    "constant; see README, 'Tide sources') or a single gauge file (CSV or Rijkswaterstaat DIA "
                    "high/low waters or series).",
        epilog="examples:\n"
               "  riverdepth tide level tide_tables/mahakam_2006-08-02 --chainage-km 41.543 --time 2006-08-02T03:28:00Z\n"
               "  riverdepth tide level tide_tables/mahakam_2006-08-02 --at=-0.6,117.2 --time 2006-08-02T06:00Z --json\n"
               "  riverdepth tide series tide_tables/vlissingen_2019 --start 2019-03-01 --end 2019-03-02 --step 10min\n"
               "  riverdepth tide plot tide_tables/mahakam_2006-08-02 --chainage-km 20 -o mahakam.png")
    tsub = tide.add_subparsers(dest="tide_command", metavar="TIDE_COMMAND")
    tide.set_defaults(func=lambda a: (tide.print_help(), 1)[1], verbose=0, quiet=False, debug=False)

    def tide_common(q, *, place=True):
        q.add_argument("source", metavar="SOURCE", help="tide-table directory or a single gauge file")
        if place:
            g = q.add_mutually_exclusive_group()
            g.add_argument("--chainage-km", type=float, metavar="KM", help="chainage along the river (km from the mouth)")
            g.add_argument("--at", metavar="LAT,LON", help="a position (WGS 84 degrees), located on the centreline "
                                                          "(write --at=-0.5,117.1 for a negative latitude)")
        q.add_argument("--beyond", choices=choices("tide", "beyond_gauges"), default=TideSettings.beyond_gauges,
                       help="beyond the end gauges: hold the nearest gauge (flagged) or give no level")
        q.add_argument("--centreline", metavar="FILE", help="centreline for --at and for placing gauges "
                                                            "(default: SOURCE/centreline.csv)")
        _common(q)

    p = tsub.add_parser("level", help="the level at one place and time (last line: metres above CD)",
                        description="Print the tide at a chainage or position and a UTC time; the last line is the "
                                    "level in metres above chart datum (--json for level, uncertainty, gauges, flags).")
    tide_common(p)
    p.add_argument("--time", required=True, metavar="ISO", help="UTC time, e.g. 2006-08-02T03:28:00Z")
    p.add_argument("--json", action="store_true", help="print a JSON object instead")
    p.set_defaults(func=cmd_tide_level)

    p = tsub.add_parser("series", help="CSV time,level_m from START to END every STEP",
                        description="Write the tide at one place as CSV 'time,level_m' (UTC, metres above CD; empty "
                                    "where there is no level) to stdout or -o FILE.")
    tide_common(p)
    p.add_argument("--start", required=True, metavar="ISO", help="first time (UTC)")
    p.add_argument("--end", required=True, metavar="ISO", help="last time (UTC, included)")
    p.add_argument("--step", default="10min", help="time step: 10min, 30s, 1h (default 10min)")
    p.add_argument("-o", "--output", metavar="FILE", help="write the CSV here instead of stdout")
    p.add_argument("--overwrite", action="store_true", help="replace FILE if it exists")
    p.set_defaults(func=cmd_tide_series)

    p = tsub.add_parser("plot", help="draw the curves at each gauge (and at chainages) for a day",
                        description="Draw one UTC day of the level at every gauge (dots: its high/low waters) and, "
                                    "with --chainage-km or --at, along the river with its ±1 σ band.")
    tide_common(p, place=False)
    p.add_argument("--chainage-km", type=float, action="append", metavar="KM", help="also draw the level here (repeatable)")
    p.add_argument("--at", metavar="LAT,LON", help="also draw the level at this position")
    p.add_argument("--date", metavar="YYYY-MM-DD", help="UTC day to draw (default: the first day of the source)")
    p.add_argument("-o", "--output", default="tide.png", metavar="FILE", help="figure file (.png, .pdf, .svg; default tide.png)")
    p.add_argument("--overwrite", action="store_true", help="replace FILE if it exists")
    p.set_defaults(func=cmd_tide_plot)

    cl = sub.add_parser("centreline", help="fit a centreline to survey tracks",
                        description="Centreline tools; see README, 'Centreline and chainage'.")
    csub = cl.add_subparsers(dest="centreline_command", metavar="CENTRELINE_COMMAND")
    cl.set_defaults(func=lambda a: (cl.print_help(), 1)[1])
    p = csub.add_parser(
        "fit", help="fit a centreline to one or more survey tracks", formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Fit a river centreline to survey tracks (passes up and down, round trips, stops, turns and short "
                    "detours are fine): the line midway between the passes, smoothed, simplified within --tolerance. "
                    "Prints how far each pass is from the line. Chainage 0 is where the first long pass started, "
                    "unless --mouth or --reverse.",
        epilog="examples:\n"
               "  riverdepth centreline fit raw/gnss_port.pos -o centreline.gpkg --mouth=-0.93,117.52\n"
               "  riverdepth centreline fit day1.pos day2.nmea track.csv -o centreline.csv --smooth 500")
    p.add_argument("tracks", nargs="+", metavar="TRACK",
                   help="RTKLIB .pos, NMEA log (GGA), CSV of lat/lon [time], or GeoPackage/GeoJSON of points")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="centreline file: .gpkg (with km posts), .geojson or .csv")
    c = CentrelineSettings
    p.add_argument("--spacing", type=float, default=c.fit_spacing_m, metavar="M",
                   help=f"chainage bin for averaging the passes (default {c.fit_spacing_m:g})")
    p.add_argument("--smooth", type=float, default=c.fit_smooth_m, metavar="M",
                   help=f"smoothing window along the river (default {c.fit_smooth_m:g}; about 2× the river width, less "
                        "than its bends)")
    p.add_argument("--tolerance", type=float, default=0.05, metavar="M",
                   help="convergence and simplification tolerance (default 0.05)")
    p.add_argument("--stations", type=float, default=ProductsSettings.station_interval_m, metavar="M",
                   help=f"km-post interval in the GeoPackage (default {ProductsSettings.station_interval_m:g})")
    p.add_argument("--json", action="store_true", help="print the fit report as JSON")
    p.add_argument("--overwrite", action="store_true", help="replace FILE if it exists")
    _line_options(p)
    _common(p)
    p.set_defaults(func=cmd_centreline_fit)

    p = sub.add_parser(
        "chainage", help="chainage and offset of points on a centreline", formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Read points (CSV with lat,lon or x,y columns) and write them with chainage_m, offset_m (positive to "
                    "the left bank facing upstream) and beyond (past the ends of the line or --max-offset) added.",
        epilog="examples:\n"
               "  riverdepth chainage centreline.csv --points gauges.csv\n"
               "  riverdepth chainage centreline.gpkg --points soundings.csv --track -o soundings_chainage.csv")
    p.add_argument("centreline", metavar="CENTRELINE", help="centreline: CSV of lat/lon, GeoPackage, GeoJSON or Shapefile")
    p.add_argument("--points", required=True, metavar="CSV", help="points: lat/lon (WGS 84) or x/y columns")
    p.add_argument("-o", "--output", metavar="CSV", help="write here (default: standard output)")
    p.add_argument("--layer", help="layer of the centreline file")
    p.add_argument("--xy-crs", metavar="CRS", help="CRS of x/y columns (default: the centreline's working CRS)")
    p.add_argument("--max-offset", type=float, metavar="M", help="flag points farther than this from the line as beyond")
    p.add_argument("--track", action="store_true",
                   help="the points are one track (time column, else row order): no jumps between meander limbs")
    p.add_argument("--overwrite", action="store_true", help="replace the output if it exists")
    _line_options(p)
    _common(p)
    p.set_defaults(func=cmd_chainage)
    return parser


def _windows_parser(sub) -> None:
    p = sub.add_parser(
        "windows", help="transit windows and under-keel clearance of a vessel along the surveyed channel",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="When can a vessel of a given draft pass? From the bed surface of FOLDER (an output folder of "
                    "`riverdepth process`) the controlling depth per reach of the channel (least depth below CD, or "
                    "the depth over --width-share of its width); from the tide source the level at each reach when "
                    "the vessel passes it (start time + distance / speed); UKC = depth + tide − (draft + squat), "
                    "squat = C × speed². The windows are the start times when UKC ≥ the required UKC over the whole "
                    "route; also the deepest draft with a window of --hours per day. Writes -o DIR whole.",
        epilog="examples:\n"
               "  riverdepth windows demo-survey/out --tide demo-survey/tide_tables \\\n"
               "      --template demo-survey/template.csv \\\n"
               "      --draft 6 --ukc 10% --speed 3 --squat-coefficient 0.02 --from 2026-03-14 --to 2026-03-15 "
               "-o windows/\n"
               "  riverdepth windows out/ --tide gauge.csv --channel-width 150 --draft 6 --ukc 0.5 --speed 2.5 \\\n"
               "      --direction down --from 2026-03-14T00:00Z --to 2026-03-21T00:00Z --width-share 0.5 -o week/\n\n"
               "--ukc 0.8 is metres, --ukc 10% a share of the draft. --from/--to bound the start times (UTC) at the "
               "route's start:\nthe downstream end going up, the upstream end going down; the tide must cover them "
               "plus the time under way.")
    p.add_argument("folder", metavar="FOLDER", help="output folder of `riverdepth process` (read only)")
    p.add_argument("--tide", required=True, metavar="SOURCE", help="tide-table directory (gauges.csv: tables, series, "
                                                                   "harmonics, constant …) or a single gauge file")
    p.add_argument("--draft", required=True, type=float, metavar="M", help="static draft of the vessel, m")
    p.add_argument("--ukc", required=True, metavar="M|%", help="required under-keel clearance: metres (0.8) or a "
                                                               "share of the draft (10%%)")
    p.add_argument("--speed", required=True, type=float, metavar="M/S", help="speed over the ground, m/s")
    p.add_argument("--squat-coefficient", type=float, default=0.0, metavar="C",
                   help="squat (m) = C × speed² (m/s), as vessel.squat_coefficient (default 0: no squat)")
    p.add_argument("--direction", choices=("up", "down"), default="up",
                   help="up: from the downstream end (default); down: from the upstream end")
    p.add_argument("--from", dest="start", required=True, metavar="ISO", help="first start time (UTC)")
    p.add_argument("--to", dest="end", required=True, metavar="ISO", help="last start time (UTC)")
    p.add_argument("--step", default="10min", help="start-time step before the edges are refined (default 10min)")
    p.add_argument("--hours", type=float, default=2.0, metavar="N",
                   help="window length for the deepest draft per day (default 2 h)")
    g = p.add_argument_group("the channel (one of --template or --channel-width)")
    g.add_argument("--template", metavar="CSV|GPKG", help="channel template: the route follows its bottom width")
    g.add_argument("--channel-width", type=float, metavar="M", help="channel width about the centreline (or about "
                                                                    "--axis-offset), m")
    g.add_argument("--axis-offset", type=float, default=0.0, metavar="M",
                   help="with --channel-width: its axis offset from the centreline, + left facing upstream (default 0)")
    g.add_argument("--route", type=float, nargs=2, metavar=("FROM_KM", "TO_KM"),
                   help="the route's chainage range (default: the template's, or where the survey covers the channel)")
    g.add_argument("--width-share", type=float, default=1.0, metavar="F",
                   help="depth available over this share of the channel width (Fraser River style; default 1: "
                        "the least depth)")
    g.add_argument("--reach", type=float, metavar="M",
                   help=f"chainage length of a reach (default {DredgeSettings.condition_reach_m:g} m)")
    g.add_argument("--coverage-min", type=float, metavar="SHARE",
                   help="a reach covered less than this is short of coverage "
                        f"(default {DredgeSettings.coverage_min:g})")
    g.add_argument("--uncovered", choices=("refuse", "exclude", "least", "design"), default="refuse",
                   help="reaches short of coverage: refuse (default), exclude them, use their least covered depth, or "
                        "the template's design depth where shallower")
    p.add_argument("--depart", metavar="ISO", help="a start time to draw along the route with the best one "
                                                   "(default: the worst start time)")
    p.add_argument("--beyond", choices=choices("tide", "beyond_gauges"), default=TideSettings.beyond_gauges,
                   help="beyond the end gauges: hold the nearest gauge or give no level")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="folder for the windows products")
    _common(p)
    p.set_defaults(func=cmd_windows)


#: what each subcommand writes: (its argument, a folder?); each is checked writable before any work starts
WRITES = {cmd_process: [("output", True)], cmd_demo: [("folder", True)], cmd_simulate: [("folder", True)],
          cmd_grid: [("folder", True)], cmd_report: [("folder", True)],
          cmd_dredge: [("folder", True), ("output", True)], cmd_windows: [("output", True)],
          cmd_change: [("output", True)],
          cmd_tide_series: [("output", False)], cmd_tide_plot: [("output", False)],
          cmd_centreline_fit: [("output", False)], cmd_chainage: [("output", False)]}

#: exit codes: 0 done, 1 no subcommand (help), 2 an error (one line), 130 interrupted (Ctrl-C), 141 the reader of
#: standard output went away (``| head``), as for a program stopped by SIGPIPE
EXIT_ERROR, EXIT_INTERRUPTED, EXIT_BROKEN_PIPE = 2, 130, 141


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 1
    level = logging.ERROR if args.quiet else [logging.WARNING, logging.INFO, logging.DEBUG][min(args.verbose, 2)]
    logging.basicConfig(level=level, format="riverdepth: %(levelname)s: %(message)s")
    try:
        for name, folder in WRITES.get(args.func, []):
            if getattr(args, name, None):
                check_writable(getattr(args, name), folder=folder)
        code = args.func(args)
        sys.stdout.flush()  # a reader gone away shows here, not at exit
        return code
    except RiverdepthError as exc:
        if args.debug:
            raise
        print(f"riverdepth: error: {exc}", file=sys.stderr)
        return EXIT_ERROR
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # nothing more to write at exit either
        return EXIT_BROKEN_PIPE
    except OSError as exc:  # disk full, permissions, … where no riverdepth message says more
        if args.debug:
            raise
        print(f"riverdepth: error: {exc.filename + ': ' if exc.filename else ''}{os_error_reason(exc)}",
              file=sys.stderr)
        return EXIT_ERROR
    except ImportError as exc:  # Ctrl-C while a command's libraries load: a C extension reports it this way
        if not isinstance(exc.__cause__ or exc.__context__, KeyboardInterrupt):
            raise
        print("riverdepth: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except KeyboardInterrupt as exc:
        state = getattr(exc, "folder_state", None)  # set by the output folder being written (products.folder)
        print(f"riverdepth: interrupted{'; ' + state if state else ''}", file=sys.stderr)
        return EXIT_INTERRUPTED


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
