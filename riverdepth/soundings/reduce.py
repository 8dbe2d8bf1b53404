"""Reduction of soundings: bed elevation, depth below the surface, depth below chart datum, CD height.

    bed elevation        = transducer height − sounder depth (vertical beam)       (tide-independent)
    depth below surface  = sounder depth + transducer draft below the mean surface
    water surface        = transducer height + transducer draft
    depth below CD       = depth below surface − tide            (tide = water level above CD)
    CD height            = water-surface height − tide           (ellipsoidal height of chart datum)

The draft is the transducer's depth below the *mean* water surface
(:func:`riverdepth.position.motion.transducer_draft`). Depth below the surface needs no GNSS height, so a
survey with only horizontal positions still reduces to chart datum with a tide; bed elevation and CD height
need heights.
"""

from __future__ import annotations

import numpy as np

__all__ = ["reduce_soundings"]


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
