"""Tide-table directories and gauge files: a ``gauges.csv`` index plus one file per gauge.

``gauges.csv`` (one row per gauge; see README, "Tide sources")::

    name,latitude_deg,longitude_deg,datum,file[,chainage_m][,method][,<method columns>...]

The first five columns are the original format and stay valid on their own: without ``method`` every
gauge is a high/low-water table (``tables``). Optional columns (empty cell = default):

=====================  ==================================================================================
``chainage_m``         chainage of the gauge (m from the mouth); else its position is projected onto the
                       centreline (``centreline.csv`` in the directory, or the survey's)
``method`` (or         ``tables`` (default; sine half-wave between the extremes in ``file``), ``shape``
``kind``)              (shape-aware interpolation between the extremes in ``file``, learned from
                       ``series`` or from the ``reference`` gauge's series), ``series`` (a measured or
                       predicted time series in ``file``), ``harmonic`` (UTide analysis of the series in
                       ``file``, or saved constants ``.json``), ``secondary`` (from ``reference`` by the
                       offsets below), ``constant`` (``level_m`` at all times)
``series``             a series file (or a learned shape ``.json``) for ``shape``
``reference``          name of another gauge in this file (``shape``: learn from its series;
                       ``secondary``: the standard port)
``hw_time_offset_min``, ``lw_time_offset_min``     secondary port: minutes added to the reference's HW/LW times
``hw_height_offset_m``, ``lw_height_offset_m``     secondary port: metres added to its HW/LW heights ...
``hw_height_ratio``, ``lw_height_ratio``           ... after multiplying them by these (default 1)
``level_m``            ``constant``: the level (m above the datum)
``sigma_m``            the method's error at the gauge (1 σ, m), overriding the method's default
``max_gap_min``        ``series``: longest gap bridged by interpolation (default 3 sampling intervals)
``datum_shift_m``      metres added to every height read from ``file``/``series`` (e.g. NAP → chart datum)
=====================  ==================================================================================

Gauge files, recognised by their content (any of them may also be given alone to
:func:`riverdepth.tide.load_tide_source`):

* high/low waters, CSV: ``time_utc,kind,height_m`` (``kind`` HW or LW; double low waters as LW1, AG
  (the "agger", the small high between them), LW2);
* time series, CSV: ``time_utc,level_m`` (or ``time,level_m``, as ``riverdepth tide series`` writes);
* Rijkswaterstaat DIA extremes or series (:mod:`riverdepth.io.dia`; MET times are converted to UTC).

CSV times are ISO 8601 (``Z``, ``+hh:mm`` or naive = UTC), heights in metres above the datum. Lines
starting with ``#`` are comments. A CSV may also hold several gauges with a leading ``gauge`` column;
then only the rows of that gauge are used.
"""

from __future__ import annotations

import csv
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputFileError, InputFormatError, RiverdepthWarning
from .atomic import atomic_write_text
from .dia import is_dia, read_dia

__all__ = ["Gauge", "TideSeries", "GaugeSpec", "KINDS", "METHODS", "read_tide_tables", "write_tide_tables",
           "read_gauge_index", "read_gauge_file", "file_content", "warn_datum_mismatch", "read_extremes_file", "read_series_file", "write_series_csv",
           "parse_utc"]

_INDEX = "gauges.csv"
_INDEX_COLUMNS = ("name", "latitude_deg", "longitude_deg", "datum", "file")
#: kinds of extremes: high and low water, and a double low water (first LW, agger, second LW)
KINDS = ("HW", "LW", "LW1", "AG", "LW2")
_KIND_ALIASES = {"AGGER": "AG", "TOPAGGER": "AG"}
#: gauge methods of gauges.csv
METHODS = ("tables", "shape", "series", "harmonic", "secondary", "constant")
_FLOAT_COLUMNS = ("chainage_m", "hw_time_offset_min", "lw_time_offset_min", "hw_height_offset_m",
                  "lw_height_offset_m", "hw_height_ratio", "lw_height_ratio", "level_m", "sigma_m",
                  "max_gap_min", "datum_shift_m")
