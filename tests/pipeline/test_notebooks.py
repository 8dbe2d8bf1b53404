"""The notebooks run: their code cells execute on the products of `riverdepth demo` (no Jupyter needed), and
what they print is the survey's: the counts of summary.json, the shoal the simulator put in the channel."""

from __future__ import annotations

import json
import re

import matplotlib
import pandas as pd
import pytest

from tests.paths import NOTEBOOKS as NOTEBOOK_DIR

NOTEBOOKS = sorted(NOTEBOOK_DIR.glob("*.ipynb"))


@pytest.fixture
def survey(demo_survey):
    """The notebooks are written for ../demo-survey: conftest.py's demo_survey, the output of `riverdepth demo`."""
    return demo_survey


def check_dredging_first_look(out, scope, survey):
    """What it prints is the dredging products': the template's rows, the grid's required volume with its range
    and coverage as volumes.csv has them, within 3 % of the simulator's true volume above the required-depth
    template (measured +0.2 %); the least controlling depth is the shallowest shoal's (4.48 m at km 12.5)."""
    template = scope["template"]
    m = re.search(r"^template: (\d+) rows, km ([\d.]+)–([\d.]+), required depth ([\d.]+) m below CD$", out, re.M)
    assert m and int(m[1]) == len(template) == 10 and (float(m[2]), float(m[3])) == (10.0, 15.0), out
    m = re.search(r"^required \(grid\): ([\d,]+) m³, 95 % range ([\d,]+)–([\d,]+) m³, footprint ([\d.]+)% surveyed, "
                  r"([\d.]+)% interpolated, ([\d.]+)% not covered$", out, re.M)
    assert m, out
    volume, low, high = (float(v.replace(",", "")) for v in m.groups()[:3])
    summary = json.loads((survey / "out" / "summary.json").read_text())
    grid = summary["dredge"]["volumes"]["grid"]["required"]
    assert volume == pytest.approx(grid["volume_m3"], abs=0.5) and low < volume < high
    assert float(m[4]) + float(m[5]) >= 95.0
    truth = pd.read_csv(survey / "truth" / "dredge_volumes.csv", comment="#")
    assert volume == pytest.approx(truth.volume_above_required_m3.sum(), rel=0.03)
    m = re.search(r"^least controlling depth ([\d.]+) m below CD in km ([\d.]+)–([\d.]+);", out, re.M)
    assert m and float(m[2]) <= 12.5 <= float(m[3]), out
    assert float(m[1]) == pytest.approx(summary["dredge"]["shoals"]["shallowest"]["least_depth_cd_m"], abs=0.0101)  # both rounded to 2 decimals


#: what each notebook's printed output must say (a notebook without an entry only has to run and print)
CHECKS = {"dredging_first_look.ipynb": check_dredging_first_look}


def test_the_notebooks_are_found():
    """The notebooks folder is found from this test's folder (a wrong path would quietly run no notebook)."""
    assert set(CHECKS) <= {p.name for p in NOTEBOOKS}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_code_runs(path, survey, capsys):
    """Every code cell runs in order against the demo's products and prints its results (see CHECKS)."""
    matplotlib.use("Agg")
    nb = json.loads(path.read_text())
    code = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    assert 'SURVEY = Path("../demo-survey")' in code
    code = code.replace('SURVEY = Path("../demo-survey")', f"SURVEY = Path({str(survey)!r})")
    scope = {"__name__": "__notebook__"}
    exec(compile(code, str(path), "exec"), scope)
    out = capsys.readouterr().out
    assert out.strip(), "the notebook printed nothing"
    if path.name in CHECKS:
        CHECKS[path.name](out, scope, survey)
