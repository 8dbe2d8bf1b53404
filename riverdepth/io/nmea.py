"""NMEA 0183: checksums, sentence formatting and the log reader :func:`read_nmea`.

The reader sorts every line of a log into exactly one bucket — a decoded record, a sentence of a type that
is counted but not decoded, a checksum failure, an unparseable line, a comment or a blank line — and
:meth:`NmeaLog.reconcile` checks that the buckets add up. Everything is done with numpy over the file's bytes,
with no loop over lines: line splitting, whitespace stripping and sentence starts from one pick of the bytes that
matter, checksums 8 bytes at a time, fields read as 8-byte words, and each distinct value (sentence body, field,
address, logger minute) converted once (a sounder log repeats most of them). Numbers that are not plain decimals
are read by pandas' C parser, as they always were.

Decoded types (any talker, ``$`` or ``!`` start): GGA, GNS, GLL, RMC, ZDA (they carry a time of day; RMC
and ZDA also a date), DBT, DPT, DBS, HDT, VTG (they carry no time: they get the logger timestamp of their
line or a time interpolated between the timed sentences around them). Each line may start with a logger
timestamp (ISO 8601 or epoch seconds) followed by a space, tab, comma or semicolon. The file may be
gzip-compressed, UTF-16 with a byte-order mark, or have CR-only line ends (:mod:`.rawbytes`).

The position sentences (GGA, GNS, RMC, GLL) become one set of fixes, one per time, each from the richest
sentence of its time (:func:`_merge_fixes`). Given a clock repair (``read_nmea(repair_clock=...)``), the
log's two clocks — the sentence times of the timed sentences and the logger timestamps, each in line order
— are repaired before any record takes its time, so every sentence of the log is on one repaired clock.
"""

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

from ..errors import ConfigError, InputFormatError
from ..interrupts import sigint_held
from .rawbytes import read_log_bytes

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


_P10 = 10.0 ** np.arange(23)  # exact in float64


_LOW = np.array([(1 << (8 * r)) - 1 for r in range(8)] + [2**64 - 1], dtype=np.uint64)  # the low r bytes
_LONG = np.uint64(0x0100)  # the words of a field too long to hold: a NUL then a 1, which no field starts with
_MAX_WORDS = 4  # fields up to 32 bytes are read as words
_MIX = np.uint64(0x9E3779B97F4A7C15)  # an odd multiplier that spreads the bits of a word (Fibonacci hashing)


def _unaligned_words(data: bytes) -> np.ndarray:
    """Word i of the result is the bytes ``data[i:i+8]`` as a little-endian uint64 (a view, no copy)."""
    buf = data if len(data) >= 16 else data + bytes(16)
    return np.ndarray((len(buf) - 7,), dtype="<u8", buffer=buf, strides=(1,))


def _word(u: np.ndarray, p: np.ndarray, ln: np.ndarray) -> np.ndarray:
    """The bytes ``p:p+ln`` (``ln`` clipped to 0–8) of each row as a little-endian word, zero beyond ``ln``; ``u``
    from :func:`_unaligned_words`. Near the end of the file a word is read from the last one and shifted."""
    last = u.size - 1
    w = u[np.minimum(p, last)]
    late = np.flatnonzero(p > last)
    if late.size:
        w[late] >>= (np.minimum(p[late] - last, 7) * 8).astype(np.uint64)
    return w & _LOW.take(ln, mode="clip")


def _words(u: np.ndarray, fs: np.ndarray, ln: np.ndarray, k: int) -> np.ndarray:
    """Bytes ``fs:fs+ln`` of each row as ``k`` words (rows, k), zero beyond ``ln`` (≤ 8k); see :func:`_word`."""
    if k == 1:
        return _word(u, fs, ln)[:, None]
    out = np.empty((k, fs.size), dtype=np.uint64)  # word by word: each written in one contiguous run
    for j in range(k):
        out[j] = _word(u, fs + 8 * j, ln - 8 * j)
    return out.T


