"""Survey lines of a day: the track split at turns into runs of nearly constant course, each labelled
``cross`` (across the river), ``long`` (along it) or ``oblique``, and matched to a planned line when a plan is
given; each ping takes its epoch's line.

Straightness is judged in river coordinates (chainage s, offset n): a long line that follows the river's bends
keeps a constant course *relative to the centreline*, so it stays one line. The relative course θ (0° =
upstream, 180° = downstream, +90° = towards the left bank) is the direction of the (s, n) displacement over a
centred window of ``smooth_s``. An epoch is in a turn where θ changes faster than ``turn_rate_deg_s`` over that
window (tight turns: a U-turn between cross-section lines), or faster than ``sweep_rate_deg_s`` over the
longer window ``sweep_s`` while also changing at that rate over ``smooth_s`` (wide turns, e.g. a U-turn across
the river at the end of a pass, slow enough to pass for steering wobble over a few seconds). Slow epochs
(``min_speed_ms``: stops, drifting) and GNSS gaps over ``max_gap_s`` are not on a line either. A line is a run
of the remaining epochs at least ``min_length_m`` long over the ground. Its kind comes from the angle between
its (s, n) chord and the centreline: over ``cross_min_deg`` → ``cross``, under ``long_max_deg`` → ``long``,
between → ``oblique`` (still a survey line: a diagonal check line, say). Epochs and pings in no line get line
0 and kind ''.

Without a centreline (an area survey, ``centreline=None``) the same rules run on x, y: θ is the course over
ground, every line has kind ``area``, its direction is the compass course of its chord (``"course 045°"``) and
its chainage and offset columns are NaN.

A plan (:func:`read_plan`: GeoJSON, GeoPackage or any GDAL vector format through pyogrio, or CSV) holds one
line per planned line with its ``name`` and ``kind``; each survey line takes the planned line nearest to it —
the median distance of points along the survey line, at most ``plan_tolerance_m`` — among those of a
compatible kind (a long line never follows a planned cross line, nor the other way), or ''.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import geopandas as gpd
import numpy as np
import pandas as pd
import shapely

from ..errors import InputFileError, InputFormatError
from ..geodesy import WGS84
from ..io.vectors import LATLON_COLUMNS
from ..labels import labels
from ..utc import seconds_since

__all__ = ["SurveyLines", "split_lines", "assign_lines", "read_plan", "along_lines", "LINE_COLUMNS", "KINDS",
           "AREA_KIND"]

KINDS = ("cross", "long", "oblique")
AREA_KIND = "area"  # the kind of every line of an area survey (no river to be across or along)
#: columns of :attr:`SurveyLines.table` (geometry: a shapely LineString in the centreline's CRS)
LINE_COLUMNS = ("survey_line", "line_kind", "start_time", "end_time", "duration_s", "chainage_start_m",
                "chainage_end_m", "chainage_min_m", "chainage_max_m", "offset_start_m", "offset_end_m", "length_m",
                "mean_speed_ms", "angle_deg", "direction", "epochs", "planned_line", "plan_distance_m", "geometry")


@dataclass(frozen=True)
class SurveyLines:
    """Per epoch the survey line (``epoch_line``, 0 = none) and kind (``epoch_kind``, '' = none); ``table``:
    one row per line (:data:`LINE_COLUMNS`)."""

    epoch_line: np.ndarray
    epoch_kind: np.ndarray
    table: pd.DataFrame


def _window(t, seg_start, seg_end, width_s):
    """Index bounds of a centred window of ``width_s`` around each sample, inside its segment."""
    lo = np.maximum(np.searchsorted(t, t - width_s / 2), seg_start)
    hi = np.minimum(np.searchsorted(t, t + width_s / 2, "right") - 1, seg_end)
    return lo, hi


def _rate(theta, t, lo, hi):
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(hi > lo, (theta[hi] - theta[lo]) / (t[hi] - t[lo]), 0.0)


def split_lines(epochs: pd.DataFrame, centreline, *, plan: gpd.GeoDataFrame | None = None,
                min_length_m: float = 50.0, min_speed_ms: float = 0.8, max_gap_s: float = 3.0,
                smooth_s: float = 10.0, turn_rate_deg_s: float = 1.5, sweep_s: float = 60.0,
                sweep_rate_deg_s: float = 0.5, cross_min_deg: float = 60.0, long_max_deg: float = 30.0,
                plan_tolerance_m: float = 10.0, crs=None) -> SurveyLines:
    """Split the GNSS epochs (``time``, ``x``, ``y``, ``speed_ms``; in time order) into survey lines.

    ``centreline`` is a :class:`~riverdepth.centreline.line.Centreline` (chainage and offset of the epochs), or
    None for an area survey (lines in x, y; ``crs``: the epochs' CRS, for the plan); ``plan`` planned lines as
    :func:`read_plan` gives them. See the module docstring for the rules.
    """
    m = len(epochs)
    epoch_line = np.zeros(m, np.int64)
    epoch_kind = np.full(m, "", dtype=object)
    time = epochs.time.to_numpy()
    x_all, y_all = epochs.x.to_numpy(float), epochs.y.to_numpy(float)
    if m < 3:
        return SurveyLines(epoch_line, epoch_kind, _table([]))
    area = centreline is None
    s_all, n_all = (x_all, y_all) if area else centreline.locate(x_all, y_all, time=time)[:2]
    t_all = seconds_since(time, time[0])
    speed = np.nan_to_num(epochs.speed_ms.to_numpy(float))
    ok = np.isfinite(s_all) & np.isfinite(n_all) & np.isfinite(t_all) & (speed >= min_speed_ms)
    idx = np.flatnonzero(ok)
    if idx.size < 3:
        return SurveyLines(epoch_line, epoch_kind, _table([]))
    t, s, n, x, y = t_all[idx], s_all[idx], n_all[idx], x_all[idx], y_all[idx]
    # segments: consecutive usable epochs with no gap over max_gap_s (a slow epoch or a GNSS gap splits)
    brk = np.r_[True, (np.diff(t) > max_gap_s) | (np.diff(idx) > 1)]
    seg = np.cumsum(brk) - 1
    starts = np.flatnonzero(brk)
    ends = np.r_[starts[1:], idx.size] - 1
    seg_start, seg_end = starts[seg], ends[seg]
    # relative course over the short window, unwrapped, and its rates over the short and the long window
    lo, hi = _window(t, seg_start, seg_end, smooth_s)
    theta = np.degrees(np.arctan2(n[hi] - n[lo], s[hi] - s[lo]))
    theta = np.degrees(np.unwrap(np.radians(theta)))
    rate = np.abs(_rate(theta, t, lo, hi))
    lo_c, hi_c = _window(t, seg_start, seg_end, sweep_s)
    sweep = np.abs(_rate(theta, t, lo_c, hi_c))
    turn = (rate > turn_rate_deg_s) | ((sweep > sweep_rate_deg_s) & (rate > sweep_rate_deg_s)) | (hi == lo)
    # runs of non-turn epochs inside a segment
    on = ~turn
    new = on & np.r_[True, ~on[:-1] | brk[1:]]
    run = np.where(on, np.cumsum(new) - 1, -1)
    n_runs = int(new.sum())
    rows = []
    if n_runs:
        step = np.r_[0.0, np.hypot(np.diff(x), np.diff(y))]
        step[new] = 0.0                                    # a run's length starts at its first epoch
        sel = np.flatnonzero(on)
        r = run[sel]
        length = np.bincount(r, weights=step[sel], minlength=n_runs)
        first = np.flatnonzero(new)
        last = np.flatnonzero(on & np.r_[new[1:] | ~on[1:], True])  # runs are contiguous blocks
        count = last - first + 1
        keep = (length >= min_length_m) & (count >= 3)
        ds, dn = s[last] - s[first], n[last] - n[first]
        angle = np.degrees(np.arctan2(np.abs(dn), np.abs(ds)))
        kind = np.where(angle > cross_min_deg, "cross", np.where(angle < long_max_deg, "long", "oblique"))
        if area:  # (s, n) = (x, y): the "angle" is that of the chord to the x axis, and there is no river
            kind[:] = AREA_KIND
            course = np.mod(np.degrees(np.arctan2(ds, dn)), 360.0)  # clockwise from grid north
        number = np.cumsum(keep)
        for k in np.flatnonzero(keep):
            a, b = first[k], last[k]
            epoch_line[idx[a:b + 1]] = number[k]
            epoch_kind[idx[a:b + 1]] = kind[k]
            dur = float(t[b] - t[a])
            geom = shapely.simplify(shapely.LineString(np.column_stack([x[a:b + 1], y[a:b + 1]])), 0.2)
            if area:
                direction = f"course {course[k]:03.0f}°"
            elif kind[k] == "long":
                direction = "upstream" if ds[k] > 0 else "downstream"
            elif kind[k] == "cross":
                direction = "to left bank" if dn[k] > 0 else "to right bank"
            else:
                direction = ("upstream" if ds[k] > 0 else "downstream") + (" to left" if dn[k] > 0 else " to right")
            if area:
                sa, sb, na, nb = (np.nan,) * 4
            else:
                sa, sb, na, nb = float(s[a]), float(s[b]), float(n[a]), float(n[b])
            rows.append({
                "survey_line": int(number[k]), "line_kind": str(kind[k]), "start_time": time[idx[a]],
                "end_time": time[idx[b]], "duration_s": round(dur, 3), "chainage_start_m": sa,
                "chainage_end_m": sb, "chainage_min_m": np.nan if area else float(s[a:b + 1].min()),
                "chainage_max_m": np.nan if area else float(s[a:b + 1].max()), "offset_start_m": na,
                "offset_end_m": nb, "length_m": float(length[k]),
                "mean_speed_ms": float(length[k] / dur) if dur > 0 else np.nan,
                "angle_deg": np.nan if area else float(angle[k]), "direction": direction, "epochs": int(b - a + 1),
                "planned_line": "", "plan_distance_m": np.nan, "geometry": geom})
    table = _table(rows)
    if plan is not None and len(table):
        _match_plan(table, plan, crs if area else centreline.crs, plan_tolerance_m)
    return SurveyLines(epoch_line, epoch_kind, table)


def _table(rows) -> pd.DataFrame:
    table = pd.DataFrame(rows, columns=list(LINE_COLUMNS))
    if not rows:
        table = table.astype({"survey_line": np.int64, "epochs": np.int64})
        table["start_time"] = table["start_time"].astype("datetime64[ns]")
        table["end_time"] = table["end_time"].astype("datetime64[ns]")
    return table


def _match_plan(table: pd.DataFrame, plan: gpd.GeoDataFrame, crs, tolerance_m: float, samples: int = 25) -> None:
    """Fill ``planned_line`` and ``plan_distance_m`` of ``table`` in place (see the module docstring)."""
    planned = plan.to_crs(crs) if plan.crs is not None else plan
    geoms = planned.geometry.to_numpy()
    pkind = planned["kind"].astype(str).str.lower().to_numpy()
    pname = planned["name"].astype(str).to_numpy()
    lines = table.geometry.to_numpy()
    pts = shapely.line_interpolate_point(lines[:, None], np.linspace(0.0, 1.0, samples)[None, :], normalized=True)
    dist = shapely.distance(pts[:, :, None], geoms[None, None, :])       # line × sample × planned line
    med = np.median(dist, axis=1)
    kind = table.line_kind.to_numpy()
    compatible = ((kind[:, None] == pkind[None, :]) | np.isin(kind, ("oblique", AREA_KIND))[:, None]
                  | ~np.isin(pkind, KINDS)[None, :])
    med = np.where(compatible, med, np.inf)
    best = np.argmin(med, axis=1)                                        # ties: the first planned line
    d = med[np.arange(len(table)), best]
    hit = d <= tolerance_m
    table["planned_line"] = np.where(hit, pname[best], "")
    table["plan_distance_m"] = np.where(hit, np.round(d, 3), np.nan)


def assign_lines(epochs: pd.DataFrame, lines: SurveyLines, sound: pd.DataFrame):
    """Survey line and kind of every ping: those of the epoch just before it (as passes); unpositioned pings
    get line 0 and kind ''. Returns ``(ping_line, ping_kind)``."""
    k = np.clip(np.searchsorted(epochs.time.to_numpy(), sound.time.to_numpy(), "right") - 1, 0, len(epochs) - 1)
    positioned = sound.positioned.to_numpy(bool) if "positioned" in sound else np.ones(len(sound), bool)
    ping_line = np.where(positioned, lines.epoch_line[k], 0)
    kinds, codes = np.unique(np.append(lines.epoch_kind.astype(str), ""), return_inverse=True)
    ping_kind = labels(np.where(positioned, codes[:-1][k], codes[-1]), kinds)
    return ping_line, ping_kind


def along_lines(table: pd.DataFrame, line, x, y) -> np.ndarray:
    """Distance (m) of each point along its survey line (``line``: its number, 0 = none → NaN), measured on
    the line's geometry from its start: the abscissa of a profile along the line."""
    line = np.asarray(line, np.int64)
    out = np.full(line.size, np.nan)
    if not len(table):
        return out
    numbers = table.survey_line.to_numpy(np.int64)
    order = np.argsort(numbers, kind="stable")
    on = np.flatnonzero(np.isin(line, numbers) & np.isfinite(x) & np.isfinite(y))
    if on.size:
        row = order[np.searchsorted(numbers[order], line[on])]
        out[on] = shapely.line_locate_point(table.geometry.to_numpy()[row],
                                            shapely.points(np.asarray(x)[on], np.asarray(y)[on]))
    return out


# ------------------------------------------------------------------------------------ reading a plan


def read_plan(path, *, layer: str | None = None) -> gpd.GeoDataFrame:
    """Planned lines: a GeoDataFrame with ``name``, ``kind`` ('' when the file has none) and LineString
    geometry, in the file's CRS (WGS 84 for CSV).

    - GIS files (GeoJSON, GeoPackage, Shapefile, ...; read through pyogrio): the line features of the first
      layer or ``layer``, with a ``name`` field (any case) and optionally ``kind``.
    - CSV: either one line a row, ``name,kind,lat1,lon1,lat2,lon2`` (a straight line between two points), or
      one vertex a row, ``name,kind`` and a latitude/longitude pair (``latitude_deg,longitude_deg``, ``lat,lon``
      or ``latitude,longitude``): the rows of one name, in file order, are its vertices. WGS 84 degrees.
    """
    path = Path(path)
    if not path.is_file():
        raise InputFileError(f"{path}: no such plan file (planned survey lines: GeoJSON, GeoPackage or CSV)")
    if path.suffix.lower() in (".csv", ".txt"):
        return _read_plan_csv(path)
    try:
        df = gpd.read_file(path, layer=layer, engine="pyogrio")
    except Exception as exc:  # pyogrio's DataSourceError/DataLayerError and friends
        raise InputFormatError(f"{path}: cannot read planned lines ({exc})") from None
    cols = {c.lower(): c for c in df.columns}
    if "name" not in cols:
        raise InputFormatError(f"{path}: the planned lines need a 'name' field; fields are {list(df.columns)}")
    lines = df.geometry.geom_type.isin(["LineString", "MultiLineString"]).to_numpy()
    if not lines.any():
        raise InputFormatError(f"{path}: no LineString features (planned survey lines)")
    out = gpd.GeoDataFrame({"name": df[cols["name"]].astype(str).to_numpy()[lines],
                            "kind": (df[cols["kind"]].fillna("").astype(str).str.lower().to_numpy()[lines]
                                     if "kind" in cols else "")},
                           geometry=df.geometry.to_numpy()[lines], crs=df.crs)
    return out.reset_index(drop=True)


def _read_plan_csv(path: Path) -> gpd.GeoDataFrame:
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            rows = [r for r in csv.reader(ln for ln in fh if ln.strip() and not ln.lstrip().startswith("#"))]
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read ({exc})") from None
    if len(rows) < 2:
        raise InputFormatError(f"{path}: no planned lines (a header and one row a line or a vertex)")
    header = [h.strip().lower() for h in rows[0]]
    body = pd.DataFrame([r + [""] * (len(header) - len(r)) for r in rows[1:]], columns=header)
    if "name" not in header:
        raise InputFormatError(f"{path}: no 'name' column in header {rows[0]}")
    kind = body["kind"].str.strip().str.lower() if "kind" in header else pd.Series([""] * len(body))

    def num(col):
        v = pd.to_numeric(body[col].str.strip(), errors="coerce").to_numpy(float)
        lim = 90.0 if col.startswith("lat") else 360.0
        bad = ~(np.abs(v) <= lim)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise InputFormatError(f"{path}:{i + 2}: {col} = {body[col].iloc[i]!r} is not a number of degrees")
        return v

    if {"lat1", "lon1", "lat2", "lon2"} <= set(header):
        la1, lo1, la2, lo2 = (num(c) for c in ("lat1", "lon1", "lat2", "lon2"))
        geoms = shapely.linestrings(np.stack([np.column_stack([lo1, la1]), np.column_stack([lo2, la2])], axis=1))
        return gpd.GeoDataFrame({"name": body["name"].str.strip().to_numpy(), "kind": kind.to_numpy()},
                                geometry=geoms, crs=WGS84)
    for lat_name, lon_name in LATLON_COLUMNS:
        if lat_name in header and lon_name in header:
            break
    else:
        raise InputFormatError(f"{path}: expected columns lat1,lon1,lat2,lon2 (one line a row) or a latitude/"
                               f"longitude pair (one vertex a row) in header {rows[0]}")
    lat, lon = num(lat_name), num(lon_name)
    names = body["name"].str.strip()
    order = pd.unique(names)
    code = pd.Categorical(names, categories=order).codes
    counts = np.bincount(code, minlength=len(order))
    if (counts < 2).any():
        raise InputFormatError(f"{path}: planned line {order[np.argmax(counts < 2)]!r} has fewer than 2 vertices")
    srt = np.argsort(code, kind="stable")
    geoms = shapely.linestrings(np.column_stack([lon, lat])[srt], indices=code[srt])
    first = np.searchsorted(code[srt], np.arange(len(order)))
    return gpd.GeoDataFrame({"name": np.asarray(order, object), "kind": kind.to_numpy()[srt][first]},
                            geometry=geoms, crs=WGS84)
