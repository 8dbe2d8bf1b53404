"""Tests of riverdepth.dredge.template: the template surface and the one-line messages for bad rows."""

from __future__ import annotations

import numpy as np
import pytest

from riverdepth.dredge import TEMPLATE_COLUMNS, Template, read_template
from riverdepth.errors import InputFileError, InputFormatError
from tests.lines import line_of_heading

HEADER = ",".join(TEMPLATE_COLUMNS)
GOOD = "0,500,10,40,5,3,0.5,0.5"


def write(tmp_path, *rows, name="template.csv"):
    path = tmp_path / name
    path.write_text("# design channel, phase 1\n" + HEADER + "\n" + "\n".join(rows) + "\n", encoding="utf-8")
    return path


def test_reads_rows_with_comments_and_reports_gaps(tmp_path):
    path = write(tmp_path, GOOD, "# a comment between rows", "", "600,900,0,30,4,2,0,0.25")
    t = read_template(path)
    assert len(t) == 2 and t.source == str(path)
    assert t.rows.loc[1, "side_slope"] == 2.0
    assert t.gaps() == [(500.0, 600.0)]
    assert list(t.row_at([0.0, 499.9, 500.0, 650.0, 900.0, 901.0])) == [0, 0, -1, 1, 1, -1]


def test_surface_formula_and_footprint():
    """d_k = D_k − max(0, |n − a| − b)/m; NaN beyond b + D_max·m = 20 + 6·3 = 38 m from the axis."""
    t = Template.from_rows([dict(zip(TEMPLATE_COLUMNS, map(float, GOOD.split(","))))])
    n = np.array([10.0, 30.0, -10.0, 35.0, 48.0, 48.1, -28.0, -28.1])
    d = t.depths(np.full(n.size, 100.0), n)
    assert np.allclose(d["required"][:7], [5.0, 5.0, 5.0, 5 - 5 / 3, 5 - 18 / 3, np.nan, 5 - 18 / 3][:7],
                       equal_nan=True)
    assert np.isnan(d["required"][5]) and np.isnan(d["required"][7])
    assert d["advance_maintenance"][1] == pytest.approx(5.5) and d["allowable_overdepth"][4] == pytest.approx(0.0)
    assert t.top_half_m()[0] == 35.0 and t.footprint_half_m()[0] == 38.0
    assert np.isnan(t.depths([600.0], [10.0])["required"][0])  # outside every row


@pytest.mark.parametrize("rows, message", [
    (("0,500,10,-40,5,3,0.5,0.5",), "row 1 (line 3): bottom_width_m = -40; expected a width > 0 m"),
    (("0,500,10,0,5,3,0.5,0.5",), "row 1 (line 3): bottom_width_m = 0; expected a width > 0 m"),
    (("0,500,10,40,5,0,0.5,0.5",), "row 1 (line 3): side_slope = 0; expected a slope > 0 (horizontal per 1 vertical)"),
    (("0,500,10,40,-2,3,0.5,0.5",), "row 1 (line 3): required_depth_m = -2; expected a depth > 0 m below CD"),
    (("0,500,10,40,5,3,-0.5,0.5",), "row 1 (line 3): advance_maintenance_m = -0.5; expected a band ≥ 0 m"),
    (("0,500,10,40,5,3,0.5,-1",), "row 1 (line 3): allowable_overdepth_m = -1; expected a band ≥ 0 m"),
    (("0,500,10,40,nan,3,0.5,0.5",), "row 1 (line 3): required_depth_m = 'nan'; expected a finite number"),
    (("0,500,10,,5,3,0.5,0.5",), "row 1 (line 3): bottom_width_m = ''; expected a number"),
    (("500,400,10,40,5,3,0.5,0.5",), "row 1 (line 3): to_chainage_m = 400 ≤ from_chainage_m = 500; expected "
                                     "to_chainage_m > from_chainage_m"),
    ((GOOD, "400,900,10,40,5,3,0.5,0.5"), "row 2 (line 4): from_chainage_m = 400 overlaps the row before (to 500); "
                                          "expected from_chainage_m ≥ the previous to_chainage_m (gaps are allowed)"),
    (("600,900,10,40,5,3,0.5,0.5", GOOD), "row 2 (line 4): from_chainage_m = 0 < 600 of the row before; expected "
                                          "rows sorted by chainage"),
    (("0,500,10,40,5,3",), "line 3: 6 fields; expected 8 as in the header"),
])
def test_bad_rows_give_one_line_messages(tmp_path, rows, message):
    path = write(tmp_path, *rows)
    with pytest.raises(InputFormatError) as exc:
        read_template(path)
    assert str(exc.value) == f"{path}: {message}"


def test_bad_columns_and_missing_file(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text(HEADER.replace("side_slope", "slope") + "\n" + GOOD + "\n", encoding="utf-8")
    with pytest.raises(InputFormatError) as exc:
        read_template(path)
    assert str(exc.value) == (f"{path}: columns missing side_slope; unknown slope; expected exactly "
                              f"{', '.join(TEMPLATE_COLUMNS)}")
    with pytest.raises(InputFileError, match="cannot read the template"):
        read_template(tmp_path / "nope.csv")
    empty = tmp_path / "e.csv"
    empty.write_text(HEADER + "\n", encoding="utf-8")
    with pytest.raises(InputFormatError, match="no template rows"):
        read_template(empty)


def test_check_on_refuses_rows_beyond_the_line(tmp_path):
    line = line_of_heading(lambda s: 0 * s + 45.0, 1000.0, 50.0, 500000.0, 9900000.0)
    ok = read_template(write(tmp_path, GOOD, "500,1000,0,30,4,2,0,0"))
    assert ok.check_on(line) is ok
    bad = read_template(write(tmp_path, GOOD, "500,1200,0,30,4,2,0,0", name="bad.csv"))
    with pytest.raises(InputFormatError) as exc:
        bad.check_on(line)
    assert str(exc.value) == (f"{tmp_path / 'bad.csv'}: row 2: chainage 500–1200 m is outside the centreline "
                              "'centreline' (0–1000.0 m); expected rows within the line")