_KNOWN_COLUMNS = set(_INDEX_COLUMNS) | set(_FLOAT_COLUMNS) | {"method", "kind", "series", "reference"}


@dataclass
class Gauge:
    """One tide gauge and its predicted high and low waters (sorted by time)."""

    name: str
    latitude_deg: float
    longitude_deg: float
    datum: str
    times: np.ndarray  # datetime64[ns], UTC
    heights: np.ndarray  # metres above datum
    kinds: np.ndarray  # "HW" / "LW" (or LW1, AG, LW2 for a double low water)
    chainage_m: float = float("nan")
    source: str = ""
    extra: dict = field(default_factory=dict)


@dataclass
class TideSeries:
    """A measured or predicted water-level series at one gauge (UTC, metres above ``datum``; NaN = missing)."""

    name: str
    times: np.ndarray  # datetime64[ns], sorted, unique
    levels_m: np.ndarray
    datum: str = ""
    source: str = ""
    latitude_deg: float = float("nan")
    longitude_deg: float = float("nan")
    extra: dict = field(default_factory=dict)


@dataclass
class GaugeSpec:
    """One validated row of an extended ``gauges.csv`` (paths absolute; missing numbers NaN)."""

    name: str
    latitude_deg: float
    longitude_deg: float
    datum: str
    file: Path | None
    method: str = "tables"
    chainage_m: float = float("nan")
    series: Path | None = None
    reference: str | None = None
    hw_time_offset_min: float = 0.0
    lw_time_offset_min: float = 0.0
    hw_height_offset_m: float = 0.0
    lw_height_offset_m: float = 0.0
    hw_height_ratio: float = 1.0
    lw_height_ratio: float = 1.0
    level_m: float = float("nan")
    sigma_m: float = float("nan")
    max_gap_min: float = float("nan")
    datum_shift_m: float = 0.0
    where: str = ""


def parse_utc(text: str, *, where: str = "") -> np.datetime64:
    """ISO 8601 time (``Z``, ``+hh:mm`` or naive = UTC) → ``datetime64[ns]`` UTC."""
    s = text.strip()
    try:
        offset = np.timedelta64(0, "m")
        if s.endswith(("Z", "z")):
            s = s[:-1]
        elif len(s) > 6 and s[-6] in "+-" and s[-3] == ":" and "T" in s:
            sign = 1 if s[-6] == "+" else -1
            offset = np.timedelta64(sign * (int(s[-5:-3]) * 60 + int(s[-2:])), "m")
            s = s[:-6]
        if not s[:4].isdigit():
            raise ValueError(s)
        return np.datetime64(s, "ns") - offset
    except (ValueError, OverflowError, TypeError):
        raise InputFormatError(f"{where}: {text!r} is not an ISO 8601 time such as 2026-03-14T05:12Z") from None


def _lines(path: Path) -> list[tuple[int, str]]:
    try:
        fh = open(path, newline="", encoding="utf-8-sig")
    except OSError as exc:
        raise InputFileError(f"{path}: cannot open tide file ({exc.strerror})") from None
    with fh:
        lines = []
        i = 0
        try:
            for i, ln in enumerate(fh, 1):
                if ln.strip() and not ln.lstrip().startswith("#"):
                    if "\x00" in ln:
                        raise InputFormatError(f"{path}:{i}: NUL byte in a text file (is it binary?)")
                    lines.append((i, ln))
        except UnicodeDecodeError as exc:
            raise InputFormatError(f"{path}:{i + 1}: not UTF-8 text (byte {exc.object[exc.start:exc.start + 1]!r}); "
                                   "tide files are UTF-8 CSV or DIA") from None
    if not lines:
        raise InputFormatError(f"{path}: empty tide file (expected a header line and rows)")
    return lines


def _header(path: Path) -> list[str]:
    return [h.strip().lower() for h in next(csv.reader([_lines(path)[0][1]]))]


def _rows(path: Path):
    """Yield (line_number, dict) from a CSV with '#' comments."""
    lines = _lines(path)
    reader = csv.reader([ln for _, ln in lines])
    header = [h.strip().lower() for h in next(reader)]
    for (lineno, _), row in zip(lines[1:], reader):
        if len(row) != len(header):
            raise InputFormatError(f"{path}:{lineno}: {len(row)} fields, header has {len(header)} ({','.join(header)})")
        yield lineno, dict(zip(header, (c.strip() for c in row)))


