"""The dredging survey of a reach of the dredged channel (``SimConfig.dredge_survey_km``).

What a survey crew runs over a dredged reach: cross-section lines every ``cross_spacing_m`` of chainage, from
``cross_run_in_m`` beyond the outermost top of slope on one side to as far beyond it on the other, surveyed
in a zig-zag (each line the other way, a U-turn of radius spacing/2 beyond its end), then longitudinal lines
along the channel axis and the toes (``long_lines``) over the whole reach, each the other way. The crew does
it on the upstream pass, when the boat reaches the reach (``dredge_survey_km[0]``): no extra transit to and
from the reach, and the long downstream pass has already shown them the state of the channel. The upstream
pass then carries on from the foot of the reach.

Everything is in river coordinates (chainage s from the mouth, offset n positive to the LEFT bank facing
upstream, as riverdepth's centreline gives them): a cross line is one chainage (a straight line across the
river), a long line follows the channel's axis offset (curving with the river). The channel's axis sits at
``channel_offset_fraction`` × width: negative = right of the centreline facing upstream.

Also here: the required-depth template of the reach (``template.csv`` rows) and the true volumes of the bed
above it, on a fine (s, n) lattice with the plan-area factor of the curved centreline.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..errors import ConfigError
from .config import SimConfig

__all__ = ["PlannedLine", "DredgePlan", "plan_dredge_survey", "template_rows", "template_level_cd",
           "template_volumes", "LONG_LINES", "TEMPLATE_COLUMNS", "VOLUME_COLUMNS"]

#: the longitudinal lines a plan may hold: name → offset from the axis in bottom half-widths
LONG_LINES = {"axis": 0.0, "left_toe": 1.0, "right_toe": -1.0}
TEMPLATE_COLUMNS = ("from_chainage_m", "to_chainage_m", "axis_offset_m", "bottom_width_m", "required_depth_m",
                    "side_slope", "advance_maintenance_m", "allowable_overdepth_m")
VOLUME_COLUMNS = ("from_chainage_m", "to_chainage_m", "volume_above_required_m3", "volume_above_design_m3",
                  "volume_above_overdepth_m3", "area_above_required_m2", "shoalest_depth_cd_m")
_STEP = 2.0        # path vertex spacing (m), as the long passes
_ENTRY_R = 30.0    # radius of the turn from the upstream pass into the first cross line (m)


@dataclass(frozen=True)
class PlannedLine:
    """One planned survey line: ``name``, ``kind`` (cross/long) and its vertices in (s, n), in survey order."""

    name: str
    kind: str
    s: np.ndarray
    n: np.ndarray


@dataclass(frozen=True)
class DredgePlan:
    """The planned lines and the boat's path through the reach (vertices ~2 m apart in (s, n)).

    ``tag`` is the index of the planned line a path vertex is on (−1: turns and transits). The path starts on
    the upstream pass's line at ``s_entry`` heading upstream and ends on it at ``s_exit`` heading upstream.
    """

    lines: list[PlannedLine]
    s: np.ndarray
    n: np.ndarray
    tag: np.ndarray
    s_entry: float
    s_exit: float
    extent_left_m: float     # cross lines reach this far left of the axis (+)
    extent_right_m: float    # ... and right of it (+)
    top_left_m: float        # outermost true top of slope, left of the axis (m from the axis)
    top_right_m: float


def chainage_name(s: float) -> str:
    """``10+050`` for chainage 10 050 m (km+metres, as dredging plans label cross-sections)."""
    m = int(round(s))
    return f"{m // 1000}+{m % 1000:03d}"


def _reach(c: SimConfig) -> tuple[float, float]:
    a, b = c.dredge_survey_km
    return a * 1000.0, b * 1000.0


def top_of_slope(river, c: SimConfig, s) -> tuple[float, float]:
    """Outermost distances (m) from the channel axis, left and right, where the cut lies below the natural
    bed over chainages ``s``: the true tops of slope of the dredged channel."""
    s = np.asarray(s, float)[:, None]
    d = np.arange(0.0, 0.5 * c.channel_width_m + 60.0 * c.channel_side_slope, 0.5)[None, :]
    axis = river.channel_centre(s)
    out = []
    for sign in (1.0, -1.0):
        n = axis + sign * d
        active = river.channel_cut_cd(s, n) < river.natural_bed_cd(s, n)
        last = np.where(active.any(axis=1), d.shape[1] - 1 - np.argmax(active[:, ::-1], axis=1), 0)
        out.append(float(d[0, last].max()))
    return out[0], out[1]


class _Pen:
    """Draws a path in (s, n) from straight pieces and circular arcs; heading h from +s towards +n (rad)."""

    def __init__(self, s: float, n: float, h: float):
        self.s, self.n, self.h = [float(s)], [float(n)], float(h)
        self.tag = [-1]

    def _add(self, s, n, tag):
        self.s.extend(np.asarray(s, float).tolist())
        self.n.extend(np.asarray(n, float).tolist())
        self.tag.extend([tag] * len(s))

    def line_to(self, s1: float, n1: float, tag: int = -1):
        s0, n0 = self.s[-1], self.n[-1]
        length = float(np.hypot(s1 - s0, n1 - n0))
        if length < 1e-6:
            return
        k = max(int(np.ceil(length / _STEP)), 1)
        f = np.arange(1, k + 1) / k
        self._add(s0 + (s1 - s0) * f, n0 + (n1 - n0) * f, tag)
        self.h = float(np.arctan2(n1 - n0, s1 - s0))

    def follow(self, s, n, tag: int):
        """Along given vertices (the first one is where the pen is)."""
        self._add(s[1:], n[1:], tag)
        self.h = float(np.arctan2(n[-1] - n[-2], s[-1] - s[-2]))

    def arc(self, radius: float, angle: float, heading: float | None = None):
        """Turn by ``angle`` (rad, > 0 left towards +n) on a circle of ``radius``, from ``heading`` (default:
        the current one)."""
        h = self.h if heading is None else heading
        sg = 1.0 if angle > 0 else -1.0
        s0, n0 = self.s[-1], self.n[-1]
        cs, cn = s0 - sg * radius * np.sin(h), n0 + sg * radius * np.cos(h)
        k = max(int(np.ceil(abs(angle) * radius / _STEP)), 2)
        phi = h + angle * np.arange(1, k + 1) / k
        self._add(cs + sg * radius * np.sin(phi), cn - sg * radius * np.cos(phi), -1)
        self.h = h + angle


def plan_dredge_survey(river, c: SimConfig, pass_offset) -> DredgePlan:
    """The planned lines of the reach and the boat's path along them (see the module docstring).

    ``pass_offset(s)`` is the offset (m) of the upstream pass's line, which the path leaves and rejoins.
    """
    s0, s1 = _reach(c)
    sp = c.cross_spacing_m
    k = int(np.floor((s1 - s0) / sp + 1e-9)) + 1
    sk = s0 + sp * np.arange(k)
    top_l, top_r = top_of_slope(river, c, np.arange(s0, s1 + 1.0, 10.0))
    ext_l = float(np.ceil(top_l + c.cross_run_in_m))
    ext_r = float(np.ceil(top_r + c.cross_run_in_m))
    axis = river.channel_centre
    half = 0.5 * c.channel_width_m
    r2 = 0.5 * sp
    s_entry = s0 - _ENTRY_R
    n_up = float(pass_offset(s_entry))
    side = 1.0 if n_up > float(axis(s0)) else -1.0     # the pass's side: the cross lines start there
    start_ext = ext_l if side > 0 else ext_r
    if side * (n_up - float(axis(s0))) - _ENTRY_R < start_ext:
        raise ConfigError(f"SimConfig.dredge_survey_km: the upstream pass line (offset {n_up:.0f} m) is too close "
                          f"to the channel to turn into the cross-section lines; use a larger line_offset_fraction")
    if len(c.long_lines) % 2 == 0:
        raise ConfigError(f"SimConfig.long_lines = {c.long_lines!r}: give an odd number of lines (1 or 3) so "
                          "that the boat ends at the foot of the reach")
    lines: list[PlannedLine] = []
    pen = _Pen(s_entry, n_up, 0.0)
    pen.arc(_ENTRY_R, -side * np.pi / 2)                # turn across the river, towards the channel
    for i, s in enumerate(sk):
        a = float(axis(s))
        d = side if i % 2 == 0 else -side                # the side the line starts on
        n_a = a + (ext_l if d > 0 else -ext_r)
        n_b = a - (ext_r if d > 0 else -ext_l)
        if i == 0:
            pen.line_to(s, n_a, -1)
        else:                                            # U-turn beyond the line's end, onto the next line
            pen.arc(r2, np.pi if pen.h < 0 else -np.pi, heading=-np.pi / 2 if pen.h < 0 else np.pi / 2)
        lines.append(PlannedLine(f"XS {chainage_name(s)}", "cross", np.array([s, s]), np.array([n_a, n_b])))
        pen.line_to(s, n_b, i)
    # the longitudinal lines, the nearest to where the last cross line ended first: a U-turn as if for the next
    # cross line, back towards the channel, and a quarter turn onto the first long line heading downstream
    end_side = -d
    inward = -end_side
    names = sorted(c.long_lines, key=lambda nm: -end_side * LONG_LINES[nm])
    s_next = float(sk[-1] + sp)
    first = float(axis(s_next)) + LONG_LINES[names[0]] * half
    r_q = min(r2, inward * (first - pen.n[-1]) - 1.0)
    if r_q < 10.0:
        raise ConfigError(f"SimConfig.cross_run_in_m = {c.cross_run_in_m}: the cross lines end too near the "
                          f"{names[0]} line to turn onto it; use a longer run-in")
    s_top, s_bot = s_next - r_q, s0 - r2
    ss = np.linspace(s_top, s_bot, int(np.ceil((s_top - s_bot) / _STEP)) + 1)
    pen.arc(r2, np.pi if pen.h < 0 else -np.pi, heading=-np.pi / 2 if pen.h < 0 else np.pi / 2)
    pen.line_to(pen.s[-1], first - inward * r_q, -1)
    pen.arc(r_q, inward * np.pi / 2, heading=inward * np.pi / 2)
    for j, nm in enumerate(names):
        sj = ss if j % 2 == 0 else ss[::-1]
        nj = axis(sj) + LONG_LINES[nm] * half
        tag = len(lines)
        lines.append(PlannedLine(f"L {nm.replace('_', ' ')}", "long", sj, nj))
        pen.line_to(float(sj[0]), float(nj[0]), -1)
        pen.follow(sj, nj, tag)
        hx = 1.0 if sj[-1] > sj[0] else -1.0             # U-turn at the line's end onto the next (or the pass)
        last = j == len(names) - 1
        target = float(pass_offset(sj[-1])) if last else float(axis(sj[-1]) + LONG_LINES[names[j + 1]] * half)
        dn = target - float(nj[-1])
        if abs(dn) < 20.0:
            raise ConfigError(f"SimConfig.long_lines: {nm} and the next line are {abs(dn):.0f} m apart, too close "
                              "for a U-turn")
        pen.arc(0.5 * abs(dn), np.pi if hx * dn > 0 else -np.pi, heading=0.0 if hx > 0 else np.pi)
    return DredgePlan(lines, np.array(pen.s), np.array(pen.n), np.array(pen.tag), s_entry, s_bot,
                      ext_l, ext_r, top_l, top_r)


# ------------------------------------------------------------------------------------ template and volumes


def template_rows(river, c: SimConfig) -> pd.DataFrame:
    """Rows of the reach's required-depth template (``template.csv``): every ``template_step_m`` of chainage
    the row's mean axis offset (riverdepth's convention, + left facing upstream) and the channel's design."""
    s0, s1 = _reach(c)
    edges = np.unique(np.r_[np.arange(s0, s1, c.template_step_m), s1])
    axis = [float(np.mean(river.channel_centre(np.linspace(a, b, int(round(b - a)) + 1))))
            for a, b in zip(edges[:-1], edges[1:])]
    return pd.DataFrame({
        "from_chainage_m": edges[:-1], "to_chainage_m": edges[1:], "axis_offset_m": np.round(axis, 2),
        "bottom_width_m": c.channel_width_m, "required_depth_m": c.required_depth_m,
        "side_slope": c.channel_side_slope, "advance_maintenance_m": c.advance_maintenance_m,
        "allowable_overdepth_m": c.allowable_overdepth_m}, columns=list(TEMPLATE_COLUMNS))


