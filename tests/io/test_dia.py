"""Tests for riverdepth.io.dia: Rijkswaterstaat DIA extremes and series, real files and written ones."""

from __future__ import annotations


import numpy as np
import pytest

from riverdepth.errors import InputFormatError
from riverdepth.io.dia import is_dia, read_dia
from riverdepth.io.tides import read_extremes_file, read_gauge_file, read_series_file
from tests.paths import SHARED_DATA

DATA = SHARED_DATA / "tide"

EXT_HEAD = """[IDT;*DIF*;A;CENT;20190213]
[W3H]
MUX;GETETBRKD2;Getijextreem berekend
LOC;TESTST;Teststad;P;RD;3048000;38522000
TYP;TN
[MUX]
MXW;1;15
MXP;1;GETETCDE;Getijextreem code;J
MXE;1;T;DIMSLS
MXW;2;18
MXP;2;WATHTBRKD;Waterhoogte berekend;J
MXE;2;I;cm
MXH;2;NAP;T.o.v. Normaal Amsterdams Peil
[TYP]
TVL;1;1;hoogwater
TVL;1;2;laagwater
TVL;1;3;laagwater 1
TVL;1;4;topagger
TVL;1;5;laagwater 2
[RKS]
TYD;20190101;0000;20190102;2359
[TPS]
STA;20190101;0000;20190102;2359;O
[WRD]
"""

SERIES_HEAD = """[IDT;*DIF*;A;CENT;20190213]
[W3H]
WNS;18
PAR;WATHTBRKD;Waterhoogte berekend;J
EHD;I;cm
HDH;NAP;T.o.v. Normaal Amsterdams Peil
LOC;TESTST;Teststad;P;RD;3048000;38522000
TYP;TE
[RKS]
TYD;20190101;0000;20190101;0100;10;min
[TPS]
STA;20190101;0000;20190101;0100;O
[WRD]
"""


def test_real_extremes_file():
    """VLISSGN_ext.txt: 1411 alternating HW/LW of 2019, first LW 04:05 MET = 03:05 UTC at −1.33 m NAP."""
    if not (DATA / "VLISSGN_ext.txt").exists():
        pytest.skip(f"{DATA / 'VLISSGN_ext.txt'} not found")
    (b,) = read_dia(DATA / "VLISSGN_ext.txt")
    assert b.kind == "extremes" and b.station == "VLISSGN" and b.datum == "NAP" and b.unit == "cm"
    assert b.times.size == 1411 and b.missing == 0
    assert str(b.times[0]) == "2019-01-01T03:05:00.000000000" and b.values_m[0] == pytest.approx(-1.33)
    assert b.kinds[0] == "LW" and b.kinds[1] == "HW" and (b.kinds[1:] != b.kinds[:-1]).all()
    assert str(b.times[-1]) == "2019-12-31T22:35:00.000000000" and b.values_m[-1] == pytest.approx(-1.42)
    assert b.latitude_deg == pytest.approx(51.442, abs=2e-3) and b.longitude_deg == pytest.approx(3.596, abs=2e-3)
    g = read_extremes_file(DATA / "VLISSGN_ext.txt")
    assert g.name == "Vlissingen" and g.datum == "NAP" and g.times.size == 1411


def test_real_series_file():
    """VLISSGN_pre.txt: 52 560 ten-minute values from 2019-01-01 00:00 MET (= 2018-12-31 23:00 UTC), 1.02 m first."""
    if not (DATA / "VLISSGN_pre.txt").exists():
        pytest.skip(f"{DATA / 'VLISSGN_pre.txt'} not found")
    (b,) = read_dia(DATA / "VLISSGN_pre.txt")
    assert b.kind == "series" and b.step_s == 600.0 and b.times.size == 52_560 == 365 * 144
    assert str(b.times[0]) == "2018-12-31T23:00:00.000000000" and b.values_m[0] == pytest.approx(1.02)
    assert b.values_m[-1] == pytest.approx(-1.41) and np.isfinite(b.values_m).all()
    assert (np.diff(b.times) == np.timedelta64(10, "m")).all()
    s = read_series_file(DATA / "VLISSGN_pre.txt")
    assert s.levels_m.size == 52_560 and s.extra["missing"] == 0


