"""What the package imports is what pyproject.toml declares, and a missing extra is named.

Read from the source (AST), so that a module added or moved anywhere in the package is covered: every
third-party import is declared (core or an extra), and the physics subpackages import only the core at
module top (an extra is imported inside the function that needs it, or through ``_extras.require``).
"""

from __future__ import annotations

import ast
import functools
import importlib.metadata
import re
import sys
import tomllib
from pathlib import Path

import pytest

from suspension._extras import ensure, require

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "suspension"
PHYSICS = ("vehicle", "machine", "drive", "rig", "system")
MISSING = "suspension_test_module_that_is_not_installed"


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _requirement_name(req: str) -> str:
    return _canonical(re.match(r"[A-Za-z0-9][A-Za-z0-9._-]*", req).group(0))


def _declared() -> tuple[set[str], set[str]]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    core = {_requirement_name(r) for r in project["dependencies"]}
    extras = {_requirement_name(r) for reqs in project["optional-dependencies"].values() for r in reqs}
    return core, extras - {"suspension"}


def _imports(path: Path) -> list[tuple[str, bool]]:
    """Top-level names of the absolute imports in ``path``, each with whether it stands at module top."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    top = {id(node) for node in tree.body}
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(a.name.partition(".")[0], id(node) in top) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.append((node.module.partition(".")[0], id(node) in top))
    return found


def _third_party(name: str) -> bool:
    return name not in sys.stdlib_module_names and name not in ("suspension", "__future__")


@functools.cache
def _distributions(name: str) -> set[str]:
    """The distributions (canonical names) that install the importable ``name``."""
    return {_canonical(d) for d in _PROVIDERS().get(name, [name])}


_PROVIDERS = functools.cache(importlib.metadata.packages_distributions)


def test_every_third_party_import_of_the_package_is_declared_in_pyproject():
    core, extras = _declared()
    undeclared = {}
    for path in PACKAGE.rglob("*.py"):
        for name, _ in _imports(path):
            if _third_party(name) and not _distributions(name) & (core | extras):
                undeclared.setdefault(name, []).append(str(path.relative_to(ROOT)))
    assert not undeclared, undeclared


def test_the_physics_subpackages_import_only_core_dependencies_at_module_top():
    core, _ = _declared()
    offending = []
    for sub in PHYSICS:
        for path in (PACKAGE / sub).rglob("*.py"):
            offending += [f"{path.relative_to(ROOT)}: {name}" for name, at_top in _imports(path)
                          if at_top and _third_party(name) and not _distributions(name) & core]
    assert not offending, offending


def test_require_returns_the_module_it_imports():
    assert require("math", "json", extra="dev") is sys.modules["json"]


def test_a_missing_module_raises_an_import_error_naming_the_extra():
    with pytest.raises(ImportError, match=r'pip install "suspension\[design\]"') as info:
        require("math", MISSING, extra="design")
    assert info.value.name == MISSING
    assert isinstance(info.value.__cause__, ModuleNotFoundError)


@pytest.mark.parametrize("modules, extra, parameter", [((), "views", "modules"), (("math",), "", "extra")])
def test_require_rejects_an_empty_request(modules, extra, parameter):
    with pytest.raises(ValueError, match=parameter):
        require(*modules, extra=extra)


def test_ensure_names_the_extra_of_a_missing_module_without_importing_the_present_ones():
    with pytest.raises(ImportError, match=r'pip install "suspension\[control\]"'):
        ensure("math", MISSING, extra="control")
    sys.modules.pop("this", None)
    ensure("this", extra="dev")  # the Zen of Python prints when imported: found, not imported
    assert "this" not in sys.modules
