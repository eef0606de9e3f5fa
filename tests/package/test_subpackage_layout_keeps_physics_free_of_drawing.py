"""The package's shape: domain subpackages, a report layer, views apart; physics and reports free of drawing libraries."""

from __future__ import annotations

import ast
import json
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2] / "suspension"
PHYSICS = ("vehicle", "machine", "drive", "rig", "system")
NO_DRAWING = (*PHYSICS, "report")
LOOSE_ALLOWED = 6


def _modules(sub: str) -> list[str]:
    return sorted(f"suspension.{sub}.{p.stem}" for p in (ROOT / sub).glob("*.py") if p.stem != "__init__")


PHYSICS_MODULES = ["suspension", "suspension.paper", "suspension._validate"] + [
    m for sub in NO_DRAWING for m in [f"suspension.{sub}", *_modules(sub)]]


def test_subpackages_exist_and_say_their_job():
    for sub in (*NO_DRAWING, "views"):
        init = ROOT / sub / "__init__.py"
        assert init.exists(), sub
        doc = ast.get_docstring(ast.parse(init.read_text()))
        assert doc and len(doc) > 40, f"{sub}/__init__ states its job"


def test_few_loose_modules_at_the_top():
    loose = sorted(p.name for p in ROOT.glob("*.py"))
    assert len(loose) <= LOOSE_ALLOWED, loose


@pytest.mark.parametrize("sub", NO_DRAWING)
def test_physics_never_imports_views(sub):
    for path in (ROOT / sub).glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.ImportFrom):
                names = [("." * node.level) + (node.module or "")] + [a.name for a in node.names]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            for n in names:
                assert "views" not in n.split("."), f"{path.name} imports {n}"
                assert not n.startswith(("matplotlib", "ipywidgets", "IPython")), f"{path.name} imports {n}"


def test_every_public_name_has_one_home():
    """No compatibility shims: the old flat module paths are gone."""
    for old in ("quarter_car", "road", "response", "requirements", "comfort", "ride", "magnets", "sizing", "fem",
                "actuator_fea", "converter", "closed_loop", "workbench", "spectrum", "plots", "widgets",
                "design_widgets", "diagrams", "fem_plots", "comfort_plots", "converter_plots", "workbench_plots",
                "reproduce"):
        assert not (ROOT / f"{old}.py").exists(), old


DRAWING = ("matplotlib", "ipywidgets", "IPython")
_PROBE = (
    "import sys, importlib, json\n"
    "out = {}\n"
    "for m in sys.argv[1:]:\n"
    "    importlib.import_module(m)\n"
    f"    out[m] = [d for d in {DRAWING!r} if d in sys.modules]\n"
    "print(json.dumps(out))\n")


def _drawing_loaded(modules: list[str]) -> dict[str, list[str]]:
    """The drawing libraries in ``sys.modules`` after importing each of ``modules`` in turn, in one fresh
    interpreter (cumulative: an entry also shows what an earlier module loaded)."""
    out = subprocess.run([sys.executable, "-c", _PROBE, *modules], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.splitlines()[-1])


@pytest.fixture(scope="module")
def drawing_libraries() -> dict[str, list[str]]:
    """What importing each physics module loads of the drawing libraries, as if imported alone.

    One interpreter imports them all (imports only add to ``sys.modules``, so when nothing is loaded at the
    end, no module loads anything alone either); only when something is, each module is imported again in an
    interpreter of its own, so that the failure names the module that loads it.
    """
    together = _drawing_loaded(PHYSICS_MODULES)
    if not any(together.values()):
        return together
    return {m: _drawing_loaded([m])[m] for m in PHYSICS_MODULES}


@pytest.mark.parametrize("module", PHYSICS_MODULES)
def test_importing_physics_loads_no_drawing_library(module, drawing_libraries):
    assert drawing_libraries[module] == [], f"{module} loads {','.join(drawing_libraries[module])}"
