"""process(): the one place that knows the order of the stages of a survey day.

raw logs → pings and GNSS epochs on one UTC base → antenna attitude and reference point → pings
positioned (transducer via lever arm) → chainage/offset on the centreline → passes and QC flags →
tide at (chainage, time) → reduction to chart datum → profiles → products.
"""

from __future__ import annotations

import logging
import time as _time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .soundings import calibrate, qc, tvu as uncertainty
from .position import motion, timebase
from .centreline.line import Centreline
from .config import SurveyConfig, load_config
from .errors import CentrelineError, ConfigError, InputFormatError, RiverdepthError, TideError
from .geodesy import Projector, resolve_crs
from .io.nmea import read_nmea
from .io.ppk import read_pos
from .soundings.profile import bin_by_chainage, pass_agreement
from .soundings.qc import Flag
from .soundings.reduce import reduce_soundings, transducer_draft
from .tide.separation import SeparationModel, build_separation, read_separation
from .tide import GaugeSource, RiverTide, TideFlag, read_gauge_sources
from .utc import seconds_since

__all__ = ["process", "SurveyResult", "position_epochs"]

log = logging.getLogger(__name__)


@dataclass
class SurveyResult:
    """Everything a survey day produced, for notebooks and for the product writers."""

    config: SurveyConfig
    crs: object
    soundings: pd.DataFrame          # one row per ping, every ping, with flags
    epochs: pd.DataFrame             # GNSS epochs: reference point, attitude, speed, pass
    centreline: Centreline
    centreline_source: str
    gauges: list[GaugeSource]
    tide: RiverTide | None
    profile: pd.DataFrame            # depth below CD per pass and chainage bin
    cd_profile: pd.DataFrame         # CD ellipsoidal height per pass and chainage bin
    summary: dict = field(default_factory=dict)
    separation: SeparationModel | None = None  # CD height model from this day's GNSS surface and tide tables


class _Stages:
    """Tiny progress reporter: a tqdm bar over named stages (silent when disabled)."""

    def __init__(self, names, enabled: bool):
        self._bar = None
        if enabled:
            from tqdm.auto import tqdm

            # disable=None: no bar when stderr is not a terminal (CI logs, pipes)
            self._bar = tqdm(total=len(names), unit="stage", disable=None,
                             bar_format="{l_bar}{bar:20}| {n}/{total} {postfix}")
        self.timings: dict[str, float] = {}
        self._t0 = None
        self._name = None

    def __call__(self, name: str):
        now = _time.perf_counter()
        if self._name is not None:
            self.timings[self._name] = round(now - self._t0, 3)
            if self._bar:
                self._bar.update(1)
        self._name, self._t0 = name, now
        if self._bar and name:
            self._bar.set_postfix_str(name)

    def close(self):
        self("")
        if self._bar:
            self._bar.close()


# --------------------------------------------------------------------------- stages


def load_pings(cfg: SurveyConfig) -> tuple[pd.DataFrame, dict]:
    """Pings from the sounder log: one per depth sentence of the chosen type, at measurement time (UTC)."""
    s = cfg["sounder"]
    nm = read_nmea(s["log"], date=cfg["survey"]["date"])
    per_type = {k: len(nm.depths[k]) for k in ("DPT", "DBT", "DBS") if k in nm.depths}
    available = [k for k, n in per_type.items() if n]
    if not available:
        raise InputFormatError(f"{s['log']}: no DPT, DBT or DBS depth sentences (found: "
                               f"{', '.join(sorted(nm.counts)) or 'nothing'}); is sounder.log the echo-sounder log?")
    kind = available[0] if s["sentence"] == "auto" else s["sentence"]
    if kind not in available:
        raise ConfigError(f"{cfg.path}: sounder.sentence = {kind!r} but {s['log']} has only {', '.join(available)}")
    d = nm.depths[kind]
    time, suspect, clock_events = timebase.repair_clock(timebase.apply_latency(d.time, s["latency_s"]))
    pings = pd.DataFrame({
        "ping": np.arange(len(d)),
        "time": time,
        "line": d.line,
        "time_source": d.time_source,
        "depth_raw_m": np.asarray(d.depth_m, float),
        "time_flags": np.where(suspect, int(Flag.TIME_SUSPECT), 0),
    })
    accounting = {
        "file": str(s["log"]),
        "lines": nm.total_lines,
        "sentences": {k: int(v) for k, v in sorted(nm.counts.items())},
        "checksum_failures": int(sum(nm.checksum_failures.values())),
        "unparseable": int(nm.unparseable_count),
        "unparseable_first": [{"line": ln, "reason": why, "text": txt} for ln, why, txt in nm.unparseable[:20]],
        "checksum_failure_lines": [int(v) for v in nm.checksum_failure_lines[:20]],
        "comments_and_blank": int(nm.comments + nm.blank),
        "lines_reconcile": bool(nm.reconcile()),
        "ping_sentence": kind,
        "pings": int(len(pings)),
        "other_depth_sentences_not_used": {k: n for k, n in per_type.items() if n and k != kind},
        "logger_lines": int(nm.logger_lines),
        "anomalies": nm.anomalies[:50],
        "anomaly_counts": dict(nm.anomaly_counts),
        "clock_events": clock_events,
    }
    return pings, accounting


