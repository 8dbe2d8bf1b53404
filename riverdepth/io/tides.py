"""Tide-table directories: a ``gauges.csv`` index and one high/low-water file per gauge.

Format (see README, "Tide tables")::

    gauges.csv   name,latitude_deg,longitude_deg,datum,file[,chainage_m]
    <file>       time_utc,kind,height_m     (kind HW or LW; ISO 8601 times; metres above the datum)

Lines starting with ``#`` are comments. A gauge file may also hold several gauges with a leading
``gauge`` column (as in the Mahakam example); then only the rows of that gauge are used.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputFileError, InputFormatError
from .atomic import atomic_write_text

__all__ = ["Gauge", "read_tide_tables", "write_tide_tables", "parse_utc"]

_INDEX = "gauges.csv"
_INDEX_COLUMNS = ("name", "latitude_deg", "longitude_deg", "datum", "file")


@dataclass
class Gauge:
    """One tide gauge and its predicted high and low waters (sorted by time)."""

    name: str
    latitude_deg: float
    longitude_deg: float
    datum: str
    times: np.ndarray  # datetime64[ns], UTC
    heights: np.ndarray  # metres above datum
    kinds: np.ndarray  # "HW" / "LW"
    chainage_m: float = float("nan")
    source: str = ""
    extra: dict = field(default_factory=dict)


def parse_utc(text: str, *, where: str = "") -> np.datetime64:
    """ISO 8601 time (``Z``, ``+hh:mm`` or naive = UTC) → ``datetime64[ns]`` UTC."""
    s = text.strip()
    offset = np.timedelta64(0, "m")
    if s.endswith(("Z", "z")):
        s = s[:-1]
    elif len(s) > 6 and s[-6] in "+-" and s[-3] == ":" and "T" in s:
        sign = 1 if s[-6] == "+" else -1
        offset = np.timedelta64(sign * (int(s[-5:-3]) * 60 + int(s[-2:])), "m")
        s = s[:-6]
    try:
        return np.datetime64(s, "ns") - offset
    except ValueError:
        raise InputFormatError(f"{where}: {text!r} is not an ISO 8601 time such as 2026-03-14T05:12Z") from None


def _rows(path: Path):
    """Yield (line_number, dict) from a CSV with '#' comments."""
    try:
        fh = open(path, newline="", encoding="utf-8-sig")
    except OSError as exc:
        raise InputFileError(f"{path}: cannot open tide table ({exc.strerror})") from None
    with fh:
        lines = [(i, ln) for i, ln in enumerate(fh, 1) if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise InputFormatError(f"{path}: empty tide table (expected a header line and rows)")
    reader = csv.reader([ln for _, ln in lines])
    header = [h.strip().lower() for h in next(reader)]
    for (lineno, _), row in zip(lines[1:], reader):
        if len(row) != len(header):
            raise InputFormatError(f"{path}:{lineno}: {len(row)} fields, header has {len(header)} ({','.join(header)})")
        yield lineno, dict(zip(header, (c.strip() for c in row)))


def _read_extremes(path: Path, gauge: str):
    times, heights, kinds = [], [], []
    for lineno, row in _rows(path):
        if "gauge" in row and row["gauge"] != gauge:
            continue
        where = f"{path}:{lineno}"
        for col in ("time_utc", "kind", "height_m"):
            if col not in row:
                raise InputFormatError(f"{path}: missing column {col!r} (expected time_utc,kind,height_m)")
        kind = row["kind"].upper()
        if kind not in ("HW", "LW"):
            raise InputFormatError(f"{where}: kind {row['kind']!r} is not HW or LW")
        try:
            h = float(row["height_m"])
        except ValueError:
            raise InputFormatError(f"{where}: height_m {row['height_m']!r} is not a number") from None
        times.append(parse_utc(row["time_utc"], where=where))
        heights.append(h)
        kinds.append(kind)
    if len(times) < 2:
        raise InputFormatError(f"{path}: gauge {gauge!r} has {len(times)} high/low waters; need at least 2")
    t = np.array(times, dtype="datetime64[ns]")
    order = np.argsort(t, kind="stable")
    return t[order], np.array(heights)[order], np.array(kinds)[order]


def read_tide_tables(directory) -> list[Gauge]:
    """Read a tide-table directory (``gauges.csv`` + one file per gauge)."""
    directory = Path(directory)
    index = directory / _INDEX if directory.is_dir() else directory
    if not index.exists():
        raise InputFileError(f"{directory}: no {_INDEX} (a tide-table directory needs an index of gauges)")
    gauges = []
    for lineno, row in _rows(index):
        missing = [c for c in _INDEX_COLUMNS if c not in row]
        if missing:
            raise InputFormatError(f"{index}: missing column(s) {', '.join(missing)} (expected {','.join(_INDEX_COLUMNS)}[,chainage_m])")
        try:
            lat, lon = float(row["latitude_deg"]), float(row["longitude_deg"])
            ch = float(row["chainage_m"]) if row.get("chainage_m") else float("nan")
        except ValueError:
            raise InputFormatError(f"{index}:{lineno}: latitude/longitude/chainage must be numbers") from None
        t, h, k = _read_extremes(index.parent / row["file"], row["name"])
        gauges.append(Gauge(row["name"], lat, lon, row["datum"], t, h, k, ch, str(index.parent / row["file"])))
    if not gauges:
        raise InputFormatError(f"{index}: lists no gauges")
    return gauges


def write_tide_tables(directory, gauges: list[Gauge], *, header_comment: str = "") -> None:
    """Write gauges as a tide-table directory (times to the minute, heights to the cm)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    with_chainage = any(np.isfinite(g.chainage_m) for g in gauges)
    index_rows = []
    for g in gauges:
        fname = f"{g.name}.csv"
        lines = [f"# {header_comment}"] if header_comment else []
        lines.append("time_utc,kind,height_m")
        for t, k, h in zip(np.datetime_as_string(g.times, unit="m"), g.kinds, g.heights):
            lines.append(f"{t}Z,{k},{h:.2f}")
        atomic_write_text(directory / fname, "\n".join(lines) + "\n")
        row = [g.name, f"{g.latitude_deg:.6f}", f"{g.longitude_deg:.6f}", g.datum, fname]
        if with_chainage:
            row.append(f"{g.chainage_m:.1f}" if np.isfinite(g.chainage_m) else "")
        index_rows.append(",".join(row))
    head = ",".join(_INDEX_COLUMNS + (("chainage_m",) if with_chainage else ()))
    atomic_write_text(directory / _INDEX, "\n".join([head, *index_rows]) + "\n")
