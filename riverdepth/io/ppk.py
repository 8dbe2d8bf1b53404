"""RTKLIB ``.pos`` solution files (lat/lon/height output of rtkpost/rnx2rtkp)."""

from __future__ import annotations

import io as _io
import logging
import warnings
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputFormatError
from ..interrupts import sigint_held
from ..utc import seconds_since
from .rawbytes import read_log_bytes
from .gpstime import gps_to_utc

__all__ = ["write_pos", "read_pos", "PosSolution", "POS_QUALITY"]

log = logging.getLogger(__name__)

#: RTKLIB solution quality codes (column Q).
POS_QUALITY = {1: "fix", 2: "float", 3: "sbas", 4: "dgps", 5: "single", 6: "ppp"}

_GPS_EPOCH = np.datetime64("1980-01-06T00:00:00", "ns")


def write_pos(path, time_gpst, lat, lon, height, q, ns, sdn, sde, sdu,
              sdne=None, sdeu=None, sdun=None, age=None, ratio=None, *,
              time_format: str = "calendar", program: str = "RTKPOST ver.2.4.3 b34 (riverdepth simulate)",
              extra_header: Iterable[str] = ()) -> None:
    """Write an RTKLIB llh ``.pos`` file.

    ``time_gpst`` is ``datetime64`` in GPS time. ``time_format`` is ``"calendar"``
    (``2026/03/14 06:00:00.000``) or ``"week"`` (``2410 518400.000``), as rtkpost writes them.
    """
    n = len(time_gpst)
    zeros = np.zeros(n)
    sdne = zeros if sdne is None else sdne
    sdeu = zeros if sdeu is None else sdeu
    sdun = zeros if sdun is None else sdun
    age = zeros if age is None else age
    ratio = zeros if ratio is None else ratio
    t = np.asarray(time_gpst, dtype="datetime64[ns]")
    if time_format == "calendar":
        stamps = [s.replace("-", "/").replace("T", " ")[:23] for s in np.datetime_as_string(t, unit="ms")]
        tcol = "  GPST                 "
    elif time_format == "week":
        sec = seconds_since(t, _GPS_EPOCH)
        week = np.floor(sec / 604800).astype(int)
        tow = sec - week * 604800
        stamps = [f"{w:4d} {s:10.3f}" for w, s in zip(week, tow)]
        tcol = "  GPST            "
    else:
        raise ValueError(f"time_format must be 'calendar' or 'week', got {time_format!r}")
    header = [
        f"% program   : {program}",
        *(f"% {h}" for h in extra_header),
        f"% obs start : {stamps[0] if n else ''} GPST",
        f"% obs end   : {stamps[-1] if n else ''} GPST",
        "% pos mode  : kinematic",
        "% elev mask : 15.0 deg",
        "% ionos opt : broadcast",
        "% tropo opt : saastamoinen",
        "% ephemeris : broadcast",
        "%",
        "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)",
        f"%{tcol}latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  sdeu(m)  sdun(m) age(s)  ratio",
    ]
    rows = [
        f"{stamps[i]} {lat[i]:14.9f} {lon[i]:14.9f} {height[i]:10.4f} {int(q[i]):3d} {int(ns[i]):3d} "
        f"{sdn[i]:8.4f} {sde[i]:8.4f} {sdu[i]:8.4f} {sdne[i]:8.4f} {sdeu[i]:8.4f} {sdun[i]:8.4f} "
        f"{age[i]:6.2f} {ratio[i]:6.1f}"
        for i in range(n)
    ]
    with open(path, "w", encoding="ascii", newline="\n") as fh:
        fh.write("\n".join(header + rows) + "\n")


# --------------------------------------------------------------------------------------------- reader

