"""Reduction of soundings: bed elevation, depth below the surface, depth below chart datum, CD height.

    bed elevation        = transducer height − sounder depth (vertical beam)       (tide-independent)
    depth below surface  = water-surface height − bed elevation
    depth below CD       = depth below surface − tide            (tide = water level above CD)
    CD height            = water-surface height − tide           (ellipsoidal height of chart datum)

The water-surface height is the mean surface at the boat: antenna-derived reference-point height with heave
removed, moved to the waterline (static waterline offset plus squat).
"""

from __future__ import annotations

import numpy as np

__all__ = ["water_surface_height", "reduce_soundings"]


def water_surface_height(rp_height, heave, squat_m, waterline_z: float) -> np.ndarray:
    """Ellipsoidal height of the mean water surface at the vessel (m).

    The waterline sits ``waterline_z`` below the reference point (z down) when at rest; squat sinks the
    hull, so the water stands ``squat`` higher on it; heave (up) is taken out to get the mean surface.
    """
    return np.asarray(rp_height) - np.asarray(heave) - waterline_z + np.asarray(squat_m)


def reduce_soundings(depth_below_transducer, transducer_height, surface_height, tide) -> dict[str, np.ndarray]:
    """All reduced quantities per sounding, as a dict of arrays (NaN propagates)."""
    bed = np.asarray(transducer_height) - np.asarray(depth_below_transducer)
    depth_surface = np.asarray(surface_height) - bed
    return {
        "bed_elevation_m": bed,
        "depth_surface_m": depth_surface,
        "depth_cd_m": depth_surface - np.asarray(tide),
        "cd_height_m": np.asarray(surface_height) - np.asarray(tide),
    }
