"""The simulated survey days the tests share: their configurations and helpers (the fixtures are in conftest.py).

Every day is simulated (and, where needed, processed) once per test session into a temporary folder. Those
folders and results are read-only for the tests: a test that needs to change an input copies the folder first
(``shutil.copytree``) or writes a variant of ``survey.toml`` elsewhere with :func:`survey_toml_elsewhere`.
conftest.py checks at the end of the session that no test changed them.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import pandas as pd

from riverdepth.sim import SimConfig
from riverdepth.sim.config import MESSY

if TYPE_CHECKING:
    from riverdepth.pipeline import SurveyResult

#: ~1.3 h in the rough reach near the mouth (second echoes, waves): km 8 → 1 with a 5-min stop at km 4 and a
#: 2-min base outage at km 6.5, back up to km 8. Most tests that need a whole day use this one.
SHORT = SimConfig(start_km=8.0, turn_km=1.0, end_km=8.0, stop_km=4.0, stop_minutes=5.0,
                  idle_start_s=60.0, idle_end_s=60.0, outage_start_km=6.5, outage_minutes=2.0)
#: the short day with the messy knobs (spikes, float/single fixes, clock step, duplicated stamps, garbage bytes,
#: truncated last line); a 3-min single-point outage, so that it fits the short day
MESSY_SHORT = SHORT.replace(**{**MESSY, "outage_minutes": 3.0})
#: a smaller day (km 5 → 1 → 5) for the many broken-input cases, each of which copies and processes it
TINY = SimConfig(start_km=5.0, turn_km=1.0, end_km=5.0, stop_km=3.0, stop_minutes=2.0, idle_start_s=30.0,
                 idle_end_s=30.0, outage_start_km=4.5, outage_minutes=1.0)
#: the short reach a day and a half earlier (another tide phase, other noise): its CD model reduces SHORT
EARLIER = SHORT.replace(seed=7, start_utc="2026-03-12T16:10:00")

#: what the processed short day adds to the simulated one: a landmark on the centreline and two cross-sections
LANDMARK = ("Pier 3", 3000.0)            # name, chainage (m) on the true centreline
CROSS_SECTIONS_M = [3000.0, 5000.0]


@dataclass(frozen=True)
class Processed:
    """A day processed with products: its input ``folder``, the output folder ``out`` and the ``result``."""

    folder: Path
    out: Path
    result: SurveyResult


def digest(folder: Path) -> str:
    """sha256 over (relative path, bytes) of every file under ``folder``."""
    h = hashlib.sha256()
    for p in sorted(Path(folder).rglob("*")):
        if p.is_file():
            h.update(str(p.relative_to(folder)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()


def fingerprint(result: SurveyResult) -> str:
    """sha256 of a result's summary and its soundings and epochs tables (to see that no test changed them)."""
    h = hashlib.sha256(json.dumps(result.summary, sort_keys=True, default=str).encode())
    for frame in (result.soundings, result.epochs):
        h.update(pd.util.hash_pandas_object(frame, index=True).to_numpy().tobytes())
        h.update(",".join(map(str, frame.columns)).encode())
    return h.hexdigest()


_PATH_LINE = re.compile(r'^(\s*\w+\s*=\s*)"([^"]+)"', re.M)


def survey_toml_elsewhere(day: Path, dest: Path, *edits: tuple[str, str]) -> Path:
    """Write ``day``'s survey.toml, changed by the ``(old, new)`` text edits (each must match), to
    ``dest``/survey.toml with its relative paths made absolute: the inputs stay in ``day``, untouched."""
    text = (day / "survey.toml").read_text()
    for old, new in edits:
        assert old in text, old
        text = text.replace(old, new)

    def absolute(m):
        value = m.group(2)
        return f'{m.group(1)}"{day / value}"' if (day / value).exists() else m.group(0)

    text = _PATH_LINE.sub(absolute, text)
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "survey.toml").write_text(text)
    return dest / "survey.toml"