_COLUMN_NAMES = {  # RTKLIB column header → PosSolution field
    "latitude(deg)": "lat", "longitude(deg)": "lon", "latitude(d'\")": "lat", "longitude(d'\")": "lon",
    "height(m)": "height", "q": "q", "ns": "ns", "sdn(m)": "sdn", "sde(m)": "sde", "sdu(m)": "sdu",
    "sdne(m)": "sdne", "sdeu(m)": "sdeu", "sdun(m)": "sdun", "sdue(m)": "sdun", "age(s)": "age", "ratio": "ratio",
}
_STANDARD = ["latitude(deg)", "longitude(deg)", "height(m)", "Q", "ns", "sdn(m)", "sde(m)", "sdu(m)", "sdne(m)",
             "sdeu(m)", "sdun(m)", "age(s)", "ratio"]
_FLOAT_FIELDS = ("lat", "lon", "height", "sdn", "sde", "sdu", "sdne", "sdeu", "sdun", "age", "ratio")
_TIME_SYSTEMS = ("GPST", "UTC", "JST")
_MAX_MALFORMED = 50
_WEEK_NS = 604_800 * 10**9
_JST_NS = 9 * 3600 * 10**9


@dataclass(eq=False)
class PosSolution:
    """An RTKLIB llh solution: one array entry per epoch, in file order.

    ``time`` UTC ``datetime64[ns]`` (converted from the file's ``time_system``: GPST with the leap-second
    table, JST − 9 h); ``lat``/``lon`` degrees; ``height`` metres (ellipsoidal unless ``height_ref`` says
    "geodetic"); ``q`` RTKLIB quality (1 fix … 6 ppp, see :data:`POS_QUALITY`); ``ns`` satellites;
    ``sdn``…``sdun`` metres (NaN when the file lacks the column); ``age`` s; ``ratio``; ``line`` 1-based.
    ``extra`` holds any further columns (e.g. velocities) by their header name. Malformed data lines are
    counted (``malformed_count``; the first 50 as (line, reason, first 60 characters)).
    """

    path: str
    time: np.ndarray
    lat: np.ndarray
    lon: np.ndarray
    height: np.ndarray
    q: np.ndarray
    ns: np.ndarray
    sdn: np.ndarray
    sde: np.ndarray
    sdu: np.ndarray
    sdne: np.ndarray
    sdeu: np.ndarray
    sdun: np.ndarray
    age: np.ndarray
    ratio: np.ndarray
    line: np.ndarray
    time_system: str
    time_format: str  # "calendar", "week", "mixed" or "" (no records)
    lat_format: str  # "deg" or "dms"
    height_ref: str  # "ellipsoidal", "geodetic" or "" (not stated)
    header: list[str]
    extra: dict[str, np.ndarray] = field(default_factory=dict)
    malformed: list[tuple[int, str, str]] = field(default_factory=list)
    malformed_count: int = 0
    header_lines: int = 0
    blank: int = 0
    total_lines: int = 0
    notes: list[str] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.line)

    @property
    def bad_line_count(self) -> int:
        """Same as ``malformed_count``: data lines that did not become an epoch."""
        return self.malformed_count

    def reconcile(self) -> bool:
        """True when records + malformed + header + blank lines add up to the file's lines."""
        return len(self) + self.malformed_count + self.header_lines + self.blank == self.total_lines

    def to_frame(self):
        """The per-epoch arrays as a :class:`pandas.DataFrame`."""
        cols = ["time", "lat", "lon", "height", "q", "ns", "sdn", "sde", "sdu", "sdne", "sdeu", "sdun", "age",
                "ratio", "line"]
        return pd.DataFrame({**{c: getattr(self, c) for c in cols}, **self.extra})


def _column_header(path, header: list[str]) -> tuple[str | None, list[str] | None, str]:
    """(time system, column names, separator) from the header line that names the columns."""
    for h in reversed(header):
        body = h[1:]
        low = body.lower()
        if "x-ecef" in low or "e-baseline" in low or "n-baseline" in low:
            kind = "ECEF x/y/z" if "x-ecef" in low else "e/n/u baseline"
            raise InputFormatError(f"{path}: RTKLIB {kind} solution; only lat/lon/height (llh) output is "
                                   f"supported: set the solution format to llh in rtkpost/rnx2rtkp (out-solformat=llh)")
        if "latitude(" in low:
            k = body.index("latitude(")
            close = body.index(")", k)
            sep = body[close + 1: close + 2] if body[close + 1: close + 2] not in ("", " ") else " "
            tokens = body.replace(sep, " ").split() if sep != " " else body.split()
            system = next((t for t in tokens if t in _TIME_SYSTEMS), None)
            names = tokens[tokens.index(system) + 1:] if system else [t for t in tokens if t not in _TIME_SYSTEMS]
            return system, names, sep
    return None, None, " "


