"""Tide: water level at gauges from any source (tables, series, harmonics, shapes, secondary ports,
constants) and along the river between them."""

from .gauges import locate_gauge, place_gauges
from .halfwave import as_utc_ns, halfwave_level, halfwave_level_rows, sine_halfwave
from .harmonic import EQUILIBRIUM_INFERENCE, HarmonicSource
from .loader import (CENTRELINE_FILE, MAX_GAUGE_OFFSET_M, build_sources, load_tide_source, read_gauge_sources,
                     source_from_file)
from .pairing import MAIN_KINDS, EventPairs, pair_events
from .river import RiverTide, TideFlag, TideResult, as_source
from .secondary import SecondarySource
from .separation import SeparationModel, build_separation, read_separation
from .series import SeriesSource
from .shape import PHASES, ShapeModel, ShapeSource, learn_shape, table_events_over
from .sources import (DEFAULT_SIGMA_M, HIGH_KINDS, LOW_KINDS, ConstantSource, Events, GaugeSource, TableSource,
                      find_extremes)

__all__ = ["halfwave_level", "halfwave_level_rows", "sine_halfwave", "as_utc_ns", "RiverTide", "TideResult",
           "TideFlag", "EventPairs", "pair_events", "MAIN_KINDS", "as_source", "GaugeSource", "TableSource",
           "ShapeSource", "ShapeModel", "learn_shape", "table_events_over", "PHASES", "SeriesSource",
           "HarmonicSource", "EQUILIBRIUM_INFERENCE", "SecondarySource", "ConstantSource", "Events", "find_extremes",
           "HIGH_KINDS", "LOW_KINDS", "DEFAULT_SIGMA_M", "load_tide_source", "read_gauge_sources", "build_sources",
           "source_from_file", "CENTRELINE_FILE", "MAX_GAUGE_OFFSET_M", "place_gauges", "locate_gauge",
           "SeparationModel", "build_separation", "read_separation"]
