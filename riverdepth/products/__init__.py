"""Products of a survey day: GeoPackage layers, the bed-surface GeoTIFF, figures, the report, summary.json."""

from .approach import nearest_approach, read_landmarks
from .files import FIGURES, PRODUCTS, check_outputs
from .layers import LAYER_DESCRIPTIONS, sounding_columns
from .redo import regrid, rereport
from .report import render_report, write_report
from .writer import write_products

__all__ = ["nearest_approach", "read_landmarks", "FIGURES", "PRODUCTS", "check_outputs", "LAYER_DESCRIPTIONS",
           "sounding_columns", "regrid", "rereport", "render_report", "write_report", "write_products"]
