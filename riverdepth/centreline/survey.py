"""The centreline of a survey day: the configured file or a line fitted from the track, mouth first."""

from __future__ import annotations

import logging

import numpy as np

from ..config import CentrelineSettings
from ..errors import CentrelineError
from ..geodesy import Projector, parse_lat_lon
from .line import Centreline
from .orient import orient_by_tide

__all__ = ["survey_centreline"]

log = logging.getLogger(__name__)


def survey_centreline(c: CentrelineSettings, crs, epochs, gauges, projector: Projector, *,
                      config_path) -> tuple[Centreline, str]:
    """The configured centreline, or one fitted from the epochs' track, with chainage 0 at the mouth; and a
    description of where it came from.

    Orientation: ``centreline.mouth`` ("lat,lon": chainage 0 at the end nearer it), else
    ``centreline.reverse``, else the file's direction (checked against the tide lag: a warning if the tide
    reaches the far end first) or, for a fitted line, the tide lag. Chainage in ``centreline.distance``
    metres (ground: at ``centreline.height_m``, default the median GNSS height of the waterline).
    """
    kw = {"distance": c.distance}
    if c.distance == "ground":
        kw["height_m"] = c.height_m if c.height_m is not None else float(np.nanmedian(epochs.height.to_numpy()))
    mouth = None
    if c.mouth is not None:
        mouth = projector.forward(*parse_lat_lon(c.mouth, f"{config_path}: centreline.mouth", CentrelineError))
    if c.file is not None:
        line = Centreline.read(c.file, crs, layer=c.layer, reverse=c.reverse, **kw)
        source = str(c.file)
        if mouth is not None:
            line = line.oriented(float(mouth[0]), float(mouth[1]))
            source += " (chainage 0 at centreline.mouth)"
        elif len(gauges) >= 2 and orient_by_tide(line, gauges, projector)[1]:
            log.warning("%s: the tide reaches the far end of the centreline first — is it drawn from the mouth "
                        "upstream? (set centreline.reverse = true or centreline.mouth)", c.file)
            source += " (warning: the tide lag suggests the far end is the mouth)"
        return line, f"{source}; {line.distance_note()}"
    try:
        line = Centreline.fit(epochs.x.to_numpy(), epochs.y.to_numpy(), crs, spacing=c.fit_spacing_m,
                              smooth_m=c.fit_smooth_m, **kw)
    except CentrelineError as exc:
        raise CentrelineError(f"{config_path}: no centreline.file given and none can be fitted from the track "
                              f"({exc}); set centreline.file to a CSV of latitude_deg,longitude_deg from the "
                              "mouth upstream (or a GeoPackage/GeoJSON line)") from None
    if mouth is not None:
        line, how = line.oriented(float(mouth[0]), float(mouth[1])), " (chainage 0 at centreline.mouth)"
    elif c.reverse:
        line, how = line.reversed(), " (reversed by centreline.reverse)"
    else:
        line, flipped = orient_by_tide(line, gauges, projector)
        how = " (turned mouth-first by the tide lag)" if flipped else ""
    return line, f"fitted from the track{how}; {line.distance_note()}"
