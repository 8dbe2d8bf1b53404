"""The package's layout rules, checked on its source: no import cycle, imports only downwards between stages,
function-level imports only for heavy optional dependencies and in the CLI's commands, one schema behind the
README's key table."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import riverdepth
from riverdepth.config import SECTIONS, markdown_table

PKG = Path(riverdepth.__file__).parent
README = PKG.parent / "README.md"
#: stage subpackages and top-level modules, lowest first: a module may import from its own rank or below
RANKS = [
    {"errors", "utc", "config", "flags", "geodesy", "labels", "interrupts"},
    {"io"},
    {"position"},
    {"centreline"},
    {"soundings"},
    {"tide"},
    {"surface"},
    {"dredge"},
    {"products", "summary"},
    {"sim"},
    {"pipeline"},
    {"cli", "__init__"},
]
RANK = {name: i for i, names in enumerate(RANKS) for name in names}
#: imported inside functions where only some work needs them: matplotlib, utide, scipy (scipy.signal: ~1.5 s)
LAZY_OK = {"matplotlib", "utide", "scipy"}
#: modules whose functions import what they run: the CLI's commands load their stages when run (a quick --help)
LAZY_MODULES = {"riverdepth.cli"}


def _modules():
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG.parent).with_suffix("")
        parts = list(rel.parts)
        is_pkg = parts[-1] == "__init__"
        name = ".".join(parts[:-1] if is_pkg else parts)
        yield name, is_pkg, ast.parse(path.read_text(encoding="utf-8"))


def _target(node: ast.ImportFrom, name: str, is_pkg: bool) -> str:
    if node.level == 0:
        return node.module or ""
    base = name.split(".") if is_pkg else name.split(".")[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _internal_imports():
    """(module, imported riverdepth module, line, at module level?) for every import inside the package."""
    known = {name for name, _, _ in _modules()}
    for name, is_pkg, tree in _modules():
        top = set(map(id, tree.body))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                target = _target(node, name, is_pkg)
                targets = [f"{target}.{a.name}" if f"{target}.{a.name}" in known else target for a in node.names]
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            else:
                continue
            for t in targets:
                yield name, t, node.lineno, id(node) in top


def _stage(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def test_no_import_cycle():
    """The module-level imports between riverdepth's modules form no cycle."""
    graph: dict[str, set[str]] = {}
    for src, dst, _, top in _internal_imports():
        if top and dst.startswith("riverdepth") and dst != src:
            graph.setdefault(src, set()).add(dst)
    state: dict[str, int] = {}

    def visit(node, path):
        state[node] = 1
        for nxt in graph.get(node, ()):
            if state.get(nxt) == 1 and not node.startswith(nxt + "."):  # a package importing its own module is fine
                pytest.fail(f"import cycle: {' → '.join(path + [nxt])}")
            if nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])


def test_stages_import_only_downwards():
    """A stage imports from its own rank or below (io at the bottom, the CLI at the top)."""
    upward = []
    for src, dst, line, _ in _internal_imports():
        if not dst.startswith("riverdepth.") or src == "riverdepth":
            continue
        a, b = _stage(src), _stage(dst)
        assert a in RANK and b in RANK, f"{src} or {dst}: a new stage must be given a rank in RANKS"
        if RANK[b] > RANK[a]:
            upward.append(f"{src}:{line} imports {dst}")
    assert not upward, "upward imports:\n" + "\n".join(upward)


def test_function_level_imports_only_for_optional_heavy_dependencies():
    """Imports inside functions are only matplotlib, utide and scipy (each says why where it stands), and the
    CLI's commands."""
    lazy = [f"{src}:{line} imports {dst}" for src, dst, line, top in _internal_imports()
            if not top and dst.split(".")[0] not in LAZY_OK and src not in LAZY_MODULES]
    assert not lazy, "function-level imports:\n" + "\n".join(lazy)


def test_cli_starts_without_the_stages():
    """`riverdepth --help` loads neither pandas nor scipy, GDAL or matplotlib (the package's names load on use)."""
    code = ("import sys, riverdepth.cli as c; c.build_parser(); "
            "print(sorted(m for m in ('pandas', 'scipy', 'pyogrio', 'rasterio', 'geopandas', 'matplotlib', 'shapely') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_public_api_names_exist_and_are_listed():
    """``riverdepth.__all__`` names real objects (imported on first use, PEP 562)."""
    missing = [n for n in riverdepth.__all__ if not hasattr(riverdepth, n)]
    assert not missing
    assert {"process", "SurveyResult", "Centreline", "load_config", "Flag", "simulate_day"} <= set(riverdepth.__all__)


def test_readme_key_table_is_the_schema():
    """The README's survey.toml table is exactly the one generated from the schema (every key, its default)."""
    text = README.read_text(encoding="utf-8")
    table = markdown_table()
    assert table in text, "README's key table differs from riverdepth.config.markdown_table(); regenerate it with " \
                          "python -c 'import riverdepth.config as c; print(c.markdown_table())'"
    keys = sum(len(cls.__dataclass_fields__) for cls in SECTIONS.values())
    assert table.count("\n| `") == keys