def read_pos(path) -> PosSolution:
    """Read an RTKLIB ``.pos`` llh solution (calendar or week/TOW times, degrees or d m s).

    Malformed data lines are counted with their line numbers, not raised. Raises :class:`InputFileError`
    when the file cannot be read and :class:`InputFormatError` for xyz/enu output or a file with no
    RTKLIB records or header at all.
    """
    path = Path(path)
    data = read_log_bytes(path, "RTKLIB solution")
    text = data.decode("latin-1")  # one char per byte: byte offsets index the text
    arr = np.frombuffer(data, dtype=np.uint8)
    starts, ends = _line_bounds(arr)
    total = int(starts.size)
    is_blank = ends <= starts
    is_header = ~is_blank & (arr[np.clip(starts, 0, max(arr.size - 1, 0))] == ord("%")) if total else is_blank
    header = [text[a:b] for a, b in zip(starts[is_header].tolist(), ends[is_header].tolist())]
    system, names, sep = _column_header(path, header)
    notes: list[str] = []
    if names is None:
        names = list(_STANDARD)
        if header:
            notes.append("no column header line: assumed the standard llh columns")
    if system is None:
        system = "GPST"
        notes.append("no time system in the header: assumed GPST")
    dms = any("d'" in n for n in names)
    height_ref = next((r for r in ("ellipsoidal", "geodetic") for h in header if f"/{r}" in h), "")
    if height_ref == "geodetic":
        notes.append("heights are geodetic (above the geoid), not ellipsoidal")
    n_tok = 2 + (6 if dms else 2) + (len(names) - 2)

    if sep != " ":  # a one-byte separator becomes a space: offsets are unchanged
        data = data.replace(sep.encode("latin-1"), b" ")
        arr, text_d = np.frombuffer(data, dtype=np.uint8), data.decode("latin-1")
    else:
        text_d = text
    di = np.flatnonzero(~is_header & ~is_blank)
    # fields per line, vectorised: a field starts after a space, a tab or a newline (as pandas splits)
    space = _FIELD_SEP[arr]
    field_start = ~space
    field_start[1:] &= space[:-1]
    fpos = np.flatnonzero(field_start)
    counts = (np.searchsorted(fpos, ends) - np.searchsorted(fpos, starts))[di]
    ctrl = np.flatnonzero((arr < 32) & ~space)  # CR or other control bytes inside a line
    has_ctrl = (np.searchsorted(ctrl, ends) > np.searchsorted(ctrl, starts))[di]
    bad: list[tuple[np.ndarray, list[str]]] = []
    wrong = (counts != n_tok) | has_ctrl
    if wrong.any():
        bad.append((di[wrong], ["control character in the line" if c else f"{k} fields, expected {n_tok}"
                                for k, c in zip(counts[wrong], has_ctrl[wrong])]))
    keep = np.flatnonzero(~wrong)
    li = di[keep]

    cols: dict[str, np.ndarray] = {}
    extra: dict[str, np.ndarray] = {}
    t_ns = np.array([], dtype=np.int64)
    time_format = ""
    if li.size:
        pos_names = ["t0", "t1"] + (["latd", "latm", "lats", "lond", "lonm", "lons"] if dms else ["lat", "lon"])
        other = [_COLUMN_NAMES.get(n.lower(), n) for n in names[2:]]
        colnames = pos_names + other
        str_cols = {"t0": str, "t1": str, **({"latd": str, "lond": str} if dms else {})}
        rows = [text_d[a:b] for a, b in zip(starts[li].tolist(), ends[li].tolist())]
        with sigint_held():  # pandas' C parser turns a Ctrl-C inside its reads into a ParserError
            df = pd.read_csv(_io.StringIO("\n".join(rows)), sep=r"\s+", header=None,
                             names=colnames, dtype=str_cols, engine="c", quoting=3, keep_default_na=False,
                             na_values=[])
        row_bad = np.zeros(li.size, dtype=bool)
        reasons = np.full(li.size, "", dtype=object)

        def numeric(name):
            s = df[name]
            if s.dtype.kind in "fiu":
                return s.to_numpy(dtype=np.float64)
            v = pd.to_numeric(s, errors="coerce").to_numpy(dtype=np.float64)
            nb = np.isnan(v)
            for i in np.flatnonzero(nb & ~row_bad):
                reasons[i] = f"{name} = {str(s.iloc[i])[:20]!r} is not a number"
            row_bad[:] |= nb
            return v

        if dms:
            for key, d, m, s_ in (("lat", "latd", "latm", "lats"), ("lon", "lond", "lonm", "lons")):
                dstr = df[d].to_numpy(dtype=str)
                neg = np.strings.startswith(dstr, "-")
                deg = pd.to_numeric(pd.Series(dstr), errors="coerce").to_numpy(dtype=np.float64)
                nb = np.isnan(deg)
                for i in np.flatnonzero(nb & ~row_bad):
                    reasons[i] = f"{key} degrees = {dstr[i][:20]!r} is not a number"
                row_bad |= nb
                val = np.abs(deg) + numeric(m) / 60.0 + numeric(s_) / 3600.0
                cols[key] = np.where(neg, -val, val)
        else:
            cols["lat"], cols["lon"] = numeric("lat"), numeric("lon")
        for name in other:
            if name in _FLOAT_FIELDS or name in ("q", "ns"):
                cols[name] = numeric(name)
            else:
                extra[name] = numeric(name)

        t0, t1 = df["t0"].to_numpy(dtype=str), df["t1"].to_numpy(dtype=str)
        cal = np.strings.find(t0, "/") >= 0
        t_ns = np.full(li.size, np.iinfo(np.int64).min, dtype=np.int64)
        if cal.any():
            d, h = t0[cal], t1[cal]
            S = np.strings
            shape = ((S.str_len(d) == 10) & (S.slice(d, 4, 5) == "/") & (S.slice(d, 7, 8) == "/")
                     & (S.str_len(h) >= 8) & (S.str_len(h) <= 18) & (S.slice(h, 2, 3) == ":")
                     & (S.slice(h, 5, 6) == ":"))
            iso = np.where(shape, S.replace(d, "/", "-") + "T" + h, "NaT")
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # numpy only warns about a time zone in the text: refuse it
                try:
                    t_ns[cal] = iso.astype("datetime64[ns]").astype(np.int64)
                except (ValueError, Warning):
                    t_ns[cal] = [_one_time(s) for s in iso.tolist()]
        wk = ~cal
        if wk.any():
            week = pd.to_numeric(pd.Series(t0[wk]), errors="coerce").to_numpy(dtype=np.float64)
            tow = pd.to_numeric(pd.Series(t1[wk]), errors="coerce").to_numpy(dtype=np.float64)
            ok = (week >= 0) & (week <= 3000) & (week == np.floor(week)) & (tow >= 0) & (tow < 604800)
            ns = _GPS_EPOCH.astype(np.int64) + np.where(ok, week, 0).astype(np.int64) * _WEEK_NS + np.round(
                np.where(ok, tow, 0) * 1e9).astype(np.int64)
            t_ns[wk] = np.where(ok, ns, np.iinfo(np.int64).min)
        nat = t_ns == np.iinfo(np.int64).min
        for i in np.flatnonzero(nat & ~row_bad):
            reasons[i] = f"time {t0[i][:12]} {t1[i][:14]} is not yyyy/mm/dd hh:mm:ss nor GPS week and seconds"
        row_bad |= nat
        time_format = "mixed" if cal.any() and wk.any() else ("calendar" if cal.any() else "week")
        for name in ("q", "ns"):
            if name in cols:
                v = cols[name]
                nb = ~row_bad & ((v != np.floor(v)) | (v < 0))
                for i in np.flatnonzero(nb):
                    reasons[i] = f"{name} = {v[i]:g} is not a non-negative integer"
                row_bad |= nb
        if row_bad.any():
            bad.append((li[row_bad], list(reasons[row_bad])))
            good = ~row_bad
            li, t_ns = li[good], t_ns[good]
            cols = {k: v[good] for k, v in cols.items()}
            extra = {k: v[good] for k, v in extra.items()}

    t = t_ns.view("datetime64[ns]")
    if system == "GPST":
        t = gps_to_utc(t)
    elif system == "JST":
        t = t - np.timedelta64(_JST_NS, "ns")
    n = li.size
    nan = np.full(n, np.nan)
    get = lambda k: cols.get(k, nan.copy())  # noqa: E731

    if bad:
        all_i = np.concatenate([b[0] for b in bad])
        all_r = [r for b in bad for r in b[1]]
        order = np.argsort(all_i, kind="stable")[:_MAX_MALFORMED]
        malformed = [(int(all_i[k]) + 1, all_r[k], text[starts[all_i[k]]:ends[all_i[k]]][:60]) for k in order]
        n_bad = int(all_i.size)
    else:
        malformed, n_bad = [], 0
    if n == 0 and not header:
        raise InputFormatError(
            f"{path}: no RTKLIB solution header ('%' lines) and no llh record in {total} lines; expected "
            f"lines such as '2026/03/13 22:30:00.000   -0.512345678  117.123456789  12.3456   1  12 ...'")
    sol = PosSolution(
        path=str(path), time=t.astype("datetime64[ns]"), lat=get("lat"), lon=get("lon"), height=get("height"),
        q=np.where(np.isnan(get("q")), -1, get("q")).astype(np.int8),
        ns=np.where(np.isnan(get("ns")), -1, get("ns")).astype(np.int16),
        sdn=get("sdn"), sde=get("sde"), sdu=get("sdu"), sdne=get("sdne"), sdeu=get("sdeu"), sdun=get("sdun"),
        age=get("age"), ratio=get("ratio"), line=li.astype(np.int64) + 1, time_system=system,
        time_format=time_format, lat_format="dms" if dms else "deg", height_ref=height_ref, header=header,
        extra=extra, malformed=malformed, malformed_count=n_bad, header_lines=int(is_header.sum()),
        blank=int(is_blank.sum()), total_lines=total, notes=notes,
    )
    log.debug("%s: %d epochs, %d malformed lines, time system %s", path, n, n_bad, system)
    return sol