def _kind(text: str, where: str) -> str:
    k = text.strip().upper()
    k = _KIND_ALIASES.get(k, k)
    if k not in KINDS:
        raise InputFormatError(f"{where}: kind {text!r} is not HW or LW (or LW1, AG, LW2 for a double low "
                               "water with its agger)")
    return k


def _time_column(row: dict, path: Path) -> str:
    for c in ("time_utc", "time"):
        if c in row:
            return c
    raise InputFormatError(f"{path}: no time_utc (or time) column; columns are {','.join(row)}")


def _read_extremes_csv(path: Path, gauge: str | None):
    times, heights, kinds = [], [], []
    for lineno, row in _rows(path):
        if gauge is not None and "gauge" in row and row["gauge"] != gauge:
            continue
        where = f"{path}:{lineno}"
        tc = _time_column(row, path)
        for col in ("kind", "height_m"):
            if col not in row:
                raise InputFormatError(f"{path}: missing column {col!r} (expected time_utc,kind,height_m)")
        kind = _kind(row["kind"], where)
        try:
            h = float(row["height_m"])
        except ValueError:
            raise InputFormatError(f"{where}: height_m {row['height_m']!r} is not a number") from None
        if not math.isfinite(h):
            raise InputFormatError(f"{where}: height_m {row['height_m']!r} is not a finite number")
        times.append(parse_utc(row[tc], where=where))
        heights.append(h)
        kinds.append(kind)
    what = f"gauge {gauge!r}" if gauge is not None else "the file"
    if len(times) < 2:
        raise InputFormatError(f"{path}: {what} has {len(times)} high/low waters; need at least 2")
    t = np.array(times, dtype="datetime64[ns]")
    order = np.argsort(t, kind="stable")
    return t[order], np.array(heights)[order], np.array(kinds, dtype="<U3")[order]


def _read_series_csv(path: Path, gauge: str | None):
    times, levels = [], []
    for lineno, row in _rows(path):
        if gauge is not None and "gauge" in row and row["gauge"] != gauge:
            continue
        where = f"{path}:{lineno}"
        tc = _time_column(row, path)
        if "level_m" not in row:
            raise InputFormatError(f"{path}: missing column 'level_m' (expected time_utc,level_m)")
        v = row["level_m"]
        try:
            h = float(v) if v not in ("", "nan", "NaN", "NA") else float("nan")
        except ValueError:
            raise InputFormatError(f"{where}: level_m {v!r} is not a number (leave it empty when missing)") from None
        times.append(parse_utc(row[tc], where=where))
        levels.append(h)
    if len(times) < 2:
        raise InputFormatError(f"{path}: {len(times)} values; a series needs at least 2")
    return np.array(times, dtype="datetime64[ns]"), np.array(levels, float)


def _sort_series(t: np.ndarray, h: np.ndarray, path) -> tuple[np.ndarray, np.ndarray]:
    order = np.argsort(t, kind="stable")
    t, h = t[order], h[order]
    dup = np.flatnonzero(t[1:] == t[:-1])
    if dup.size:
        i = int(dup[0])
        raise InputFormatError(f"{path}: time {t[i]}Z appears more than once in the series "
                               f"({dup.size} duplicate time(s)); each time needs one level")
    return t, h


def file_content(path) -> str:
    """``"extremes"`` or ``"series"``: what a gauge file holds, from its header (CSV) or its blocks (DIA)."""
    path = Path(path)
    if is_dia(path):
        return read_dia(path)[0].kind
    cols = _header(path)
    if "kind" in cols and "height_m" in cols:
        return "extremes"
    if "level_m" in cols:
        return "series"
    raise InputFormatError(f"{path}: header {','.join(cols)} is neither high/low waters (time_utc,kind,height_m) "
                           "nor a series (time_utc,level_m), and the file is not DIA")