def test_written_extremes_with_double_low_water_and_missing_height(tmp_path):
    """Codes 1–5 map to HW, LW, LW1, AG, LW2; times come back in UTC (MET − 1 h); values in metres."""
    p = tmp_path / "x_ext.txt"
    p.write_text(EXT_HEAD + "20190101;0405;1/0;173:\n20190101;1015;3/0;-133:\n20190101;1210;4/0;-101:\n"
                 "20190101;1400;5/0;-120/0:\n20190101;1830;1/0;180:\n", encoding="latin-1")
    assert is_dia(p)
    (b,) = read_dia(p)
    assert b.kinds.tolist() == ["HW", "LW1", "AG", "LW2", "HW"]
    np.testing.assert_allclose(b.values_m, [1.73, -1.33, -1.01, -1.20, 1.80])
    assert str(b.times[0]) == "2019-01-01T03:05:00.000000000"
    (b0,) = read_dia(p, utc_offset_h=0.0)
    assert str(b0.times[0]) == "2019-01-01T04:05:00.000000000"
    g = read_gauge_file(p)
    assert g.kinds.tolist()[1:4] == ["LW1", "AG", "LW2"] and g.name == "Teststad"
    p.write_text(EXT_HEAD + "20190101;0405;1/0;999999999:\n20190101;1015;2/0;-133:\n", encoding="latin-1")
    with pytest.raises(InputFormatError, match="missing height"):
        read_extremes_file(p)


def test_written_series_missing_values_and_two_blocks(tmp_path):
    """Missing values (999999999 or quality 99) become NaN and are counted; blocks of a file are joined."""
    p = tmp_path / "x_pre.txt"
    second = SERIES_HEAD.replace("20190101;0000;20190101;0100", "20190101;0110;20190101;0210")
    p.write_text(SERIES_HEAD + "10/0:20/0:999999999/99:\n40/0:50/0:60/0:70/99:\n"
                 + second + "80/0:90/0:100/0:110/0:120/0:130/0:140/0:\n", encoding="latin-1")
    blocks = read_dia(p)
    assert [b.missing for b in blocks] == [2, 0]
    s = read_series_file(p)
    assert s.times.size == 14 and s.extra["missing"] == 2
    assert np.isnan(s.levels_m[[2, 6]]).all()
    np.testing.assert_allclose(s.levels_m[[0, 7, 13]], [0.10, 0.80, 1.40])
    assert str(s.times[7]) == "2019-01-01T00:10:00.000000000"  # 01:10 MET


def test_bad_dia_files_name_file_and_line(tmp_path):
    """Wrong value counts, bad records, unknown codes and text before [IDT] give InputFormatError with file:line."""
    p = tmp_path / "bad.txt"
    p.write_text(SERIES_HEAD + "10/0:20/0:\n", encoding="latin-1")
    with pytest.raises(InputFormatError, match=r"bad.txt:1: series has 2 values.*needs 7"):
        read_dia(p)
    p.write_text(EXT_HEAD + "20190101;0405;1/0;173:\n20190101;1015;9/0;-133:\n", encoding="latin-1")
    with pytest.raises(InputFormatError, match=r"bad.txt:26: extreme code '9/0'"):
        read_dia(p)
    p.write_text(EXT_HEAD + "20190101;04x5;1/0;173:\n", encoding="latin-1")
    with pytest.raises(InputFormatError, match=r"bad.txt:25: date/time"):
        read_dia(p)
    p.write_text("hello\n" + SERIES_HEAD, encoding="latin-1")
    with pytest.raises(InputFormatError, match=r"bad.txt:1: 'hello' before the first \[IDT\]"):
        read_dia(p)
    assert not is_dia(p)
    p.write_text(SERIES_HEAD + "10/0:20/0:30/0:40/0:50/0:60/0:70/0:\n", encoding="latin-1")
    with pytest.raises(InputFormatError, match="not high/low waters|holds a time series"):
        read_extremes_file(p)
