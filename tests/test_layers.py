"""The layers hold: an ``ast`` walk of every import in the three packages.

Function bodies, ``TYPE_CHECKING`` blocks and ``try`` blocks count: an import is an edge
wherever it is written. The rules (docs/ARCHITECTURE.md):

- ``fpgroups`` imports neither ``topo`` nor ``planning``; ``topo`` does not import
  ``planning``.
- Inside fpgroups a module imports only its own layer or lower (the table below), and the
  module graph has no cycle. The only sanctioned back-edge is ``Presentation``'s
  delegating I/O methods (``to_gap``, ``from_gap``, ...), which import ``fpgroups.interop``
  when called.
- Inside a layer, ``rewriting`` does not import ``dehn`` (the Dehn check may use rewriting
  systems as a triviality oracle, not the reverse).
- No ``except ImportError`` wraps an import of our own modules.
"""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx
import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("fpgroups", "topo", "planning")

#: fpgroups' internal layers, lowest first: a module may import its own layer or lower.
#: Keys are module names relative to ``fpgroups`` (a key names a module or a package and
#: everything under it); the longest matching key wins.
LAYERS = {
    "errors": 0, "_progress": 0, "_runner": 0,
    "words": 1, "_parsing": 1, "presentation": 1, "proofs": 1, "symmetrized": 1,
    "homomorphism": 2, "interop": 2, "examples": 2, "braids": 2, "permgroups": 2,
    "tietze": 3, "solvers": 3,
    "invariants": 4, "rewriting": 4, "dehn": 4, "cosets": 4, "subgroups": 4,
    "recognition": 5,
    "front_door": 6, "non_isomorphism": 6, "finite_isomorphism": 6,
    "isomorphism_search": 6,
    "batch": 7, "cli": 7, "testing": 7, "__main__": 7, "": 7,  # "" = fpgroups/__init__
}

#: (importer, imported) pairs allowed against the layer order.
SANCTIONED = {("fpgroups.presentation", "fpgroups.interop"),
              ("fpgroups.presentation", "fpgroups.cosets")}


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    out = {}
    for pkg in PACKAGES:
        for path in sorted((ROOT / pkg).rglob("*.py")):
            out[_module_name(path)] = path
    return out


MODULES = _modules()


def _resolve(importer: str, path: Path, node: ast.ImportFrom) -> list[str]:
    """The modules an ``ImportFrom`` reads: the module itself, or submodules it names."""
    if node.level:
        base = importer.split(".")
        if path.name != "__init__.py":
            base = base[:-1]
        base = base[: len(base) - (node.level - 1)]
        target = ".".join(base + ([node.module] if node.module else []))
    else:
        target = node.module or ""
    out = []
    for alias in node.names:
        sub = f"{target}.{alias.name}"
        out.append(sub if sub in MODULES else target)
    return out


def _imports(name: str, path: Path) -> list[tuple[str, int, bool]]:
    """``(imported module, line, guarded by except ImportError)`` for every import."""
    tree = ast.parse(path.read_text(), str(path))
    guarded_lines: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Try) and any(
                isinstance(h.type, ast.Name) and h.type.id in ("ImportError",
                                                               "ModuleNotFoundError")
                or isinstance(h.type, ast.Tuple) and any(
                    isinstance(e, ast.Name) and e.id in ("ImportError", "ModuleNotFoundError")
                    for e in h.type.elts)
                for h in node.handlers):
            for stmt in node.body:
                for sub in ast.walk(stmt):
                    if isinstance(sub, (ast.Import, ast.ImportFrom)):
                        guarded_lines.add(sub.lineno)
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                out.append((alias.name, node.lineno, node.lineno in guarded_lines))
        elif isinstance(node, ast.ImportFrom):
            for target in _resolve(name, path, node):
                out.append((target, node.lineno, node.lineno in guarded_lines))
    return out


def _ours(target: str) -> bool:
    return target.split(".")[0] in PACKAGES


EDGES = [(name, target, line, guarded)
         for name, path in MODULES.items()
         for target, line, guarded in _imports(name, path) if _ours(target)]


def _layer(module: str) -> int:
    rel = module[len("fpgroups."):] if module.startswith("fpgroups.") else ""
    parts = rel.split(".") if rel else []
    for k in range(len(parts), -1, -1):
        key = ".".join(parts[:k])
        if key in LAYERS:
            return LAYERS[key]
    raise KeyError(module)


def _where(name: str, line: int) -> str:
    return f"{MODULES[name].relative_to(ROOT)}:{line}"