def _dia_block(path: Path, kind: str, gauge: str | None):
    blocks = [b for b in read_dia(path) if b.kind == kind]
    if not blocks:
        other = "a time series" if kind == "extremes" else "high/low waters"
        raise InputFormatError(f"{path}: this DIA file holds {other}, not {kind}")
    stations = sorted({b.station for b in blocks})
    if gauge is not None and len(stations) > 1:
        mine = [b for b in blocks if gauge in (b.station, b.station_name)]
        if not mine:
            raise InputFormatError(f"{path}: DIA stations are {', '.join(stations)}; none is {gauge!r}")
        blocks = mine
    elif len(stations) > 1:
        raise InputFormatError(f"{path}: DIA file holds stations {', '.join(stations)}; name one in gauges.csv")
    return blocks


def read_extremes_file(path, gauge: str | None = None, *, datum_shift_m: float = 0.0) -> Gauge:
    """High and low waters of one gauge from a CSV (``time_utc,kind,height_m``) or DIA extremes file.

    ``gauge`` selects rows of a multi-gauge CSV (``gauge`` column) or a DIA station; the returned Gauge's
    name is ``gauge`` or the file's station (or the file's stem), lat/lon NaN unless the file gives them.
    """
    path = Path(path)
    if is_dia(path):
        blocks = _dia_block(path, "extremes", gauge)
        t = np.concatenate([b.times for b in blocks])
        h = np.concatenate([b.values_m for b in blocks])
        k = np.concatenate([b.kinds for b in blocks])
        if np.isnan(h).any():
            i = int(np.flatnonzero(np.isnan(h))[0])
            raise InputFormatError(f"{path}: extreme at {t[i]}Z has a missing height; every extreme needs one")
        order = np.argsort(t, kind="stable")
        b = blocks[0]
        return Gauge(gauge or b.station_name or b.station, b.latitude_deg, b.longitude_deg, b.datum,
                     t[order], h[order] + datum_shift_m, k[order], source=str(path),
                     extra={"station": b.station, "format": "DIA", "utc_from": "MET (UTC+1)"})
    if file_content(path) != "extremes":
        raise InputFormatError(f"{path}: holds a time series (time_utc,level_m), not high/low waters; "
                               "use method 'series' or 'harmonic' for it")
    t, h, k = _read_extremes_csv(path, gauge)
    return Gauge(gauge or path.stem, float("nan"), float("nan"), "", t, h + datum_shift_m, k, source=str(path))


def read_series_file(path, gauge: str | None = None, *, datum_shift_m: float = 0.0) -> TideSeries:
    """A water-level series from a CSV (``time_utc,level_m``) or a DIA series (UTC, metres; NaN = missing)."""
    path = Path(path)
    if is_dia(path):
        blocks = _dia_block(path, "series", gauge)
        t = np.concatenate([b.times for b in blocks])
        h = np.concatenate([b.values_m for b in blocks])
        t, h = _sort_series(t, h, path)
        b = blocks[0]
        return TideSeries(gauge or b.station_name or b.station, t, h + datum_shift_m, b.datum, str(path),
                          b.latitude_deg, b.longitude_deg,
                          extra={"station": b.station, "format": "DIA", "utc_from": "MET (UTC+1)",
                                 "missing": int(sum(x.missing for x in blocks)), "step_s": b.step_s})
    if file_content(path) != "series":
        raise InputFormatError(f"{path}: holds high/low waters (time_utc,kind,height_m), not a series; "
                               "use method 'tables' or 'shape' for it")
    t, h = _read_series_csv(path, gauge)
    t, h = _sort_series(t, h, path)
    return TideSeries(gauge or path.stem, t, h + datum_shift_m, "", str(path))


def read_gauge_file(path, gauge: str | None = None, *, datum_shift_m: float = 0.0) -> Gauge | TideSeries:
    """Whatever one gauge file holds: a :class:`Gauge` (high/low waters) or a :class:`TideSeries`."""
    if file_content(path) == "extremes":
        return read_extremes_file(path, gauge, datum_shift_m=datum_shift_m)
    return read_series_file(path, gauge, datum_shift_m=datum_shift_m)