_SPACE = np.zeros(256, dtype=bool)
_SPACE[[9, 10, 11, 12, 13, 32]] = True  # stripped from line ends
_FIELD_SEP = np.zeros(256, dtype=bool)
_FIELD_SEP[[9, 10, 32]] = True


def _line_bounds(arr: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(start, end) byte offsets of each line with surrounding whitespace stripped, vectorised."""
    n = arr.size
    if n == 0:
        return np.array([], dtype=np.int64), np.array([], dtype=np.int64)
    nl = np.flatnonzero(arr == 10)
    starts = np.concatenate(([0], nl + 1)).astype(np.int64)
    ends = np.concatenate((nl, [n])).astype(np.int64)
    if starts[-1] == n:
        starts, ends = starts[:-1], ends[:-1]
    idx = np.flatnonzero((ends > starts) & _SPACE[arr[np.clip(ends - 1, 0, n - 1)]])
    while idx.size:
        ends[idx] -= 1
        idx = idx[(ends[idx] > starts[idx]) & _SPACE[arr[np.clip(ends[idx] - 1, 0, n - 1)]]]
    idx = np.flatnonzero((ends > starts) & _SPACE[arr[np.clip(starts, 0, n - 1)]])
    while idx.size:
        starts[idx] += 1
        idx = idx[(ends[idx] > starts[idx]) & _SPACE[arr[np.clip(starts[idx], 0, n - 1)]]]
    return starts, ends


def _one_time(s: str) -> int:
    try:
        return int(np.datetime64(s, "ns").astype(np.int64))
    except (ValueError, Warning):
        return int(np.iinfo(np.int64).min)
