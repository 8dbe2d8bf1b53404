"""riverdepth: river bathymetry survey processing, raw logs to chart-datum depths by chainage.

The public API, for scripts and notebooks::

    import riverdepth as rd
    result = rd.process("demo-survey/survey.toml")        # SurveyResult: soundings DataFrame, centreline, tide …
    line = rd.Centreline.read("centreline.csv", "EPSG:32750")
    s, n, beyond = line.locate(x, y)

The stages live in subpackages that import only downwards (see docs/architecture.md): ``io`` (readers and
writers), ``position``, ``centreline``, ``soundings``, ``tide``, ``products`` and ``sim``; ``pipeline``
runs them in order.
"""

__version__ = "0.1.0"

import importlib as _importlib

#: public name → the module it comes from; imported on first use (PEP 562), so ``import riverdepth`` and the
#: ``riverdepth`` command start without loading every stage (pandas, scipy, GDAL, …) first
_EXPORTS = {
    "RiverdepthError": ".errors", "SurveyConfig": ".config", "load_config": ".config", "Flag": ".flags",
    "read_nmea": ".io.nmea", "read_pos": ".io.ppk", "Gauge": ".io.tides", "read_tide_tables": ".io.tides",
    "inspect_log": ".io.inspect", "Centreline": ".centreline.line", "RiverTide": ".tide",
    "halfwave_level": ".tide", "load_tide_source": ".tide", "read_gauge_sources": ".tide",
    "SeparationModel": ".tide.separation", "read_separation": ".tide.separation",
    "estimate_latency": ".soundings.calibrate", "sound_speed": ".soundings.calibrate",
    "best_order": ".soundings.tvu", "estimate_tvu": ".soundings.tvu", "grid_soundings": ".surface.grid",
    "Template": ".dredge", "read_template": ".dredge", "run_dredge": ".dredge",
    "nearest_approach": ".products.approach", "redredge": ".products.redo", "SurveyProducts": ".products.output",
    "read_products": ".products.output", "compare_surveys": ".dredge.compare", "compare_folders": ".products.change",
    "write_report": ".products.report", "SurveyResult": ".pipeline", "process": ".pipeline", "SimConfig": ".sim",
    "simulate_day": ".sim",
}

__all__ = [
    "__version__", "RiverdepthError", "SurveyConfig", "load_config", "Flag", "read_nmea", "read_pos", "Gauge",
    "read_tide_tables", "inspect_log", "Centreline", "RiverTide", "halfwave_level", "load_tide_source",
    "read_gauge_sources", "SeparationModel", "read_separation", "estimate_latency", "sound_speed", "best_order",
    "estimate_tvu", "grid_soundings", "Template", "read_template", "run_dredge", "nearest_approach", "write_report",
    "redredge", "SurveyProducts", "read_products", "SurveyResult", "process", "SimConfig",
    "simulate_day",
    "compare_surveys", "compare_folders",   # two surveys compared (riverdepth change)
]


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'riverdepth' has no attribute {name!r}")
    value = getattr(_importlib.import_module(_EXPORTS[name], __name__), name)
    globals()[name] = value  # once
    return value


def __dir__():
    return sorted({*globals(), *_EXPORTS})
