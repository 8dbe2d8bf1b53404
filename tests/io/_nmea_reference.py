"""The reader of riverdepth.io.nmea as it was before issue 13 made it fast (commit 5b15351), kept unchanged as
the reference of tests/io/test_nmea_equivalence.py: the fast reader must give exactly what this one gives.
Only its imports are made absolute; its record classes are its own."""

from __future__ import annotations

import csv
import io
import logging
from collections.abc import Iterable
from dataclasses import dataclass, field, fields as dc_fields
from functools import reduce
from pathlib import Path

import numpy as np
import pandas as pd

from riverdepth.errors import ConfigError, InputFormatError
from riverdepth.io.rawbytes import read_log_bytes

__all__ = [
    "checksum",
    "format_sentence",
    "read_nmea",
    "NmeaLog",
    "Fixes",
    "FIX_TYPES",
    "Rmc",
    "Depths",
    "Headings",
    "Vtg",
    "SentenceTimes",
    "TIMED_TYPES",
    "UNTIMED_TYPES",
    "DECODED_TYPES",
]

log = logging.getLogger(__name__)

#: Sentence types that carry a time of day (RMC and ZDA also a date).
TIMED_TYPES = ("GGA", "GNS", "GLL", "RMC", "ZDA")
#: Position sentences, richest first: GGA and GNS carry height, fix quality, satellites and HDOP; RMC and GLL
#: only latitude and longitude. Fixes are merged from all of them, one per time (:func:`_merge_fixes`).
FIX_TYPES = ("GGA", "GNS", "RMC", "GLL")
#: Depth sentence types; DBT/DPT give depth below the transducer, DBS below the surface.
DEPTH_TYPES = ("DBT", "DPT", "DBS")
#: Decoded sentence types without a time of their own.
UNTIMED_TYPES = (*DEPTH_TYPES, "HDT", "VTG")
DECODED_TYPES = TIMED_TYPES + UNTIMED_TYPES

MAX_UNPARSEABLE = 50  # unparseable lines kept with text; all are counted
MAX_ANOMALIES_PER_KIND = 50  # anomaly entries kept per kind; all are counted in anomaly_counts

_KNOT_MS = 1852.0 / 3600.0
_FOOT_M = 0.3048
_FATHOM_M = 1.8288
_HALF_DAY_S = 43200.0
_NS_PER_DAY = 86_400 * 10**9
_NAT_I8 = np.iinfo(np.int64).min  # the int64 pattern of NaT
_MIN_FIELDS = {"GGA": 10, "GNS": 11, "GLL": 5, "RMC": 10, "ZDA": 5, "DBT": 4, "DBS": 4, "DPT": 2, "HDT": 2, "VTG": 5}
#: NMEA mode indicator → GGA fix quality (GNS: of its first constellation with a fix)
_MODE_QUALITY = {"A": 1, "D": 2, "P": 3, "R": 4, "F": 5, "E": 6, "M": 7, "S": 8, "N": 0}
#: the same for RMC and GLL, which carry no fix quality, satellites or height: their RTK modes (R, F) are taken
#: as differential (2), since nothing in them backs an RTK claim; no mode at all is autonomous (1)
_POSITION_ONLY_QUALITY = {**_MODE_QUALITY, "R": 2, "F": 2, "": 1}

_HEX = np.full(256, -1, dtype=np.int16)
for _i, _c in enumerate(b"0123456789ABCDEF"):
    _HEX[_c] = _i
for _i, _c in enumerate(b"abcdef", 10):
    _HEX[_c] = _i
_WS = np.zeros(256, dtype=bool)
_WS[[9, 11, 12, 13, 32]] = True


def checksum(body: str) -> int:
    """XOR of the bytes between ``$``/``!`` and ``*`` (``body`` excludes both)."""
    return reduce(lambda acc, b: acc ^ b, body.encode("ascii", "replace"), 0)


def format_sentence(address: str, fields: Iterable[object]) -> str:
    """Return ``$<address>,<fields>*HH`` with its checksum, e.g. ``format_sentence("SDDPT", [5.3, 0.4])``."""
    body = ",".join([address, *("" if f is None else str(f) for f in fields)])
    return f"${body}*{checksum(body):02X}"


# --------------------------------------------------------------------------------------------- tables


class _Table:
    """Mixin for a dataclass of equal-length numpy arrays: ``len()`` and a pandas view."""

    def __len__(self) -> int:
        return len(self.line)  # type: ignore[attr-defined]

    def to_frame(self):
        """The arrays as a :class:`pandas.DataFrame`, one column per field."""
        return pd.DataFrame({f.name: getattr(self, f.name) for f in dc_fields(self)})  # type: ignore[arg-type]


@dataclass(eq=False)
class Fixes(_Table):
    """Position fixes merged from GGA, GNS, RMC and GLL: one per time, from the richest sentence of that time
    (GGA, then GNS, RMC, GLL; one with a position before one without). Fixes without a time are all kept.

    ``time`` UTC datetime64[ns] (NaT: empty time field or no date); ``lat``/``lon`` degrees (NaN when
    empty); ``quality`` GGA fix quality 0–9 (GNS: from its mode; RMC/GLL: from status and mode, never RTK,
    see ``_POSITION_ONLY_QUALITY``; −1 empty); ``n_sats`` (−1 empty or not in the sentence); ``hdop``;
    ``alt_msl`` and ``geoid_sep`` metres (NaN: RMC and GLL have no height); ``line`` 1-based;
    ``logger_time`` NaT when the line had no logger timestamp; ``sentence`` "GGA", "GNS", "RMC" or "GLL":
    an RMC/GLL fix has a position only.
    """

    time: np.ndarray
    lat: np.ndarray
    lon: np.ndarray
    quality: np.ndarray
    n_sats: np.ndarray
    hdop: np.ndarray
    alt_msl: np.ndarray
    geoid_sep: np.ndarray
    line: np.ndarray
    logger_time: np.ndarray
    sentence: np.ndarray


@dataclass(eq=False)
class Rmc(_Table):
    """RMC records: ``status`` "A" valid / "V" void / "" empty, ``sog_ms`` m/s, ``cog_deg`` true."""

    time: np.ndarray
    lat: np.ndarray
    lon: np.ndarray
    status: np.ndarray
    sog_ms: np.ndarray
    cog_deg: np.ndarray
    line: np.ndarray
    logger_time: np.ndarray


@dataclass(eq=False)
class Depths(_Table):
    """One record per depth sentence, dropouts (empty depth field) kept as NaN.

    ``depth_m`` metres below the transducer (DBT, DPT) or below the surface (DBS): DBT/DBS use the
    metre field, else feet or fathoms converted. ``offset_m`` is the DPT offset (positive: transducer to
    waterline, negative: transducer to keel), NaN for DBT/DBS. ``time_source`` is "logger",
    "interpolated" (by line index between the timed sentences around it), "previous" (after the last
    timed sentence: its time) or "none" (NaT).
    """

    time: np.ndarray
    logger_time: np.ndarray
    time_source: np.ndarray
    depth_m: np.ndarray
    offset_m: np.ndarray
    sentence: np.ndarray
    talker: np.ndarray
    line: np.ndarray


@dataclass(eq=False)
class Headings(_Table):
    """HDT true headings (degrees), timed like :class:`Depths`."""

    time: np.ndarray
    logger_time: np.ndarray
    time_source: np.ndarray
    heading_deg: np.ndarray
    line: np.ndarray


@dataclass(eq=False)
class Vtg(_Table):
    """VTG course (degrees true) and speed over ground (m/s), timed like :class:`Depths`."""

    time: np.ndarray
    logger_time: np.ndarray
    time_source: np.ndarray
    sog_ms: np.ndarray
    cog_deg: np.ndarray
    line: np.ndarray


