"""Score the tide sources on the simulated river: tide at the boat against the simulator's truth.

Simulates the demo survey day and an earlier day (``--days-before``, default 4: its series do not overlap
the survey day) and scores RiverTide along the river with the gauges as

* tables   — the day's high/low-water tables, sine half-wave (riverdepth's tables method);
* shape    — the same tables, shape-aware, each gauge's shape learned from its own series of the earlier day;
* series   — the gauges' true 10-minute series of the day (what a gauge that records would give);
* shape, a month — shapes learnt from the 30 days of gauge records before the survey day's tables
  (the simulator's true level at each gauge, 10-minute samples);
* harmonic — UTide constants from the earlier day's ~3.5-day series (too short: shown for contrast),
  and from the same month of records;

against the true tide at every ping (truth/pings.csv: true chainage and time). Also prints each method's
error at the gauges themselves, and how often |error| < 2σ (σ = TideResult.uncertainty_m).

    python scripts/score_tide_simulated.py [--seed 2026] [--days-before 4] [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from riverdepth.io.tides import read_series_file, read_tide_tables
from riverdepth.sim import SimConfig, simulate_day
from riverdepth.tide import HarmonicSource, RiverTide, SeriesSource, ShapeSource, TableSource, learn_shape


def _stats(err, sigma):
    ok = np.isfinite(err)
    e = err[ok]
    return {"n": int(ok.sum()), "missing": int((~ok).sum()), "rms_m": float(np.sqrt(np.mean(e ** 2))),
            "max_m": float(np.max(np.abs(e))), "mean_sigma_m": float(np.nanmean(sigma[ok])),
            "within_2sigma": float(np.mean(np.abs(e) < 2 * sigma[ok]))}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--days-before", type=float, default=4.0, help="the earlier day the shapes are learnt from")
    ap.add_argument("--keep", metavar="DIR", help="simulate into DIR and keep it (default: a temporary folder)")
    ap.add_argument("--json", action="store_true", help="also print the numbers as JSON")
    args = ap.parse_args(argv)

    tmp = tempfile.TemporaryDirectory() if args.keep is None else None
    root = Path(args.keep or tmp.name)
    base = SimConfig(seed=args.seed)
    start = np.datetime64(base.start_utc, "s")
    earlier = str(start - np.timedelta64(int(round(args.days_before * 86400)), "s"))
    t0 = time.perf_counter()
    day = simulate_day(root / "day", base)
    prev = simulate_day(root / "earlier", base.replace(start_utc=earlier))
    print(f"simulated the survey day ({base.start_utc}Z) and an earlier day ({earlier}Z) in "
          f"{time.perf_counter() - t0:.1f} s")

    chain = {g["name"]: g["chainage_m"] for g in day.stats["gauges"]}
    tables = read_tide_tables(day.paths["tide_tables"])
    pings = pd.read_csv(day.paths["pings"])
    s = pings.chainage_m.to_numpy()
    t = pd.to_datetime(pings.time_utc, utc=True).dt.tz_localize(None).to_numpy("datetime64[ns]")
    truth = pings.tide_m.to_numpy()

    def series_of(res, name):
        return read_series_file(res.paths[f"tide_series_{name}"], name)

    models = {}
    for g in tables:
        ser = series_of(prev, g.name)
        models[g.name] = learn_shape(ser.times, ser.levels_m, trained_on=f"{g.name}, {earlier[:10]}")
    month_end = np.datetime64(day.stats["tide"]["tables_span_utc"][0][:16], "m") - np.timedelta64(1, "D")
    t_month = np.arange(month_end - np.timedelta64(30, "D"), month_end, np.timedelta64(10, "m")).astype("datetime64[ns]")
    month = {name: day.river.tide(c, t_month) for name, c in chain.items()}
    models_month = {name: learn_shape(t_month, h, trained_on=f"{name}, 30 days") for name, h in month.items()}
    builds = {
        "tables (sine)": lambda: [TableSource.from_gauge(g) for g in tables],
        "shape (learnt earlier day)": lambda: [ShapeSource.from_gauge(g, models[g.name]) for g in tables],
        "shape (learnt a month)": lambda: [ShapeSource.from_gauge(g, models_month[g.name]) for g in tables],
        "series (gauges record)": lambda: [SeriesSource.from_series(series_of(day, g.name)) for g in tables],
        "harmonic (earlier 3.5 d)": lambda: [HarmonicSource.from_series(
            g.name, series_of(prev, g.name).times, series_of(prev, g.name).levels_m, latitude_deg=g.latitude_deg)
            for g in tables],
        "harmonic (a month)": lambda: [HarmonicSource.from_series(g.name, t_month, month[g.name],
                                                                  latitude_deg=g.latitude_deg) for g in tables],
    }
    rows, at_gauges = {}, {}
    for label, build in builds.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sources = build()
        rt = RiverTide(sources, [chain[x.name] for x in sources])
        t1 = time.perf_counter()
        r = rt.level(s, t)
        dt = time.perf_counter() - t1
        rows[label] = {**_stats(r.level_m - truth, r.uncertainty_m), "level_s": round(dt, 3)}
        errs = {}
        for src in sources:
            ser = series_of(day, src.name)
            inside = (ser.times >= t.min()) & (ser.times <= t.max())
            e = src.level(ser.times[inside]) - ser.levels_m[inside]
            errs[src.name] = float(np.sqrt(np.nanmean(e ** 2)))
        at_gauges[label] = errs | {"sigma_m": {x.name: round(x.sigma_m, 4) for x in sources}}

    print(f"\ntide at the boat vs truth: {len(s)} pings, chainage {np.nanmin(s) / 1000:.1f}–{np.nanmax(s) / 1000:.1f} km, "
          f"gauges at {', '.join(f'{k} {v / 1000:.1f} km' for k, v in chain.items())}")
    print(f"{'method':28s} {'RMS m':>8s} {'max m':>8s} {'mean σ m':>9s} {'|e|<2σ':>7s} {'missing':>8s} {'level() s':>9s}")
    ref = rows["tables (sine)"]["rms_m"]
    for label, v in rows.items():
        print(f"{label:28s} {v['rms_m']:8.4f} {v['max_m']:8.4f} {v['mean_sigma_m']:9.4f} {v['within_2sigma']:7.1%} "
              f"{v['missing']:8d} {v['level_s']:9.3f}   ({v['rms_m'] / ref:.2f} × tables)")
    print("\nRMS error (m) at the gauges over the survey hours, and each method's σ:")
    for label, v in at_gauges.items():
        print(f"  {label:28s} " + ", ".join(f"{k} {e:.4f} (σ {v['sigma_m'][k]:.3f})" for k, e in v.items() if k != "sigma_m"))
    if args.json:
        print(json.dumps({"at_boat": rows, "at_gauges": at_gauges}, indent=2))
    if tmp is not None:
        tmp.cleanup()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
