"""Synthetic survey days with known truth, written as real raw formats.

``simulate_day(outdir, SimConfig())`` writes a survey.toml, the raw GNSS (.pos, NMEA) and echo-sounder
logs, tide tables and the truth (per-ping true positions, bed, tide, chart datum) of one day on a
simulated tidal river. The implementation lives in :mod:`riverdepth.sim`.
"""

from .sim import River, SimConfig, SimGauge, SimResult, Track, simulate_day, vessel_to_enu

__all__ = ["SimConfig", "River", "SimGauge", "SimResult", "Track", "simulate_day", "vessel_to_enu"]
