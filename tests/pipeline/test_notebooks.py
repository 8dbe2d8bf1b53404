"""The notebooks run: their code cells execute on a short simulated day's products (no Jupyter needed)."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib
import pytest

from riverdepth.pipeline import process
from riverdepth.sim import SimConfig, simulate_day
from tests.paths import NOTEBOOKS as NOTEBOOK_DIR

NOTEBOOKS = sorted(NOTEBOOK_DIR.glob("*.ipynb"))
SHORT = SimConfig(start_km=14.0, turn_km=9.0, end_km=14.0, stop_km=12.0, stop_minutes=2.0, idle_start_s=30.0,
                  idle_end_s=30.0, outage_start_km=13.5, outage_minutes=1.0)


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    folder = tmp_path_factory.mktemp("nb") / "demo-survey"
    simulate_day(folder, SHORT)
    process(folder / "survey.toml", folder / "out")
    return folder


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_code_runs(path, survey, capsys):
    """Every code cell runs in order against the survey's products and prints its result."""
    matplotlib.use("Agg")
    nb = json.loads(path.read_text())
    code = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    assert 'SURVEY = Path("../demo-survey")' in code
    code = code.replace('SURVEY = Path("../demo-survey")', f"SURVEY = Path({str(survey)!r})")
    exec(compile(code, str(path), "exec"), {"__name__": "__notebook__"})
    out = capsys.readouterr().out
    assert "accepted" in out and "below CD" in out
