"""Simulation of survey days with known truth (see :mod:`riverdepth.sim` for the public API)."""

from .boat import Track, vessel_to_enu
from .config import SimConfig
from .day import SimResult, simulate_day
from .river import River, SimGauge

__all__ = ["SimConfig", "River", "SimGauge", "SimResult", "Track", "simulate_day", "vessel_to_enu"]