def _distinct(words: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows of a (rows, k) word matrix → (code per row, first row of each code), codes in order of appearance.
    Runs of equal rows (a log's offsets, minutes, the stamp a DPT and DBT share) are taken once. Column by
    column (the matrices of :func:`_words` are stored so)."""
    cols = [np.ascontiguousarray(words[:, j]) for j in range(words.shape[1])]
    n = words.shape[0]
    start = np.ones(n, dtype=bool)
    if n > 1:
        change = cols[0][1:] != cols[0][:-1]
        for c in cols[1:]:
            change |= c[1:] != c[:-1]
        start[1:] = change
    heads = np.flatnonzero(start)
    if heads.size < n:
        cols = [c[heads] for c in cols]
    if len(cols) == 1:
        code, _ = pd.factorize(cols[0])
        first = _first_rows(code)
    else:  # one factorize of a hash of the words, checked: rows with one code must have the same words
        h = cols[0] * _MIX
        for c in cols[1:]:
            h = (h ^ (h >> np.uint64(31)) ^ c) * _MIX
        code, _ = pd.factorize(h)
        first = _first_rows(code)
        if not all(np.array_equal(c[first][code], c) for c in cols):  # a collision: word by word
            code, _ = pd.factorize(cols[0])
            for c in cols[1:]:
                cc, u = pd.factorize(c)
                code, _ = pd.factorize(code * len(u) + cc)
            first = _first_rows(code)
    return (code[np.cumsum(start) - 1] if heads.size < n else code), heads[first]


def _first_rows(code: np.ndarray) -> np.ndarray:
    """The first row of each code of a factorization (codes numbered in order of appearance: where the running
    maximum rises)."""
    return np.flatnonzero(np.concatenate(([True], code[1:] > np.maximum.accumulate(code)[:-1])))


def _decimals(m: np.ndarray, ln: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Fields (rows of the byte matrix ``m``, zero beyond their lengths ``ln``) → (float64, NaN when empty; mask
    of the plain decimals ``-?d+(.d+)?`` of at most 16 characters and 15 digits, other than '-0'). A plain
    decimal's value is its digits as an exact integer divided by an exact power of ten: the correctly rounded
    value, as Python's ``float`` and pandas' C parser (``precise_xstrtod``, exact below 17 digits) give. Values
    outside the mask are NaN here: the caller parses them as before."""
    n = ln.size
    val = np.full(n, np.nan)
    plain = np.zeros(n, dtype=bool)
    fit = (ln > 0) & (ln <= 16)
    if not fit.any():
        return val, plain
    w = int(ln[fit].max())
    m = np.where(fit[:, None], m[:, :w], 0)
    neg = m[:, 0] == ord("-")
    d = m - np.uint8(48)  # wraps: digits are 0..9, everything else ≥ 10
    isd = d < 10
    isdot = m == ord(".")
    cols = np.arange(w)
    body = (cols < ln[:, None]) & ~((cols == 0) & neg[:, None])
    ndig = np.count_nonzero(isd, axis=1)
    ndot = np.count_nonzero(isdot, axis=1)
    dotpos = np.argmax(isdot, axis=1)
    start = neg.astype(np.int64)
    mant = np.zeros(n, dtype=np.int64)
    for j in range(w):  # Horner over the digit columns (at most 16)
        mant = np.where(isd[:, j], mant * 10 + d[:, j], mant)
    plain = (fit & ~np.any(body & ~isd & ~isdot, axis=1) & (ndig >= 1) & (ndig <= 15)
             & ((ndot == 0) | ((ndot == 1) & (dotpos > start) & (dotpos < ln - 1)))
             & ~(neg & (mant == 0) & (ndot == 0)))  # '-0': pandas reads an integer column's -0 as 0
    frac = np.where(ndot == 1, ln - 1 - dotpos, 0)
    v = mant / _P10[np.clip(frac, 0, 22)]
    v = np.where(neg, -v, v)
    val[plain] = v[plain]
    return val, plain


class _PandasFields:
    """The fields of one sentence type's lines, read by pandas' C parser: the reading of numeric fields that are
    not plain decimals (:func:`_decimals`), kept so that such values come out as they always did.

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
        with sigint_held():  # pandas' C parser turns a Ctrl-C inside its reads into a ParserError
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


class _Fields:
    """The fields of one sentence type's lines (0-based line indices ``li``), read from the file's bytes.

    Field ``k`` counts from the address (field 0), as in the NMEA standard; a field beyond a line's last is
    empty. Numbers are read by :func:`_decimals`; a numeric field with any value that is not a plain decimal
    is read for all lines of the type by :class:`_PandasFields`, as before.
    """

    def __init__(self, sc: _Scan, li: np.ndarray, n_fields: np.ndarray, str_fields: Iterable[int]):
        self.sc, self.li, self.nf, self.n = sc, li, n_fields, li.size
        self.n_cols, self.nf_min = int(n_fields.max()), int(n_fields.min())
        self.str_fields = tuple(str_fields)
        self._bounds: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self._distinct: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self._pandas: _PandasFields | None = None

    def bounds(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Byte offsets (start, length) of field ``k`` in every line (length 0 when empty or absent)."""
        if k not in self._bounds:
            sc, li, nf = self.sc, self.li, self.nf
            be = sc.body_end[li]
            c0 = sc.comma_first[li]
            top = max(sc.commas.size - 1, 0)
            if k == 0:
                fs = sc.sent[li] + 1
                fe = np.where(nf > 1, sc.commas[np.clip(c0, 0, top)] if sc.commas.size else be, be)
            elif self.nf_min > k + 1:  # the field and a comma after it in every line
                fs = sc.commas[c0 + (k - 1)] + 1
                fe = sc.commas[c0 + k]
            elif self.nf_min > k:  # the field in every line, the last one in some
                fs = sc.commas[c0 + (k - 1)] + 1
                fe = np.where(k < nf - 1, sc.commas[np.minimum(c0 + k, top)], be)
            else:
                has = k < nf
                j = np.clip(c0 + k - 1, 0, top)
                fs = np.where(has, sc.commas[j] + 1, 0) if sc.commas.size else np.zeros(self.n, np.int64)
                nxt = sc.commas[np.clip(c0 + k, 0, top)] if sc.commas.size else be
                fe = np.where(has, np.where(k < nf - 1, nxt, be), 0)
            self._bounds[k] = (fs, fe - fs)
        return self._bounds[k]

    def distinct(self, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Field ``k``'s distinct values: (code per row, their bytes as a (values, 8·words) matrix, their lengths).
        A log repeats most field values (depths to the centimetre, one offset, one talker): each distinct value
        is parsed once. Fields over 32 bytes share one code (their matrix row is not their text)."""
        if k not in self._distinct:
            fs, ln = self.bounds(k)
            nw = min(max(-(-int(ln.max()) // 8), 1), _MAX_WORDS) if self.n else 1
            words = _words(self.sc.u64, fs, ln, nw)
            words[ln > 8 * nw] = _LONG
            code, first = _distinct(words)
            self._distinct[k] = (code, words[first].view(np.uint8).reshape(first.size, 8 * nw), ln[first])
        return self._distinct[k]

    def raw(self, k: int, i: int) -> str:
        """Field ``k`` of row ``i`` as text."""
        fs, ln = self.bounds(k)
        return self.sc.data[fs[i]:fs[i] + ln[i]].decode("latin-1")

    def text(self, k: int) -> np.ndarray:
        """Field ``k`` as a str array ('' when empty or absent)."""
        code, m, ln = self.distinct(k)
        w = int(ln.max()) if ln.size else 0
        if w > 8 * _MAX_WORDS:  # a long field (garbage): the text of each value
            return np.array([self.raw(k, i) for i in range(self.n)], dtype=object)
        # latin-1: one byte is one code point, so widened bytes are the UCS-4 text
        w = max(w, 1)
        return np.ascontiguousarray(m[:, :w]).astype(np.uint32).view(f"U{w}").reshape(ln.size)[code]

    def num(self, k: int, rows: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Field ``k`` as float64 (NaN when empty) and a mask of values that are not finite numbers; only the
        values of ``rows`` (default: all) are used. Other values (NaN, not marked) may be left unread."""
        code, m, ln = self.distinct(k)
        v, plain = _decimals(m, ln)
        odd = ~plain & (ln > 0)
        if odd.any():
            used = np.ones(self.n, dtype=bool) if rows is None else rows
            # pandas reads every value of the column, and how (its type for the column) may depend on all of
            # them; the values of `rows` come out the same if all are plain and none is zero (a zero read as
            # a number in a column of mixed type would become NaN through _num)
            if np.any(odd[code] & used) or np.any((v[code] == 0) & used):
                return self.pandas().num(k)
        return v[code], np.zeros(self.n, dtype=bool)

    def plain_or_num(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Field ``k`` through Python's float (:func:`_num`, inf: not a number) and its lengths."""
        code, m, ln = self.distinct(k)
        v, plain = _decimals(m, ln)
        odd = np.flatnonzero(~plain & (ln > 0))
        if odd.size:
            first = _first_rows(code)
            v[odd] = [_num(self.raw(k, int(i))) for i in first[odd]]
        return v[code], ln[code]

    @property
    def used_pandas(self) -> bool:
        return self._pandas is not None

    def pandas(self) -> _PandasFields:
        if self._pandas is None:
            sc, data = self.sc, self.sc.data
            joined = "\n".join([data[a + 1:b].decode("latin-1")
                                for a, b in zip(sc.sent[self.li].tolist(), sc.body_end[self.li].tolist())])
            self._pandas = _PandasFields(joined, self.n, self.n_cols, self.str_fields)
        return self._pandas


class _Checks:
    """Field access for one sentence type, collecting bad-field masks; the first bad field of a row
    gives its reason."""

    def __init__(self, key: str, fields: _Fields, n_fields: np.ndarray):
        self.key, self.fd, self.nf = key, fields, n_fields
        self.bad = np.zeros(fields.n, dtype=bool)
        self.reason: dict[int, str] = {}

    def add(self, name: str, mask: np.ndarray, k: int, accepted: str) -> None:
        new = np.flatnonzero(mask & ~self.bad)
        for i in new.tolist():
            self.reason[i] = f"{self.key} field {k} ({name}) = {self.fd.raw(k, i)[:20]!r} is not {accepted}"
        self.bad |= mask

    def text(self, k: int) -> np.ndarray:
        return self.fd.text(k)

    def floats(self, name: str, k: int, accepted: str = "a number", rows: np.ndarray | None = None) -> np.ndarray:
        v, bad = self.fd.num(k, rows)
        self.add(name, bad if rows is None else bad & rows, k, accepted)
        return v

    def ints(self, name: str, k: int) -> np.ndarray:
        v = self.floats(name, k, "a non-negative integer")
        bad = (v < 0) | ((np.floor(v) != v) & ~np.isnan(v)) | (v > 32767)
        self.add(name, bad, k, "a non-negative integer")
        return np.where(np.isnan(v) | bad, -1, v).astype(np.int16)

    def tod(self, k: int) -> np.ndarray:
        """'hhmmss[.sss]' → seconds of day (NaN when empty), rounded to the microsecond."""
        v, lens = self.fd.plain_or_num(k)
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
        code, m, ln = self.fd.distinct(k)
        w = min(max(widths), m.shape[1])
        d = m[:, :w].astype(np.int64) - 48
        inside = np.arange(w) < ln[:, None]
        alld = np.all(~inside | ((d >= 0) & (d <= 9)), axis=1)
        val = np.zeros(ln.size, dtype=np.int64)
        for j in range(w):
            val = np.where(inside[:, j], val * 10 + d[:, j], val)
        v = np.where(ln == 0, -1, np.where(np.isin(ln, widths) & alld, val, -2))[code]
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
    data: bytes  # the file's bytes
    arr: np.ndarray  # the same as uint8
    u64: np.ndarray  # the same as overlapping words (:func:`_unaligned_words`)
    starts: np.ndarray  # first byte of the stripped line
    ends: np.ndarray  # one past the last byte of the stripped line
    sent: np.ndarray  # position of the '$'/'!' starting the sentence (n_bytes when none)
    body_end: np.ndarray  # position of '*' (or the line end when there is no checksum)
    comma0: np.ndarray  # first ',' after the sentence start (body_end when none)
    n_fields: np.ndarray  # fields including the address
    commas: np.ndarray  # positions of every ','
    comma_first: np.ndarray  # per line: index in ``commas`` of the first at or after the sentence start
    blank: np.ndarray
    comment: np.ndarray
    no_start: np.ndarray
    control: np.ndarray  # control character inside the sentence
    bad_cs_field: np.ndarray
    truncated: np.ndarray
    cs_fail: np.ndarray
    ok: np.ndarray  # sentence with a matching checksum or none
    no_cs: np.ndarray


def _fold(x: np.ndarray) -> np.ndarray:
    """XOR of the 8 bytes of each uint64."""
    x = x ^ (x >> np.uint64(32))
    x = x ^ (x >> np.uint64(16))
    x = x ^ (x >> np.uint64(8))
    return (x & np.uint64(0xFF)).astype(np.int16)


_LOW_BYTES = _LOW[:8]


def _xor_ranges(data: bytes, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """XOR of the bytes ``data[a:b]`` for each pair, from a prefix XOR over the file's aligned 8-byte words (one
    pass, then four lookups a range): the bytes [a, b) are the words from a's to b's, less the bytes of a's word
    before a, plus those of b's word before b."""
    nw = len(data) // 8
    words = np.frombuffer(data, dtype="<u8", count=nw)
    tail = np.frombuffer(data[nw * 8:].ljust(8, b"\0"), dtype="<u8")[0]  # the last, partial word
    prefix = np.zeros(nw + 1, dtype=np.uint64)
    np.bitwise_xor.accumulate(words, out=prefix[1:])

    def word(q):
        return np.where(q < nw, words[np.minimum(q, nw - 1)], tail) if nw else np.full(q.size, tail)

    qa, qb = a >> 3, b >> 3
    return _fold(prefix[qb] ^ prefix[qa] ^ (word(qa) & _LOW_BYTES[a & 7]) ^ (word(qb) & _LOW_BYTES[b & 7]))


def _first_at_or_after(pos: np.ndarray, at: np.ndarray, none: int) -> np.ndarray:
    """For each value of ``at``, the first element of sorted ``pos`` ≥ it (``none`` when there is none)."""
    k = np.searchsorted(pos, at)
    return np.where(k < pos.size, pos[np.minimum(k, pos.size - 1)], none) if pos.size else np.full(at.size, none)


def _scan(data: bytes) -> _Scan:
    """Split into lines, strip whitespace, find sentence starts and verify checksums, vectorised.

    Every byte that the line structure depends on (LF, control characters, '$', '!', '*', ',') is ≤ ',': one
    pass over the file picks those (about a sixth of a log's bytes), and each line finds its own among them by
    binary search.
    """
    arr = np.frombuffer(data, dtype=np.uint8)
    u64 = _unaligned_words(data)
    n = arr.size
    last = n - 1
    pick = np.flatnonzero(arr <= ord(","))
    val = arr[pick]
    nl = pick[val == 10]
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
    sent = _first_at_or_after(pick[(val == ord("$")) | (val == ord("!"))], starts, n)
    has_start = cand & (sent < ends)
    ctrl = pick[(val < 32) & (val != 10)]
    control = has_start & (np.searchsorted(ctrl, ends) > np.searchsorted(ctrl, sent))
    has_start &= ~control

    star_end = has_start & (ends - sent >= 4) & (arr[np.clip(ends - 3, 0, last)] == ord("*"))
    h1 = _HEX[arr[np.clip(ends - 2, 0, last)]]
    h2 = _HEX[arr[np.clip(ends - 1, 0, last)]]
    hex_ok = star_end & (h1 >= 0) & (h2 >= 0)
    bad_cs_field = has_start & ~hex_ok
    if bad_cs_field.any():  # a '*' without its two hex digits at the end, or no checksum at all
        stars = pick[val == ord("*")]
        li = np.flatnonzero(bad_cs_field)
        bad_cs_field[li] = np.searchsorted(stars, ends[li]) > np.searchsorted(stars, sent[li])
    no_cs = has_start & ~hex_ok & ~bad_cs_field
    truncated = np.zeros_like(no_cs)
    if not terminated and no_cs.size:
        truncated[-1] = no_cs[-1]  # a last line cut off mid-sentence looks like one without checksum
    no_cs &= ~truncated
    body_end = np.where(hex_ok, ends - 3, ends)
    cs_fail = np.zeros_like(hex_ok)
    hi = np.flatnonzero(hex_ok)
    if hi.size:
        cs_fail[hi] = _xor_ranges(data, sent[hi] + 1, body_end[hi]) != h1[hi] * 16 + h2[hi]
    commas = pick[val == ord(",")]
    comma_first = np.searchsorted(commas, sent)  # a sentence's field k ends at commas[comma_first + k]
    n_fields = 1 + np.searchsorted(commas, body_end) - comma_first
    comma0 = np.where(n_fields > 1, commas[np.minimum(comma_first, max(commas.size - 1, 0))] if commas.size else 0,
                      body_end)
    return _Scan(data, arr, u64, starts, ends, sent, body_end, comma0, n_fields, commas, comma_first, ~nonempty,
                 comment, cand & (sent >= ends), control, bad_cs_field, truncated, cs_fail, (hex_ok & ~cs_fail) | no_cs,
                 no_cs)


def _addresses(sc: _Scan, sent_idx: np.ndarray) -> tuple[np.ndarray, list[str]]:
    """The address ('$GPGGA', '!AIVDM') of each sentence line ``sent_idx`` as (code per line, the distinct
    addresses as text; code ``len(addresses)``: one longer than any address can be). The addresses' bytes are
    packed into 8-byte words and the words factorized, so the text is made once per distinct address."""
    a = sc.sent[sent_idx]
    hl = sc.comma0[sent_idx] - a
    too_long = hl > 17  # '$' and at most 16 letters or digits
    if not sent_idx.size:
        return np.zeros(0, dtype=np.int64), []
    width = -(-int(np.minimum(hl, 17).max()) // 8) * 8
    code, first = _distinct(_words(sc.u64, a, np.where(too_long, 0, hl), width // 8))
    heads = [sc.data[i:i + k].decode("latin-1") for i, k in zip(a[first].tolist(), hl[first].tolist())]
    return np.where(too_long, len(heads), code), heads


def _address_key(head: str) -> tuple[str, str] | None:
    """('$GPGGA') → ('GGA', 'GP'); ('!AIVDM') → ('AIVDM', 'AI'); ('$PGRME') → ('PGRME', ''); bad → None."""
    addr = head[1:]
    if not (0 < len(addr) <= 16 and addr.isascii() and addr.isalnum() and addr.upper() == addr):
        return None
    if len(addr) == 5 and addr[0] != "P" and (head[0] == "$" or addr[2:] in DECODED_TYPES):
        return addr[2:], addr[:2]
    return addr, (addr[:2] if head[0] == "!" and len(addr) == 5 else "")


# --------------------------------------------------------------------------------------------- logger time


def _logger_times(u: np.ndarray, ps: np.ndarray, pe: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """Parse logger timestamps in bytes ``ps:pe`` (``u`` from :func:`_unaligned_words`) → (int64 ns UTC, bad mask,
    count without zone).

    ISO 8601 ``YYYY-MM-DD[T ]hh:mm[:ss[.f…]]`` followed by ``Z``, ``±hh:mm``, ``±hhmm`` or nothing (taken
    as UTC), or epoch seconds with 9–10 integer digits and up to 9 decimals. A timestamp is at most 35
    characters (ISO with nanoseconds and an offset). The stamps of each length are parsed together, digit by
    digit over a matrix of their bytes; an ISO stamp in two parts, its first 16 bytes (date, hour, minute) and
    the rest (seconds, fraction, zone), each distinct part once: a day's log has a few hundred minutes.
    """
    n = ps.size
    length = pe - ps
    out = np.full(n, _NAT_I8, dtype=np.int64)
    bad = np.ones(n, dtype=bool)
    naive = 0
    for w in np.flatnonzero(np.bincount(length[length <= 35], minlength=1)).tolist():
        rows = np.flatnonzero(length == w)
        every = rows.size == n  # a log's stamps usually have one length
        words = _words(u, ps if every else ps[rows], length if every else length[rows], max(-(-w // 8), 1))
        t = np.full(rows.size, _NAT_I8, dtype=np.int64)
        ok = np.zeros(rows.size, dtype=bool)
        hcode, hfirst = _distinct(words[:, :2])
        head = words[hfirst].view(np.uint8)[:, :min(w, 16)]
        iso_h, ok_h, base_h, zulu15 = _iso_head(head, w)
        iso = iso_h[hcode]
        if iso.any():
            if w > 16:
                tcode, tfirst = _distinct(words[:, 2:])
                ok_t, delta_t, naive_t = _iso_tail(words[tfirst].view(np.uint8)[:, 16:w], w, None)
            else:  # 16 bytes: no tail; a 'Z' in the last byte leaves no minutes
                tcode = hcode
                ok_t, delta_t, naive_t = _iso_tail(np.zeros((hfirst.size, 0), np.uint8), w, zulu15)
            ok = iso & ok_h[hcode] & ok_t[tcode]
            t = np.where(ok, base_h[hcode] + delta_t[tcode], _NAT_I8)
            naive += int(np.count_nonzero(ok & naive_t[tcode]))
        ep = np.flatnonzero(~iso)
        if ep.size and w <= 20:
            t_ep, ok_ep = _epoch(words[ep].view(np.uint8)[:, :w], w)
            t[ep], ok[ep] = t_ep, ok_ep
        if every:
            return np.where(ok, t, _NAT_I8), ~ok, naive
        out[rows] = np.where(ok, t, _NAT_I8)
        bad[rows] = ~ok
    return out, bad, naive


def _byte_reader(p: np.ndarray, first: int, w: int):
    """Helpers over the byte matrix ``p`` holding bytes ``first``… of stamps ``w`` long: ``at(j)`` the byte at
    position j (0 outside), ``number(offsets)`` → (value, all digits), ``fraction(first, count)`` → (`count`
    (0–9) digits from `first` padded to 9: nanoseconds, all digits)."""
    n = p.shape[0]
    zero = np.zeros(n, dtype=np.int64)

    def at(j):
        return p[:, j - first].astype(np.int64) if first <= j < w else zero

    def number(offs):
        val, ok = np.zeros(n, dtype=np.int64), np.ones(n, dtype=bool)
        for off in offs:
            d = at(off) - 48
            isd = (d >= 0) & (d <= 9)
            val, ok = val * 10 + np.where(isd, d, 0), ok & isd
        return val, ok

    def fraction(start, count):
        val, ok = np.zeros(n, dtype=np.int64), np.ones(n, dtype=bool)
        for k in range(9):
            d = at(start + k) - 48
            isd = (d >= 0) & (d <= 9)
            inside = np.broadcast_to(k < count, (n,))  # count: one per row or one for all
            val = val * 10 + np.where(inside & isd, d, 0)
            ok &= ~inside | isd
        return val, ok & (count >= 0) & (count <= 9)

    return at, number, fraction


def _iso_head(p: np.ndarray, w: int):
    """The first 16 bytes of ISO stamps ``w`` long → (ISO shape, date/hour/minute valid, their ns, 'Z' at byte
    15 — the zone of a 16-byte stamp)."""
    at, number, _ = _byte_reader(p, 0, w)
    n = p.shape[0]
    if w < 16:
        no = np.zeros(n, dtype=bool)
        return no, no, np.zeros(n, dtype=np.int64), no
    iso = ((at(4) == ord("-")) & (at(7) == ord("-")) & ((at(10) == ord("T")) | (at(10) == ord(" ")))
           & (at(13) == ord(":")))
    year, oky = number([0, 1, 2, 3])
    mon, okm = number([5, 6])
    day, okd = number([8, 9])
    hh, okh = number([11, 12])
    mi, okmi = number([14, 15])
    days, bad_day = _days(np.where(oky & okm & okd, year, -1), mon, day)
    ok = oky & okm & okd & okh & okmi & ~bad_day & ~np.isnat(days) & (hh <= 23) & (mi <= 59)
    base = days.astype(np.int64) * _NS_PER_DAY + (hh * 3600 + mi * 60) * 10**9
    return iso, ok, base, (at(15) == ord("Z")) | (at(15) == ord("z"))


def _iso_tail(p: np.ndarray, w: int, zulu15):
    """Bytes 16… of ISO stamps ``w`` long (seconds, fraction, zone) → (valid, ns to add to the head's, no zone).
    The zone's sign must come after hh:mm (offset 16) so the date's dashes never count."""
    at, number, fraction = _byte_reader(p, 16, w)
    last = at(w - 1)
    zulu = (last == ord("Z")) | (last == ord("z")) if zulu15 is None else zulu15
    s6, s5 = at(w - 6), at(w - 5)
    zh6, ok6 = number([w - 5, w - 4])
    zm6, okm6 = number([w - 2, w - 1])
    off6 = ~zulu & (w - 6 >= 16) & ((s6 == ord("+")) | (s6 == ord("-"))) & (at(w - 3) == ord(":")) & ok6 & okm6
    zh5, ok5 = number([w - 4, w - 3])
    zm5, okm5 = number([w - 2, w - 1])
    off5 = ~zulu & ~off6 & (w - 5 >= 16) & ((s5 == ord("+")) | (s5 == ord("-"))) & ok5 & okm5
    zone_min = np.where(off6, zh6 * 60 + zm6, np.where(off5, zh5 * 60 + zm5, 0))
    zone_min = np.where((off6 & (s6 == ord("-"))) | (off5 & (s5 == ord("-"))), -zone_min, zone_min)
    core = w - np.where(zulu, 1, np.where(off6, 6, np.where(off5, 5, 0)))
    ss, oks = number([17, 18])
    has_s = (core >= 19) & (at(16) == ord(":")) & oks
    frac, okf = fraction(20, core - 20)
    has_f = has_s & (core >= 21) & (at(19) == ord(".")) & okf
    shape_ok = (core == 16) | (has_s & (core == 19)) | has_f
    ok = shape_ok & (np.where(has_s, ss, 0) <= 60) & (np.abs(zone_min) < 24 * 60)
    delta = (np.where(has_s, ss, 0) - zone_min * 60) * 10**9 + np.where(has_f, frac, 0)
    return ok, delta, core == w


def _epoch(p: np.ndarray, w: int) -> tuple[np.ndarray, np.ndarray]:
    """Epoch-second stamps ``w`` long (9–10 integer digits, up to 9 decimals) → (int64 ns, valid)."""
    at, number, fraction = _byte_reader(p, 0, w)
    n = p.shape[0]
    out = np.full(n, _NAT_I8, dtype=np.int64)
    good = np.zeros(n, dtype=bool)
    nd = np.zeros(n, dtype=np.int64)  # leading digits (stop counting at the first non-digit)
    run = np.ones(n, dtype=bool)
    for k in range(11):
        d = at(k) - 48
        run &= (d >= 0) & (d <= 9)
        nd += run
    for digits in (9, 10):
        sel = nd == digits
        if not sel.any():
            continue
        sec, _ = number(range(digits))
        has_dot = (w > digits) & (at(digits) == ord("."))
        efrac, okef = fraction(digits + 1, w - digits - 1)
        ok = sel & ((w == digits) | (has_dot & (w - digits - 1 >= 1) & okef))
        val = sec * 10**9 + np.where(has_dot, efrac, 0)
        out[ok] = val[ok]
        good |= ok
    return out, good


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


_TIME_SOURCES = np.array(["none", "interpolated", "previous", "logger"], dtype="U12")


def _interp_untimed(u_line: np.ndarray, ref_line: np.ndarray, ref_t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times of untimed sentences by line index between the timed ones: (int64 ns, time_source as an index
    into _TIME_SOURCES)."""
    src = np.zeros(u_line.size, dtype=np.int8)  # index into _TIME_SOURCES
    out = np.full(u_line.size, _NAT_I8, dtype=np.int64)
    if ref_line.size == 0 or u_line.size == 0:
        return out, src
    k = np.searchsorted(ref_line, u_line)
    mid = (k > 0) & (k < ref_line.size)
    after = k == ref_line.size
    rel = (ref_t - ref_t[0]).astype(np.float64)  # offsets keep ns precision in float64
    out[mid] = ref_t[0] + np.round(np.interp(u_line[mid], ref_line, rel)).astype(np.int64)
    out[after] = ref_t[-1]
    src[mid] = 1
    src[after] = 2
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

    def report(self, sc: _Scan) -> tuple[list[tuple[int, str, str]], int]:
        if not self.idx:
            return [], 0
        all_i = np.concatenate(self.idx)
        reasons: list[str] = []
        for idx, r in zip(self.idx, self.reasons):
            reasons.extend([r] * idx.size if isinstance(r, str) else r)
        first = np.argsort(all_i, kind="stable")[:MAX_UNPARSEABLE]
        return ([(int(all_i[i]) + 1, reasons[i], sc.data[sc.starts[all_i[i]]:sc.ends[all_i[i]]].decode("latin-1")[:60])
                 for i in first],
                int(all_i.size))


def _decode(key: str, li: np.ndarray, sc: _Scan, unp: _Unparseable) -> tuple[np.ndarray, dict]:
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
    # A record is a function of its sentence body alone, and a log repeats bodies (a sounder's DPT at one depth,
    # one offset): each distinct body is decoded once, on its first line, unless a field needs pandas, which
    # reads a column of all lines at once (and may read one text two ways): then every line is decoded.
    body_len = sc.body_end[li] - sc.sent[li] - 1
    nw = -(-int(body_len.max()) // 8)
    code = first = None
    if nw <= 16:
        code, first = _distinct(_words(sc.u64, sc.sent[li] + 1, body_len, nw))
    if code is None or first.size == li.size:
        chk = _Checks(key, _Fields(sc, li, nf, str_fields), nf)
        cols = decoder(chk)
    else:
        chk = _Checks(key, _Fields(sc, li[first], nf[first], str_fields), nf[first])
        cols = decoder(chk)
        if chk.fd.used_pandas:
            chk = _Checks(key, _Fields(sc, li, nf, str_fields), nf)
            cols = decoder(chk)
        else:
            reason = chk.reason
            chk.bad = chk.bad[code]
            chk.reason = {i: reason[int(c)] for i, c in zip(np.flatnonzero(chk.bad).tolist(),
                                                              code[chk.bad].tolist())}
            cols = {c: v[code] for c, v in cols.items()}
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
    total = int(sc.starts.size)
    anomalies = _Anomalies()
    unp = _Unparseable()
    unp.add(np.flatnonzero(sc.no_start), "no '$' or '!' sentence start")
    unp.add(np.flatnonzero(sc.control), "control character inside the sentence")
    unp.add(np.flatnonzero(sc.bad_cs_field), "'*' not followed by two hex digits at the end of the line")
    unp.add(np.flatnonzero(sc.truncated), "truncated last line (no newline and no checksum)")

    # ---- address of every sentence line → type key (read once per distinct address)
    sent_idx = np.flatnonzero(sc.ok | sc.cs_fail)
    addr, heads = _addresses(sc, sent_idx)
    keys = [_address_key(h) for h in heads]
    type_names = list(dict.fromkeys(k[0] for k in keys if k is not None))
    type_of = np.array([type_names.index(k[0]) if k is not None else -1 for k in keys] + [-1], dtype=np.int16)
    talker_of = np.array([k[1] if k is not None else "" for k in keys] + [""], dtype="U2")
    tcode = type_of[addr]
    addr_of_line = np.full(total, len(heads), dtype=np.int64)
    addr_of_line[sent_idx] = addr
    bad_addr = tcode < 0
    unp.add(sent_idx[bad_addr], "bad sentence address (expected letters/digits such as GPGGA)")

    is_fail = sc.cs_fail[sent_idx] & ~bad_addr
    n_fail = np.bincount(tcode[is_fail], minlength=len(type_names))
    checksum_failures = {type_names[t]: int(n_fail[t]) for t in pd.unique(tcode[is_fail]).tolist()}
    fail_lines = sent_idx[is_fail] + 1

    # ---- logger timestamps before the accepted sentences
    good = ~is_fail & ~bad_addr
    logger = np.full(total, _NAT_I8, dtype=np.int64)
    pre = sent_idx[good & (sc.sent[sent_idx] > sc.starts[sent_idx])]
    if pre.size:
        pe, ps = sc.sent[pre], sc.starts[pre]
        sep = np.zeros(256, dtype=bool)
        sep[[9, 32, 44, 59]] = True  # tab, space, comma, semicolon
        j = np.flatnonzero((pe > ps) & sep[sc.arr[pe - 1]])
        while j.size:  # strip the separators before the '$'
            pe[j] -= 1
            j = j[(pe[j] > ps[j]) & sep[sc.arr[pe[j] - 1]]]
        lt, lbad, naive = _logger_times(sc.u64, ps, pe)
        logger[pre] = lt
        unp.add(pre[lbad], "text before the sentence is not a logger timestamp (ISO 8601 or epoch seconds)")
        drop = np.zeros(total, dtype=bool)
        drop[pre[lbad]] = True
        good &= ~drop[sent_idx]
        if naive:
            anomalies.add("logger time without zone", int(pre[~lbad][0]) + 1,
                          f"{naive} logger timestamps have no Z or offset: taken as UTC")

    # ---- group by type (in the order of their first line), decode the types we read
    counts: dict[str, int] = {}
    accepted = np.zeros(total, dtype=bool)
    talkers: dict[str, list[str]] = {}
    dec: dict[str, tuple[np.ndarray, dict]] = {}  # type → (0-based line indices, columns)
    good_code = np.where(good, tcode, -1)
    for t in pd.unique(tcode[good]).tolist():
        key = type_names[t]
        li = sent_idx[good_code == t]
        if key in _DECODERS:
            li, cols = _decode(key, li, sc, unp)
            if li.size:
                dec[key] = (li, cols)
        if li.size:
            accepted[li] = True
            counts[key] = int(li.size)
            seen = np.flatnonzero(np.bincount(addr_of_line[li], minlength=len(heads)))
            talkers[key] = sorted({str(talker_of[a]) for a in seen.tolist()})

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
        src[has] = 3
        if repair_clock is not None and ref_line.size:  # interpolated between two suspect timed sentences
            k = np.searchsorted(ref_line, li)
            before = suspect[ref_line[np.maximum(k - 1, 0)]]
            after = suspect[ref_line[np.minimum(k, ref_line.size - 1)]] | (k == ref_line.size)
            across = (k > 0) & before & after
            suspect[li[~has & across]] = True
        return _ns(t), _ns(logger[li]), _TIME_SOURCES[src]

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
        talker = talker_of[addr_of_line[li]]
        depths[k] = Depths(*untimed(li), c["depth_m"], c["offset_m"], np.full(li.size, k, dtype="U3"), talker, li + 1)
    li = dec["HDT"][0] if "HDT" in dec else e_i
    headings = Headings(*untimed(li), dec["HDT"][1]["heading_deg"] if "HDT" in dec else e_f, li + 1)
    li = dec["VTG"][0] if "VTG" in dec else e_i
    vtg = Vtg(*untimed(li), dec["VTG"][1]["sog_ms"] if "VTG" in dec else e_f,
              dec["VTG"][1]["cog_deg"] if "VTG" in dec else e_f, li + 1)

    unparseable, n_unp = unp.report(sc)
    # Evidence of NMEA: a sentence with a checksum, or without one but with a talker+type or proprietary
    # address and fields. Stray '$' bytes in binary data make neither, so such a file is refused.
    plausible = np.zeros(total, dtype=bool)
    head_len = sc.comma0[sent_idx] - sc.sent[sent_idx]
    plausible[sent_idx] = (head_len == 6) | ((head_len > 2) & (sc.arr[np.minimum(sc.sent[sent_idx] + 1, len(data) - 1)]
                                                               == ord("P")))
    plausible &= sc.n_fields >= 2
    if not ((accepted & (~sc.no_cs | plausible)) | (sc.cs_fail & plausible)).any():
        sample = next((data[a:b].decode("latin-1")[:60] for a, b in zip(sc.starts.tolist(), sc.ends.tolist())
                       if b > a), "")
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
