"""The bed surface: accepted soundings gridded by kriging in channel coordinates (:mod:`.grid`), what the
dredging computations and the products are built on."""

from .grid import (BANDS, COVERAGE_INTERPOLATED, COVERAGE_SURVEYED, BedGrid, GridParams, Variogram, accepted_soundings,
                   contour_lines, coverage_polygons, cross_section_lines, decimate, default_sections, fit_variogram,
                   grid_soundings, krige, sample_sections)

__all__ = ["BANDS", "COVERAGE_INTERPOLATED", "COVERAGE_SURVEYED", "BedGrid", "GridParams", "Variogram",
           "accepted_soundings", "contour_lines", "coverage_polygons", "cross_section_lines", "decimate",
           "default_sections", "fit_variogram", "grid_soundings", "krige", "sample_sections"]
