"""The fast NMEA reader (issue 13) gives exactly what the reader before it gave (tests/io/_nmea_reference.py, the
module as of commit 5b15351): every record array with its dtype and bits, every count, list and dict in its order,
and the same error for a file that is not NMEA — on small logs made to hit each rule and on fuzzed ones."""

from __future__ import annotations

import dataclasses
import gzip

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from riverdepth.errors import RiverdepthError
from riverdepth.io.nmea import format_sentence as S
from riverdepth.io.nmea import read_nmea
from riverdepth.position.timebase import repair_clock
from tests.io import _nmea_reference as ref
from tests.paths import SHARED_DATA


def _same_array(a, b, what):
    a, b = np.asarray(a), np.asarray(b)
    assert a.dtype == b.dtype and a.shape == b.shape, (what, a.dtype, b.dtype, a.shape, b.shape)
    if a.dtype.kind in "fmM":  # bit for bit: NaN and NaT where they are, the sign of zero kept
        as_int = f"i{a.itemsize}"
        assert np.array_equal(a.view(as_int), b.view(as_int)), what
    else:
        assert np.array_equal(a, b), what


def _same_table(a, b, what):
    names = [f.name for f in dataclasses.fields(a)]
    assert names == [f.name for f in dataclasses.fields(b)], what
    for name in names:
        _same_array(getattr(a, name), getattr(b, name), f"{what}.{name}")


def _same_value(a, b, what):
    if isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), (what, list(a), list(b))
        for k in a:
            _same_value(a[k], b[k], f"{what}[{k!r}]")
    elif isinstance(a, (list, tuple)):
        assert type(a) is type(b) and len(a) == len(b), (what, a, b)
        for i, (x, y) in enumerate(zip(a, b)):
            _same_value(x, y, f"{what}[{i}]")
    elif isinstance(a, np.ndarray):
        _same_array(a, b, what)
    elif dataclasses.is_dataclass(a):
        _same_table(a, b, what)
    elif isinstance(a, float):
        assert type(b) is float and (a == b or (a != a and b != b)), (what, a, b)
    else:
        assert type(a) is type(b) and a == b, (what, a, b)


def assert_same_log(new, old):
    """Every field of two NmeaLogs (the new reader's and the reference's) equal, types and order included."""
    names = [f.name for f in dataclasses.fields(new)]
    assert names == [f.name for f in dataclasses.fields(old)]
    for name in names:
        _same_value(getattr(new, name), getattr(old, name), name)
    _same_table(new.all_depths, old.all_depths, "all_depths")
    assert new.reconcile() == old.reconcile()


def _both(path, **kw):
    """The new and the reference reader on one file: the same log, or the same error."""
    try:
        old = ref.read_nmea(path, **kw)
    except RiverdepthError as exc:
        with pytest.raises(type(exc)) as info:
            read_nmea(path, **kw)
        assert str(info.value) == str(exc)
        return None
    new = read_nmea(path, **kw)
    assert_same_log(new, old)
    return new


def _check(tmp_path, data: bytes, name="log.nmea"):
    p = tmp_path / name
    p.write_bytes(data)
    _both(p)
    _both(p, date="2026-03-13", repair_clock=repair_clock)


def _lines(lines, end="\n"):
    return (end.join(lines) + end).encode("latin-1")


def _gga(hms, lat="5251.0094", ns="N", lon="00518.8172", ew="E", q=4, alt="-4.1"):
    return S("GPGGA", [hms, lat, ns, lon, ew, q, 12, "0.6", alt, "M", "46.8", "M", "", ""])


def _rmc(hms, ddmmyy, talker="GP", mode="A"):
    return S(f"{talker}RMC", [hms, "A", "5251.0093", "N", "00518.8170", "E", "5.6", "230.5", ddmmyy, "1.4", "E", mode])


# ------------------------------------------------------------------ small logs, one rule each


