"""riverdepth: river bathymetry survey processing, raw logs to chart-datum depths by chainage.

The public API, for scripts and notebooks::

    import riverdepth as rd
    result = rd.process("demo-survey/survey.toml")        # SurveyResult: soundings DataFrame, centreline, tide …
    line = rd.Centreline.read("centreline.csv", "EPSG:32750")
    s, n, beyond = line.locate(x, y)

Names are imported on first use, so ``import riverdepth`` stays quick for the CLI.
"""

from importlib import import_module

__version__ = "0.1.0"

_API = {
    "process": "pipeline", "SurveyResult": "pipeline",
    "load_config": "config", "SurveyConfig": "config",
    "Centreline": "centreline",
    "RiverTide": "tide", "halfwave_level": "tide", "load_tide_source": "tide", "read_gauge_sources": "tide",
    "SeparationModel": "separation", "read_separation": "separation",
    "grid_soundings": "grid", "nearest_approach": "approach", "write_report": "report",
    "estimate_latency": "calibrate", "sound_speed": "calibrate", "estimate_tvu": "uncertainty",
    "best_order": "uncertainty",
    "read_tide_tables": "io.tides", "Gauge": "io.tides",
    "read_nmea": "io.nmea", "read_pos": "io.ppk",
    "inspect_log": "inspect",
    "Flag": "qc",
    "simulate_day": "simulate", "SimConfig": "simulate",
    "RiverdepthError": "errors",
}

__all__ = ["__version__", *_API]


def __getattr__(name):
    if name in _API:
        value = getattr(import_module(f".{_API[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'riverdepth' has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
