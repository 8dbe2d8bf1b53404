"""One loader for every tide source: a tide-table directory or a single gauge file.

``load_tide_source(path)``:

* a **directory** (or its ``gauges.csv``) → :class:`RiverTide` over all its gauges, each built by the
  method its row names (format: :mod:`riverdepth.io.tides`). Gauges without ``chainage_m`` are placed by
  projecting their position onto ``centreline`` (or the directory's ``centreline.csv``); the centreline
  used is kept as ``RiverTide.centreline`` (None without one);
* a **single gauge file** → its :class:`GaugeSource`: CSV or DIA high/low waters → :class:`TableSource`,
  CSV or DIA series → :class:`SeriesSource`, harmonic constants ``.json`` → :class:`HarmonicSource`.
"""

from __future__ import annotations

import logging
import math
from pathlib import Path

from ..centreline.line import Centreline
from ..errors import InputFormatError, TideError
from ..geodesy import Projector
from ..io.tides import (GaugeSpec, file_content, read_extremes_file, read_gauge_index, read_series_file,
    warn_datum_mismatch)
from ..utc import to_seconds
from .gauges import locate_gauge, place_gauges
from .harmonic import HarmonicSource
from .river import RiverTide
from .secondary import SecondarySource
from .series import SeriesSource
from .shape import ShapeModel, ShapeSource, learn_shape
from .sources import ConstantSource, GaugeSource, TableSource

__all__ = ["load_tide_source", "read_gauge_sources", "build_sources", "source_from_file", "CENTRELINE_FILE",
           "MAX_GAUGE_OFFSET_M"]

log = logging.getLogger(__name__)

#: the optional centreline of a tide-table directory (CSV of latitude_deg,longitude_deg from the mouth)
CENTRELINE_FILE = "centreline.csv"
#: a gauge farther than this from the centreline (or beyond its ends) cannot be placed on it
MAX_GAUGE_OFFSET_M = 2000.0


def _is_index(path: Path) -> bool:
    return path.is_dir() or path.name.lower() == "gauges.csv"


def source_from_file(path, name: str | None = None, **kw) -> GaugeSource:
    """The source a single gauge file holds (see module docstring)."""
    path = Path(path)
    if path.suffix.lower() == ".json":
        return HarmonicSource.load(path, **({"name": name} if name else {}), **kw)
    if file_content(path) == "extremes":
        g = read_extremes_file(path, name)
        return TableSource(g.name, g.times, g.heights, g.kinds, latitude_deg=g.latitude_deg,
                           longitude_deg=g.longitude_deg, datum=g.datum, source=str(path), extra=g.extra, **kw)
    s = read_series_file(path, name)
    kw.setdefault("latitude_deg", s.latitude_deg)
    kw.setdefault("longitude_deg", s.longitude_deg)
    return SeriesSource(s.name, s.times, s.levels_m, datum=s.datum, source=str(path), extra=s.extra, **kw)


def _sigma(spec: GaugeSpec):
    return spec.sigma_m if math.isfinite(spec.sigma_m) else None


def _common(spec: GaugeSpec, source, lat=math.nan, lon=math.nan) -> dict:
    return dict(latitude_deg=spec.latitude_deg if math.isfinite(spec.latitude_deg) else lat,
                longitude_deg=spec.longitude_deg if math.isfinite(spec.longitude_deg) else lon,
                datum=spec.datum, chainage_m=spec.chainage_m, source=str(source), sigma_m=_sigma(spec),
                extra={"method": spec.method, "index": spec.where})


def _learn_for(spec: GaugeSpec, table, built: dict, specs: dict) -> ShapeModel:
    if spec.series is not None:
        if spec.series.suffix.lower() == ".json":
            return ShapeModel.load(spec.series)
        ser = read_series_file(spec.series, spec.name, datum_shift_m=spec.datum_shift_m)
        warn_datum_mismatch(spec, ser.datum, spec.series)
        t0, t1 = to_seconds(ser.times[0]), to_seconds(ser.times[-1])
        inside = (table.events.t >= t0) & (table.events.t <= t1)
        events = table.events.window(float(t0), float(t1)) if inside.sum() >= 3 else None
        how = "the tables' extremes" if events is not None else "its own extremes"
        try:
            return learn_shape(ser.times, ser.levels_m, events, trained_on=f"{spec.series.name} ({how})")
        except TideError as exc:
            raise TideError(f"{spec.where}: gauge {spec.name!r}: {exc}") from None
    ref = built[spec.reference]
    if isinstance(ref, ShapeSource):
        return ref.model
    if isinstance(ref, SeriesSource):
        t, h = ref.series
        return learn_shape(t, h, ref._events_s(-math.inf, math.inf), trained_on=f"gauge {ref.name} series")
    raise TideError(f"{spec.where}: gauge {spec.name!r} learns its shape from reference {ref.name!r}, which is "
                    f"a {ref.method} gauge; the reference must be a series or shape gauge")