def load_gnss(cfg: SurveyConfig) -> tuple[dict, dict]:
    """Antenna solutions (UTC, latency applied) keyed 'port'/'starboard', from .pos files or the NMEA GGA log.

    Each antenna carries its epoch quality flags (:func:`qc.gnss_quality`): RTKLIB Q codes for .pos files,
    GGA fix quality for NMEA.
    """
    g = cfg["gnss"]
    limits = {"min_sats": g["min_satellites"], "max_sdu_m": g["max_sdu_m"], "max_sdh_m": g["max_sdh_m"],
              "max_hdop": g["max_hdop"]}
    antennas, accounting = {}, {}
    for name, key in (("port", "port_pos"), ("starboard", "starboard_pos")):
        if g[key] is None:
            continue
        sol = read_pos(g[key])
        if np.isfinite(sol.lat).sum() < 2:
            first = f"; first bad line {sol.malformed[0][0]}: {sol.malformed[0][1]}" if sol.malformed else ""
            raise InputFormatError(f"{g[key]}: gnss.{key} has no usable epochs ({len(sol)} epochs, "
                                   f"{sol.malformed_count} malformed lines{first}); expected an RTKLIB llh .pos file")
        flags = qc.gnss_quality(sol.q, sol.ns, sol.sdu, sdn=sol.sdn, sde=sol.sde, system="rtklib", **limits)
        antennas[name] = {"time": timebase.apply_latency(sol.time, g["latency_s"]), "lat": sol.lat, "lon": sol.lon,
                          "height": sol.height, "flags": flags, "sdu": np.asarray(sol.sdu, float)}
        accounting[name] = {"file": str(g[key]), "epochs": int(len(sol.time)), "time_system": sol.time_system,
                            "q_counts": {int(k): int(v) for k, v in zip(*np.unique(sol.q, return_counts=True))},
                            "malformed_lines": int(sol.malformed_count),
                            "malformed_first": [{"line": ln, "reason": why} for ln, why, _ in sol.malformed[:20]],
                            "lines_reconcile": bool(sol.reconcile())}
    if not antennas:
        nm = read_nmea(g["nmea"], date=cfg["survey"]["date"])
        f = nm.fixes
        flags = qc.gnss_quality(f.quality, f.n_sats, None, hdop=f.hdop, system="gga", **limits)
        antennas["port"] = {"time": timebase.apply_latency(f.time, g["latency_s"]), "lat": f.lat, "lon": f.lon,
                            "height": f.alt_msl + f.geoid_sep, "flags": flags, "sdu": np.full(len(f.lat), np.nan)}
        accounting["port"] = {"file": str(g["nmea"]), "epochs": int(len(f.lat)), "time_system": "UTC (NMEA)",
                              "fix_quality_counts": {int(k): int(v) for k, v in zip(*np.unique(f.quality, return_counts=True))},
                              "lines_reconcile": bool(nm.reconcile())}
    return antennas, accounting


#: Epoch flags under which antenna heights are too poor for roll (metre-level noise between the antennas).
_POOR_HEIGHT = Flag.GNSS_FLOAT | Flag.GNSS_DGPS | Flag.GNSS_SINGLE | Flag.GNSS_STD
_POOR_POSITION = Flag.GNSS_DGPS | Flag.GNSS_SINGLE


def position_epochs(cfg: SurveyConfig, antennas: dict, projector: Projector) -> pd.DataFrame:
    """Reference point, heading, roll, heave, speed and quality flags at each GNSS epoch, in the projected CRS.

    Where the solution is poor the baseline is not trusted: roll is taken as 0 where heights are poor, and
    course over ground stands in for heading where positions are poor; heave is taken only from good heights.
    """
    v = cfg["vessel"]
    enu, eflags, esdu = {}, {}, {}
    for name, a in antennas.items():
        order, _ = timebase.sort_unique(a["time"])
        x, y = projector.forward(a["lon"][order], a["lat"][order])
        enu[name] = (np.asarray(a["time"])[order], np.column_stack([x, y, np.asarray(a["height"], float)[order]]))
        eflags[name] = np.asarray(a["flags"], np.int64)[order]
        esdu[name] = np.asarray(a["sdu"], float)[order]
    t_p, p = enu["port"]
    pitch = v["pitch_deg"]
    if "starboard" in enu:
        t_s, s = enu["starboard"]
        common, ip, is_ = np.intersect1d(t_p.astype(np.int64), t_s.astype(np.int64), return_indices=True)
        t = common.astype("datetime64[ns]")
        p, s = p[ip], s[is_]
        flags = eflags["port"][ip] | eflags["starboard"][is_]
        sdu = 0.5 * (esdu["port"][ip] + esdu["starboard"][is_])  # largely common errors: no √2 gain
        heading, roll = motion.attitude_from_antennas(p, s, v["port_antenna"], v["starboard_antenna"])
    else:
        t, flags, sdu = t_p, eflags["port"], esdu["port"]
        heading, roll = np.full(len(t), np.nan), np.zeros(len(t))
    if len(t) < 2:
        raise InputFormatError("fewer than 2 GNSS epochs with positions: cannot position the survey")
    ts = seconds_since(t, t[0])
    poor_h, poor_p = (flags & _POOR_HEIGHT) != 0, (flags & _POOR_POSITION) != 0
    roll = np.where(poor_h, 0.0, roll)
    if "starboard" in enu:
        mid = 0.5 * (p + s)
    else:
        mid = p
    course = motion.heading_from_track(ts, mid[:, 0], mid[:, 1])
    heading = np.where(poor_p | ~np.isfinite(heading), course, heading)
    # where the boat is too slow for a course, keep the last heading
    heading = pd.Series(heading).ffill().bfill().fillna(0.0).to_numpy()
    rp = p - motion.vessel_to_enu(v["port_antenna"], heading, pitch, roll)
    if "starboard" in enu:
        rp = 0.5 * (rp + s - motion.vessel_to_enu(v["starboard_antenna"], heading, pitch, roll))
    good_height = np.where(poor_h, np.nan, rp[:, 2])
    return pd.DataFrame({
        "time": t, "x": rp[:, 0], "y": rp[:, 1], "height": rp[:, 2], "heading_deg": heading, "roll_deg": roll,
        "heave_m": motion.heave_from_height(ts, good_height),
        "speed_ms": motion.speed_over_ground(ts, rp[:, 0], rp[:, 1]),
        "course_deg": course, "gnss_flags": flags, "sdu_m": sdu,
    })


