"""The package layers: physics below ship_env below agents below the shipsim application.

Checked on the source (every import statement, at any depth: a lazy import inside a function
breaks the layering as much as one at the top), so it holds whatever the tests happen to import.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# package -> the project packages it must not import
FORBIDDEN = {
    "physics": {"ship_env", "agents", "shipsim"},
    "ship_env": {"agents", "shipsim"},
    "agents": {"shipsim"},
}


def _imported_roots(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    roots = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            roots.add(node.module.split(".")[0])
    return roots


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_no_import_upwards(package):
    bad = []
    for path in sorted((ROOT / package).rglob("*.py")):
        hits = _imported_roots(path) & FORBIDDEN[package]
        if hits:
            bad.append(f"{path.relative_to(ROOT)} imports {', '.join(sorted(hits))}")
    assert not bad, "\n".join(bad)


def test_the_check_sees_lazy_imports(tmp_path):
    p = tmp_path / "m.py"
    p.write_text("def f():\n    from agents.evaluate import x\n    import ship_env.env\n")
    assert _imported_roots(p) == {"agents", "ship_env"}


def test_cli_lists_every_command_module():
    from shipsim import cli

    modules = {p.stem for p in (ROOT / "shipsim" / "commands").glob("*.py")
               if not p.stem.startswith("_")}
    assert {m.__name__.rsplit(".", 1)[1] for m in cli.COMMANDS} == modules