CASES = {
    "bad checksums and no checksums": [
        _rmc("100000", "130326"), "$SDDPT,5.0,0.4,*00", S("SDDPT", ["5.1", "0.4"]), "$SDDPT,5.2,0.4",
        "$GPGGA,100001,5251.0,N,00518.8,E,4,12,0.6,1.0,M,46.8,M,,*FF", "$SDDBT,1.0,f,0.3,M,0.2,F*zz",
        "$SDDPT,5.3,0.4*7", S("SDDBT", ["17.2", "f", "5.25", "M", "2.9", "F"]).lower(), _gga("100002"),
    ],
    "truncated last line": [_rmc("100000", "130326"), S("SDDPT", ["5.0", "0.4"]), "$SDDPT,5.1,0."],
    "mixed talkers and types": [
        _rmc("100000", "130326"), _rmc("100001", "130326", "GN"), _gga("100001"), S("GNGGA", ["100002", "5251.0",
        "N", "00518.8", "E", 2, 8, "1.2", "3.0", "M", "46.8", "M", "", ""]), S("GPGNS", ["100003", "5251.0", "N",
        "00518.8", "E", "RN", 9, "0.9", "2.0", "46.8", "", ""]), S("GPGLL", ["5251.0", "N", "00518.8", "E", "100004",
        "A", "D"]), S("GPZDA", ["100005", "13", "03", "26", "00", "00"]), S("SDDPT", ["5.0", "0.4", ""]),
        S("SDDBT", ["16.4", "f", "5.0", "M", "2.7", "F"]), S("SSDBS", ["", "f", "6.5", "M", "", "F"]),
        S("HEHDT", ["231.5", "T"]), S("GPVTG", ["230.5", "T", "229.1", "M", "5.6", "N", "10.4", "K", "A"]),
        S("GPVTG", ["230.5", "229.1", "5.6", "10.4"]), S("SDHDG", ["12.0", "", "", "1.3", "E"]),
        S("PGRME", ["1.0", "M"]), "!" + S("AIVDM", ["1", "1", "", "A", "13u?etPv2;0n:dDPwUM1U1Cb069D", "0"])[1:],
        "!" + S("SDDPT", ["6.0", "0.4"])[1:], S("GPGSV", ["3", "1", "11"]), S("GPGGA", ["100006"]),
        S("TOOLONGADDRESSXYZW", ["1"]), S("gpgga", ["1"]), S("GP-GA", ["1"]), "$,1,2", "$*00",
    ],
    "comments, blanks, junk and controls": [
        "# a comment", "", "   ", "\t", "junk without a start", _rmc("100000", "130326"),
        "x\x01 " + S("SDDPT", ["5.0", "0.4"]), S("SDDPT", ["5.0\x07", "0.4"]),
        "  " + S("SDDPT", ["5.1", "0.4"]) + "  \r",
        S("SDDPT", ["5.2", "0.4"]) + "\r", "\xe9t\xe9 " + S("SDDPT", ["5.3", "0.4"]), S("SDDPT", ["5\xb2", "0.4"]),
    ],
    "logger stamps": [
        "2026-03-13T10:00:00.354Z " + _rmc("100000", "130326"),
        "2026-03-13T10:00:00.4Z\t" + S("SDDPT", ["5.0", "0.4"]),
        "2026-03-13 10:00:00.5+01:00," + S("SDDPT", ["5.1", "0.4"]),
        "2026-03-13T10:00:01-0130;" + S("SDDPT", ["5.2", "0.4"]),
        "2026-03-13T10:00:01.123456789Z " + S("SDDPT", ["5.3", "0.4"]),
        "2026-03-13T10:00:02 " + S("SDDPT", ["5.4", "0.4"]),
        "2026-03-13T10:00 " + S("SDDPT", ["5.5", "0.4"]),
        "2026-03-13T23:59:60Z " + S("SDDPT", ["5.6", "0.4"]),
        "1773396002.25 " + S("SDDPT", ["5.7", "0.4"]), "177339600 " + S("SDDPT", ["5.8", "0.4"]),
        "1773396003.1234567891 " + S("SDDPT", ["5.9", "0.4"]), "17733960034 " + S("SDDPT", ["6.0", "0.4"]),
        "2026-02-30T10:00:00Z " + S("SDDPT", ["6.1", "0.4"]), "2026-03-13T24:00:00Z " + S("SDDPT", ["6.2", "0.4"]),
        "2026-03-13T10:00:00+25:00 " + S("SDDPT", ["6.3", "0.4"]), "not a stamp " + S("SDDPT", ["6.4", "0.4"]),
        ", " + S("SDDPT", ["6.5", "0.4"]), "2026-03-13T10:00:00.Z " + S("SDDPT", ["6.6", "0.4"]),
        "2026-03-13T10:0Z " + S("SDDPT", ["6.7", "0.4"]), "2026-03-13T10:01Z " + S("SDDPT", ["6.8", "0.4"]),
        "2026-03-13T10:01:02z " + S("SDDPT", ["6.9", "0.4"]), "2026-03-13T10:01:02+0100 " + S("SDDPT", ["7.0", "0.4"]),
        "2026-03-13T10:00:03.000Z " + _gga("100003"),
    ],
    "numbers that are not plain decimals": [
        _rmc("100000", "130326"), S("SDDPT", ["1e1", "0.4"]), S("SDDPT", [" 5", "+0.4"]), S("SDDPT", ["-0", "-0.0"]),
        S("SDDPT", [".5", "5."]), S("SDDPT", ["nan", "inf"]), S("SDDPT", ["1234567890.1234567", "0.4"]),
        S("SDDPT", ["1_0", "0x1"]), S("SDDPT", ["5.0", "0.4"]), S("GPHDT", ["361", "T"]), S("GPHDT", ["-1e-2", "T"]),
        S("SDDBT", ["1.0.0", "f", "--1", "M", "1-", "F"]), _gga("100001", alt="+4.1"), _gga("1000", q="1.5"),
        _gga("100002.5", lat="9100.0"), _gga("100003", ns="X"), _gga("256199"), _gga("10000a"),
        S("GPRMC", ["100004", "X", "5251.0", "N", "00518.8", "E", "1", "2", "310426", "", "", "A"]),
        S("GPZDA", ["100005", "32", "13", "2026", "", ""]), S("GPZDA", ["100006", "1", "3", "26a", "", ""]),
    ],
    "dates and midnight": [
        _gga("235958"), _rmc("235959", "130326"), _gga("000000"), _gga("000001"), _gga("235959.9"),
        S("GPZDA", ["000002", "14", "03", "2026", "", ""]), _gga("000003"), _gga("000003"), _gga("000002"),
    ],
}


