"""Products of a survey day: GeoPackage layers, the bed-surface GeoTIFF, figures, the report, summary.json.

Read an output folder back with :func:`read_products`. The figure modules are public too, for notebooks and
scripts (each function writes one PNG): :mod:`.plots` (the day's figures), :mod:`.quality_figures` (TVU against
the IHO orders), :mod:`.dredge_figures` and :mod:`.channel_figures` (the dredging plan).
"""

import importlib as _importlib

#: public name → its module, imported on first use (PEP 562): ``riverdepth.products.files`` (the product names,
#: which the CLI's options need) loads without the writers, figures and GDAL
_EXPORTS = {"nearest_approach": ".approach", "read_landmarks": ".approach", "FIGURES": ".files", "PRODUCTS": ".files",
            "check_outputs": ".files", "LAYER_DESCRIPTIONS": ".layers", "sounding_columns": ".layers",
            "SurveyProducts": ".output", "read_products": ".output", "regrid": ".redo", "rereport": ".redo",
            "render_report": ".report", "write_report": ".report", "write_products": ".writer"}

__all__ = ["nearest_approach", "read_landmarks", "FIGURES", "PRODUCTS", "check_outputs", "LAYER_DESCRIPTIONS",
           "sounding_columns", "SurveyProducts", "read_products", "regrid", "rereport", "render_report", "write_report",
           "write_products"]


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'riverdepth.products' has no attribute {name!r}")
    value = getattr(_importlib.import_module(_EXPORTS[name], __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted({*globals(), *_EXPORTS})
