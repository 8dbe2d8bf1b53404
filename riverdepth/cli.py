"""The ``riverdepth`` command: one function per subcommand, shared options defined once."""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from pathlib import Path

from . import __version__
from .errors import RiverdepthError

log = logging.getLogger("riverdepth")

EPILOG = """\
typical day:
  riverdepth demo                                  simulate a survey day into demo-survey/ and process it
  riverdepth inspect raw/sounder.log               what is in a raw log before you process it
  riverdepth process survey.toml -o out/           reduce the day to chart datum; open out/survey.gpkg in QGIS

errors are one line; add --debug for the full traceback.
"""


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    p.add_argument("-q", "--quiet", action="store_true", help="only errors; no progress bar")
    p.add_argument("--debug", action="store_true", help="show Python tracebacks on errors")


def _summary_lines(summary: dict) -> list[str]:
    p = summary["pings"]
    lines = [f"pings: {p['total']} — {p['usable']} usable, {p['flagged']} flagged, {p['rejected_layer']} not positioned (layer 'rejected')"]
    flagged = {k: v for k, v in p["per_flag"].items() if v}
    if flagged:
        lines.append("flags: " + ", ".join(f"{k} {v}" for k, v in flagged.items()))
    for name, info in summary.get("passes", {}).items():
        lines.append(f"pass {name}: {info['start'][11:19]}–{info['end'][11:19]} UTC, km {info['chainage_km'][0]:.1f}–{info['chainage_km'][1]:.1f}")
    ag = summary.get("cd_height_pass_agreement")
    if ag and ag["per_5km"]:
        worst = max(abs(r["mean_m"]) for r in ag["per_5km"])
        lines.append(f"CD height from GNSS, pass-to-pass difference: worst 5-km mean {worst:.3f} m")
    tr = summary.get("truth")
    if tr:
        b, d = tr["bed_elevation"], tr["depth_cd"]
        lines.append(f"vs truth: bed elevation RMS {b['rms_m']:.3f} m, depth below CD RMS {d['rms_m']:.3f} m, "
                     f"tide at boat RMS {tr['tide_at_boat']['rms_m']:.3f} m")
    return lines


def cmd_process(args) -> int:
    from .pipeline import process

    t0 = time.perf_counter()
    result = process(args.config, args.output, overwrite=args.overwrite, progress=not args.quiet,
                     products=args.products)
    if not args.quiet:
        for line in _summary_lines(result.summary):
            print(line)
        print(f"wrote {args.output}/ (survey.gpkg, profile.csv, profile.png, summary.json) in {time.perf_counter() - t0:.1f} s")
        print(f"next: open {Path(args.output) / 'survey.gpkg'} in QGIS, {Path(args.output) / 'profile.png'} in an image viewer")
    return 0


def cmd_demo(args) -> int:
    from .pipeline import process
    from .products import check_outputs
    from .simulate import SimConfig, simulate_day

    folder = Path(args.folder)
    out = folder / "out"
    if (folder / "survey.toml").exists() and not args.overwrite:
        raise RiverdepthError(f"{folder}: already holds a survey; pass --overwrite to regenerate it or give another folder")
    check_outputs(out, overwrite=True)
    t0 = time.perf_counter()
    if not args.quiet:
        print(f"simulating a survey day into {folder}/ …", flush=True)
    simulate_day(folder, SimConfig(seed=args.seed))
    t1 = time.perf_counter()
    result = process(folder / "survey.toml", out, overwrite=True, progress=not args.quiet)
    t2 = time.perf_counter()
    if not args.quiet:
        for line in _summary_lines(result.summary):
            print(line)
        print(f"simulated in {t1 - t0:.1f} s, processed in {t2 - t1:.1f} s")
        print(f"raw logs, tide tables and survey.toml: {folder}/   products: {out}/")
        print(f"next: riverdepth inspect {folder / 'raw' / 'sounder.log'}   |   "
              f"riverdepth process {folder / 'survey.toml'} -o out/")
    return 0


def cmd_inspect(args) -> int:
    from .inspect import format_report, inspect_log

    reports = [inspect_log(path) for path in args.logs]
    if args.json:
        print(json.dumps(reports[0] if len(reports) == 1 else reports, indent=2, default=str))
    else:
        print("\n\n".join(format_report(r) for r in reports))
    return 0


def cmd_simulate(args) -> int:
    from .simulate import SimConfig, simulate_day

    folder = Path(args.folder)
    if (folder / "survey.toml").exists() and not args.overwrite:
        raise RiverdepthError(f"{folder}: already holds a survey; pass --overwrite to regenerate it")
    simulate_day(folder, SimConfig(seed=args.seed))
    if not args.quiet:
        print(f"wrote {folder}/ — next: riverdepth process {folder / 'survey.toml'} -o out/")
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
                                   "and write survey.gpkg, profile.csv, profile.png and summary.json.")
    p.add_argument("config", metavar="SURVEY_TOML", help="survey configuration (see README, 'survey.toml')")
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder (created if missing)")
    p.add_argument("--overwrite", action="store_true", help="replace existing products in DIR")
    p.add_argument("--products", nargs="+", choices=["gpkg", "profile_csv", "profile_png", "summary"],
                   help="write only these products (default: all)")
    _common(p)
    p.set_defaults(func=cmd_process)

    p = sub.add_parser("demo", help="simulate a realistic survey day and process it",
                       description="Write a simulated survey day (raw NMEA and RTKLIB logs, tide tables, survey.toml "
                                   "and the simulator's truth) into FOLDER, then process it into FOLDER/out.")
    p.add_argument("folder", nargs="?", default="demo-survey", metavar="FOLDER", help="default: demo-survey")
    p.add_argument("--seed", type=int, default=2026, help="simulation seed (default 2026)")
    p.add_argument("--overwrite", action="store_true", help="regenerate FOLDER if it already holds a survey")
    _common(p)
    p.set_defaults(func=cmd_demo)

    p = sub.add_parser("inspect", help="report what is in raw logs (NMEA 0183 or RTKLIB .pos)",
                       description="Counts per sentence type, time span, checksum failures, unparseable lines and "
                                   "time anomalies of each LOG.")
    p.add_argument("logs", nargs="+", metavar="LOG")
    p.add_argument("--json", action="store_true", help="machine-readable JSON instead of a table")
    _common(p)
    p.set_defaults(func=cmd_inspect)

    p = sub.add_parser("simulate", help="only write a simulated survey day (no processing)")
    p.add_argument("folder", metavar="FOLDER")
    p.add_argument("--seed", type=int, default=2026)
    p.add_argument("--overwrite", action="store_true")
    _common(p)
    p.set_defaults(func=cmd_simulate)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 1
    level = logging.ERROR if args.quiet else [logging.WARNING, logging.INFO, logging.DEBUG][min(args.verbose, 2)]
    logging.basicConfig(level=level, format="riverdepth: %(levelname)s: %(message)s")
    try:
        return args.func(args)
    except RiverdepthError as exc:
        if args.debug:
            raise
        print(f"riverdepth: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("riverdepth: interrupted; products already written are intact (outputs are replaced atomically)",
              file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
