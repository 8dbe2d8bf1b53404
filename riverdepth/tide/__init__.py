"""Tide: water level at gauges from any source (tables, series, harmonics, shapes, secondary ports,
constants) and along the river between them."""

from .halfwave import halfwave_level, halfwave_level_rows
from .harmonic import HarmonicSource
from .loader import build_sources, load_tide_source, read_gauge_sources, source_from_file
from .pairing import EventPairs, pair_events
from .river import RiverTide, TideFlag, TideResult, as_source
from .secondary import SecondarySource
from .series import SeriesSource
from .shape import ShapeModel, ShapeSource, learn_shape
from .sources import ConstantSource, GaugeSource, TableSource, find_extremes

__all__ = ["halfwave_level", "halfwave_level_rows", "RiverTide", "TideResult", "TideFlag", "EventPairs", "pair_events",
           "as_source", "GaugeSource", "TableSource", "ShapeSource", "ShapeModel", "learn_shape", "SeriesSource",
           "HarmonicSource", "SecondarySource", "ConstantSource", "find_extremes", "load_tide_source",
           "read_gauge_sources", "build_sources", "source_from_file"]