def _float(row: dict, col: str, where: str, default: float) -> float:
    v = row.get(col, "")
    if v == "":
        return default
    try:
        x = float(v)
    except ValueError:
        raise InputFormatError(f"{where}: {col} {v!r} is not a number") from None
    if not math.isfinite(x):
        raise InputFormatError(f"{where}: {col} {v!r} must be a finite number")
    return x


def read_gauge_index(directory) -> list[GaugeSpec]:
    """The rows of a tide-table directory's ``gauges.csv`` (original or extended format), validated."""
    directory = Path(directory)
    index = directory / _INDEX if directory.is_dir() else directory
    if not index.exists():
        raise InputFileError(f"{directory}: no {_INDEX} (a tide-table directory needs an index of gauges)")
    specs: list[GaugeSpec] = []
    header_checked = False
    for lineno, row in _rows(index):
        where = f"{index}:{lineno}"
        if not header_checked:
            missing = [c for c in _INDEX_COLUMNS if c not in row]
            if missing:
                raise InputFormatError(f"{index}: missing column(s) {', '.join(missing)} (expected "
                                       f"{','.join(_INDEX_COLUMNS)}[,chainage_m][,method,...])")
            unknown = sorted(set(row) - _KNOWN_COLUMNS)
            if unknown:
                raise InputFormatError(f"{index}: unknown column(s) {', '.join(unknown)}; known columns are "
                                       f"{', '.join(sorted(_KNOWN_COLUMNS))}")
            header_checked = True
        name = row["name"]
        if not name:
            raise InputFormatError(f"{where}: empty gauge name")
        method = (row.get("method") or row.get("kind") or "tables").strip().lower()
        if method not in METHODS:
            raise InputFormatError(f"{where}: method {method!r} of gauge {name!r} is not one of {', '.join(METHODS)}")
        nan = float("nan")
        lat = _float(row, "latitude_deg", where, nan)
        lon = _float(row, "longitude_deg", where, nan)
        vals = {c: _float(row, c, where, d) for c, d in (
            ("chainage_m", nan), ("hw_time_offset_min", 0.0), ("lw_time_offset_min", 0.0),
            ("hw_height_offset_m", 0.0), ("lw_height_offset_m", 0.0), ("hw_height_ratio", 1.0),
            ("lw_height_ratio", 1.0), ("level_m", nan), ("sigma_m", nan), ("max_gap_min", nan),
            ("datum_shift_m", 0.0))}
        file = index.parent / row["file"] if row.get("file") else None
        series = index.parent / row["series"] if row.get("series") else None
        reference = row.get("reference") or None
        spec = GaugeSpec(name, lat, lon, row["datum"], file, method, series=series, reference=reference,
                         where=where, **vals)
        _check_spec(spec)
        specs.append(spec)
    if not specs:
        raise InputFormatError(f"{index}: lists no gauges")
    names = [s.name for s in specs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputFormatError(f"{index}: gauge name(s) {', '.join(dup)} listed more than once")
    for s in specs:
        if s.reference is not None and s.reference not in names:
            raise InputFormatError(f"{s.where}: reference {s.reference!r} of gauge {s.name!r} is not a gauge in "
                                   f"{index.name} ({', '.join(names)})")
        if s.reference == s.name:
            raise InputFormatError(f"{s.where}: gauge {s.name!r} cannot be its own reference")
    return specs


def _check_spec(s: GaugeSpec) -> None:
    w, m = s.where, s.method
    needs_file = m in ("tables", "shape", "series", "harmonic")
    if needs_file and s.file is None:
        raise InputFormatError(f"{w}: gauge {s.name!r} (method {m}) needs a file")
    if m in ("secondary", "constant") and s.file is not None:
        raise InputFormatError(f"{w}: gauge {s.name!r} (method {m}) takes no file; leave the file cell empty")
    if m == "shape" and (s.series is None) == (s.reference is None):
        raise InputFormatError(f"{w}: gauge {s.name!r} (method shape) needs exactly one of 'series' (a series "
                               "file or learned shape .json to learn from) or 'reference' (a gauge with a series)")
    if m == "secondary" and s.reference is None:
        raise InputFormatError(f"{w}: gauge {s.name!r} (method secondary) needs a 'reference' gauge (the standard port)")
    if m not in ("shape", "secondary") and s.reference is not None:
        raise InputFormatError(f"{w}: gauge {s.name!r}: 'reference' is used only by methods shape and secondary, not {m}")
    if m != "shape" and s.series is not None:
        raise InputFormatError(f"{w}: gauge {s.name!r}: 'series' is used only by method shape, not {m}")
    if m == "constant" and not math.isfinite(s.level_m):
        raise InputFormatError(f"{w}: gauge {s.name!r} (method constant) needs level_m")
    if m == "secondary" and not (s.hw_height_ratio > 0 and s.lw_height_ratio > 0):
        raise InputFormatError(f"{w}: gauge {s.name!r}: height ratios must be > 0, got "
                               f"{s.hw_height_ratio}, {s.lw_height_ratio}")
    if math.isfinite(s.sigma_m) and s.sigma_m < 0:
        raise InputFormatError(f"{w}: sigma_m {s.sigma_m} must be >= 0 (metres, 1 sigma)")
    if math.isfinite(s.max_gap_min) and s.max_gap_min <= 0:
        raise InputFormatError(f"{w}: max_gap_min {s.max_gap_min} must be > 0 (minutes)")


def read_tide_tables(directory) -> list[Gauge]:
    """Read a tide-table directory of high/low-water tables (``gauges.csv`` + one file per gauge).

    Every gauge must use method ``tables`` (the default); for the other methods use
    :func:`riverdepth.tide.load_tide_source` or :func:`riverdepth.tide.read_gauge_sources`.
    """
    gauges = []
    for s in read_gauge_index(directory):
        if s.method != "tables":
            raise InputFormatError(f"{s.where}: gauge {s.name!r} uses method {s.method!r}; read_tide_tables reads "
                                   "only high/low-water tables — use riverdepth.tide.load_tide_source for the others")
        g = read_extremes_file(s.file, s.name, datum_shift_m=s.datum_shift_m)
        warn_datum_mismatch(s, g.datum, s.file)
        extra = {"sigma_m": s.sigma_m} if math.isfinite(s.sigma_m) else {}
        gauges.append(Gauge(s.name, s.latitude_deg, s.longitude_deg, s.datum, g.times, g.heights, g.kinds,
                            s.chainage_m, str(s.file), extra))
    return gauges


def warn_datum_mismatch(spec: GaugeSpec, file_datum: str, path) -> None:
    """Warn when a gauge file states a datum other than gauges.csv's and no datum_shift_m is given."""
    if file_datum and spec.datum and file_datum.upper() != spec.datum.upper() and spec.datum_shift_m == 0:
        warnings.warn(f"{spec.where}: gauge {spec.name!r} is listed in datum {spec.datum!r} but {path} gives heights "
                      f"above {file_datum!r} and no datum_shift_m is set; heights are used as they are",
                      RiverdepthWarning, stacklevel=3)


def write_tide_tables(directory, gauges: list[Gauge], *, header_comment: str = "") -> None:
    """Write gauges as a tide-table directory (times to the minute, heights to the cm)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    with_chainage = any(np.isfinite(g.chainage_m) for g in gauges)
    index_rows = []
    for g in gauges:
        fname = f"{g.name}.csv"
        lines = [f"# {ln}" for ln in header_comment.splitlines()] if header_comment else []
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


def write_series_csv(path, times, levels_m, *, header_comment: str = "", time_column: str = "time",
                     decimals: int = 4) -> None:
    """Write a series as CSV ``time,level_m`` (ISO 8601 UTC to the second, NaN as an empty cell), atomically."""
    t = np.datetime_as_string(np.asarray(times, "datetime64[s]"), unit="s")
    h = np.asarray(levels_m, float)
    lines = [f"# {ln}" for ln in header_comment.splitlines()] if header_comment else []
    lines.append(f"{time_column},level_m")
    fmt = f"{{:.{decimals}f}}"
    lines += [f"{a}Z,{fmt.format(b) if np.isfinite(b) else ''}" for a, b in zip(t.tolist(), h.tolist())]
    atomic_write_text(path, "\n".join(lines) + "\n")