def _build_one(spec: GaugeSpec, built: dict, specs: dict) -> GaugeSource:
    m = spec.method
    try:
        if m in ("tables", "shape"):
            g = read_extremes_file(spec.file, spec.name, datum_shift_m=spec.datum_shift_m)
            warn_datum_mismatch(spec, g.datum, spec.file)
            kw = _common(spec, spec.file, g.latitude_deg, g.longitude_deg)
            table = TableSource(spec.name, g.times, g.heights, g.kinds, **kw)
            if m == "tables":
                return table
            return ShapeSource(spec.name, g.times, g.heights, g.kinds, _learn_for(spec, table, built, specs), **kw)
        if m == "series":
            s = read_series_file(spec.file, spec.name, datum_shift_m=spec.datum_shift_m)
            warn_datum_mismatch(spec, s.datum, spec.file)
            gap = spec.max_gap_min * 60.0 if math.isfinite(spec.max_gap_min) else None
            return SeriesSource(spec.name, s.times, s.levels_m, max_gap_s=gap,
                                **_common(spec, spec.file, s.latitude_deg, s.longitude_deg))
        if m == "harmonic":
            if spec.file.suffix.lower() == ".json":
                kw = _common(spec, spec.file)
                if not math.isfinite(kw["latitude_deg"]):
                    kw.pop("latitude_deg")
                return HarmonicSource.load(spec.file, name=spec.name, **kw)
            s = read_series_file(spec.file, spec.name, datum_shift_m=spec.datum_shift_m)
            warn_datum_mismatch(spec, s.datum, spec.file)
            kw = _common(spec, spec.file, s.latitude_deg, s.longitude_deg)
            lat = kw.pop("latitude_deg")
            return HarmonicSource.from_series(spec.name, s.times, s.levels_m, latitude_deg=lat, **kw)
        if m == "secondary":
            return SecondarySource(spec.name, built[spec.reference], hw_time_offset_min=spec.hw_time_offset_min,
                                   lw_time_offset_min=spec.lw_time_offset_min,
                                   hw_height_offset_m=spec.hw_height_offset_m,
                                   lw_height_offset_m=spec.lw_height_offset_m, hw_height_ratio=spec.hw_height_ratio,
                                   lw_height_ratio=spec.lw_height_ratio, **_common(spec, f"secondary of {spec.reference}"))
        return ConstantSource(spec.name, spec.level_m, **_common(spec, "constant"))
    except TideError as exc:
        msg = str(exc)
        raise TideError(msg if spec.where in msg else f"{spec.where}: {msg}") from None


def build_sources(specs: list[GaugeSpec]) -> list[GaugeSource]:
    """Sources for the rows of a gauges.csv, in its order (references are built first; cycles refused)."""
    by_name = {s.name: s for s in specs}
    built: dict[str, GaugeSource] = {}
    visiting: list[str] = []

    def build(name: str) -> GaugeSource:
        if name in built:
            return built[name]
        if name in visiting:
            cycle = " → ".join(visiting[visiting.index(name):] + [name])
            raise InputFormatError(f"{by_name[name].where}: gauges refer to each other in a circle ({cycle})")
        visiting.append(name)
        spec = by_name[name]
        if spec.reference is not None:
            build(spec.reference)
        built[name] = _build_one(spec, built, by_name)
        visiting.pop()
        return built[name]

    return [build(s.name) for s in specs]


def read_gauge_sources(path) -> list[GaugeSource]:
    """Every gauge of a tide-table directory as a source, or the one source of a single gauge file."""
    path = Path(path)
    if _is_index(path):
        return build_sources(read_gauge_index(path))
    return [source_from_file(path)]


def _place(sources: list[GaugeSource], centreline, where: str) -> None:
    """Place the gauges without ``chainage_m`` on ``centreline`` (:func:`place_gauges`); refuse what it cannot."""
    placed, _ = place_gauges(sources, centreline, max_beyond_m=MAX_GAUGE_OFFSET_M, max_offset_m=MAX_GAUGE_OFFSET_M,
                             warn=False)
    kept = {id(s) for s in placed}
    for s in sources:  # the first gauge, in the file's order, that could not be placed
        if id(s) in kept:
            if not (math.isfinite(s.chainage_m) or (math.isfinite(s.latitude_deg) and math.isfinite(s.longitude_deg))):
                raise TideError(f"{where}: gauge {s.name!r} has neither chainage_m nor a position to place it on "
                                "the centreline")
            continue
        _, off, past = locate_gauge(s, centreline, Projector(centreline.crs))
        raise TideError(f"{where}: gauge {s.name!r} lies {abs(off):.0f} m from the centreline and "
                        f"{past:.0f} m beyond its ends; give its chainage_m in gauges.csv")


def load_tide_source(path, *, centreline=None, beyond: str = "hold", **river_kw) -> RiverTide | GaugeSource:
    """A tide-table directory → :class:`RiverTide`; a single gauge file → its :class:`GaugeSource`.

    ``centreline``: a :class:`riverdepth.centreline.line.Centreline` to place gauges without ``chainage_m``
    (default: the directory's ``centreline.csv``, read in its own UTM zone). Other keywords go to RiverTide.
    """
    path = Path(path)
    if not _is_index(path):
        return source_from_file(path)
    directory = path if path.is_dir() else path.parent
    sources = build_sources(read_gauge_index(path))
    cl_file = directory / CENTRELINE_FILE
    if centreline is None and cl_file.exists():
        centreline = Centreline.read(cl_file, "auto")
    if len(sources) > 1 and any(not math.isfinite(s.chainage_m) for s in sources):
        if centreline is None:
            missing = [s.name for s in sources if not math.isfinite(s.chainage_m)]
            raise TideError(f"{directory}: gauge(s) {', '.join(missing)} have no chainage_m and there is no "
                            f"{CENTRELINE_FILE} to place them on; add either")
        _place(sources, centreline, str(directory))
    rt = RiverTide(sources, beyond=beyond, **river_kw)
    rt.centreline = centreline
    rt.origin = str(directory)
    return rt

