"""The notebooks run: their code cells execute on the products of `riverdepth demo` (no Jupyter needed), and
what they print is the survey's: the counts of summary.json, the shoal the simulator put in the channel."""

from __future__ import annotations

import json
import re

import matplotlib
import numpy as np
import pytest

from riverdepth.sim import River, SimConfig
from tests.paths import NOTEBOOKS as NOTEBOOK_DIR

NOTEBOOKS = sorted(NOTEBOOK_DIR.glob("*.ipynb"))


@pytest.fixture
def survey(demo_survey):
    """The notebooks are written for ../demo-survey: conftest.py's demo_survey, the output of `riverdepth demo`."""
    return demo_survey


def _true_shoal(design_depth_m, km, offset_m, cell_m=5.0):
    """Area (ha) and volume (m³) of the simulated river's bed above ``design_depth_m`` below CD in the channel box."""
    river = River(SimConfig())  # the demo's day
    s, n = np.meshgrid(np.arange(km[0] * 1000, km[1] * 1000, cell_m), np.arange(*offset_m, cell_m))
    depth = -river.bed_cd(s.ravel(), n.ravel())
    shoal = depth < design_depth_m
    return shoal.sum() * cell_m ** 2 / 1e4, ((design_depth_m - depth[shoal]) * cell_m ** 2).sum()


def check_dredging_first_look(out, scope, survey):
    """The counts it prints are summary.json's, and the shoal it finds above the design depth is the simulator's
    km-12.5 shoal: its area within 10 % of the true bed's, its volume 70–105 % (the gridded surface smooths the
    shoal's top; measured 94 % and 77 %)."""
    summary = json.loads((survey / "out" / "summary.json").read_text())
    m = re.search(r"^(\d+) soundings, (\d+) accepted; CRS (\S+)$", out, re.M)
    assert m, out
    assert (int(m[1]), int(m[2]), m[3]) == (summary["pings"]["soundings_layer"], summary["pings"]["usable"],
                                            summary["crs"])
    m = re.search(r"^([\d.]+) ha of the channel shallower than ([\d.]+) m below CD in km ([\d.]+)–([\d.]+); "
                  r"volume above design depth ≈ ([\d,]+) m³", out, re.M)
    assert m, out
    area_ha, volume_m3 = float(m[1]), float(m[5].replace(",", ""))
    assert float(m[2]) == scope["DESIGN_DEPTH_M"] and (float(m[3]), float(m[4])) == scope["CHANNEL_KM"]
    true_ha, true_m3 = _true_shoal(scope["DESIGN_DEPTH_M"], scope["CHANNEL_KM"], scope["CHANNEL_OFFSET_M"])
    assert true_ha > 10 and area_ha == pytest.approx(true_ha, rel=0.10)
    assert 0.70 * true_m3 <= volume_m3 <= 1.05 * true_m3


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