@pytest.mark.parametrize("case", list(CASES))
def test_same_log_as_before(tmp_path, case):
    """Each hand-made log reads exactly as before, without a clock repair and with one."""
    _check(tmp_path, _lines(CASES[case]))


@pytest.mark.parametrize("wrap", ["gzip", "utf-16", "cr", "crlf", "bom", "no final newline"])
def test_same_log_as_before_wrapped(tmp_path, wrap):
    lines = CASES["mixed talkers and types"] + CASES["logger stamps"]
    text = "\n".join(lines) + "\n"
    data = {"gzip": gzip.compress(text.encode("latin-1")), "utf-16": text.encode("utf-16"),
            "cr": text.replace("\n", "\r").encode("latin-1"), "crlf": text.replace("\n", "\r\n").encode("latin-1"),
            "bom": b"\xef\xbb\xbf" + text.encode("latin-1"), "no final newline": text[:-1].encode("latin-1")}[wrap]
    _check(tmp_path, data)


def test_clock_steps_same_as_before(tmp_path):
    """Sentence-time and logger clocks stepping back and forward: the repaired times, the suspect lines and the
    clock events are the reference's."""
    t0 = np.datetime64("2026-03-13T10:00:00.300", "ms")
    lines = []
    for k in range(40):
        stamp = f"{t0 + np.timedelta64(1000 * k - (3000 if 12 <= k < 30 else 0), 'ms')}Z"
        sec = k - (5 if k >= 20 else 0) + (7 if k >= 33 else 0)
        hms = f"10{sec // 60:02d}{sec % 60:02d}"
        lines += [f"{stamp} {_gga(hms)}", f"{stamp} {_rmc(hms, '130326')}"]
        lines += [f"{stamp} {S('SDDPT', [f'{5 + k / 10:.2f}', '0.4', ''])}",
                  f"{stamp} {S('SDDBT', ['', 'f', f'{5 + k / 10:.2f}', 'M', '', 'F'])}", S("SDDPT", ["4.0", "0.4"])]
    _check(tmp_path, _lines(lines))


