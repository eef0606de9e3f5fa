"""The package's layering: each subpackage imports only from the layers below it (or from itself), every
import between subpackages stands at module top, and the subpackages form no cycle.

The order, bottom to top::

    _validate, paper < vehicle < machine < drive < rig < system < report < views

``system`` composes the domains (vehicle, machine and drive) into a corner, its control and its thermal
duty; ``report`` assembles rows, tables and JSON from the physics; ``views`` draws and interacts.
The imports are read from the source (``ast``), never executed.
"""

from __future__ import annotations

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2] / "suspension"
LAYERS = (("_validate", "_extras", "paper"), ("vehicle",), ("machine",), ("drive",), ("rig",), ("system",), ("report",),
          ("views",))
"""Bottom to top; the names in one tuple share a layer (and do not import each other)."""
RANK = {name: i for i, layer in enumerate(LAYERS) for name in layer}
FACADE = ("__init__", "__main__")
"""The package's own ``__init__`` (re-exports) and ``__main__`` (the command line) stand above every layer."""

KNOWN_FUNCTION_LEVEL: dict[str, str] = {}
"""Files whose function-level crossings are still to be moved to module top (strict xfail: the test fails
once a file is fixed, so that its entry is removed)."""
KNOWN_UPWARD: dict[str, str] = {}
"""Files whose upward imports are still to be removed (strict xfail, as above)."""


def _files() -> list[pathlib.Path]:
    return sorted(ROOT.rglob("*.py"))


def _key(path: pathlib.Path) -> str:
    return path.relative_to(ROOT).as_posix()


def _layer(path: pathlib.Path) -> str:
    """The layer a file belongs to: its subpackage, or its own name at the package top."""
    parts = path.relative_to(ROOT).parts
    return parts[0] if len(parts) > 1 else path.stem


def _package(path: pathlib.Path) -> list[str]:
    parts = ["suspension", *path.relative_to(ROOT).with_suffix("").parts]
    return parts[:-1]


def _targets(path: pathlib.Path, node: ast.Import | ast.ImportFrom) -> list[str]:
    """The layers of ``suspension`` an import statement reaches (empty for third-party imports)."""
    if isinstance(node, ast.Import):
        dotted = [a.name.split(".") for a in node.names]
    elif node.level:
        base = _package(path)[:len(_package(path)) - node.level + 1]
        module = base + (node.module.split(".") if node.module else [])
        dotted = [module + [a.name] for a in node.names] if len(module) == 1 else [module]
    else:
        module = node.module.split(".")
        dotted = [module + [a.name] for a in node.names] if len(module) == 1 else [module]
    return [d[1] for d in dotted if d[0] == "suspension" and len(d) > 1]


def _imports(path: pathlib.Path) -> list[tuple[int, str, bool]]:
    """``(line, layer reached, inside a function)`` for every import of the package in ``path``."""
    out: list[tuple[int, str, bool]] = []

    def visit(node: ast.AST, in_function: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.Import, ast.ImportFrom)):
                out.extend((child.lineno, t, in_function) for t in _targets(path, child))
            visit(child, in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)))

    visit(ast.parse(path.read_text(encoding="utf-8")), False)
    return out


def _crossings(path: pathlib.Path) -> list[tuple[int, str, bool]]:
    me = _layer(path)
    return [(line, t, f) for line, t, f in _imports(path) if t != me]


def _marked(known: dict[str, str]) -> list:
    return [pytest.param(p, id=_key(p), marks=[pytest.mark.xfail(strict=True, reason=known[_key(p)])]
                         if _key(p) in known else []) for p in _files()]


def test_every_layer_is_a_module_or_subpackage_of_the_package():
    found = {_layer(p) for p in _files()} - set(FACADE)
    assert found == set(RANK), f"layers without a rank: {found - set(RANK)}; ranked but absent: {set(RANK) - found}"


@pytest.mark.parametrize("path", _marked(KNOWN_FUNCTION_LEVEL))
def test_every_import_between_layers_stands_at_module_top(path):
    inside = [f"line {line}: {t}" for line, t, in_function in _crossings(path) if in_function]
    assert not inside, f"{_key(path)} imports other layers inside functions: {inside}"


@pytest.mark.parametrize("path", _marked(KNOWN_UPWARD))
def test_imports_go_only_downward(path):
    me = _layer(path)
    if me in FACADE:
        return
    upward = [f"line {line}: {t}" for line, t, _ in _crossings(path) if t in RANK and RANK[t] >= RANK[me]]
    assert not upward, f"{_key(path)} ({me}, layer {RANK[me]}) imports from the same or a higher layer: {upward}"


def _graph() -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {name: set() for name in RANK}
    for path in _files():
        me = _layer(path)
        if me not in FACADE:
            graph[me].update(t for _, t, _ in _crossings(path) if t in RANK)
    return graph


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` as a list of nodes (first repeated at the end), or ``None``."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def dfs(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in sorted(graph[n]):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state and (found := dfs(m)):
                return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state and (found := dfs(n)):
            return found
    return None


def test_the_layers_form_no_cycle():
    assert _cycle(_graph()) is None, f"import cycle between layers: {' -> '.join(_cycle(_graph()))}"


def test_the_cycle_finder_finds_a_planted_cycle():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set(), "c": {"a", "b"}}) is None


def test_the_import_reader_sees_function_level_and_relative_imports(tmp_path):
    pkg = tmp_path / "suspension" / "drive"
    pkg.mkdir(parents=True)
    f = pkg / "m.py"
    f.write_text("from .. import paper\nfrom ..vehicle.road import Sine\nimport numpy\n"
                 "def g():\n    from ..machine import fem\n    from . import losses\n", encoding="utf-8")
    global ROOT
    saved, ROOT = ROOT, tmp_path / "suspension"
    try:
        assert _imports(f) == [(1, "paper", False), (2, "vehicle", False), (5, "machine", True), (6, "drive", True)]
        assert _crossings(f) == [(1, "paper", False), (2, "vehicle", False), (5, "machine", True)]
    finally:
        ROOT = saved


def test_system_composes_vehicle_machine_and_drive():
    assert {"vehicle", "machine", "drive"} <= _graph()["system"]