def _row_of(rows: pd.DataFrame, s) -> np.ndarray:
    edges = rows.from_chainage_m.to_numpy()
    return np.clip(np.searchsorted(edges, s, "right") - 1, 0, len(rows) - 1)


def template_level_cd(rows: pd.DataFrame, s, n, lower_m=0.0):
    """Height above CD (m) of the template (lowered by ``lower_m``) at (s, n): the bottom at −(required depth +
    lower) over the bottom width about the row's axis, side slopes 1:side_slope rising from the toes."""
    s, n = np.broadcast_arrays(np.asarray(s, float), np.asarray(n, float))
    r = _row_of(rows, s)
    axis = rows.axis_offset_m.to_numpy()[r]
    half = 0.5 * rows.bottom_width_m.to_numpy()[r]
    slope = rows.side_slope.to_numpy()[r]
    return -(rows.required_depth_m.to_numpy()[r] + lower_m) + np.maximum(np.abs(n - axis) - half, 0.0) / slope


def template_volumes(bed_cd, rows: pd.DataFrame, *, curvature=None, bin_m: float = 100.0, cell_m: float = 1.0,
                     max_bed_cd_m: float = 3.0) -> pd.DataFrame:
    """True volumes of the bed above the template per ``bin_m`` of chainage over the rows' reach.

    ``bed_cd(s, n)`` is the bed height above CD (m); the bed is sampled at the centres of ``cell_m`` cells
    in (s, n) and each cell's plan area is cell² × (1 + curvature(s)·n) (the centreline's curvature, 1/m,
    positive turning right going upstream: cells on the outside of a bend are larger). Levels: the required
    depth, the design depth (+ advance maintenance) and the overdepth limit (+ allowable overdepth), each the
    template lowered by that much. Across the channel the lattice reaches as far as a slope can rise to
    ``max_bed_cd_m``. ``shoalest_depth_cd_m``: the least depth below CD within the bottom width.
    """
    s0, s1 = float(rows.from_chainage_m.iloc[0]), float(rows.to_chainage_m.iloc[-1])
    am = rows.advance_maintenance_m.to_numpy()
    od = rows.allowable_overdepth_m.to_numpy()
    reach = max(float((rows.required_depth_m + rows.advance_maintenance_m + rows.allowable_overdepth_m).max()), 0.0)
    w = float((0.5 * rows.bottom_width_m + rows.side_slope * (reach + max_bed_cd_m)).max())
    nj = (np.arange(int(np.ceil(2 * w / cell_m))) + 0.5) * cell_m - w
    edges = np.unique(np.r_[np.arange(s0, s1, bin_m), s1])
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        si = a + (np.arange(int(np.ceil((b - a) / cell_m - 1e-9))) + 0.5) * cell_m
        si = si[si < b]
        r = _row_of(rows, si)
        axis = rows.axis_offset_m.to_numpy()[r][:, None]
        half = 0.5 * rows.bottom_width_m.to_numpy()[r][:, None]
        s, n = np.broadcast_arrays(si[:, None], axis + nj[None, :])
        z = bed_cd(s, n)
        area = np.full(s.shape, cell_m * cell_m) if curvature is None else cell_m * cell_m * (1.0 + curvature(s) * n)
        base = template_level_cd(rows, s, n)
        vols = [float(np.sum(np.maximum(z - (base - lower[r][:, None]), 0.0) * area))
                for lower in (np.zeros(len(rows)), am, am + od)]
        inside = np.abs(n - axis) <= half
        out.append((a, b, *vols, float(np.sum(area[z > base])), float(-np.max(np.where(inside, z, -np.inf)))))
    df = pd.DataFrame(out, columns=list(VOLUME_COLUMNS))
    return df.round({"volume_above_required_m3": 1, "volume_above_design_m3": 1, "volume_above_overdepth_m3": 1,
                     "area_above_required_m2": 1, "shoalest_depth_cd_m": 3})


