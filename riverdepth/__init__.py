"""riverdepth: river bathymetry survey processing, raw logs to chart-datum depths by chainage."""

__version__ = "0.1.0"