def position_pings(cfg: SurveyConfig, pings: pd.DataFrame, epochs: pd.DataFrame) -> pd.DataFrame:
    """Interpolate epoch quantities to ping times; transducer position, height and draft via the lever arm.

    A ping is *positioned* when the horizontal position and heading can be interpolated; heights are
    interpolated separately (a GGA log without geoid separation, say, has none): without them bed
    elevation and CD height are NaN but depth below the surface still follows from the draft.
    """
    v, max_gap = cfg["vessel"], cfg["gnss"]["max_gap_s"]
    t_src, t_q = epochs.time.to_numpy(), pings.time.to_numpy()
    hor, ok = timebase.interp_at(t_src, epochs[["x", "y", "roll_deg", "speed_ms"]].to_numpy(), t_q, max_gap,
                                 method="cubic")
    vert, _ = timebase.interp_at(t_src, epochs[["height", "heave_m", "sdu_m"]].to_numpy(), t_q, max_gap, method="cubic")
    heading, ok_h = timebase.interp_angle_deg(t_src, epochs.heading_deg.to_numpy(), t_q, max_gap, method="cubic")
    rp_x, rp_y, roll, speed = hor.T
    rp_h, heave, sdu = vert.T
    gnss_flags = qc.flags_at(t_src, epochs.gnss_flags.to_numpy(), t_q)
    # short gaps beyond max_gap_s: carried forward from the last epoch's speed and course, flagged
    bridge = ~(ok & ok_h) & ~np.isnat(t_q)
    if cfg["gnss"]["dead_reckoning_s"] > max_gap and bridge.any():
        dx, dy, ok_dr = calibrate.dead_reckon(t_src, epochs.x.to_numpy(), epochs.y.to_numpy(), epochs.speed_ms.to_numpy(),
                                              epochs.course_deg.to_numpy(), t_q[bridge], cfg["gnss"]["dead_reckoning_s"])
        idx = np.flatnonzero(bridge)[ok_dr]
        rp_x[idx], rp_y[idx] = dx[ok_dr], dy[ok_dr]
        k = np.clip(np.searchsorted(t_src, t_q[idx], "right") - 1, 0, len(t_src) - 1)
        heading[idx], roll[idx], speed[idx] = epochs.heading_deg.to_numpy()[k], 0.0, epochs.speed_ms.to_numpy()[k]
        rp_h[idx], heave[idx] = np.nan, np.nan
        ok[idx], ok_h[idx] = True, True
        gnss_flags[idx] |= Flag.DEAD_RECKONED
    lever = motion.vessel_to_enu(v["transducer"], np.nan_to_num(heading), v["pitch_deg"], np.nan_to_num(roll))
    out = pings.copy()
    out["x"], out["y"] = rp_x + lever[:, 0], rp_y + lever[:, 1]
    out["transducer_height_m"] = rp_h + lever[:, 2]
    out["heading_deg"], out["roll_deg"], out["speed_ms"], out["heave_m"] = heading, roll, speed, heave
    out["squat_m"] = motion.squat(speed, v["squat_coefficient"])
    out["transducer_draft_m"] = transducer_draft(lever[:, 2], np.nan_to_num(heave), out["squat_m"].to_numpy(),
                                                 v["waterline_z"])
    out["positioned"] = ok & ok_h
    out["gnss_sdu_m"] = sdu
    out["gnss_flags"] = np.where(out["positioned"], gnss_flags, 0)
    return out