# ------------------------------------------------------------------------------------ files of the day


def _lonlat(river, s, n, step_m: float | None = None):
    s, n = np.asarray(s, float), np.asarray(n, float)
    if step_m is not None and s.size > 2:  # long lines: a vertex every step_m (and the last one)
        k = max(int(round(step_m / max(abs(s[1] - s[0]), 1e-9))), 1)
        idx = np.unique(np.r_[np.arange(0, s.size, k), s.size - 1])
        s, n = s[idx], n[idx]
    return river.projector.inverse(*river.to_xy(s, n))


def plan_geojson_text(river, lines: list[PlannedLine]) -> str:
    """``plan/lines.geojson``: one LineString feature per planned line (``name``, ``kind``), WGS 84 lon/lat."""
    feats = []
    for ln in lines:
        lon, lat = _lonlat(river, ln.s, ln.n, 10.0)
        coords = [[round(a, 8), round(b, 8)] for a, b in zip(lon.tolist(), lat.tolist())]
        feats.append({"type": "Feature", "properties": {"name": ln.name, "kind": ln.kind},
                      "geometry": {"type": "LineString", "coordinates": coords}})
    return json.dumps({"type": "FeatureCollection", "name": "lines", "features": feats}, separators=(",", ":")) + "\n"


def plan_csv_lines(river, lines: list[PlannedLine]) -> list[str]:
    """``plan/lines.csv``: one vertex a row (``name,kind,vertex,latitude_deg,longitude_deg``), in line order."""
    out = ["name,kind,vertex,latitude_deg,longitude_deg"]
    for ln in lines:
        lon, lat = _lonlat(river, ln.s, ln.n, 10.0)
        out.extend(f"{ln.name},{ln.kind},{i},{b:.8f},{a:.8f}" for i, (a, b) in enumerate(zip(lon.tolist(), lat.tolist())))
    return out


def truth_lines_csv(lines: list[dict]) -> list[str]:
    """``truth/lines.csv``: when the boat was on each planned line (first/last ping) and where the line is."""
    out = ["name,kind,time_start_utc,time_end_utc,ping_first,ping_last,chainage_from_m,chainage_to_m,"
           "offset_from_m,offset_to_m"]
    for ln in lines:
        t0, t1 = (str(np.datetime_as_string(ln[k], unit="ms")) + "Z" for k in ("start", "end"))
        out.append(f"{ln['name']},{ln['kind']},{t0},{t1},{ln['ping_first']},{ln['ping_last']},{ln['s'][0]:.2f},"
                   f"{ln['s'][-1]:.2f},{ln['n'][0]:.2f},{ln['n'][-1]:.2f}")
    return out
