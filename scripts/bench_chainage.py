"""Benchmark: riverdepth Centreline.locate against shapely.line_locate_point, in one run on one machine.

A 5,000-vertex meandering centreline (10 m vertices, 50 km, UTM coordinates) and 100,000 points scattered
up to 300 m either side of it (a river survey). Prints:

- the time of ``Centreline.locate`` (median of 3 runs, each on a fresh line: the index is built inside
  the timing) and of
  ``shapely.line_locate_point`` (one vectorised call, line prepared) on the same points, and their ratio;
- the largest chainage difference where the nearest segment is unambiguous — every segment within 1 mm of
  the nearest distance gives the same chainage to 1 mm (found by brute force over all segments);
- the time of ``Centreline.locate`` on 10,000,000 points (a fresh line again).

Usage: python scripts/bench_chainage.py [--points 100000] [--big 10000000] [--seed 1]
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np
import shapely

from riverdepth.centreline.line import Centreline
from riverdepth.centreline.index import segment_dist2

CRS = "EPSG:32750"


def meander_line(nvert: int = 5000, ds: float = 10.0):
    """Vertices of a meandering centreline: heading = sum of sinusoids of arc length (bends down to ~700 m radius)."""
    s = np.arange(nvert) * ds
    head = np.radians(290 + 50 * np.sin(2 * np.pi * s / 6000) + 25 * np.sin(2 * np.pi * s / 2300 + 1.0)
                      + 10 * np.sin(2 * np.pi * s / 900 + 2.0))
    x = 520000.0 + np.concatenate(([0.0], np.cumsum(np.sin(head[:-1]) * ds)))
    y = 9900000.0 + np.concatenate(([0.0], np.cumsum(np.cos(head[:-1]) * ds)))
    return x, y


def survey_points(x, y, n: int, rng, half_width: float = 300.0):
    """Points scattered uniformly up to ``half_width`` either side of random places on the line."""
    k = rng.integers(0, x.size - 1, n)
    t = rng.random(n)
    cx, cy = x[k] + t * (x[k + 1] - x[k]), y[k] + t * (y[k + 1] - y[k])
    return cx + rng.uniform(-half_width, half_width, n), cy + rng.uniform(-half_width, half_width, n)


def unambiguous(line: Centreline, px, py, tol: float = 1e-3) -> np.ndarray:
    """Mask of points whose segments within ``tol`` of the nearest distance all give the same chainage (±tol)."""
    x0, y0 = line.x[:-1], line.y[:-1]
    dx, dy = np.diff(line.x), np.diff(line.y)
    inv = 1.0 / (dx * dx + dy * dy)
    vc = line.vertex_chainage
    ok = np.empty(px.size, bool)
    for a in range(0, px.size, 200):  # brute force over all segments, 200 points at a time
        qx, qy = px[a:a + 200, None], py[a:a + 200, None]
        d = np.sqrt(segment_dist2(qx, qy, x0, y0, dx, dy, inv))
        t = np.clip(((qx - x0) * dx + (qy - y0) * dy) * inv, 0.0, 1.0)
        chain = vc[:-1] + t * np.sqrt(1.0 / inv)
        near = d <= d.min(axis=1, keepdims=True) + tol
        hi = np.where(near, chain, -np.inf).max(axis=1)
        lo = np.where(near, chain, np.inf).min(axis=1)
        ok[a:a + 200] = hi - lo <= tol
    return ok


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=100_000)
    ap.add_argument("--big", type=int, default=10_000_000)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    x, y = meander_line()
    px, py = survey_points(x, y, args.points, rng)
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, numpy {np.__version__}, "
          f"shapely {shapely.__version__} (GEOS {'.'.join(map(str, shapely.geos_version))})")
    print(f"centreline: {x.size} vertices, {Centreline(x, y, CRS).length / 1000:.1f} km; "
          f"{args.points:,} points within 300 m of it")

    cold = []
    for _ in range(3):  # a fresh line each time: the index is built inside the timing
        t0 = time.perf_counter()
        line = Centreline(x, y, CRS)
        ours, _, _ = line.locate(px, py)
        cold.append(time.perf_counter() - t0)
    t_ours = float(np.median(cold))
    t0 = time.perf_counter()
    line.locate(px, py)
    t_warm = time.perf_counter() - t0

    geom = shapely.linestrings(x, y)
    shapely.prepare(geom)
    pts = shapely.points(px, py)
    t0 = time.perf_counter()
    theirs = shapely.line_locate_point(geom, pts)
    t_shapely = time.perf_counter() - t0

    print(f"riverdepth Centreline.locate : {t_ours:8.3f} s (median of 3 on a fresh line, index built inside: "
          f"{', '.join(f'{t:.3f}' for t in cold)} s; {t_warm:.3f} s once built)")
    print(f"shapely.line_locate_point    : {t_shapely:8.3f} s (one vectorised call, prepared line)")
    print(f"ratio shapely / riverdepth   : {t_shapely / t_ours:8.1f} x  (target >= 100 x)")

    clear = unambiguous(line, px, py)
    diff = np.abs(ours - theirs)
    print(f"max chainage difference      : {diff[clear].max() * 1000:8.2g} mm over {clear.sum():,} points with an "
          f"unambiguous nearest segment (target <= 1 mm); {int((~clear).sum())} ambiguous points, "
          f"max difference there {diff[~clear].max() if (~clear).any() else 0.0:.3f} m")

    if args.big:
        del pts
        bx, by = survey_points(x, y, args.big, rng)
        t0 = time.perf_counter()
        Centreline(x, y, CRS).locate(bx, by)
        t_big = time.perf_counter() - t0
        print(f"riverdepth on {args.big:,} points: {t_big:8.2f} s (index built inside; target <= 10 s)")


if __name__ == "__main__":
    main()