def test_not_nmea_same_error(tmp_path):
    for i, data in enumerate([b"hello\nworld\n", bytes(range(256)) * 4, b"$\x00\x01\n", b"\n\n"]):
        _check(tmp_path, data, name=f"x{i}.bin")


# ------------------------------------------------------------------ fuzzed logs

_FIELD = st.text(alphabet="0123456789.,-+NSEWAVTMfFe x\"'\xe9", max_size=12)
_ADDR = st.sampled_from(["GPGGA", "GPGNS", "GPGLL", "GPRMC", "GPZDA", "SDDBT", "SDDPT", "SDDBS", "GPHDT", "GPVTG",
                         "SDHDG", "GNGGA", "IIDPT", "PGRME"])
_PREFIX = st.sampled_from(["", "2026-03-13T22:30:00Z ", "1773441000.5 ", "2026-03-13T22:30:00.1234567891Z ", "x ",
                           "2026-03-13T22:30:00.25+01:00\t", "2026-03-14 00:00:01.5,", "1773441001;"])


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(sents=st.lists(st.tuples(_PREFIX, _ADDR, st.lists(_FIELD, max_size=16), st.sampled_from(["ok", "bad", "none"])),
                      min_size=1, max_size=12))
def test_fuzz_same_as_before(tmp_path, sents):
    """Random fields of every decoded type, after random logger prefixes, with good, bad or no checksums."""
    lines = []
    for pre, addr, fields, cs in sents:
        s = S(addr, fields)
        lines.append(pre + (s if cs == "ok" else s[:-2] + "00" if cs == "bad" else s[:-3]))
    _check(tmp_path, _lines(lines))


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.binary(max_size=300))
def test_fuzz_bytes_same_as_before(tmp_path, data):
    _check(tmp_path, data)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(picks=st.lists(st.tuples(st.integers(0, 5), st.integers(-30, 2), st.integers(0, 2)), min_size=2, max_size=30))
def test_fuzz_clock_steps_same_as_before(tmp_path, picks):
    """Timed sentences whose clock steps anywhere, with pings between them and logger stamps that step too."""
    sec, stamp, lines = 36000, 0.0, []
    for kind, step, pings in picks:
        sec += step
        stamp += step if kind % 2 else 1
        hms = f"{sec // 3600:02d}{sec // 60 % 60:02d}{sec % 60:02d}"
        pre = f"{1773396000 + stamp:.3f} " if kind < 4 else ""
        lines.append(pre + (_gga(hms) if kind % 3 else _rmc(hms, "130326")))
        lines += [pre + S("SDDPT", ["5.0", "0.4", ""])] * pings
    _check(tmp_path, _lines(lines))


def test_distinct_values_exact_also_when_the_hash_collides(monkeypatch):
    """Distinct rows of words are found exactly, by the hash or, when two rows share a hash, word by word."""
    from riverdepth.io import nmea

    w = np.random.default_rng(1).integers(0, 4, (5000, 3)).astype(np.uint64)
    distinct = {tuple(r) for r in w.tolist()}
    for mix in (nmea._MIX, np.uint64(0)):  # a zero multiplier makes every row collide
        monkeypatch.setattr(nmea, "_MIX", mix)
        code, first = nmea._distinct(w.T.copy().T)
        assert np.array_equal(w[first][code], w) and len(first) == len(distinct)
        assert np.all(np.diff(code[first]) == 1)  # numbered in order of appearance


# ------------------------------------------------------------------ the real sample logs


@pytest.mark.parametrize("name", ["bundg_zeus_9.log", "sounder.log", "gofree-merrimac.log"])
def test_real_logs_same_as_before(name):
    p = SHARED_DATA / "nmea" / name
    if not p.exists():
        pytest.skip(f"{p} not available")
    _both(p)
    _both(p, repair_clock=repair_clock)