def load_centreline(cfg: SurveyConfig, crs, epochs: pd.DataFrame, gauges: list[GaugeSource],
                    projector: Projector) -> tuple[Centreline, str]:
    """The configured centreline, or one fitted from the track, with chainage 0 at the mouth.

    Orientation: ``centreline.mouth`` ("lat,lon": chainage 0 at the end nearer it), else
    ``centreline.reverse``, else the file's direction (checked against the tide lag: a warning if the tide
    reaches the far end first) or, for a fitted line, the tide lag. Chainage in ``centreline.distance``
    metres (ground: at ``centreline.height_m``, default the median GNSS height of the waterline).
    """
    from .centreline.line import parse_lat_lon

    c = cfg["centreline"]
    kw = {"distance": c["distance"]}
    if c["distance"] == "ground":
        kw["height_m"] = c["height_m"] if c["height_m"] is not None else float(np.nanmedian(epochs.height.to_numpy()))
    mouth = None
    if c["mouth"] is not None:
        mouth = projector.forward(*parse_lat_lon(c["mouth"], f"{cfg.path}: centreline.mouth"))
    if c["file"] is not None:
        line = Centreline.read(c["file"], crs, layer=c["layer"], reverse=c["reverse"], **kw)
        source = str(c["file"])
        if mouth is not None:
            line = line.oriented(float(mouth[0]), float(mouth[1]))
            source += " (chainage 0 at centreline.mouth)"
        elif len(gauges) >= 2 and orient_by_tide(line, gauges, projector)[1]:
            log.warning("%s: the tide reaches the far end of the centreline first — is it drawn from the mouth "
                        "upstream? (set centreline.reverse = true or centreline.mouth)", c["file"])
            source += " (warning: the tide lag suggests the far end is the mouth)"
        return line, f"{source}; {line.distance_note()}"
    try:
        line = Centreline.fit(epochs.x.to_numpy(), epochs.y.to_numpy(), crs, spacing=c["fit_spacing_m"],
                              smooth_m=c["fit_smooth_m"], **kw)
    except CentrelineError as exc:
        raise CentrelineError(f"{cfg.path}: no centreline.file given and none can be fitted from the track "
                              f"({exc}); set centreline.file to a CSV of latitude_deg,longitude_deg from the "
                              "mouth upstream (or a GeoPackage/GeoJSON line)") from None
    if mouth is not None:
        line, how = line.oriented(float(mouth[0]), float(mouth[1])), " (chainage 0 at centreline.mouth)"
    elif c["reverse"]:
        line, how = line.reversed(), " (reversed by centreline.reverse)"
    else:
        line, flipped = orient_by_tide(line, gauges, projector)
        how = " (turned mouth-first by the tide lag)" if flipped else ""
    return line, f"fitted from the track{how}; {line.distance_note()}"


def read_gauges(cfg: SurveyConfig) -> list[GaugeSource]:
    """Tide gauges of the configured tide-table directory, any source kind per gauge ([] for a constant level)."""
    return read_gauge_sources(cfg["tide"]["tables"]) if cfg["tide"]["tables"] is not None else []


def orient_by_tide(centreline: Centreline, gauges: list[GaugeSource], projector: Projector) -> tuple[Centreline, bool]:
    """Reverse a fitted centreline if the tide reaches its far end first (chainage 0 must be the mouth).

    The tide travels upstream: high water comes later at the upstream gauge. Compares the two gauges
    farthest apart along the line by the median lag of their high waters.
    """
    if len(gauges) < 2:
        log.warning("fitted centreline: fewer than 2 gauges, so its direction (mouth first) is taken from the track")
        return centreline, False
    gx, gy = projector.forward([g.longitude_deg for g in gauges], [g.latitude_deg for g in gauges])
    s, _, _ = centreline.locate(gx, gy, extend=True)
    a, b = gauges[int(np.nanargmin(s))], gauges[int(np.nanargmax(s))]
    hw_a, hw_b = a.times[a.kinds == "HW"], b.times[b.kinds == "HW"]
    if not (len(hw_a) and len(hw_b)):
        return centreline, False
    lag = (hw_b[:, None] - hw_a[None, :]) / np.timedelta64(1, "h")
    nearest = lag[np.arange(lag.shape[0]), np.argmin(np.abs(lag), axis=1)]
    if np.median(nearest) < 0:
        log.info("fitted centreline reversed: high water reaches %s before %s, so %s is downstream", b.name, a.name, b.name)
        return centreline.reversed(), True
    return centreline, False


def place_gauges(gauges: list[GaugeSource], centreline: Centreline, projector: Projector, *,
                 max_beyond_m: float = 2000.0, max_offset_m: float = 2000.0) -> tuple[list[GaugeSource], list[dict]]:
    """Chainage of each gauge (from gauges.csv, else its position projected onto the centreline).

    A gauge up to ``max_beyond_m`` past an end gets the chainage of the line extended straight; one farther
    away cannot be placed and is left out (returned with the reason, and warned about).
    """
    placed, left_out = [], []
    for g in gauges:
        if not np.isfinite(g.chainage_m):
            gx, gy = projector.forward([g.longitude_deg], [g.latitude_deg])
            s, n, _ = centreline.locate(gx, gy, extend=True)
            past = max(-s[0], s[0] - centreline.length, 0.0)
            if past > max_beyond_m or abs(n[0]) > max_offset_m:
                reason = (f"{past / 1000:.1f} km beyond the end of the centreline" if past > max_beyond_m
                          else f"{abs(n[0]):.0f} m from the centreline")
                log.warning("gauge %s (%s) not used: %s; give chainage_m in gauges.csv or a longer centreline",
                            g.name, g.source, reason)
                left_out.append({"name": g.name, "reason": reason})
                continue
            g.chainage_m, g.extra["offset_m"] = float(s[0]), float(n[0])
        placed.append(g)
    placed.sort(key=lambda g: g.chainage_m)
    return placed, left_out


