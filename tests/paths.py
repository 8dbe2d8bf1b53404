"""Where the tests find the repository's own files and the optional real data, from any test folder's depth.

Real data live beside the repository, in ``../shared/data`` (absent on CI: tests that need them skip).
"""

from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = REPO.parent / "shared" / "data"
TIDE_TABLES = REPO / "tide_tables"
NOTEBOOKS = REPO / "notebooks"
SCRIPTS = REPO / "scripts"
