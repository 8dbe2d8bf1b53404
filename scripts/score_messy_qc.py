"""Score the QC filters of riverdepth.soundings.qc on a messy simulated day against the simulator's truth.

    python scripts/score_messy_qc.py [FOLDER] [--short]

Simulates ``SimConfig.messy()`` (or a 1.3-h version with --short) into FOLDER (default: a temporary
folder), processes it, then runs the filters as pure functions on the soundings — depth gate, multiple
echoes, spikes, GNSS quality of the bracketing .pos epochs, repeated logger stamps — and prints, per truth
status, how many pings the filter meant for it caught, and how many good pings any of them flagged.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from riverdepth.flags import Flag
from riverdepth.io.ppk import read_pos
from riverdepth.pipeline import process
from riverdepth.position import timebase
from riverdepth.position.gnss import flags_at, gnss_quality
from riverdepth.sim import SimConfig, simulate_day
from riverdepth.sim.config import MESSY
from riverdepth.soundings import qc

SHORT = dict(start_km=8.0, turn_km=1.0, end_km=8.0, stop_km=4.0, stop_minutes=5.0, idle_start_s=60.0,
             idle_end_s=60.0, outage_start_km=6.5, outage_minutes=3.0)
TARGET = {"dropout": Flag.NO_DEPTH | Flag.DEPTH_GATE, "second_echo": Flag.MULTIPLE_ECHO, "spike": Flag.SPIKE,
          "float_fix": Flag.GNSS_FLOAT, "single_fix": Flag.GNSS_SINGLE, "duplicate_time": Flag.TIME_SUSPECT}
BAD_SOUNDING = (Flag.NO_DEPTH | Flag.DEPTH_GATE | Flag.MULTIPLE_ECHO | Flag.SPIKE | Flag.GNSS_FLOAT | Flag.GNSS_DGPS
                | Flag.GNSS_SINGLE | Flag.GNSS_STD | Flag.TIME_SUSPECT)


def filter_flags(folder: Path) -> tuple[np.ndarray, pd.Series]:
    """Flags from the qc filters on the processed day, and the truth status per ping."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        res = process(folder / "survey.toml")
    s = res.soundings
    cfg = res.config
    t, d = s.time.to_numpy(), s.depth_raw_m.to_numpy()
    flags = qc.depth_gate(d, cfg.qc.min_depth_m, cfg.qc.max_depth_m)
    usable = flags == 0
    draft = cfg.vessel.transducer[2] - cfg.vessel.waterline_z
    flags[qc.multiple_echoes(t, d, usable, draft=draft)] |= Flag.MULTIPLE_ECHO
    flags[qc.spikes(t, d, flags == 0)] |= Flag.SPIKE
    for key in ("port_pos", "starboard_pos"):
        sol = read_pos(getattr(cfg.gnss, key))
        order, _ = timebase.sort_unique(sol.time)
        epoch = gnss_quality(sol.q[order], sol.ns[order], sol.sdu[order], sdn=sol.sdn[order], sde=sol.sde[order])
        flags |= flags_at(sol.time[order], epoch, t)
    stamp = t + np.timedelta64(int(round(cfg.sounder.latency_s * 1e9)), "ns")
    flags[1:][np.diff(stamp) == np.timedelta64(0, "ns")] |= Flag.TIME_SUSPECT  # a stamp equal to the one before
    truth = pd.read_csv(folder / "truth" / "pings.csv").status
    return flags, truth


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", nargs="?")
    ap.add_argument("--short", action="store_true", help="a 1.3-h day near the mouth instead of the full day")
    a = ap.parse_args(argv)
    folder = Path(a.folder) if a.folder else Path(tempfile.mkdtemp(prefix="messy-"))
    cfg = SimConfig(**{**SHORT, **{k: v for k, v in MESSY.items() if k != "outage_minutes"}}) if a.short else SimConfig.messy()
    t0 = time.perf_counter()
    simulate_day(folder, cfg)
    flags, status = filter_flags(folder)
    st = status.to_numpy()
    print(f"{folder}: {st.size} pings ({time.perf_counter() - t0:.1f} s)")
    bad_n = caught = 0
    for name, target in TARGET.items():
        sel = st == name
        hit = int(((flags[sel] & target) != 0).sum())
        bad_n, caught = bad_n + int(sel.sum()), caught + hit
        print(f"  {name:15s} {int(sel.sum()):7d} injected  {hit:7d} caught by {Flag(target).name}")
    good = st == "good"
    false = int(((flags[good] & BAD_SOUNDING) != 0).sum())
    print(f"  bad soundings caught: {caught}/{bad_n} = {100 * caught / max(bad_n, 1):.2f} %")
    print(f"  good soundings flagged: {false}/{int(good.sum())} = {100 * false / max(int(good.sum()), 1):.3f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
