"""Score the tide methods on real data: Vlissingen 2019, the official 10-minute prediction as truth.

Reads the Rijkswaterstaat DIA files of ../shared/data/tide (hatyan test data, GPL-3.0, used as reference
data; times MET = UTC+1, converted to UTC by the reader) and prints, side by side, the RMS and maximum
error against the series of

  (a) the sine half-wave between the official high and low waters (riverdepth's tables method);
  (b) the shape-aware interpolation, shapes learnt from January only (series + January's extremes),
      applied between the extremes of February–December;
  (c) UTide harmonic constants from January only, predicting February–December (and, for contrast,
      with K2, P1, ν2, L2 inferred from their neighbours);

all scored on February–December (the sine also over the whole year). Skips with a message when the data
are absent. Run: ``python scripts/score_tide_vlissingen.py [--json]``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from riverdepth.io.tides import read_extremes_file, read_series_file
from riverdepth.tide import HarmonicSource, ShapeSource, TableSource, learn_shape
from riverdepth.tide.shape import table_events_over

DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "tide"
#: end of the learning month (UTC): January 2019 in MET ends at 2019-01-31T23:00Z
JAN_END = np.datetime64("2019-01-31T23:00", "ns")


def _score(level, truth):
    e = level - truth
    ok = np.isfinite(e)
    return {"rms_m": float(np.sqrt(np.mean(e[ok] ** 2))), "max_m": float(np.max(np.abs(e[ok]))), "n": int(ok.sum()),
            "missing": int((~ok).sum())}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", type=Path, default=DATA, help=f"folder with VLISSGN_ext.txt and VLISSGN_pre.txt ({DATA})")
    ap.add_argument("--json", action="store_true", help="also print the numbers as JSON")
    args = ap.parse_args(argv)
    ext, pre = args.data / "VLISSGN_ext.txt", args.data / "VLISSGN_pre.txt"
    if not (ext.exists() and pre.exists()):
        print(f"skipped: Vlissingen DIA files not found in {args.data} (need VLISSGN_ext.txt and VLISSGN_pre.txt)")
        return 0

    g = read_extremes_file(ext)
    s = read_series_file(pre)
    print(f"Vlissingen 2019: {g.times.size} extremes, {s.times.size} 10-min values "
          f"({s.times[0]}Z..{s.times[-1]}Z, UTC from MET), heights m above {s.datum}")
    jan = s.times < JAN_END
    rest = ~jan
    truth_rest = s.levels_m[rest]

    results, timing = {}, {}
    t0 = time.perf_counter()
    table = TableSource.from_gauge(g)
    results["(a) sine half-wave, whole year"] = _score(table.level(s.times), s.levels_m)
    results["(a) sine half-wave"] = _score(table.level(s.times[rest]), truth_rest)
    timing["(a)"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    events = table_events_over(table, s.times[0], s.times[jan][-1])
    model = learn_shape(s.times[jan], s.levels_m[jan], events, trained_on="Vlissingen January 2019")
    shape = ShapeSource.from_gauge(g, model)
    results["(b) shape-aware, learnt Jan"] = _score(shape.level(s.times[rest]), truth_rest)
    model_own = learn_shape(s.times[jan], s.levels_m[jan], trained_on="January series' own extremes")
    results["(b') shape-aware, Jan, series' own extremes"] = _score(
        ShapeSource.from_gauge(g, model_own).level(s.times[rest]), truth_rest)
    timing["(b)"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    harm = HarmonicSource.from_series("Vlissingen", s.times[jan], s.levels_m[jan], latitude_deg=s.latitude_deg)
    results["(c) UTide harmonics, Jan"] = _score(harm.level(s.times[rest]), truth_rest)
    timing["(c)"] = time.perf_counter() - t0
    harm_inf = HarmonicSource.from_series("Vlissingen", s.times[jan], s.levels_m[jan], latitude_deg=s.latitude_deg,
                                          infer=True)
    results["(c') UTide, Jan, K2/P1/NU2/L2 inferred"] = _score(harm_inf.level(s.times[rest]), truth_rest)

    sigma = {"(a)": table.sigma_m, "(b)": shape.sigma_m, "(c)": harm.sigma_m}
    print(f"\nscored on February–December ({int(rest.sum())} values) unless stated; error = method − official series")
    print(f"{'method':46s} {'RMS m':>8s} {'max m':>8s}")
    ref = results["(a) sine half-wave"]["rms_m"]
    for label, v in results.items():
        print(f"{label:46s} {v['rms_m']:8.4f} {v['max_m']:8.3f}   ({v['rms_m'] / ref:.2f} × sine)")
    print(f"\n{model.describe()}")
    print(f"harmonic: {len(harm.coef['name'])} constituents from {harm.extra['analysed_days']} days; fit RMS "
          f"{harm.fit_rms_m:.3f} m on January")
    print("stated σ (sigma_m): " + ", ".join(f"{k} {v:.3f} m" for k, v in sigma.items()))
    print("target for (b): RMS <= 0.10 m — " + ("met" if results["(b) shape-aware, learnt Jan"]["rms_m"] <= 0.10
                                                  else "NOT met"))
    print("time: " + ", ".join(f"{k} {v:.2f} s" for k, v in timing.items()))
    if args.json:
        print(json.dumps({"results": results, "sigma_m": sigma}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