def tide_from_tables(tide: RiverTide, chainage, time):
    """Tide above CD at each sounding from the gauges' tables: ``(level, uncertainty, flags)``."""
    res = tide.level(chainage, time)
    level = np.asarray(res.level_m, float)
    sigma = np.asarray(getattr(res, "uncertainty_m", np.full(level.shape, np.nan)), float)
    flags = np.zeros(level.shape, np.int64)
    flags[(np.asarray(res.flags) & TideFlag.BEYOND_GAUGES).astype(bool) & np.isfinite(level)] |= Flag.TIDE_HELD
    flags[~np.isfinite(level) & np.isfinite(chainage)] |= Flag.NO_TIDE
    return level, sigma, flags


def tide_from_gnss(model: SeparationModel, chainage, surface_height):
    """Tide above CD measured by GNSS: water-surface height minus the CD height of a separation model.

    Soundings outside the model's chainage range get no tide (``NO_TIDE``).
    """
    cd, sigma, inside = model.at(chainage)
    level = np.asarray(surface_height, float) - cd
    flags = np.zeros(level.shape, np.int64)
    flags[~inside & np.isfinite(chainage)] |= Flag.NO_TIDE
    return level, sigma, flags


def compare_reductions(tables, gnss, chainage, usable, reach_m: float = 5000.0) -> dict:
    """Depth below CD by GNSS + separation model minus by tide tables (= tide_tables − tide_gnss).

    Reported overall and per reach, with the share of soundings where the difference lies within the
    two methods' combined 1σ and 2σ.
    """
    diff = tables[0] - gnss[0]
    sigma = np.hypot(tables[1], gnss[1])
    ok = usable & np.isfinite(diff)
    if not ok.any():
        return {}
    d, sg, sc = diff[ok], sigma[ok], np.asarray(chainage)[ok]
    reach = np.floor(sc / reach_m).astype(int)
    per_reach = [{"from_km": r * reach_m / 1000, "to_km": (r + 1) * reach_m / 1000, "mean_m": _round(d[reach == r].mean()),
                  "std_m": _round(d[reach == r].std()), "combined_sigma_m": _round(np.nanmean(sg[reach == r]))}
                 for r in np.unique(reach)]
    return {"what": "depth_cd(gnss + separation model) − depth_cd(tide tables), m", "n": int(ok.sum()),
            "mean_m": _round(d.mean()), "std_m": _round(d.std()), "rms_m": _round(np.sqrt(np.mean(d ** 2))),
            "combined_sigma_mean_m": _round(np.nanmean(sg)),
            "within_1_sigma": _round(np.mean(np.abs(d) <= sg)), "within_2_sigma": _round(np.mean(np.abs(d) <= 2 * sg)),
            "per_reach": per_reach}


def _finite_stat(fn, values):
    """``fn`` over the finite values, rounded; None when there are none."""
    values = np.asarray(values, float)
    values = values[np.isfinite(values)]
    return _round(fn(values)) if values.size else None


def _round(x, nd: int = 4):
    return None if x is None or not np.isfinite(x) else round(float(x), nd)