@dataclass(eq=False)
class SentenceTimes(_Table):
    """Every GGA/GNS/GLL/RMC/ZDA in line order: ``tod_s`` seconds of day (NaN empty), resolved UTC ``time``
    (on the repaired clock when the log was read with one)."""

    sentence: np.ndarray
    line: np.ndarray
    tod_s: np.ndarray
    time: np.ndarray
    logger_time: np.ndarray


@dataclass(eq=False)
class NmeaLog:
    """What :func:`read_nmea` found in one log.

    Records: ``fixes``, ``rmc``, ``depths`` (a dict of :class:`Depths` keyed by sentence type, "DPT",
    "DBT", "DBS", holding only the types present; :attr:`all_depths` merges them in line order),
    ``headings``, ``vtg``, ``times`` (all timed sentences).
    Accounting: ``counts`` per sentence type of sentences accepted (decoded or only counted; keys are
    the 3-letter type such as "DPT", the full address for proprietary sentences and for ``!``
    encapsulation sentences such as "AIVDM"), ``talkers`` per type, ``checksum_failures`` per type and
    their ``checksum_failure_lines``, ``no_checksum`` (accepted without ``*hh``), ``unparseable`` (the
    first 50 as (line, reason, first 60 characters)) and ``unparseable_count``, ``comments``, ``blank``,
    ``total_lines``, ``logger_lines`` (lines with a logger timestamp). ``anomalies`` are dicts
    {"kind", "line", "detail"} (at most 50 per kind; ``anomaly_counts`` has the totals).
    ``logger_offset_s`` is the median logger − sentence time over timed sentences that have both.
    ``fix_sentences`` counts the fixes taken from each position sentence type and ``fixes_merged`` the
    position sentences left out because a richer (or earlier) one had the same time.
    Read with a clock repair: ``time_suspect_lines`` (1-based) are the records whose time was moved, sits
    at a reversal of the clock, or was interpolated across one; ``clock_events`` say what was done.
    """

    path: str
    fixes: Fixes
    rmc: Rmc
    depths: dict[str, Depths]
    headings: Headings
    vtg: Vtg
    times: SentenceTimes
    counts: dict[str, int]
    talkers: dict[str, list[str]]
    checksum_failures: dict[str, int]
    checksum_failure_lines: np.ndarray
    no_checksum: int
    unparseable: list[tuple[int, str, str]]
    unparseable_count: int
    comments: int
    blank: int
    total_lines: int
    logger_lines: int
    anomalies: list[dict] = field(default_factory=list)
    anomaly_counts: dict[str, int] = field(default_factory=dict)
    logger_offset_s: float = float("nan")
    fix_sentences: dict[str, int] = field(default_factory=dict)
    fixes_merged: int = 0
    time_suspect_lines: np.ndarray = field(default_factory=lambda: np.array([], dtype=np.int64))
    clock_events: list[dict] = field(default_factory=list)

    @property
    def all_depths(self) -> Depths:
        """Every depth record of every depth sentence type, in line order."""
        parts = [self.depths[k] for k in DEPTH_TYPES if k in self.depths]
        if not parts:
            e_i, e_t = np.array([], dtype=np.int64), np.array([], dtype="datetime64[ns]")
            return Depths(e_t, e_t.copy(), np.array([], "U12"), np.array([]), np.array([]), np.array([], "U3"),
                          np.array([], "U2"), e_i)
        order = np.argsort(np.concatenate([p.line for p in parts]), kind="stable")
        return Depths(*(np.concatenate([getattr(p, f.name) for p in parts])[order] for f in dc_fields(Depths)))

    @property
    def decoded_count(self) -> int:
        """Lines that became a record."""
        return sum(n for k, n in self.counts.items() if k in DECODED_TYPES)

    @property
    def undecoded_count(self) -> int:
        """Valid sentences of types that are only counted (HDG, GSV, AIVDM, ...)."""
        return sum(n for k, n in self.counts.items() if k not in DECODED_TYPES)

    def reconcile(self) -> bool:
        """True when every line is in exactly one bucket and every decoded sentence is one record."""
        buckets = (self.decoded_count + self.undecoded_count + sum(self.checksum_failures.values())
                   + self.unparseable_count + self.comments + self.blank)
        c = self.counts.get
        n_timed = sum(c(t, 0) for t in TIMED_TYPES)
        return (
            buckets == self.total_lines
            and len(self.times) == n_timed
            and len(self.fixes) + self.fixes_merged == sum(c(t, 0) for t in FIX_TYPES)
            and sum(self.fix_sentences.values()) == len(self.fixes)
            and len(self.rmc) == c("RMC", 0)
            and all(len(self.depths.get(t, ())) == c(t, 0) for t in DEPTH_TYPES)
            and len(self.headings) == c("HDT", 0)
            and len(self.vtg) == c("VTG", 0)
            and len(self.checksum_failure_lines) == sum(self.checksum_failures.values())
            and len(self.unparseable) == min(self.unparseable_count, MAX_UNPARSEABLE)
        )


# --------------------------------------------------------------------------------------------- field helpers


def _num(s: str) -> float:
    """'' → NaN; a finite number → its value; anything else → +inf (marks a bad field)."""
    if not s:
        return np.nan
    try:
        v = float(s)
    except ValueError:
        return np.inf
    return v if v - v == 0.0 else np.inf


