"""Simulated survey days with known truth, written as real raw formats: ``simulate_day(outdir, SimConfig())``
writes a survey.toml, the raw GNSS (.pos, NMEA) and echo-sounder logs, tide tables and the truth of one day
on a simulated tidal river; :mod:`riverdepth.sim.truth` scores a processed day against it."""

from .boat import Track, vessel_to_enu
from .config import SimConfig
from .day import SimResult, simulate_day
from .river import River, SimGauge

__all__ = ["SimConfig", "River", "SimGauge", "SimResult", "Track", "simulate_day", "vessel_to_enu"]