def corrected_depth(cfg: SurveyConfig, sound: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """Depth below the transducer corrected for sound speed and beam tilt, and the tilt flags."""
    snd, q = cfg["sounder"], cfg["qc"]
    depth = sound.depth_raw_m.to_numpy()
    if snd["nominal_sound_speed_ms"] is not None:
        actual = snd["sound_speed_ms"]
        if actual is None and snd["water_temperature_c"] is not None:
            actual = float(calibrate.sound_speed(snd["water_temperature_c"], snd["salinity_psu"] or 0.0))
        if actual is not None:
            depth = calibrate.correct_sound_speed(depth, snd["nominal_sound_speed_ms"], actual)
    factor, tilt_flags = qc.tilt(sound.roll_deg.to_numpy(), cfg["vessel"]["pitch_deg"], snd["beam_half_angle_deg"],
                                 q["max_tilt_deg"])
    return depth * factor, tilt_flags


def latency_check(cfg: SurveyConfig, sound: pd.DataFrame, flags, rejecting: int) -> dict:
    """Sounder latency as the data see it (heave in depths vs GNSS heights, or passes over slopes).

    Reported, not applied: the configured ``sounder.latency_s`` stays in force; a clear disagreement is
    logged as a warning with the value to configure.
    """
    usable = (flags & (rejecting | qc.HEIGHT_REJECTING | Flag.TIME_SUSPECT | Flag.STOPPED)) == 0
    if usable.sum() < 1000:
        return {"estimated": False, "reason": f"only {int(usable.sum())} usable soundings with good heights"}
    try:
        est = calibrate.estimate_latency(sound.time.to_numpy(), sound.depth_m.to_numpy(),
                                         sound.transducer_height_m.to_numpy(), usable=usable,
                                         chainage=sound.chainage_m.to_numpy(), offset=sound.offset_m.to_numpy(),
                                         passes=sound["pass"].to_numpy())
    except RiverdepthError as exc:
        return {"estimated": False, "reason": str(exc)}
    configured = cfg["sounder"]["latency_s"]
    out = {"estimated": True, "configured_s": configured, "estimated_s": round(configured + est.offset_s, 4),
           **est.as_dict()}
    if abs(est.offset_s) > max(3 * est.uncertainty_s, 0.05) and not est.at_edge:
        log.warning("the data suggest a sounder latency of %.3f ± %.3f s (configured %.3f s): check sounder.latency_s",
                    configured + est.offset_s, est.uncertainty_s, configured)
    return out


def sounding_tvu(cfg: SurveyConfig, sound: pd.DataFrame, *, two_antennas: bool) -> np.ndarray:
    """Estimated TVU (m, 95 %) per sounding from its parts (1σ each, in quadrature).

    Sounder 0.03 m ⊕ 0.1 % of depth; GNSS height ``sdu`` of the .pos (it moves the heave and, in GNSS mode,
    the surface); the tide's own uncertainty; heave residual ``vessel.heave_sigma_m``; and roll: with two
    antennas the roll error σφ ≈ √2·sdu / baseline moves a transducer ``y`` off the centre line by y·σφ.
    """
    v = cfg["vessel"]
    sdu = sound.gnss_sdu_m.to_numpy()
    gnss = np.where(np.isfinite(sdu), sdu, 0.0)
    roll = np.zeros(len(sound))
    if two_antennas:
        base = float(np.linalg.norm(np.subtract(v["starboard_antenna"], v["port_antenna"])))
        lever_y = abs(v["transducer"][1] - 0.5 * (v["starboard_antenna"][1] + v["port_antenna"][1]))
        roll = lever_y * np.sqrt(2.0) * gnss / base
    heave = np.full(len(sound), v["heave_sigma_m"])
    return uncertainty.estimate_tvu(sound.depth_cd_m.to_numpy(), gnss_sigma_m=gnss,
                                    tide_sigma_m=sound.tide_uncertainty_m.to_numpy(), other_sigma_m=(roll, heave))


def rejecting_flags(ppk: bool) -> int:
    """Flags that keep a sounding out of the products; among PPK solutions a single-point fix is metres off."""
    return int(qc.REJECTING | (Flag.GNSS_SINGLE if ppk else 0))


def apply_qc(cfg: SurveyConfig, sound: pd.DataFrame, chainage_beyond: np.ndarray, time_flags: np.ndarray) -> np.ndarray:
    """Integer flags per ping from every filter (before tide); ``sound.depth_m`` is the corrected depth."""
    q, v = cfg["qc"], cfg["vessel"]
    time = sound.time.to_numpy()
    depth = sound.depth_m.to_numpy()
    flags = qc.depth_gate(depth, q["min_depth_m"], q["max_depth_m"]) | time_flags
    flags[np.isnat(time)] |= Flag.NO_TIME
    draft = v["transducer"][2] - v["waterline_z"]
    echo = qc.multiple_echoes(time, depth, flags == 0, draft=draft,
                              window_s=q["multiple_echo_window_s"], tolerance=q["multiple_echo_tolerance"])
    flags[echo] |= Flag.MULTIPLE_ECHO
    heave_free = depth - np.nan_to_num(sound.heave_m.to_numpy())
    usable = (flags & qc.REJECTING) == 0
    flags[qc.spikes(time, heave_free, usable, window_s=q["spike_window_s"], n_mad=q["spike_n_mad"],
                    min_abs_m=q["spike_min_m"])] |= Flag.SPIKE
    usable = (flags & qc.REJECTING) == 0
    flags[qc.steep_slope(time, heave_free, usable, latency_uncertainty_s=q["latency_uncertainty_s"],
                         limit_m=q["steep_slope_limit_m"])] |= Flag.STEEP_SLOPE
    flags[~sound.positioned.to_numpy()] |= Flag.NO_POSITION
    flags |= sound.gnss_flags.to_numpy()
    flags |= qc.speed_limits(sound.speed_ms.to_numpy(), q["stop_speed_ms"], q["max_speed_ms"])
    flags[chainage_beyond] |= Flag.BEYOND_CENTRELINE
    return flags


# --------------------------------------------------------------------------- process


def process(config, outdir=None, *, overwrite: bool = False, progress: bool = False,
            products=None) -> SurveyResult:
    """Process one survey day described by ``survey.toml``; write products to ``outdir`` when given."""
    cfg = config if isinstance(config, SurveyConfig) else load_config(config)
    names = ["read sounder", "read GNSS", "position", "centreline", "QC", "tide", "reduce", "truth", "products"]
    stage = _Stages(names, progress)
    t_start = _time.perf_counter()
    if outdir is not None:
        from .products.writer import check_outputs

        check_outputs(outdir, overwrite=overwrite)

    stage("read sounder")
    pings, sounder_acc = load_pings(cfg)
    stage("read GNSS")
    antennas, gnss_acc = load_gnss(cfg)
    port = antennas["port"]
    crs = resolve_crs(cfg["survey"]["crs"], port["lon"], port["lat"], key=f"{cfg.path}: survey.crs")
    projector = Projector(crs)

    stage("position")
    epochs = position_epochs(cfg, antennas, projector)
    sound = position_pings(cfg, pings, epochs)

    stage("centreline")
    all_gauges = read_gauges(cfg)
    centreline, cl_source = load_centreline(cfg, crs, epochs, all_gauges, projector)
    # in time order, so that a sounding near a tight meander's neck stays on the limb the boat is on
    s, n, beyond = centreline.locate(sound.x.to_numpy(), sound.y.to_numpy(), max_offset=cfg["qc"]["max_offset_m"],
                                     time=sound.time.to_numpy())
    sound["chainage_m"], sound["offset_m"] = s, n
    located = sound.positioned.to_numpy()
    if located.any() and beyond[located].mean() > 0.5:
        raise CentrelineError(f"{cl_source}: the centreline does not reach the survey: {beyond[located].mean():.0%} of "
                              f"the soundings lie beyond its ends or more than qc.max_offset_m = "
                              f"{cfg['qc']['max_offset_m']:.0f} m from it; check the file and its CRS, or omit "
                              "centreline.file to fit one from the track")
    es, _, _ = centreline.locate(epochs.x.to_numpy(), epochs.y.to_numpy(), time=epochs.time.to_numpy())
    epochs["chainage_m"] = es

    stage("QC")
    ppk = cfg["gnss"]["port_pos"] is not None
    rejecting = rejecting_flags(ppk)
    sound["depth_m"], tilt_flags = corrected_depth(cfg, sound)
    flags = apply_qc(cfg, sound, beyond, sound.time_flags.to_numpy() | tilt_flags)
    t0 = epochs.time.iloc[0]
    moving = ~qc.stops(np.nan_to_num(epochs.speed_ms.to_numpy()), cfg["qc"]["stop_speed_ms"])
    epoch_pass, directions = qc.split_passes(seconds_since(epochs.time, t0), es, moving)
    epochs["pass"] = epoch_pass
    # a ping belongs to the pass of the epoch just before it
    k = np.clip(np.searchsorted(epochs.time.to_numpy(), sound.time.to_numpy(), "right") - 1, 0, len(epochs) - 1)
    sound["pass"] = np.where(sound.positioned, epoch_pass[k], 0)
    sound["pass_name"] = [f"{p} {directions.get(p, '')}".strip() if p else "" for p in sound["pass"]]

    stage("tide")
    gauges, gauges_left_out = place_gauges(all_gauges, centreline, projector, max_offset_m=cfg["qc"]["max_offset_m"])
    if all_gauges and not gauges:
        raise TideError(f"{cfg['tide']['tables']}: no gauge lies on or near the centreline "
                        f"({'; '.join(g['name'] + ': ' + g['reason'] for g in gauges_left_out)})")
    tide = RiverTide(gauges, [g.chainage_m for g in gauges], beyond=cfg["tide"]["beyond_gauges"]) if gauges else None
    times = sound.time.to_numpy()
    from_tables = tide_from_tables(tide, s, times) if tide is not None else None
    model = read_separation(cfg["tide"]["separation_model"]) if cfg["tide"]["separation_model"] else None
    surface = sound.transducer_height_m.to_numpy() + sound.transducer_draft_m.to_numpy()
    from_gnss = tide_from_gnss(model, s, surface) if model is not None else None
    if cfg["tide"]["mode"] == "gnss":
        level, tide_sigma, tide_flags = from_gnss
    elif from_tables is not None:
        level, tide_sigma, tide_flags = from_tables
    else:  # lakes and impounded reaches
        level = np.full(len(sound), cfg["tide"]["constant_level_m"] or 0.0)
        tide_sigma, tide_flags = np.zeros(len(sound)), np.zeros(len(sound), np.int64)
    if from_tables is not None and cfg["tide"]["mode"] == "tables":
        no_tide = (tide_flags & Flag.NO_TIDE) != 0
        if no_tide[located].mean() > 0.5:
            lo, hi = (str(v)[:16] for v in tide.span)
            raise TideError(f"{cfg['tide']['tables']}: the tide tables cover {lo} – {hi} UTC but the survey runs "
                            f"{str(np.nanmin(times))[:16]} – {str(np.nanmax(times))[:16]} UTC; "
                            f"{no_tide[located].mean():.0%} of the soundings have no tide. Use tables for the survey day")
    flags |= tide_flags
    sound["tide_m"], sound["tide_uncertainty_m"] = level, tide_sigma

    stage("reduce")
    red = reduce_soundings(sound.depth_m.to_numpy(), sound.transducer_height_m.to_numpy(),
                           sound.transducer_draft_m.to_numpy(), level)
    for key, val in red.items():
        sound[key] = val
    sound["depth_cd_m"] = np.where(flags & (Flag.NO_DEPTH | Flag.NO_POSITION), np.nan, sound.depth_cd_m)
    sound["qc_flags"] = flags
    sound["qc_flag_names"] = qc.flag_names(flags)
    good = (flags & rejecting) == 0
    sound["accepted"] = good
    sound["tvu_m"] = sounding_tvu(cfg, sound, two_antennas="starboard" in antennas)
    sound["iho_order"] = uncertainty.best_order(sound.tvu_m.to_numpy(), sound.depth_cd_m.to_numpy())
    bin_m = cfg["qc"]["profile_bin_m"]
    profile = bin_by_chainage(s[good], red["depth_cd_m"][good], sound.pass_name.to_numpy()[good], bin_m, name="depth_cd_m")
    cd_ok = good & ((flags & (Flag.STOPPED | qc.HEIGHT_REJECTING)) == 0)
    cd_profile = bin_by_chainage(s[cd_ok], red["cd_height_m"][cd_ok], sound.pass_name.to_numpy()[cd_ok],
                                 cfg["qc"]["cd_bin_m"], name="cd_height_m")
    separation = None
    if cfg["tide"]["mode"] == "tables" and from_tables is not None and cd_ok.sum() > 0:
        separation = build_separation(
            s[cd_ok], red["cd_height_m"][cd_ok], sound.pass_name.to_numpy()[cd_ok], bin_m=cfg["qc"]["cd_bin_m"],
            tide_uncertainty=tide_sigma[cd_ok],
            meta={"crs": crs.to_string(), "centreline": cl_source, "survey": cfg["survey"]["name"],
                  "tide_tables": str(cfg["tide"]["tables"]), "time_span": f"{np.nanmin(times)} / {np.nanmax(times)}"})

    stage("truth")
    summary = _summary(cfg, sound, epochs, flags, rejecting, sounder_acc, gnss_acc, centreline, cl_source, gauges,
                       directions, cd_profile, crs)
    summary["gauges_left_out"] = gauges_left_out
    summary["tide"] = {"mode": cfg["tide"]["mode"],
                       "source": (str(cfg["tide"]["separation_model"]) if cfg["tide"]["mode"] == "gnss"
                                  else str(cfg["tide"]["tables"]) if tide is not None
                                  else f"constant {cfg['tide']['constant_level_m'] or 0.0} m"),
                       "uncertainty_m": {"mean": _finite_stat(np.mean, tide_sigma[good]),
                                         "max": _finite_stat(np.max, tide_sigma[good])}}
    if from_tables is not None and from_gnss is not None:
        summary["reduction_comparison"] = compare_reductions(from_tables, from_gnss, s, good)

    def med(col):
        return _finite_stat(np.median, sound[col].to_numpy()[good])

    summary["tvu_components"] = {
        "source": "riverdepth.pipeline.sounding_tvu (95 %: 1.96 × the 1σ parts in quadrature)",
        "sounder": "0.03 m ⊕ 0.1 % of depth (1σ)",
        "gnss": f"sdu of the GNSS solutions, median {med('gnss_sdu_m')} m (1σ)",
        "tide": f"tide uncertainty of the tide stage, median {med('tide_uncertainty_m')} m (1σ)",
        "roll": "transducer athwartship lever arm × √2·sdu / antenna baseline (1σ)",
        "heave": f"vessel.heave_sigma_m = {cfg['vessel']['heave_sigma_m']} m (1σ)", "k": 1.96}
    if cfg["qc"]["estimate_latency"]:
        summary["sounder_latency"] = latency_check(cfg, sound, flags, rejecting)
    if cfg["truth"]["dir"] is not None:
        from .sim.truth import compare_with_truth

        summary["truth"] = compare_with_truth(cfg["truth"]["dir"], sound, flags, directions, rejecting)

    result = SurveyResult(cfg, crs, sound, epochs, centreline, cl_source, gauges, tide, profile, cd_profile, summary,
                          separation)
    stage("products")
    summary["timings_s"] = stage.timings
    if outdir is not None:
        from .products.writer import write_products

        summary["processing_time_s"] = round(_time.perf_counter() - t_start, 2)
        write_products(result, outdir, products=products)
        if separation is not None and (products is None or "separation" in products):
            separation.write(Path(outdir) / "cd_separation.csv")
    stage.close()
    return result


def _summary(cfg, sound, epochs, flags, rejecting, sounder_acc, gnss_acc, centreline, cl_source, gauges, directions,
             cd_profile, crs) -> dict:
    t = sound.time.to_numpy()
    per_flag = {f.name: int(((flags & f) != 0).sum()) for f in Flag}
    positioned = sound.positioned.to_numpy()
    in_layer, rejected = int(positioned.sum()), int((~positioned).sum())
    usable = int(((flags & rejecting) == 0).sum())
    passes = {}
    for p, name in directions.items():
        sel = sound["pass"].to_numpy() == p
        if sel.any():
            passes[f"{p} {name}"] = {
                "start": str(t[sel].min()), "end": str(t[sel].max()), "pings": int(sel.sum()),
                "chainage_km": [round(float(np.nanmin(sound.chainage_m[sel])) / 1000, 3),
                                round(float(np.nanmax(sound.chainage_m[sel])) / 1000, 3)],
            }
    agreement = None
    names = list(passes)
    if len(names) >= 2:
        ag = pass_agreement(cd_profile.rename(columns={"group": "group"}), "cd_height_m", names[0], names[1])
        agreement = {"passes": names[:2], "per_5km": ag.round(4).to_dict(orient="records")}
    return {
        "survey": cfg["survey"]["name"],
        "config": str(cfg.path),
        "crs": crs.to_string(),
        "time_span": {"start": str(np.nanmin(t)), "end": str(np.nanmax(t))},
        "inputs": {"sounder": sounder_acc, "gnss": gnss_acc},
        "pings": {
            "total": int(len(sound)),
            "soundings_layer": in_layer,
            "rejected_layer": rejected,
            "usable": usable,
            "flagged": int((flags != 0).sum()),
            "per_flag": per_flag,
            # every sounder line in one bucket, every ping in exactly one layer, every unpositioned ping flagged
            "reconciles": bool(sounder_acc["lines_reconcile"] and len(sound) == sounder_acc["pings"]
                               and in_layer + rejected == len(sound) and per_flag["NO_POSITION"] == rejected),
        },
        "passes": passes,
        "centreline": {"source": cl_source, "length_m": round(float(centreline.length), 1), **centreline.describe(),
                       **({"fit": centreline.fit_report} if hasattr(centreline, "fit_report") else {})},
        "gauges": [{"name": g.name, "chainage_m": round(g.chainage_m, 1), "events": int(len(g.times))} for g in gauges],
        "cd_height_pass_agreement": agreement,
    }