def test_every_fpgroups_module_has_a_layer():
    missing = [m for m in MODULES if m.startswith("fpgroups") and m != "fpgroups"
               and not any(m[len("fpgroups."):].split(".")[0] == k for k in LAYERS)]
    assert not missing, f"give these modules a layer in LAYERS (and ARCHITECTURE.md): {missing}"


@pytest.mark.parametrize("low, high", [("fpgroups", "topo"), ("fpgroups", "planning"),
                                       ("topo", "planning")])
def test_packages_import_only_downwards(low, high):
    bad = [f"{_where(a, line)} imports {b}" for a, b, line, _ in EDGES
           if a.split(".")[0] == low and b.split(".")[0] == high]
    assert not bad, "\n".join(bad)


def test_fpgroups_imports_only_its_own_layer_or_lower():
    bad = []
    for a, b, line, _ in EDGES:
        if not (a.startswith("fpgroups") and b.startswith("fpgroups")) or b == "fpgroups":
            continue
        if (a, b.rsplit(".", 1)[0]) in SANCTIONED or (a, b) in SANCTIONED:
            continue
        if _layer(b) > _layer(a):
            bad.append(f"{_where(a, line)}: {a} (layer {_layer(a)}) imports {b} "
                       f"(layer {_layer(b)})")
    assert not bad, "\n".join(bad)


def test_rewriting_does_not_import_dehn():
    bad = [f"{_where(a, line)} imports {b}" for a, b, line, _ in EDGES
           if a.startswith("fpgroups.rewriting") and b.startswith("fpgroups.dehn")]
    assert not bad, "\n".join(bad)


def test_only_the_package_init_imports_the_package_itself():
    """``from fpgroups import x`` inside fpgroups would read the package half built."""
    bad = [f"{_where(a, line)} imports {b}" for a, b, line, _ in EDGES
           if b in PACKAGES and a != b and a.split(".")[0] == b]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("package", PACKAGES)
def test_no_import_cycle(package):
    graph = nx.DiGraph()
    for a, b, _, _ in EDGES:
        if a.split(".")[0] == package and b.split(".")[0] == package and a != b:
            if (a, b.rsplit(".", 1)[0]) in SANCTIONED or (a, b) in SANCTIONED:
                continue
            # a package's __init__ re-exporting its own submodules is not a cycle edge
            # unless a submodule imports the package back (checked through the graph)
            graph.add_edge(a, b)
    cycles = [sorted(c) for c in nx.strongly_connected_components(graph) if len(c) > 1]
    assert not cycles, f"import cycles in {package}: {cycles}"


def test_no_except_import_error_around_our_own_modules():
    bad = [f"{_where(a, line)} guards the import of {b}" for a, b, line, guarded in EDGES
           if guarded]
    assert not bad, "\n".join(bad)


def test_the_walk_sees_function_level_imports():
    """The walk must not be blind: the sanctioned back-edge is function-level."""
    assert any(a == "fpgroups.presentation" and b.startswith("fpgroups.interop")
               for a, b, _, _ in EDGES)


def _top_level_imports(tree: ast.Module) -> set[int]:
    """Ids of imports at module level, in ``if TYPE_CHECKING:`` blocks included."""
    top: set[int] = set()
    for node in tree.body:
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            top.add(id(node))
        elif isinstance(node, ast.If):
            top.update(id(n) for n in node.body if isinstance(n, (ast.Import, ast.ImportFrom)))
    return top


#: function-level imports of our own modules that are allowed: Presentation's I/O methods
LAZY_OK = {("fpgroups.presentation", "fpgroups.interop"),
           ("fpgroups.presentation", "fpgroups.cosets")}


@pytest.mark.parametrize("package", PACKAGES)
def test_own_imports_sit_at_the_top(package):
    bad = []
    for name, path in MODULES.items():
        if name.split(".")[0] != package:
            continue
        tree = ast.parse(path.read_text())
        top = _top_level_imports(tree)
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)) and id(node) not in top:
                targets = ([a.name for a in node.names] if isinstance(node, ast.Import)
                           else _resolve(name, path, node))
                for target in targets:
                    if _ours(target) and not any(name == a and target.startswith(b)
                                                 for a, b in LAZY_OK):
                        bad.append(f"{_where(name, node.lineno)} imports {target} inside a "
                                   "function")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("package", PACKAGES)
def test_no_assert_in_library_code(package):
    """``python -O`` drops asserts: library code raises typed errors instead."""
    bad = [f"{_where(name, node.lineno)}" for name, path in MODULES.items()
           if name.split(".")[0] == package
           for node in ast.walk(ast.parse(path.read_text())) if isinstance(node, ast.Assert)]
    assert not bad, "assert in library code: " + ", ".join(bad)
