"""Vessel motion: attitude from two antennas, lever arms rotated in 3-D, speed over ground, squat, heave,
the transducer's draft.

Vessel frame: x forward, y starboard, z down. World frame: local east, north, up (grid E/N of the projected
CRS and ellipsoidal height). Angles in degrees: heading ψ clockwise from grid north, pitch θ bow up positive,
roll φ starboard down positive. The rotation vessel → NED is R = Rz(ψ)·Ry(θ)·Rx(φ); NED → ENU swaps the first
two axes and negates the third. One rotation function serves every offset.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "rotation_vessel_to_enu", "vessel_to_enu", "attitude_from_antennas", "heading_from_track",
    "speed_over_ground", "squat", "heave_from_height", "transducer_draft",
]


def rotation_vessel_to_enu(heading_deg, pitch_deg, roll_deg) -> np.ndarray:
    """(N, 3, 3) matrices taking vessel-frame vectors (x fwd, y stbd, z down) to ENU."""
    psi, theta, phi = (np.radians(np.asarray(a, float)) for a in np.broadcast_arrays(heading_deg, pitch_deg, roll_deg))
    cps, sps, cth, sth, cph, sph = np.cos(psi), np.sin(psi), np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
    # rows of R_ned = Rz(psi) Ry(theta) Rx(phi)
    r_n = np.stack([cps * cth, cps * sth * sph - sps * cph, cps * sth * cph + sps * sph], -1)
    r_e = np.stack([sps * cth, sps * sth * sph + cps * cph, sps * sth * cph - cps * sph], -1)
    r_d = np.stack([-sth, cth * sph, cth * cph], -1)
    return np.stack([r_e, r_n, -r_d], -2)


def vessel_to_enu(offset, heading_deg, pitch_deg, roll_deg) -> np.ndarray:
    """ENU displacement (N, 3) of a vessel-frame offset (3,) or (N, 3) at the given attitude."""
    rot = rotation_vessel_to_enu(heading_deg, pitch_deg, roll_deg)
    off = np.broadcast_to(np.asarray(offset, float), rot.shape[:-1])
    return np.einsum("nij,nj->ni", rot, off)


def attitude_from_antennas(port_enu, starboard_enu, port_offset, starboard_offset):
    """Heading and roll (degrees) from two antenna positions (N, 3) ENU and their vessel-frame offsets.

    b = S − P; heading ψ = azimuth(b) − azimuth of the baseline in the vessel frame (90° for a purely
    athwartships pair). Roll φ = atan2(−b_up, |b_horizontal|): starboard antenna lower → b_up < 0 → φ > 0,
    the starboard-down-positive convention. Exact for zero pitch; the configured pitch is small on a survey
    launch.
    """
    b = np.asarray(starboard_enu, float) - np.asarray(port_enu, float)
    bv = np.asarray(starboard_offset, float) - np.asarray(port_offset, float)
    azimuth = np.degrees(np.arctan2(b[:, 0], b[:, 1]))
    heading = (azimuth - np.degrees(np.arctan2(bv[1], bv[0]))) % 360.0
    roll = np.degrees(np.arctan2(-b[:, 2], np.hypot(b[:, 0], b[:, 1])))
    return heading, roll


def heading_from_track(t_s, east, north, *, min_speed=0.3):
    """Course over ground (degrees) from positions, used as heading when only one antenna is present."""
    ve, vn = np.gradient(east, t_s), np.gradient(north, t_s)
    course = np.degrees(np.arctan2(ve, vn)) % 360.0
    return np.where(np.hypot(ve, vn) >= min_speed, course, np.nan)


def speed_over_ground(t_s, east, north, *, window_s: float = 5.0) -> np.ndarray:
    """Speed over ground (m/s) from positions, centred differences over about ``window_s``."""
    t_s = np.asarray(t_s, float)
    n = t_s.size
    if n < 2:
        return np.full(n, np.nan)
    dt = np.median(np.diff(t_s))
    k = max(1, int(round(window_s / dt / 2)))
    i0, i1 = np.clip(np.arange(n) - k, 0, n - 1), np.clip(np.arange(n) + k, 0, n - 1)
    span = t_s[i1] - t_s[i0]
    dist = np.hypot(east[i1] - east[i0], north[i1] - north[i0])
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(span > 0, dist / span, np.nan)


def squat(speed_ms, coefficient: float) -> np.ndarray:
    """Squat (m, positive = vessel sinks) = coefficient × speed²."""
    return coefficient * np.asarray(speed_ms, float) ** 2


def heave_from_height(t_s, height, *, window_s: float = 30.0) -> np.ndarray:
    """Heave (m, up) = height minus its centred running mean over ``window_s``.

    Tide and squat change over minutes, waves over seconds: the high-pass keeps the waves. Works on an
    irregular series with gaps (the mean is taken over samples within ±window/2 in time).
    """
    t_s, height = np.asarray(t_s, float), np.asarray(height, float)
    good = np.isfinite(height) & np.isfinite(t_s)
    tg, hg = t_s[good], height[good]
    csum = np.concatenate([[0.0], np.cumsum(hg)])
    lo = np.searchsorted(tg, tg - window_s / 2, "left")
    hi = np.searchsorted(tg, tg + window_s / 2, "right")
    out = np.full(height.shape, np.nan)
    out[good] = hg - (csum[hi] - csum[lo]) / (hi - lo)
    return out


def transducer_draft(lever_up, heave, squat_m, waterline_z: float) -> np.ndarray:
    """Depth (m, positive down) of the transducer below the mean water surface.

    ``lever_up`` is the up component of the rotated reference-point → transducer lever arm (negative for a
    transducer below the reference point). The static waterline lies ``waterline_z`` below the reference point
    (z down); squat sinks the hull, raising the water on it; heave (up) lifts the transducer above its mean.
    """
    return -np.asarray(lever_up) - waterline_z + np.asarray(squat_m) - np.asarray(heave)
