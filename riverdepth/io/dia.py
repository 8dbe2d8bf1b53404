"""Rijkswaterstaat DIA files: water-level extremes and time series, returned in UTC and metres.

A DIA file holds one or more blocks, each starting with an ``[IDT;...]`` line and made of sections:

``[W3H]``  metadata, one ``CODE;value;...`` per line: ``LOC;VLISSGN;Vlissingen;P;RD;x;y`` (station code,
           name, point, coordinate system, x and y in cm), ``PAR``/``EHD``/``HDH`` (parameter, unit, datum)
           of a single series, ``MUX`` when several parameters are multiplexed, ``TYP;TE`` (equidistant
           series) or ``TYP;TN`` (non-equidistant, e.g. extremes).
``[MUX]``  the multiplexed parameters: ``MXP;n;code;...``, ``MXE;n;I;cm`` (unit), ``MXH;n;NAP;...`` (datum).
           An extremes file multiplexes the extreme code (``GETETCDE``) and the height (``WATHTBRKD``).
``[TYP]``  ``TVL;1;code;text`` — the meaning of the extreme codes: 1 hoogwater (high water), 2 laagwater
           (low water), 3 laagwater 1 (first low water), 4 topagger (the small high between a double low
           water), 5 laagwater 2 (second low water).
``[RKS]``  ``TYD;yyyymmdd;hhmm;yyyymmdd;hhmm[;step;unit]`` — the time span (and step of a series).
``[TPS]``  status of the period.
``[WRD]``  the values. A series: ``value/quality:`` tokens in time order, several per line, starting at
           the ``TYD`` start and advancing by the step. Extremes: one record per line,
           ``yyyymmdd;hhmm;code/quality;height[/quality]:``.

**Times in DIA files are Dutch standard time, MET = UTC+1 (no summer time).** Every reader here takes
``utc_offset_h`` (default 1.0) off and returns UTC ``datetime64[ns]``. Heights are converted to metres from
the unit the file states (cm, mm or m). Missing values (``999999999`` or quality 99) become NaN and are
counted, never dropped.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputFileError, InputFormatError
from ..geodesy import WGS84, transform_xy

__all__ = ["DiaBlock", "read_dia", "is_dia", "EXTREME_CODES"]

#: DIA extreme codes (GETETCDE) → riverdepth kinds.
EXTREME_CODES = {1: "HW", 2: "LW", 3: "LW1", 4: "AG", 5: "LW2"}
_TEXT_KIND = {"hoogwater": "HW", "laagwater": "LW", "laagwater 1": "LW1", "topagger": "AG", "agger": "AG",
              "laagwater 2": "LW2"}
_UNITS = {"cm": 0.01, "mm": 0.001, "m": 1.0, "dm": 0.1}
_MISSING = 999999999
RD_NEW = "EPSG:28992"  # Amersfoort / RD New, the CRS of the station coordinates (cm) in [W3H] LOC
_MISSING_QUALITY = 99


@dataclass
class DiaBlock:
    """One block of a DIA file, in UTC and metres.

    ``kind`` is ``"series"`` (``times``, ``values_m``) or ``"extremes"`` (also ``kinds``: HW, LW, LW1, AG,
    LW2). ``quality`` holds the quality code of each value; ``missing`` counts values that were NaN.
    ``latitude_deg``/``longitude_deg`` are set when the station's coordinates are in RD (EPSG:28992).
    """

    kind: str
    station: str
    station_name: str
    parameter: str
    datum: str
    unit: str
    times: np.ndarray
    values_m: np.ndarray
    quality: np.ndarray
    kinds: np.ndarray | None = None
    step_s: float | None = None
    latitude_deg: float = float("nan")
    longitude_deg: float = float("nan")
    missing: int = 0
    source: str = ""
    header: dict = field(default_factory=dict)


def is_dia(path) -> bool:
    """True if the file starts like a DIA file (an ``[IDT`` line before any data)."""
    try:
        with open(path, encoding="latin-1") as fh:
            for line in fh:
                if line.strip():
                    return line.lstrip().upper().startswith("[IDT")
    except OSError:
        return False
    return False


def _time(date: str, hhmm: str, where: str) -> np.datetime64:
    if not (len(date) == 8 and date.isdigit() and len(hhmm) == 4 and hhmm.isdigit()):
        raise InputFormatError(f"{where}: date/time {date!r};{hhmm!r} is not yyyymmdd;hhmm")
    try:
        return np.datetime64(f"{date[:4]}-{date[4:6]}-{date[6:]}T{hhmm[:2]}:{hhmm[2:]}", "ns")
    except ValueError:
        raise InputFormatError(f"{where}: {date};{hhmm} is not a valid date and time") from None


def _value(tok: str, where: str) -> tuple[float, int]:
    """``value/quality`` (quality optional) → (value, quality); missing → NaN."""
    parts = tok.strip().split("/")
    try:
        v = int(parts[0]) if re.fullmatch(r"[+-]?\d+", parts[0].strip()) else float(parts[0])
        q = int(parts[1]) if len(parts) > 1 and parts[1].strip() else 0
    except ValueError:
        raise InputFormatError(f"{where}: value {tok!r} is not 'number/quality'") from None
    if abs(v) >= _MISSING or q == _MISSING_QUALITY:
        return float("nan"), q
    return float(v), q


def _rd_to_wgs84(x_cm: float, y_cm: float) -> tuple[float, float]:
    """(lat, lon) WGS 84 degrees of a station's RD New (EPSG:28992) coordinates in centimetres."""
    lon, lat = transform_xy(x_cm / 100.0, y_cm / 100.0, RD_NEW, WGS84)
    return float(lat), float(lon)


def _split_blocks(path: Path) -> list[list[tuple[int, str]]]:
    try:
        text = path.read_text(encoding="latin-1")
    except OSError as exc:
        raise InputFileError(f"{path}: cannot open DIA file ({exc.strerror})") from None
    blocks: list[list[tuple[int, str]]] = []
    for lineno, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if not s:
            continue
        if s.upper().startswith("[IDT"):
            blocks.append([])
        elif not blocks:
            raise InputFormatError(f"{path}:{lineno}: {s[:40]!r} before the first [IDT] line; "
                                   "a DIA file starts with [IDT;...]")
        blocks[-1].append((lineno, s))
    if not blocks:
        raise InputFormatError(f"{path}: empty DIA file (expected [IDT], [W3H], ..., [WRD] sections)")
    return blocks


def _sections(block: list[tuple[int, str]]) -> dict[str, list[tuple[int, str]]]:
    out: dict[str, list[tuple[int, str]]] = {}
    name = None
    for lineno, s in block:
        m = re.match(r"\[([A-Za-z0-9]+)", s)
        if m and s.startswith("["):
            name = m.group(1).upper()
            out.setdefault(name, [])
            if name == "IDT":
                out[name].append((lineno, s))
            continue
        out.setdefault(name, []).append((lineno, s))
    return out


def _records(lines) -> dict[str, list[list[str]]]:
    rec: dict[str, list[list[str]]] = {}
    for _, s in lines:
        f = s.split(";")
        rec.setdefault(f[0].upper(), []).append(f[1:])
    return rec


def _parse_block(block, path: Path, utc_offset_h: float) -> DiaBlock:
    sec = _sections(block)
    first = block[0][0]
    where = f"{path}:{first}"
    for need in ("W3H", "RKS", "WRD"):
        if need not in sec:
            raise InputFormatError(f"{where}: DIA block has no [{need}] section (found "
                                   f"{', '.join('[' + k + ']' for k in sec if k)})")
    w3h = _records(sec["W3H"])
    rks = _records(sec["RKS"])
    loc = w3h.get("LOC", [[""]])[0]
    station = loc[0] if loc else ""
    station_name = loc[1] if len(loc) > 1 else station
    lat = lon = float("nan")
    if len(loc) >= 6 and loc[3].upper() == "RD":
        try:
            lat, lon = _rd_to_wgs84(float(loc[4]), float(loc[5]))
        except ValueError:
            pass
    typ = (w3h.get("TYP", [[""]])[0] or [""])[0].upper()
    offset = np.timedelta64(int(round(utc_offset_h * 3600e9)), "ns")
    tyd = rks.get("TYD")
    if not tyd or len(tyd[0]) < 4:
        raise InputFormatError(f"{where}: [RKS] has no 'TYD;start date;time;end date;time' line")
    tyd = tyd[0]
    t_start = _time(tyd[0], tyd[1], f"{where} [RKS] TYD")
    t_end = _time(tyd[2], tyd[3], f"{where} [RKS] TYD")
    header = {k: v for k, v in w3h.items()}
    wrd = sec["WRD"]

    if "MUX" in w3h or typ == "TN":
        mux = _records(sec.get("MUX", []))
        units = {int(r[0]): r[2] for r in mux.get("MXE", []) if len(r) >= 3 and r[0].isdigit()}
        datums = {int(r[0]): r[1] for r in mux.get("MXH", []) if len(r) >= 2 and r[0].isdigit()}
        params = {int(r[0]): r[1] for r in mux.get("MXP", []) if len(r) >= 2 and r[0].isdigit()}
        unit = units.get(2, "cm")
        datum = datums.get(2, "")
        code_map = dict(EXTREME_CODES)
        for r in _records(sec.get("TYP", [])).get("TVL", []):
            if len(r) >= 3 and r[1].strip().isdigit():
                code_map[int(r[1])] = _TEXT_KIND.get(r[2].strip().lower(), code_map.get(int(r[1]), r[2].strip()))
        if unit.lower() not in _UNITS:
            raise InputFormatError(f"{where}: height unit {unit!r} (MXE;2) is not one of {', '.join(_UNITS)}")
        times, vals, qual, kinds = [], [], [], []
        for lineno, s in wrd:
            f = s.rstrip(":").split(";")
            w = f"{path}:{lineno}"
            if len(f) < 4:
                raise InputFormatError(f"{w}: extreme record {s!r} is not 'yyyymmdd;hhmm;code/quality;height:'")
            code, _ = _value(f[2], w)
            if not np.isfinite(code) or int(code) not in code_map:
                raise InputFormatError(f"{w}: extreme code {f[2]!r} is not one of "
                                       f"{', '.join(f'{k} ({v})' for k, v in code_map.items())}")
            v, q = _value(f[3], w)
            times.append(_time(f[0], f[1], w) - offset)
            vals.append(v * _UNITS[unit.lower()])
            qual.append(q)
            kinds.append(code_map[int(code)])
        vals_a = np.array(vals, float)
        return DiaBlock("extremes", station, station_name, params.get(2, ""), datum, unit,
                        np.array(times, "datetime64[ns]"), vals_a, np.array(qual, int), np.array(kinds, dtype="<U3"),
                        None, lat, lon, int(np.isnan(vals_a).sum()), str(path), header)

    # an equidistant series
    unit = (w3h.get("EHD", [["", "cm"]])[0] + ["cm"])[1]
    datum = (w3h.get("HDH", [[""]])[0] or [""])[0]
    par = (w3h.get("PAR", [[""]])[0] or [""])[0]
    if unit.lower() not in _UNITS:
        raise InputFormatError(f"{where}: unit {unit!r} (EHD) is not one of {', '.join(_UNITS)}")
    if len(tyd) < 6:
        raise InputFormatError(f"{where}: [RKS] TYD {';'.join(tyd)!r} has no step; a series needs "
                               "'TYD;start;time;end;time;step;unit'")
    step_unit = tyd[5].strip().lower() if len(tyd) > 5 else "min"
    mult = {"min": 60, "s": 1, "sec": 1, "h": 3600, "uur": 3600, "u": 3600}.get(step_unit)
    try:
        step_s = float(tyd[4]) * mult
    except (TypeError, ValueError):
        raise InputFormatError(f"{where}: series step {tyd[4]!r} {tyd[5]!r} is not a number of min, s or h") from None
    vals, qual = [], []
    for lineno, s in wrd:
        w = f"{path}:{lineno}"
        for tok in s.split(":"):
            if tok.strip():
                v, q = _value(tok, w)
                vals.append(v)
                qual.append(q)
    step = np.timedelta64(int(round(step_s * 1e9)), "ns")
    n_expected = int((t_end - t_start) // step) + 1
    if len(vals) != n_expected:
        raise InputFormatError(f"{where}: series has {len(vals)} values, but [RKS] {t_start}..{t_end} every "
                               f"{step_s:g} s needs {n_expected}")
    times = t_start - offset + np.arange(len(vals)) * step
    vals_a = np.array(vals, float) * _UNITS[unit.lower()]
    return DiaBlock("series", station, station_name, par, datum, unit, times, vals_a, np.array(qual, int), None,
                    step_s, lat, lon, int(np.isnan(vals_a).sum()), str(path), header)


def read_dia(path, *, utc_offset_h: float = 1.0) -> list[DiaBlock]:
    """Every block of a DIA file, times converted to UTC (``time − utc_offset_h``; MET = UTC+1), metres.

    Raises InputFormatError naming the file and line for a malformed block.
    """
    path = Path(path)
    return [_parse_block(b, path, utc_offset_h) for b in _split_blocks(path)]
