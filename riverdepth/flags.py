"""Quality flags of a sounding, and the one rule for which of them keep it out of the products.

Every sounding keeps its flags; nothing is dropped. ``Flag`` values are stable (they are written to the
GeoPackage as integers), so new flags only ever take new bits.
"""

from __future__ import annotations

import enum

import numpy as np

from .labels import labels

__all__ = ["Flag", "REJECTING", "HEIGHT_REJECTING", "rejecting_flags", "flag_names"]


class Flag(enum.IntFlag):
    """Why a sounding is doubtful. 0 = accepted."""

    NO_DEPTH = 1           # sounder gave an empty or zero depth (dropout)
    DEPTH_GATE = 2         # depth outside qc.min_depth_m .. qc.max_depth_m
    MULTIPLE_ECHO = 4      # ≈ 2× or 3× the local depth: a second (or third) echo
    NO_POSITION = 8        # no GNSS within gnss.max_gap_s of the ping: cannot be positioned (→ rejected)
    STOPPED = 16           # speed over ground below qc.stop_speed_ms
    BEYOND_CENTRELINE = 32  # foot of the perpendicular beyond the ends of the centreline, or offset too large
    TIDE_HELD = 64         # beyond the end gauges: the nearest gauge's tide was held
    NO_TIDE = 128          # no tide for this place and time (outside the tables, or refused)
    NO_TIME = 256          # the ping has no usable time
    SPIKE = 512            # departs from the along-track rolling median by more than the robust threshold (fish, weed)
    GNSS_FLOAT = 1024      # positioned from a float (or PPP) GNSS solution: decimetre heights
    GNSS_DGPS = 2048       # positioned from a DGPS/SBAS solution: decimetre-to-metre positions, metre heights
    GNSS_SINGLE = 4096     # positioned from a single-point (or invalid/estimated/unknown) solution: metres
    GNSS_STD = 8192        # GNSS standard deviation, satellite count or HDOP beyond its limit
    SPEED = 16384          # speed over ground above qc.max_speed_ms
    TILT_CORRECTED = 32768  # beam tilted beyond its half-angle: depth corrected for the tilt
    TILT = 65536           # beam tilt beyond qc.max_tilt_deg: the correction is not trusted
    STEEP_SLOPE = 131072   # depth changes so fast that the latency uncertainty makes an error above the limit
    DEAD_RECKONED = 262144  # position bridged over a GNSS gap from the last speed and course
    TIME_SUSPECT = 524288  # the logger time was duplicated or out of order and had to be adjusted (ping or its epochs)


#: Flags that make a sounding unusable for the products (others only qualify it).
REJECTING = (Flag.NO_DEPTH | Flag.DEPTH_GATE | Flag.MULTIPLE_ECHO | Flag.NO_POSITION | Flag.NO_TIDE | Flag.NO_TIME
             | Flag.SPIKE | Flag.TILT)

#: Flags that keep a sounding out of products built on its GNSS height (CD height, separation model).
HEIGHT_REJECTING = Flag.GNSS_FLOAT | Flag.GNSS_DGPS | Flag.GNSS_SINGLE | Flag.GNSS_STD | Flag.DEAD_RECKONED


def flag_names(flags):
    """Readable ``"NO_DEPTH|STOPPED"`` strings for an integer flag array ('' when accepted): a text column."""
    values, codes = np.unique(np.asarray(flags, dtype=np.int64).ravel(), return_inverse=True)
    return labels(codes, ["|".join(f.name for f in Flag if f & value) for value in values])


def rejecting_flags(ppk: bool) -> int:
    """Flags that keep a sounding out of the products: :data:`REJECTING`, and among PPK solutions also a
    single-point fix (metres off where the others are centimetres)."""
    return int(REJECTING | (Flag.GNSS_SINGLE if ppk else 0))
