"""Benchmark riverdepth's NMEA reader against pynmea2 on a synthetic survey log.

Writes a log of ``--lines`` lines (default 300 000: per second GGA, RMC, ZDA, VTG, HDT, HDG and 10 depth
sentences, some with empty depth fields) to a temporary folder, then times ``read_nmea`` on it and
``pynmea2.parse`` on each of its lines (checksums verified by both).

pynmea2 is only a benchmark peer, not a dependency: install it with ``pip install '.[bench]'``.

    python scripts/bench_nmea.py [--lines N] [--logger] [--repeat R]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from riverdepth.io.nmea import format_sentence, read_nmea


def _dm(value: float, lat: bool) -> tuple[str, str]:
    hemi = ("N" if value >= 0 else "S") if lat else ("E" if value >= 0 else "W")
    v = abs(value)
    deg = int(v)
    return f"{deg:0{2 if lat else 3}d}{(v - deg) * 60:07.4f}", hemi


def synthetic_log(n_lines: int, *, logger: bool = False, seed: int = 1) -> list[str]:
    """Lines of a plausible survey log starting 2026-03-13 23:50 UTC (so it crosses midnight)."""
    rng = np.random.default_rng(seed)
    t0 = np.datetime64("2026-03-13T23:50:00", "ms")
    lines: list[str] = []
    lat, lon = -0.55, 117.25
    k = 0
    while len(lines) < n_lines:
        t = t0 + np.timedelta64(k, "s")
        iso = str(t)
        hms = iso[11:13] + iso[14:16] + iso[17:19] + ".00"
        ddmmyy = iso[8:10] + iso[5:7] + iso[2:4]
        lat += 1e-5
        lon += 2e-5
        la, ns = _dm(lat, True)
        lo, ew = _dm(lon, False)
        block = [
            format_sentence("GPGGA", [hms, la, ns, lo, ew, 4, 14, "0.8", f"{rng.normal(2, .1):.3f}", "M", "47.1",
                                      "M", "1.0", "0000"]),
            format_sentence("GPRMC", [hms, "A", la, ns, lo, ew, "4.1", "63.4", ddmmyy, "", "", "D"]),
            format_sentence("GPZDA", [hms, iso[8:10], iso[5:7], iso[0:4], "00", "00"]),
            format_sentence("GPVTG", ["63.4", "T", "", "M", "4.1", "N", "7.6", "K", "D"]),
            format_sentence("GPHDT", [f"{rng.uniform(0, 360):.1f}", "T"]),
            format_sentence("SDHDG", [f"{rng.uniform(0, 360):.1f}", "", "", "1.3", "E"]),
        ]
        for j in range(10):
            d = rng.uniform(2, 12)
            dropout = rng.random() < 0.02
            if j % 2:
                block.append(format_sentence("SDDPT", ["" if dropout else f"{d:.2f}", "0.40", ""]))
            else:
                block.append(format_sentence("SDDBT", ["" if dropout else f"{d / 0.3048:.1f}", "f",
                                                       "" if dropout else f"{d:.2f}", "M",
                                                       "" if dropout else f"{d / 1.8288:.1f}", "F"]))
        if logger:
            block = [f"{t + np.timedelta64(i * 60, 'ms')}Z {s}" for i, s in enumerate(block)]
        lines.extend(block)
        k += 1
    return lines[:n_lines]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lines", type=int, default=300_000)
    ap.add_argument("--logger", action="store_true", help="prefix every line with an ISO 8601 logger time")
    ap.add_argument("--repeat", type=int, default=3, help="best of R runs for read_nmea")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.nmea"
        path.write_text("\n".join(synthetic_log(args.lines, logger=args.logger)) + "\n", encoding="ascii")
        best = float("inf")
        for _ in range(args.repeat):
            t = time.perf_counter()
            log = read_nmea(path)
            best = min(best, time.perf_counter() - t)
        assert log.reconcile()
        print(f"read_nmea: {log.total_lines} lines, {len(log.all_depths)} depths, {len(log.fixes)} fixes "
              f"in {best:.3f} s (best of {args.repeat})")
        try:
            import pynmea2
        except ImportError:
            print("pynmea2 not installed: pip install '.[bench]'")
            return
        t = time.perf_counter()
        n_ok = 0
        with open(path, encoding="ascii") as fh:
            for line in fh:
                line = line.strip()
                if line:
                    if args.logger:
                        line = line.split(" ", 1)[1]
                    pynmea2.parse(line, check=True)
                    n_ok += 1
        peer = time.perf_counter() - t
        print(f"pynmea2.parse: {n_ok} sentences in {peer:.3f} s")
        print(f"ratio pynmea2 / read_nmea: {peer / best:.1f}x")


if __name__ == "__main__":
    main()
