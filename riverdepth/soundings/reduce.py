"""Reduction of soundings: bed elevation, depth below the surface, depth below chart datum, CD height.

    bed elevation        = transducer height − sounder depth (vertical beam)       (tide-independent)
    depth below surface  = sounder depth + transducer draft below the mean surface
    water surface        = transducer height + transducer draft
    depth below CD       = depth below surface − tide            (tide = water level above CD)
    CD height            = water-surface height − tide           (ellipsoidal height of chart datum)

The draft is the transducer's depth below the *mean* water surface: static waterline, lever arm rotated by
the attitude, squat, and heave taken out. Depth below the surface needs no GNSS height, so a survey with
only horizontal positions still reduces to chart datum with a tide; bed elevation and CD height need heights.
"""

from __future__ import annotations

import numpy as np

__all__ = ["transducer_draft", "reduce_soundings"]


def transducer_draft(lever_up, heave, squat_m, waterline_z: float) -> np.ndarray:
    """Depth (m, positive down) of the transducer below the mean water surface.

    ``lever_up`` is the up component of the rotated reference-point → transducer lever arm (negative for a
    transducer below the reference point). The static waterline lies ``waterline_z`` below the reference point
    (z down); squat sinks the hull, raising the water on it; heave (up) lifts the transducer above its mean.
    """
    return -np.asarray(lever_up) - waterline_z + np.asarray(squat_m) - np.asarray(heave)


def reduce_soundings(depth_below_transducer, transducer_height, draft, tide) -> dict[str, np.ndarray]:
    """All reduced quantities per sounding, as a dict of arrays (NaN propagates)."""
    d = np.asarray(depth_below_transducer, float)
    z_tr, draft, tide = (np.asarray(a, float) for a in (transducer_height, draft, tide))
    depth_surface = d + draft
    surface = z_tr + draft
    return {
        "bed_elevation_m": z_tr - d,
        "depth_surface_m": depth_surface,
        "water_surface_m": surface,
        "depth_cd_m": depth_surface - tide,
        "cd_height_m": surface - tide,
    }
