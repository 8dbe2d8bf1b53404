"""Nearest approach: when and how close each pass came to each gauge and landmark.

The track of a pass is the polyline of its GNSS epochs (the vessel reference point, 1 Hz), broken where
epochs are more than ``max_gap_s`` apart (an outage is not a straight run). For every target the closest
point of approach (CPA) is found on every segment of the pass — the foot of the perpendicular, clamped to
the segment — and the nearest one kept; its time, speed and heading are interpolated along the segment.
``at_pass_end`` marks a CPA at the first or last epoch of the pass: the boat turned or stopped before it
came abeam, so the "approach" is only the pass's end.

Landmarks (bridge piers, jetties, …) come from a CSV ``name,latitude_deg,longitude_deg[,kind]`` (WGS 84
degrees; ``#`` lines are comments), the same convention as the tide tables' ``gauges.csv``.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputFileError, InputFormatError
from ..utc import seconds_since

__all__ = ["read_landmarks", "gauge_targets", "nearest_approach", "pass_times", "APPROACH_COLUMNS"]

#: columns of the nearest-approach table, in order
APPROACH_COLUMNS = ["target", "kind", "pass", "pass_name", "time_utc", "distance_m", "at_pass_end", "side",
                    "relative_bearing_deg", "speed_ms", "heading_deg", "boat_chainage_m", "target_chainage_m",
                    "target_offset_m", "boat_x", "boat_y", "target_x", "target_y"]


def read_landmarks(path) -> pd.DataFrame:
    """Landmarks as a DataFrame ``name, kind, longitude_deg, latitude_deg`` (see module docstring)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise InputFileError(f"{path}: no such landmarks file (products.landmarks; a CSV with "
                             "name,latitude_deg,longitude_deg[,kind])") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read the landmarks file ({exc})") from None
    lines = [(i, ln) for i, ln in enumerate(text.splitlines(), 1) if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise InputFormatError(f"{path}: no landmarks (expected a header name,latitude_deg,longitude_deg[,kind])")
    header = [h.strip().lower() for h in next(csv.reader([lines[0][1]]))]
    need = ("name", "latitude_deg", "longitude_deg")
    missing = [c for c in need if c not in header]
    if missing:
        raise InputFormatError(f"{path}: line {lines[0][0]}: header {','.join(header)} lacks {', '.join(missing)}; "
                               "expected name,latitude_deg,longitude_deg[,kind]")
    rows = []
    for lineno, ln in lines[1:]:
        cells = [c.strip() for c in next(csv.reader([ln]))]
        if len(cells) < len(header):
            raise InputFormatError(f"{path}: line {lineno}: {len(cells)} fields, the header has {len(header)}")
        rec = dict(zip(header, cells))
        try:
            lat, lon = float(rec["latitude_deg"]), float(rec["longitude_deg"])
        except ValueError:
            raise InputFormatError(f"{path}: line {lineno}: latitude_deg={rec['latitude_deg']!r}, longitude_deg="
                                   f"{rec['longitude_deg']!r}; expected decimal degrees") from None
        if not (-90 <= lat <= 90 and -180 <= lon <= 360):
            raise InputFormatError(f"{path}: line {lineno}: latitude {lat} / longitude {lon} out of range "
                                   "(latitude −90..90, longitude −180..360 degrees)")
        if not rec["name"]:
            raise InputFormatError(f"{path}: line {lineno}: empty name")
        rows.append({"name": rec["name"], "kind": rec.get("kind") or "landmark", "longitude_deg": lon,
                     "latitude_deg": lat})
    return pd.DataFrame(rows, columns=["name", "kind", "longitude_deg", "latitude_deg"])


def gauge_targets(gauges) -> pd.DataFrame:
    """Tide gauges (:class:`riverdepth.io.tides.Gauge`) as targets ``name, kind, longitude_deg, latitude_deg``."""
    return pd.DataFrame({"name": [g.name for g in gauges], "kind": "tide gauge",
                         "longitude_deg": [g.longitude_deg for g in gauges],
                         "latitude_deg": [g.latitude_deg for g in gauges]},
                        columns=["name", "kind", "longitude_deg", "latitude_deg"])


def nearest_approach(targets: pd.DataFrame, epochs: pd.DataFrame, *, max_gap_s: float = 3.0, centreline=None,
                     pass_names: dict | None = None) -> pd.DataFrame:
    """Closest point of approach of every pass to every target (one row per target and pass).

    ``targets``: columns ``name, kind, x, y`` (projected metres, same CRS as the epochs). ``epochs``: columns
    ``time, x, y, pass`` (pass 0 = not on a pass), optionally ``speed_ms, heading_deg, chainage_m``.
    ``centreline`` gives the targets' chainage and offset. Returns :data:`APPROACH_COLUMNS`.
    """
    e = epochs[np.isfinite(epochs["x"].to_numpy(float)) & np.isfinite(epochs["y"].to_numpy(float))]
    e = e[e["pass"].to_numpy() > 0].sort_values("time", kind="stable")
    tx, ty = targets["x"].to_numpy(float), targets["y"].to_numpy(float)
    if centreline is not None and len(targets):
        ts, tn, _ = centreline.locate(tx, ty, extend=True)
    else:
        ts = tn = np.full(len(targets), np.nan)
    rows = []
    for p, grp in e.groupby("pass", sort=True):
        t = grp["time"].to_numpy("datetime64[ns]")
        x, y = grp["x"].to_numpy(float), grp["y"].to_numpy(float)
        if x.size < 2:
            continue
        sec = seconds_since(t, t[0])
        seg = np.flatnonzero(np.diff(sec) <= max_gap_s)  # segment i joins epochs i and i+1
        if not seg.size:
            continue
        ax, ay, bx, by = x[seg], y[seg], x[seg + 1], y[seg + 1]
        dx, dy = bx - ax, by - ay
        len2 = dx * dx + dy * dy
        speed = grp["speed_ms"].to_numpy(float) if "speed_ms" in grp else np.full(x.size, np.nan)
        heading = grp["heading_deg"].to_numpy(float) if "heading_deg" in grp else np.full(x.size, np.nan)
        chain = grp["chainage_m"].to_numpy(float) if "chainage_m" in grp else np.full(x.size, np.nan)
        for k in range(len(targets)):
            with np.errstate(invalid="ignore", divide="ignore"):
                f = np.where(len2 > 0, ((tx[k] - ax) * dx + (ty[k] - ay) * dy) / len2, 0.0)
            f = np.clip(f, 0.0, 1.0)
            px, py = ax + f * dx, ay + f * dy
            d = np.hypot(tx[k] - px, ty[k] - py)
            j = int(np.argmin(d))
            i0, fj = seg[j], f[j]
            when = t[i0] + np.timedelta64(int(round(fj * (sec[i0 + 1] - sec[i0]) * 1e9)), "ns")
            hd = _interp_angle(heading[i0], heading[i0 + 1], fj)
            bearing = np.degrees(np.arctan2(tx[k] - px[j], ty[k] - py[j])) % 360.0  # grid bearing boat → target
            rel = (bearing - hd) % 360.0 if np.isfinite(hd) else np.nan
            at_end = (i0 == 0 and fj == 0.0) or (i0 + 1 == x.size - 1 and fj == 1.0)
            rows.append({
                "target": targets["name"].iloc[k], "kind": targets["kind"].iloc[k], "pass": int(p),
                "pass_name": (pass_names or {}).get(int(p), str(p)), "time_utc": when,
                "distance_m": round(float(d[j]), 2), "at_pass_end": bool(at_end),
                "side": "" if not np.isfinite(rel) else ("starboard" if rel < 180 else "port"),
                "relative_bearing_deg": round(float(rel), 1) if np.isfinite(rel) else np.nan,
                "speed_ms": round(float(speed[i0] + fj * (speed[i0 + 1] - speed[i0])), 3),
                "heading_deg": round(float(hd), 1) if np.isfinite(hd) else np.nan,
                "boat_chainage_m": round(float(chain[i0] + fj * (chain[i0 + 1] - chain[i0])), 1),
                "target_chainage_m": round(float(ts[k]), 1), "target_offset_m": round(float(tn[k]), 1),
                "boat_x": float(px[j]), "boat_y": float(py[j]), "target_x": float(tx[k]), "target_y": float(ty[k]),
            })
    out = pd.DataFrame(rows, columns=APPROACH_COLUMNS)
    return out.sort_values(["target_chainage_m", "target", "pass"], kind="stable").reset_index(drop=True)


def _interp_angle(a: float, b: float, f: float) -> float:
    """Angle (degrees) a fraction ``f`` of the way from ``a`` to ``b`` along the shorter arc."""
    if not (np.isfinite(a) and np.isfinite(b)):
        return a if np.isfinite(a) else b
    return float((a + f * (((b - a) + 180.0) % 360.0 - 180.0)) % 360.0)


def pass_times(approach: pd.DataFrame, target: str) -> dict[str, np.datetime64]:
    """``{pass_name: time of closest approach}`` of one target (only passes that came abeam of it)."""
    sel = approach[(approach["target"] == target) & ~approach["at_pass_end"].astype(bool)]
    times = pd.to_datetime(sel["time_utc"], utc=True).dt.tz_localize(None).to_numpy("datetime64[ns]")
    return dict(zip(sel["pass_name"].astype(str), times))
