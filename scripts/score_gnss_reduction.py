"""Reduce the demo day twice — tide tables, and GNSS + a CD separation model from an earlier day — and compare.

    python scripts/score_gnss_reduction.py [WORKDIR]

Simulates an earlier survey day (other seed, three days before, other tide phase), processes it with
tide tables to build its ``cd_separation.csv``, then processes the demo day in ``tide.mode = "gnss"``
with that model while keeping the tables, so the summary compares both reductions; prints both against
the simulator's truth.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

from riverdepth.pipeline import process
from riverdepth.sim import SimConfig, simulate_day


def main(work: Path) -> None:
    earlier, today = work / "earlier", work / "today"
    simulate_day(earlier, SimConfig(seed=11, start_utc="2026-03-10T20:10:00"))
    simulate_day(today, SimConfig())
    process(earlier / "survey.toml", earlier / "out", overwrite=True)
    model = earlier / "out" / "cd_separation.csv"
    text = (today / "survey.toml").read_text().replace(
        'beyond_gauges = "hold"', f'beyond_gauges = "hold"\nmode = "gnss"\nseparation_model = "{model}"')
    (today / "survey_gnss.toml").write_text(text)
    tables = process(today / "survey.toml").summary
    gnss = process(today / "survey_gnss.toml").summary
    comp = gnss["reduction_comparison"]
    print("depth below CD against truth (RMS / mean, m):")
    for name, s in (("tide tables", tables), ("GNSS + separation model", gnss)):
        d = s["truth"]["depth_cd"]
        print(f"  {name:26s} {d['rms_m']:.4f} / {d['mean_m']:+.4f}   (tide at boat RMS {s['truth']['tide_at_boat']['rms_m']:.4f})")
    print(f"GNSS − tables: mean {comp['mean_m']:+.4f} m, std {comp['std_m']:.4f} m, combined 1σ {comp['combined_sigma_mean_m']:.4f} m; "
          f"within 1σ {comp['within_1_sigma']:.1%}, within 2σ {comp['within_2_sigma']:.1%}")
    print(json.dumps(comp["per_reach"], indent=1))


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="rd-gnss-")))
