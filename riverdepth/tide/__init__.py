"""Tide from gauge tables: sine half-wave between extremes and interpolation along the river."""

from .halfwave import halfwave_level, halfwave_level_rows
from .river import EventPairs, RiverTide, TideFlag, TideResult

__all__ = ["halfwave_level", "halfwave_level_rows", "RiverTide", "TideResult", "TideFlag", "EventPairs"]
