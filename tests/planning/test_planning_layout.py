"""planning's modules, read as source: imports of our own code at the top, no asserts.

``tests/test_layers.py`` checks the layers across packages; this checks two habits of
the issue's part 4 inside planning: a function-level import of fpgroups or planning hides
a dependency (and once hid an import cycle), and an ``assert`` on user input vanishes
under ``python -O``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import planning

SOURCES = sorted(Path(planning.__file__).parent.glob("*.py"))
# topo is left out for now: planning's function-level topo imports (scenarios, braid_check)
# are being rewritten on the topo branch (topo.knots.complement, topo.coordination); add
# "topo" here once both branches are merged
OURS = ("fpgroups", "planning")


def _nested_imports(tree: ast.Module):
    top = set(map(id, tree.body))
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)) and id(node) not in top:
            yield node


def _names(node) -> list[str]:
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if node.level:                                   # from . import x, from .x import y
        return ["planning"]
    return [node.module or ""]


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_own_imports_sit_at_the_top(path):
    tree = ast.parse(path.read_text())
    nested = [(n.lineno, name) for n in _nested_imports(tree) for name in _names(n)
              if name.split(".")[0] in OURS]
    # `if TYPE_CHECKING:` blocks are top-level statements, so they are allowed
    assert nested == [], f"{path.name}: function-level imports of our modules {nested}"


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.name)
def test_no_assert_in_library_code(path):
    tree = ast.parse(path.read_text())
    asserts = [n.lineno for n in ast.walk(tree) if isinstance(n, ast.Assert)]
    assert asserts == [], f"{path.name}: assert on lines {asserts}"


def test_no_except_import_error_around_our_code():
    for path in SOURCES:
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Try) and any(
                    isinstance(h.type, ast.Name) and h.type.id in ("ImportError",
                                                                 "ModuleNotFoundError")
                    for h in node.handlers):
                inner = [name for n in ast.walk(ast.Module(body=node.body, type_ignores=[]))
                         if isinstance(n, (ast.Import, ast.ImportFrom)) for name in _names(n)]
                assert not any(name.split(".")[0] in OURS + ("topo",) for name in inner), \
                    f"{path.name}:{node.lineno} guards an import of our own code"
