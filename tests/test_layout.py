"""The tests mirror the package: one folder per stage, each an importable package so that test modules of the
same name in different folders (test_cli.py in pipeline/, centreline/ and tide/) do not collide."""

from __future__ import annotations

from tests.paths import REPO

TESTS = REPO / "tests"


def test_every_test_folder_is_a_package():
    """Every folder holding test modules has an __init__.py (without it pytest's default import mode would
    import two test_cli.py as the same module)."""
    folders = {p.parent for p in TESTS.rglob("test_*.py")}
    assert {f.relative_to(TESTS).as_posix() for f in folders} >= {".", "io", "position", "centreline", "soundings",
                                                                  "tide", "products", "sim", "pipeline"}
    assert [f for f in folders if not (f / "__init__.py").is_file()] == []


def test_every_stage_has_its_test_folder():
    """Each stage subpackage of riverdepth has tests/<stage>/ with test modules in it."""
    stages = sorted(p.parent.name for p in (REPO / "riverdepth").glob("*/__init__.py"))
    assert stages, "riverdepth's subpackages not found"
    assert [s for s in stages if not list((TESTS / s).glob("test_*.py"))] == []