class _Fields:
    """The fields of one sentence type's lines, read by pandas' C parser.

    Field ``k`` counts from the address (field 0), as in the NMEA standard; ``n_cols`` is the largest
    number of fields in a line. Columns that should hold
    numbers come out as floats; a column where pandas finds something else is converted value by value
    so that the bad values can be named.
    """

    def __init__(self, joined: str, n_rows: int, n_cols: int, str_fields: Iterable[int]):
        self.n, self.n_cols, self._joined = n_rows, n_cols, joined
        self._text: dict[int, np.ndarray] = {}
        self._df = self._read(dtype={0: str, **{k: str for k in str_fields if k < n_cols}})

    def _read(self, **kw):
        return pd.read_csv(io.StringIO(self._joined), header=None, names=list(range(self.n_cols)), sep=",",
                           quoting=csv.QUOTE_NONE, keep_default_na=False, na_values=[""],
                           skip_blank_lines=False, engine="c", **kw)

    def text(self, k: int) -> np.ndarray:
        """Field ``k`` as an object array of str ('' when empty or absent)."""
        if k not in self._text:
            j = k
            if j >= self.n_cols:
                self._text[k] = np.full(self.n, "", dtype=object)
            else:
                col = self._df[j]
                if col.dtype.kind in "fiub":  # pandas took it for numbers: re-read the original text
                    col = self._read(usecols=[j], dtype={j: str})[j]
                self._text[k] = col.to_numpy(dtype=object, na_value="")
        return self._text[k]

    def num(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Field ``k`` as float64 (NaN when empty) and a mask of values that are not finite numbers."""
        j = k
        if j >= self.n_cols:
            return np.full(self.n, np.nan), np.zeros(self.n, dtype=bool)
        col = self._df[j]
        if col.dtype.kind in "fiu":
            v = col.to_numpy(dtype=np.float64, copy=True)
        else:
            v = np.fromiter(map(_num, self.text(k)), dtype=np.float64, count=self.n)
        bad = np.isinf(v)
        v[bad] = np.nan
        return v, bad


class _Checks:
    """Field access for one sentence type, collecting bad-field masks; the first bad field of a row
    gives its reason."""

    def __init__(self, key: str, fields: _Fields, n_fields: np.ndarray):
        self.key, self.fd, self.nf = key, fields, n_fields
        self.bad = np.zeros(fields.n, dtype=bool)
        self.reason: dict[int, str] = {}

    def add(self, name: str, mask: np.ndarray, k: int, accepted: str) -> None:
        new = np.flatnonzero(mask & ~self.bad)
        if new.size:
            col = self.fd.text(k)
            for i in new:
                self.reason[int(i)] = f"{self.key} field {k} ({name}) = {col[i][:20]!r} is not {accepted}"
        self.bad |= mask

    def text(self, k: int) -> np.ndarray:
        return self.fd.text(k)

    def floats(self, name: str, k: int, accepted: str = "a number", rows: np.ndarray | None = None) -> np.ndarray:
        v, bad = self.fd.num(k)
        self.add(name, bad if rows is None else bad & rows, k, accepted)
        return v

    def ints(self, name: str, k: int) -> np.ndarray:
        v = self.floats(name, k, "a non-negative integer")
        bad = (v < 0) | ((np.floor(v) != v) & ~np.isnan(v)) | (v > 32767)
        self.add(name, bad, k, "a non-negative integer")
        return np.where(np.isnan(v) | bad, -1, v).astype(np.int16)

    def tod(self, k: int) -> np.ndarray:
        """'hhmmss[.sss]' → seconds of day (NaN when empty), rounded to the microsecond."""
        col = self.fd.text(k)
        v = np.fromiter(map(_num, col), dtype=np.float64, count=self.fd.n)
        lens = np.fromiter(map(len, col), dtype=np.int64, count=self.fd.n)
        with np.errstate(invalid="ignore"):
            hh = np.floor(v / 1e4)
            mm = np.floor(v / 100.0) - hh * 100.0
            ss = v - hh * 1e4 - mm * 100.0
            bad = np.isinf(v) | ((lens > 0) & (lens < 6)) | (v < 0) | (hh > 23) | (mm > 59) | (ss >= 61)
        self.add("time", bad, k, "a time hhmmss[.ss]")
        t = hh * 3600.0 + mm * 60.0 + ss
        t[bad] = np.nan
        return np.round(t, 6)

    def latlon(self, name: str, kv: int, kh: int, pos: str, neg: str, maxdeg: int) -> np.ndarray:
        v = self.floats(name, kv, "ddmm.mmmm")
        deg = np.floor(v / 100.0)
        minutes = v - deg * 100.0
        self.add(name, (v < 0) | (minutes >= 60.0) | (deg > maxdeg), kv, f"ddmm.mmmm within {maxdeg}°")
        h = self.fd.text(kh)
        is_neg = h == neg
        self.add(f"{name} hemisphere", ~np.isnan(v) & ~((h == pos) | is_neg), kh, f"{pos!r} or {neg!r}")
        out = deg + minutes / 60.0
        return np.where(is_neg, -out, out)

    def choice(self, name: str, k: int, allowed: tuple[str, ...]) -> np.ndarray:
        a = self.fd.text(k)
        ok = np.isin(a, [*allowed, ""])
        self.add(name, ~ok, k, " or ".join(repr(x) for x in allowed))
        return np.where(ok, a, "").astype("U1")

    def digits(self, name: str, k: int, widths: tuple[int, ...], accepted: str) -> np.ndarray:
        """All-digit field of an allowed width → int64; −1 when empty (bad values are marked)."""
        col = self.fd.text(k)
        v = np.fromiter((int(s) if s.isdigit() and s.isascii() and len(s) in widths else (-1 if not s else -2)
                         for s in col), dtype=np.int64, count=self.fd.n)
        self.add(name, v == -2, k, accepted)
        return np.where(v == -2, -1, v)


def _days(y: np.ndarray, m: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Integer year/month/day (−1 = missing) → (datetime64[D] with NaT, invalid mask)."""
    have = (y >= 0) & (m >= 0) & (d >= 0)
    ok = have & (m >= 1) & (m <= 12) & (d >= 1) & (d <= 31) & (y >= 1900) & (y < 2200)
    yy = np.where(ok, y, 1970) - 1970
    month = yy.astype("datetime64[Y]").astype("datetime64[M]") + (np.where(ok, m, 1) - 1).astype("timedelta64[M]")
    day = month.astype("datetime64[D]") + (np.where(ok, d, 1) - 1).astype("timedelta64[D]")
    ok &= day.astype("datetime64[M]") == month  # 31 April → invalid
    day[~ok] = np.datetime64("NaT")
    return day, have & ~ok


# --------------------------------------------------------------------------------------------- decoders
# Each reads its fields through a _Checks (field 0 is the address) and returns a dict of arrays.
# STR_FIELDS: fields kept as text (times and dates, where leading zeros and widths matter).


def _dec_gga(chk):
    return {
        "tod": chk.tod(1),
        "lat": chk.latlon("latitude", 2, 3, "N", "S", 90),
        "lon": chk.latlon("longitude", 4, 5, "E", "W", 180),
        "quality": chk.ints("quality", 6),
        "n_sats": chk.ints("satellites", 7),
        "hdop": chk.floats("hdop", 8),
        "alt_msl": chk.floats("altitude", 9),
        "geoid_sep": chk.floats("geoid separation", 11),
    }


def _mode_quality(modes, table: dict, default: int) -> np.ndarray:
    """Mode indicator strings → fix quality of their first letter that is not N (all N: N; '' → table or
    ``default``), by code-point lookup over the array (GNS has one letter per constellation)."""
    codes = np.asarray(modes, dtype="U8").view(np.uint32).reshape(len(modes), 8)
    fix = (codes != 0) & (codes != ord("N"))
    first = codes[np.arange(len(modes)), np.where(fix.any(axis=1), fix.argmax(axis=1), 0)]
    lut = np.full(128, default, dtype=np.int16)
    for letter, q in table.items():
        lut[ord(letter) if letter else 0] = q
    return np.where(first < 128, lut[np.minimum(first, 127)], default).astype(np.int16)


def _position_only_quality(status: np.ndarray, modes, lat: np.ndarray) -> np.ndarray:
    """RMC/GLL quality: from the mode (never RTK), 0 when void, −1 with neither status nor position."""
    q = _mode_quality(modes, _POSITION_ONLY_QUALITY, 1)
    q[status == "V"] = 0
    q[np.isnan(lat) & (status == "")] = -1
    return q


def _dec_gns(chk):
    return {
        "tod": chk.tod(1),
        "lat": chk.latlon("latitude", 2, 3, "N", "S", 90),
        "lon": chk.latlon("longitude", 4, 5, "E", "W", 180),
        "quality": _mode_quality(chk.text(6), _MODE_QUALITY, -1),
        "n_sats": chk.ints("satellites", 7),
        "hdop": chk.floats("hdop", 8),
        "alt_msl": chk.floats("altitude", 9),
        "geoid_sep": chk.floats("geoid separation", 10),
    }


def _dec_gll(chk):
    n = chk.fd.n
    status = chk.choice("status", 6, ("A", "V"))
    lat = chk.latlon("latitude", 1, 2, "N", "S", 90)
    q = _position_only_quality(status, chk.text(7), lat)
    return {
        "tod": chk.tod(5),
        "lat": lat,
        "lon": chk.latlon("longitude", 3, 4, "E", "W", 180),
        "quality": q,
        "n_sats": np.full(n, -1, dtype=np.int16),
        "hdop": np.full(n, np.nan),
        "alt_msl": np.full(n, np.nan),
        "geoid_sep": np.full(n, np.nan),
    }


def _dec_rmc(chk):
    v = chk.digits("date", 9, (6,), "a date ddmmyy")
    dd, mm, yy = v // 10000, (v // 100) % 100, v % 100
    yy = np.where(yy < 80, 2000 + yy, 1900 + yy)  # NMEA two-digit years: 1980–2079
    day, bad = _days(np.where(v >= 0, yy, -1), np.where(v >= 0, mm, -1), np.where(v >= 0, dd, -1))
    chk.add("date", bad, 9, "a valid date ddmmyy")
    status = chk.choice("status", 2, ("A", "V"))
    lat = chk.latlon("latitude", 3, 4, "N", "S", 90)
    return {
        "tod": chk.tod(1),
        "status": status,
        "quality": _position_only_quality(status, chk.text(12), lat),  # field 12: mode (NMEA 2.3 and later)
        "lat": lat,
        "lon": chk.latlon("longitude", 5, 6, "E", "W", 180),
        "sog_ms": chk.floats("speed", 7) * _KNOT_MS,
        "cog_deg": chk.floats("course", 8),
        "day": day,
    }


def _dec_zda(chk):
    d = chk.digits("day", 2, (1, 2), "a day 1–31")
    m = chk.digits("month", 3, (1, 2), "a month 1–12")
    y = chk.digits("year", 4, (2, 4), "a four-digit year")
    two = (y >= 0) & (y < 100)
    y = np.where(two, np.where(y < 80, 2000 + y, 1900 + y), y)
    day, bad = _days(y, m, d)
    chk.add("date", bad, 2, "part of a valid date")
    return {"tod": chk.tod(1), "day": day, "two_digit_year": two}


def _dec_dbt(chk):
    ft, m, fa = chk.floats("feet", 1), chk.floats("metres", 3), chk.floats("fathoms", 5)
    depth = np.where(np.isnan(m), np.where(np.isnan(ft), fa * _FATHOM_M, ft * _FOOT_M), m)
    return {"depth_m": depth, "offset_m": np.full(chk.fd.n, np.nan)}


def _dec_dpt(chk):
    return {"depth_m": chk.floats("depth", 1), "offset_m": chk.floats("offset", 2)}


def _dec_hdt(chk):
    h = chk.floats("heading", 1)
    chk.add("heading", (h < 0) | (h > 360), 1, "a heading 0–360")
    return {"heading_deg": h}


def _dec_vtg(chk):
    old = chk.nf <= 5  # NMEA 1.5 form without unit letters: cog, cog_mag, knots, km/h
    kn = np.where(old, chk.floats("speed knots", 3, rows=old), chk.floats("speed knots", 5, rows=~old))
    kmh = np.where(old, chk.floats("speed km/h", 4, rows=old), chk.floats("speed km/h", 7, rows=~old))
    return {"sog_ms": np.where(np.isnan(kn), kmh / 3.6, kn * _KNOT_MS), "cog_deg": chk.floats("course", 1)}


_DECODERS = {"GGA": (_dec_gga, (1,)), "GNS": (_dec_gns, (1, 6)), "GLL": (_dec_gll, (5,)), "RMC": (_dec_rmc, (1, 9, 12)),
             "ZDA": (_dec_zda, (1, 2, 3, 4)), "DBT": (_dec_dbt, ()), "DBS": (_dec_dbt, ()),
             "DPT": (_dec_dpt, ()), "HDT": (_dec_hdt, ()), "VTG": (_dec_vtg, ())}


# --------------------------------------------------------------------------------------------- line scan


@dataclass
class _Scan:
    arr: np.ndarray  # the file's bytes
    starts: np.ndarray  # first byte of the stripped line
    ends: np.ndarray  # one past the last byte of the stripped line
    sent: np.ndarray  # position of the '$'/'!' starting the sentence (n_bytes when none)
    body_end: np.ndarray  # position of '*' (or the line end when there is no checksum)
    comma0: np.ndarray  # first ',' after the sentence start (body_end when none)
    n_fields: np.ndarray  # fields including the address
    blank: np.ndarray
    comment: np.ndarray
    no_start: np.ndarray
    control: np.ndarray  # control character inside the sentence
    bad_cs_field: np.ndarray
    truncated: np.ndarray
    cs_fail: np.ndarray
    ok: np.ndarray  # sentence with a matching checksum or none
    no_cs: np.ndarray


def _first_at_or_after(pos: np.ndarray, at: np.ndarray, none: int) -> np.ndarray:
    """For each value of ``at``, the first element of sorted ``pos`` ≥ it (``none`` when there is none)."""
    k = np.searchsorted(pos, at)
    return np.where(k < pos.size, pos[np.minimum(k, pos.size - 1)], none) if pos.size else np.full(at.size, none)


def _scan(data: bytes) -> _Scan:
    """Split into lines, strip whitespace, find sentence starts and verify checksums, vectorised."""
    arr = np.frombuffer(data, dtype=np.uint8)
    n = arr.size
    last = n - 1
    nl = np.flatnonzero(arr == 10)
    starts = np.concatenate(([0], nl + 1)).astype(np.int64)
    ends = np.concatenate((nl, [n])).astype(np.int64)
    terminated = bool(starts[-1] == n)
    if terminated:  # the text after the final newline is not a line
        starts, ends = starts[:-1], ends[:-1]
    if data[:3] == b"\xef\xbb\xbf" and ends[0] >= 3:
        starts[0] = 3
    idx = np.flatnonzero((ends > starts) & _WS[arr[np.clip(ends - 1, 0, last)]])
    while idx.size:
        ends[idx] -= 1
        idx = idx[(ends[idx] > starts[idx]) & _WS[arr[np.clip(ends[idx] - 1, 0, last)]]]
    idx = np.flatnonzero((ends > starts) & _WS[arr[np.clip(starts, 0, last)]])
    while idx.size:
        starts[idx] += 1
        idx = idx[(ends[idx] > starts[idx]) & _WS[arr[np.clip(starts[idx], 0, last)]]]

    nonempty = ends > starts
    comment = nonempty & (arr[np.clip(starts, 0, last)] == ord("#"))
    cand = nonempty & ~comment
    sent = _first_at_or_after(np.flatnonzero((arr == ord("$")) | (arr == ord("!"))), starts, n)
    has_start = cand & (sent < ends)
    ctrl = np.flatnonzero((arr < 32) & (arr != 10))
    control = has_start & (np.searchsorted(ctrl, ends) > np.searchsorted(ctrl, sent))
    has_start &= ~control

    star_end = has_start & (ends - sent >= 4) & (arr[np.clip(ends - 3, 0, last)] == ord("*"))
    h1 = _HEX[arr[np.clip(ends - 2, 0, last)]]
    h2 = _HEX[arr[np.clip(ends - 1, 0, last)]]
    hex_ok = star_end & (h1 >= 0) & (h2 >= 0)
    stars = np.flatnonzero(arr == ord("*"))
    n_star = np.searchsorted(stars, ends) - np.searchsorted(stars, sent)
    bad_cs_field = has_start & ~hex_ok & (n_star > 0)
    no_cs = has_start & ~hex_ok & (n_star == 0)
    truncated = np.zeros_like(no_cs)
    if not terminated and no_cs.size:
        truncated[-1] = no_cs[-1]  # a last line cut off mid-sentence looks like one without checksum
    no_cs &= ~truncated
    body_end = np.where(hex_ok, ends - 3, ends)
    # XOR of each body [sent+1, body_end) in one reduceat over interleaved bounds (lines are disjoint
    # and ordered, so the bounds increase); an empty body reduces to 0, not to reduceat's arr[a].
    cs_fail = np.zeros_like(hex_ok)
    hi = np.flatnonzero(hex_ok)
    if hi.size:
        a, b = sent[hi] + 1, body_end[hi]
        bounds = np.empty(2 * hi.size, dtype=np.int64)
        bounds[0::2], bounds[1::2] = a, b
        calc = np.bitwise_xor.reduceat(arr, bounds)[0::2].astype(np.int16)
        calc[a == b] = 0
        cs_fail[hi] = calc != h1[hi] * 16 + h2[hi]
    commas = np.flatnonzero(arr == ord(","))
    comma0 = np.minimum(_first_at_or_after(commas, sent, n), body_end)
    n_fields = 1 + np.searchsorted(commas, body_end) - np.searchsorted(commas, sent)
    return _Scan(arr, starts, ends, sent, body_end, comma0, n_fields, ~nonempty, comment, cand & (sent >= ends),
                 control, bad_cs_field, truncated, cs_fail, (hex_ok & ~cs_fail) | no_cs, no_cs)


def _address_key(head: str) -> tuple[str, str] | None:
    """('$GPGGA') → ('GGA', 'GP'); ('!AIVDM') → ('AIVDM', 'AI'); ('$PGRME') → ('PGRME', ''); bad → None."""
    addr = head[1:]
    if not (0 < len(addr) <= 16 and addr.isascii() and addr.isalnum() and addr.upper() == addr):
        return None
    if len(addr) == 5 and addr[0] != "P" and (head[0] == "$" or addr[2:] in DECODED_TYPES):
        return addr[2:], addr[:2]
    return addr, (addr[:2] if head[0] == "!" and len(addr) == 5 else "")


# --------------------------------------------------------------------------------------------- logger time


def _logger_times(arr: np.ndarray, ps: np.ndarray, pe: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """Parse logger timestamps in ``arr[ps:pe]`` → (int64 ns UTC, bad mask, count without zone).

    ISO 8601 ``YYYY-MM-DD[T ]hh:mm[:ss[.f…]]`` followed by ``Z``, ``±hh:mm``, ``±hhmm`` or nothing (taken
    as UTC), or epoch seconds with 9–10 integer digits and up to 9 decimals. Parsed digit by digit over
    all lines at once (byte gathers), since a logged survey has one timestamp per line.
    """
    n = ps.size
    length = pe - ps
    top = arr.size - 1

    def at(off):  # byte at ps + off (off an int or an array), 0 outside the prefix
        off = np.broadcast_to(off, ps.shape)
        return np.where((off >= 0) & (off < length), arr[np.clip(ps + off, 0, top)], 0).astype(np.int64)

    def digit(off):
        d = at(off) - 48
        return d, (d >= 0) & (d <= 9)

    def number(offs):  # fixed digit positions → (value, all digits)
        val, ok = np.zeros(n, dtype=np.int64), np.ones(n, dtype=bool)
        for off in offs:
            d, isd = digit(off)
            val, ok = val * 10 + np.where(isd, d, 0), ok & isd
        return val, ok

    def fraction(first, count):  # `count` (0–9) digits from `first`, padded to 9 → (nanoseconds, all digits)
        val, ok = np.zeros(n, dtype=np.int64), np.ones(n, dtype=bool)
        for k in range(9):
            d, isd = digit(first + k)
            inside = k < count
            val = val * 10 + np.where(inside & isd, d, 0)
            ok &= ~inside | isd
        return val, ok & (count >= 0) & (count <= 9)

    out = np.full(n, _NAT_I8, dtype=np.int64)
    bad = np.ones(n, dtype=bool)
    iso = (length >= 16) & (at(4) == ord("-")) & (at(7) == ord("-")) & np.isin(at(10), (ord("T"), ord(" "))) & (
        at(13) == ord(":"))
    # zone suffix; its sign must come after hh:mm (offset 16) so the date's dashes never count
    zulu = np.isin(at(length - 1), (ord("Z"), ord("z")))
    s6, s5 = at(length - 6), at(length - 5)
    zh6, ok6 = number([length - 5, length - 4])
    zm6, okm6 = number([length - 2, length - 1])
    off6 = ~zulu & (length - 6 >= 16) & np.isin(s6, (ord("+"), ord("-"))) & (at(length - 3) == ord(":")) & ok6 & okm6
    zh5, ok5 = number([length - 4, length - 3])
    zm5, okm5 = number([length - 2, length - 1])
    off5 = ~zulu & ~off6 & (length - 5 >= 16) & np.isin(s5, (ord("+"), ord("-"))) & ok5 & okm5
    zone_min = np.where(off6, zh6 * 60 + zm6, np.where(off5, zh5 * 60 + zm5, 0))
    zone_min = np.where((off6 & (s6 == ord("-"))) | (off5 & (s5 == ord("-"))), -zone_min, zone_min)
    core = length - np.where(zulu, 1, np.where(off6, 6, np.where(off5, 5, 0)))
    year, oky = number([0, 1, 2, 3])
    mon, okm = number([5, 6])
    day, okd = number([8, 9])
    hh, okh = number([11, 12])
    mi, okmi = number([14, 15])
    ss, oks = number([17, 18])
    has_s = (core >= 19) & (at(16) == ord(":")) & oks
    frac, okf = fraction(20, core - 20)
    has_f = has_s & (core >= 21) & (at(19) == ord(".")) & okf
    shape_ok = (core == 16) | (has_s & (core == 19)) | has_f
    days, bad_day = _days(np.where(oky & okm & okd, year, -1), mon, day)
    iso_ok = (iso & shape_ok & oky & okm & okd & okh & okmi & ~bad_day & ~np.isnat(days) & (hh <= 23) & (mi <= 59)
              & (np.where(has_s, ss, 0) <= 60) & (np.abs(zone_min) < 24 * 60))
    frac = np.where(has_f, frac, 0)
    secs = hh * 3600 + mi * 60 + np.where(has_s, ss, 0) - zone_min * 60
    ns = days.astype(np.int64) * _NS_PER_DAY + secs * 10**9 + frac
    out[iso_ok] = ns[iso_ok]
    bad[iso_ok] = False
    naive = int((iso_ok & (core == length)).sum())

    ep = ~iso
    if ep.any():
        nd = np.zeros(n, dtype=np.int64)  # leading digits (stop counting at the first non-digit)
        run = np.ones(n, dtype=bool)
        for k in range(11):
            run &= digit(k)[1]
            nd += run
        sec = np.zeros(n, dtype=np.int64)
        for k in range(10):
            d, _ = digit(k)
            sec = np.where(k < nd, sec * 10 + d, sec)
        has_dot = (length > nd) & (at(nd) == ord("."))
        efrac, okef = fraction(nd + 1, length - nd - 1)
        ep_ok = ep & (nd >= 9) & (nd <= 10) & ((length == nd) | (has_dot & (length - nd - 1 >= 1) & okef))
        val = sec * 10**9 + np.where(has_dot, efrac, 0)
        out[ep_ok] = val[ep_ok]
        bad[ep_ok] = False
    return out, bad, naive


# --------------------------------------------------------------------------------------------- time


class _Anomalies:
    def __init__(self):
        self.items: list[dict] = []
        self.counts: dict[str, int] = {}

    def add(self, kind: str, line: int | None, detail: str) -> None:
        n = self.counts.get(kind, 0)
        self.counts[kind] = n + 1
        if n < MAX_ANOMALIES_PER_KIND:
            self.items.append({"kind": kind, "line": None if line is None else int(line), "detail": detail})


def _fmt_tod(s: float) -> str:
    s = float(s)
    return f"{int(s // 3600):02d}:{int(s // 60 % 60):02d}:{s % 60:06.3f}"


def _resolve_times(line: np.ndarray, tod: np.ndarray, own_day: np.ndarray, default_day,
                   anomalies: _Anomalies) -> np.ndarray:
    """Dates for timed sentences (``line`` ascending) → int64 ns UTC (NaT pattern where unknown).

    A sentence without a date of its own takes the date of the most recent RMC/ZDA (the next one when
    there was none yet; else ``default_day``), plus one day for each drop of the time of day by more than
    12 h since that dated sentence (minus one for each such rise: a late sentence from before midnight).
    """
    out = np.full(line.size, _NAT_I8, dtype=np.int64)
    vi = np.flatnonzero(~np.isnan(tod))
    if vi.size == 0:
        return out
    t = tod[vi]
    has = ~np.isnat(own_day[vi])
    dnum = own_day[vi].astype(np.int64)
    step = np.zeros(vi.size, dtype=np.int64)
    d = np.diff(t)
    step[1:] = (d < -_HALF_DAY_S).astype(np.int64) - (d > _HALF_DAY_S)
    c = np.cumsum(step)
    day = np.empty(vi.size, dtype=np.int64)
    if has.any():
        src = np.maximum.accumulate(np.where(has, np.arange(vi.size), -1))
        fwd = src >= 0
        day[fwd] = dnum[src[fwd]] + c[fwd] - c[src[fwd]]
        first = int(np.argmax(has))
        day[:first] = dnum[first] - (c[first] - c[:first])
        rolled = (step != 0) & ~has
        rolled[1:first + 1] |= step[1:first + 1] != 0
    elif default_day is not None:
        day[:] = default_day + c
        rolled = step != 0
    else:
        anomalies.add("no date", int(line[vi[0]]), "no RMC or ZDA date in the log and no date given: "
                      "sentence times are NaT (pass a date: survey.date, or --date for riverdepth inspect)")
        return out
    for i in np.flatnonzero(rolled):
        anomalies.add("midnight rollover", int(line[vi[i]]),
                      f"time of day went from {_fmt_tod(t[i - 1])} to {_fmt_tod(t[i])}: "
                      f"date set to {np.datetime64(int(day[i]), 'D')}")
    out[vi] = day * _NS_PER_DAY + np.round(t * 1e6).astype(np.int64) * 1000
    return out


def _interp_untimed(u_line: np.ndarray, ref_line: np.ndarray, ref_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times of untimed sentences by line index between the timed ones: (int64 ns, time_source)."""
    src = np.full(u_line.size, "none", dtype="U12")
    out = np.full(u_line.size, _NAT_I8, dtype=np.int64)
    if ref_line.size == 0 or u_line.size == 0:
        return out, src
    k = np.searchsorted(ref_line, u_line)
    mid = (k > 0) & (k < ref_line.size)
    after = k == ref_line.size
    rel = (ref_t - ref_t[0]).astype(np.float64)  # offsets keep ns precision in float64
    out[mid] = ref_t[0] + np.round(np.interp(u_line[mid], ref_line, rel)).astype(np.int64)
    out[after] = ref_t[-1]
    src[mid] = "interpolated"
    src[after] = "previous"
    return out, src


def _as_day(date) -> int | None:
    if date is None:
        return None
    try:
        return int(np.datetime64(str(date)[:10], "D").astype(np.int64))
    except ValueError:
        raise ConfigError(f"date = {date!r} is not a date (expected YYYY-MM-DD)") from None


def _ns(a: np.ndarray) -> np.ndarray:
    return a.astype(np.int64).view("datetime64[ns]")


# --------------------------------------------------------------------------------------------- reader


class _Unparseable:
    """Unparseable lines gathered stage by stage; reported in line order."""

    def __init__(self):
        self.idx: list[np.ndarray] = []
        self.reasons: list[str | list[str]] = []  # one str for a whole array, or one per line

    def add(self, idx, reason) -> None:
        idx = np.asarray(idx, dtype=np.int64)
        if idx.size:
            self.idx.append(idx)
            self.reasons.append(reason)

    def report(self, text: str, sc: _Scan) -> tuple[list[tuple[int, str, str]], int]:
        if not self.idx:
            return [], 0
        all_i = np.concatenate(self.idx)
        reasons: list[str] = []
        for idx, r in zip(self.idx, self.reasons):
            reasons.extend([r] * idx.size if isinstance(r, str) else r)
        first = np.argsort(all_i, kind="stable")[:MAX_UNPARSEABLE]
        return ([(int(all_i[i]) + 1, reasons[i], text[sc.starts[all_i[i]]:sc.ends[all_i[i]]][:60]) for i in first],
                int(all_i.size))


def _decode(key: str, li: np.ndarray, text: str, sc: _Scan, unp: _Unparseable) -> tuple[np.ndarray, dict]:
    """Decode the sentences of one type at line indices ``li`` → (line indices kept, columns)."""
    nf = sc.n_fields[li]
    short = nf < _MIN_FIELDS[key]
    unp.add(li[short], f"{key} with too few fields ({_MIN_FIELDS[key] - 1} needed)")
    long = nf > 64
    unp.add(li[long], f"{key} with more than 63 fields")
    li, nf = li[~short & ~long], nf[~short & ~long]
    decoder, str_fields = _DECODERS[key]
    if li.size == 0:
        return li, {}
    # whole bodies, address included: no row is ever blank and field k is column k
    joined = "\n".join([text[a + 1:b] for a, b in zip(sc.sent[li].tolist(), sc.body_end[li].tolist())])
    chk = _Checks(key, _Fields(joined, li.size, int(nf.max()), str_fields), nf)
    cols = decoder(chk)
    if chk.bad.any():
        bi = np.flatnonzero(chk.bad)
        unp.add(li[bi], [chk.reason[int(i)] for i in bi])
        cols = {c: v[~chk.bad] for c, v in cols.items()}
        li = li[~chk.bad]
    return li, cols


def read_nmea(path, *, date=None, repair_clock=None) -> NmeaLog:
    """Read an NMEA 0183 log (optionally with logger timestamps) into arrays; see :class:`NmeaLog`.

    ``date`` (``YYYY-MM-DD``, ``datetime.date`` or ``datetime64``) is used for time-only sentences when the
    log has no RMC or ZDA. ``repair_clock`` (such as :func:`riverdepth.position.timebase.repair_clock`:
    datetime64 array → (repaired, suspect mask, events); called with ``regular=True`` for the sentence
    times) repairs the log's sentence-time and logger clocks before any record takes its time; without it
    times are as written (what ``riverdepth inspect`` shows).
    Raises :class:`InputFileError` when the file cannot be read and :class:`InputFormatError` when it holds
    no NMEA sentence at all.
    """
    path = Path(path)
    default_day = _as_day(date)
    data = read_log_bytes(path, "NMEA log")
    if not data:
        raise InputFormatError(f"{path}: file is empty (expected NMEA 0183 sentences such as '$GPGGA,...*hh')")
    sc = _scan(data)
    text = data.decode("latin-1")  # one char per byte, so byte offsets index the text
    total = int(sc.starts.size)
    anomalies = _Anomalies()
    unp = _Unparseable()
    unp.add(np.flatnonzero(sc.no_start), "no '$' or '!' sentence start")
    unp.add(np.flatnonzero(sc.control), "control character inside the sentence")
    unp.add(np.flatnonzero(sc.bad_cs_field), "'*' not followed by two hex digits at the end of the line")
    unp.add(np.flatnonzero(sc.truncated), "truncated last line (no newline and no checksum)")

    # ---- address of every sentence line → type key (cached per distinct address)
    sent_idx = np.flatnonzero(sc.ok | sc.cs_fail)
    heads = [text[a:b] for a, b in zip(sc.sent[sent_idx].tolist(), sc.comma0[sent_idx].tolist())]
    cache = {h: _address_key(h) for h in set(heads)}
    keys = [cache[h] for h in heads]
    bad_addr = np.fromiter((k is None for k in keys), dtype=bool, count=len(keys))
    unp.add(sent_idx[bad_addr], "bad sentence address (expected letters/digits such as GPGGA)")

    is_fail = sc.cs_fail[sent_idx] & ~bad_addr
    checksum_failures: dict[str, int] = {}
    for j in np.flatnonzero(is_fail).tolist():
        k = keys[j][0]  # type: ignore[index]
        checksum_failures[k] = checksum_failures.get(k, 0) + 1
    fail_lines = sent_idx[is_fail] + 1

    # ---- logger timestamps before the accepted sentences
    good = ~is_fail & ~bad_addr
    logger = np.full(total, _NAT_I8, dtype=np.int64)
    pre = sent_idx[good & (sc.sent[sent_idx] > sc.starts[sent_idx])]
    if pre.size:
        pe = sc.sent[pre].copy()
        sep = np.zeros(256, dtype=bool)
        sep[[9, 32, 44, 59]] = True  # tab, space, comma, semicolon
        j = np.arange(pre.size)
        while j.size:  # strip the separators before the '$'
            j = j[(pe[j] > sc.starts[pre[j]]) & sep[sc.arr[pe[j] - 1]]]
            pe[j] -= 1
        lt, lbad, naive = _logger_times(sc.arr, sc.starts[pre], pe)
        logger[pre] = lt
        unp.add(pre[lbad], "text before the sentence is not a logger timestamp (ISO 8601 or epoch seconds)")
        drop = np.zeros(total, dtype=bool)
        drop[pre[lbad]] = True
        good &= ~drop[sent_idx]
        if naive:
            anomalies.add("logger time without zone", int(pre[~lbad][0]) + 1,
                          f"{naive} logger timestamps have no Z or offset: taken as UTC")

    # ---- group by type, decode the types we read
    groups: dict[str, list[int]] = {}
    for j in np.flatnonzero(good).tolist():
        groups.setdefault(keys[j][0], []).append(j)  # type: ignore[index]
    counts: dict[str, int] = {}
    accepted = np.zeros(total, dtype=bool)
    talkers: dict[str, list[str]] = {}
    dec: dict[str, tuple[np.ndarray, dict]] = {}  # type → (0-based line indices, columns)
    for key, js in groups.items():
        li = sent_idx[np.asarray(js, dtype=np.int64)]
        if key in _DECODERS:
            li, cols = _decode(key, li, text, sc, unp)
            if li.size:
                dec[key] = (li, cols)
        if li.size:
            accepted[li] = True
            counts[key] = int(li.size)
            pos = np.searchsorted(sent_idx, li)
            talkers[key] = sorted({keys[j][1] for j in pos.tolist()})  # type: ignore[index]

    # ---- times of the timed sentences (line order across types)
    parts = [(k, *dec[k]) for k in TIMED_TYPES if k in dec]
    no_day = np.datetime64("NaT", "D")
    t_type = np.concatenate([np.full(li.size, k, dtype="U3") for k, li, _ in parts] + [np.array([], "U3")])
    t_li = np.concatenate([li for _, li, _ in parts] + [np.array([], np.int64)])
    t_tod = np.concatenate([c["tod"] for _, _, c in parts] + [np.array([])])
    t_day = np.concatenate([c.get("day", np.full(li.size, no_day)) for _, li, c in parts]
                           + [np.array([], "datetime64[D]")])
    order = np.argsort(t_li, kind="stable")
    t_type, t_li, t_tod, t_day = t_type[order], t_li[order], t_tod[order], t_day[order]
    t_ns = _resolve_times(t_li + 1, t_tod, t_day, default_day, anomalies)
    if "ZDA" in dec and dec["ZDA"][1]["two_digit_year"].any():
        li = dec["ZDA"][0][dec["ZDA"][1]["two_digit_year"]]
        anomalies.add("two-digit year", int(li[0]) + 1,
                      f"{li.size} ZDA sentences have a two-digit year: read as 19yy/20yy")
    t_logger = logger[t_li]
    times = SentenceTimes(t_type, t_li + 1, t_tod, _ns(t_ns), _ns(t_logger))
    _time_anomalies(times, anomalies)
    both = (t_ns != _NAT_I8) & (t_logger != _NAT_I8)
    logger_offset = float("nan")
    if both.any():
        off = (t_logger[both] - t_ns[both]) / 1e9
        logger_offset = float(np.median(off))
        anomalies.add("logger offset", int(t_li[both][0]) + 1,
                      f"logger − sentence time: median {logger_offset:+.3f} s over {off.size} timed sentences "
                      f"(range {off.min():+.3f} … {off.max():+.3f} s)")

    # ---- one repaired clock per log: sentence times and logger stamps, each in line order
    suspect = np.zeros(total, dtype=bool)  # per line: time moved, at a reversal, or interpolated across one
    clock_events: list[dict] = []
    logger_clock = logger
    if repair_clock is not None:
        t_ns, sus, ev = _on_repaired_clock(t_ns, t_li, repair_clock, "sentence times", regular=True)
        suspect[t_li[sus]] = True
        stamped = np.flatnonzero(logger != _NAT_I8)
        rep_lg, sus, ev_lg = _on_repaired_clock(logger[stamped], stamped, repair_clock, "logger timestamps")
        logger_clock = logger.copy()
        logger_clock[stamped] = rep_lg
        suspect[stamped[sus]] = True
        clock_events = ev + ev_lg
        times = SentenceTimes(t_type, t_li + 1, t_tod, _ns(t_ns), _ns(t_logger))

    ref = t_ns != _NAT_I8
    ref_line, ref_t = t_li[ref], t_ns[ref]
    e_i, e_f = np.array([], dtype=np.int64), np.array([])
    e_t = _ns(e_i)

    def timed_of(key):  # resolved times of one timed type in its line order (lines are unique)
        return _ns(t_ns[np.searchsorted(t_li, dec[key][0])])

    def untimed(li):
        lg = logger_clock[li]
        t, src = _interp_untimed(li, ref_line, ref_t)
        has = lg != _NAT_I8
        t[has] = lg[has]
        src[has] = "logger"
        if repair_clock is not None and ref_line.size:  # interpolated between two suspect timed sentences
            k = np.searchsorted(ref_line, li)
            before = suspect[ref_line[np.maximum(k - 1, 0)]]
            after = suspect[ref_line[np.minimum(k, ref_line.size - 1)]] | (k == ref_line.size)
            across = (k > 0) & before & after
            suspect[li[~has & across]] = True
        return _ns(t), _ns(logger[li]), src

    fixes, fix_sentences, fixes_merged = _merge_fixes(
        {k: (_ns(t_ns[np.searchsorted(t_li, dec[k][0])]), dec[k][0], dec[k][1]) for k in FIX_TYPES if k in dec},
        logger)
    if "RMC" in dec:
        li, c = dec["RMC"]
        rmc = Rmc(timed_of("RMC"), c["lat"], c["lon"], c["status"], c["sog_ms"], c["cog_deg"], li + 1, _ns(logger[li]))
    else:
        rmc = Rmc(e_t, e_f, e_f, np.array([], "U1"), e_f, e_f, e_i, e_t)

    depths: dict[str, Depths] = {}
    for k in (k for k in DEPTH_TYPES if k in dec):
        li, c = dec[k]
        pos = np.searchsorted(sent_idx, li).tolist()
        talker = np.array([keys[j][1] for j in pos], dtype="U2")  # type: ignore[index]
        depths[k] = Depths(*untimed(li), c["depth_m"], c["offset_m"], np.full(li.size, k, dtype="U3"), talker, li + 1)
    li = dec["HDT"][0] if "HDT" in dec else e_i
    headings = Headings(*untimed(li), dec["HDT"][1]["heading_deg"] if "HDT" in dec else e_f, li + 1)
    li = dec["VTG"][0] if "VTG" in dec else e_i
    vtg = Vtg(*untimed(li), dec["VTG"][1]["sog_ms"] if "VTG" in dec else e_f,
              dec["VTG"][1]["cog_deg"] if "VTG" in dec else e_f, li + 1)

    unparseable, n_unp = unp.report(text, sc)
    # Evidence of NMEA: a sentence with a checksum, or without one but with a talker+type or proprietary
    # address and fields. Stray '$' bytes in binary data make neither, so such a file is refused.
    plausible = np.zeros(total, dtype=bool)
    plausible[sent_idx] = [len(h) == 6 or (len(h) > 2 and h[1] == "P") for h in heads]
    plausible &= sc.n_fields >= 2
    if not ((accepted & (~sc.no_cs | plausible)) | (sc.cs_fail & plausible)).any():
        sample = next((text[a:b][:60] for a, b in zip(sc.starts.tolist(), sc.ends.tolist()) if b > a), "")
        controls = int(np.count_nonzero((sc.arr < 32) & ~_WS[sc.arr] & (sc.arr != 10)))
        binary = " (it looks binary)" if controls > len(data) // 100 else ""
        raise InputFormatError(
            f"{path}: no NMEA 0183 sentence in {total} lines{binary}; expected lines such as "
            f"'$GPGGA,...*hh' or '$SDDPT,5.3,0.4*79', optionally after a logger timestamp; "
            f"first line: {sample!r}")

    result = NmeaLog(
        path=str(path), fixes=fixes, rmc=rmc, depths=depths, headings=headings, vtg=vtg, times=times,
        counts=counts, talkers=talkers, checksum_failures=checksum_failures,
        checksum_failure_lines=fail_lines.astype(np.int64),
        no_checksum=int(sc.no_cs[accepted].sum()),
        unparseable=unparseable, unparseable_count=n_unp, comments=int(sc.comment.sum()),
        blank=int(sc.blank.sum()), total_lines=total, logger_lines=int((logger != _NAT_I8).sum()),
        anomalies=sorted(anomalies.items, key=lambda a: (a["line"] is None, a["line"] or 0)),
        anomaly_counts=anomalies.counts, logger_offset_s=logger_offset, fix_sentences=fix_sentences,
        fixes_merged=fixes_merged, time_suspect_lines=np.flatnonzero(suspect) + 1, clock_events=clock_events,
    )
    log.debug("%s: %d lines, %d sentences, %d checksum failures, %d unparseable", path, total,
              sum(counts.values()), sum(checksum_failures.values()), n_unp)
    return result


_FIX_COLUMNS = ("lat", "lon", "quality", "n_sats", "hdop", "alt_msl", "geoid_sep")


def _merge_fixes(parts: dict[str, tuple[np.ndarray, np.ndarray, dict]], logger: np.ndarray
                 ) -> tuple[Fixes, dict[str, int], int]:
    """One fix per time from the position sentences ``parts`` (type → (times, 0-based lines, columns)).

    At each time the fix comes from the sentence with a position, then the richest type (:data:`FIX_TYPES`
    order), then the earliest line; fixes without a time are all kept. Returns (fixes in line order, fixes
    per sentence type, sentences left out).
    """
    keys = [k for k in FIX_TYPES if k in parts]
    n_each = [parts[k][1].size for k in keys]
    time = np.concatenate([parts[k][0].astype(np.int64) for k in keys] + [np.array([], np.int64)])
    line = np.concatenate([parts[k][1] for k in keys] + [np.array([], np.int64)])
    rank = np.repeat(np.array([FIX_TYPES.index(k) for k in keys], dtype=np.int64), n_each)
    cols = {}
    for name in _FIX_COLUMNS:
        dtype = np.int16 if name in ("quality", "n_sats") else np.float64
        cols[name] = np.concatenate([parts[k][2][name] if name in parts[k][2]
                                     else np.full(parts[k][1].size, -1 if dtype is np.int16 else np.nan, dtype)
                                     for k in keys] + [np.array([], dtype)]).astype(dtype)
    rank = rank + len(FIX_TYPES) * ~(np.isfinite(cols["lat"]) & np.isfinite(cols["lon"]))
    order = np.lexsort((line, rank, time))
    ts = time[order]
    keep = np.ones(order.size, dtype=bool)
    keep[1:] = (ts[1:] != ts[:-1]) | (ts[1:] == _NAT_I8)
    kept = order[keep]
    kept = kept[np.argsort(line[kept], kind="stable")]
    sentence = np.array(FIX_TYPES, dtype="U3")[rank[kept] % len(FIX_TYPES)]
    fixes = Fixes(_ns(time[kept]), *(cols[c][kept] for c in _FIX_COLUMNS), line[kept] + 1, _ns(logger[line[kept]]),
                  sentence)
    per_type = {k: int(np.count_nonzero(sentence == k)) for k in keys}
    return fixes, per_type, int(order.size - kept.size)


def _on_repaired_clock(t: np.ndarray, lines: np.ndarray, repair_clock, clock: str, **kw):
    """``t`` (int64 ns, NaT pattern; one per line ``lines``, 0-based, in line order) on the repaired clock.

    Consecutive equal times are one reading of the clock (GGA, RMC and ZDA of one epoch; a DPT and DBT of
    one ping): ``repair_clock`` sees each reading once (with the keywords ``kw``). Returns (repaired int64,
    suspect mask, events with 1-based lines).
    """
    out, sus = t.copy(), np.zeros(t.size, dtype=bool)
    vi = np.flatnonzero(t != _NAT_I8)
    if vi.size == 0:
        return out, sus, []
    v = t[vi]
    head = np.ones(v.size, dtype=bool)
    head[1:] = v[1:] != v[:-1]
    run = np.cumsum(head) - 1
    repaired, run_sus, events = repair_clock(_ns(v[head]), **kw)
    out[vi] = np.asarray(repaired, "datetime64[ns]").astype(np.int64)[run]
    sus[vi] = np.asarray(run_sus, bool)[run]
    run_line = lines[vi[head]] + 1
    named = []
    for e in events:
        e = {"clock": clock, **e}
        for key, new in (("index", "line"), ("first_index", "first_line")):
            if key in e:
                e[new] = int(run_line[e.pop(key)])
        named.append(e)
    return out, sus, named


def _time_anomalies(times: SentenceTimes, anomalies: _Anomalies) -> None:
    """Timed sentences earlier than, or equal to, the previous one of the same type."""
    ti = times.time.astype(np.int64)
    for key in TIMED_TYPES:
        sel = np.flatnonzero((times.sentence == key) & (ti != _NAT_I8))
        if sel.size < 2:
            continue
        d = np.diff(ti[sel])
        for kind, mask in (("time backwards", d < 0), ("duplicate time", d == 0)):
            idx = np.flatnonzero(mask)
            for i in idx[:MAX_ANOMALIES_PER_KIND]:  # spelled out; the rest are only counted
                a, b = sel[i], sel[i + 1]
                anomalies.add(kind, int(times.line[b]),
                              f"{key} at {str(times.time[b])[:23]} is {(ti[a] - ti[b]) / 1e9:.3f} s before "
                              f"the previous {key} (line {times.line[a]})" if kind == "time backwards" else
                              f"{key} repeats the time {str(times.time[b])[:23]} of line {times.line[a]}")
            if idx.size > MAX_ANOMALIES_PER_KIND:
                anomalies.counts[kind] += idx.size - MAX_ANOMALIES_PER_KIND
