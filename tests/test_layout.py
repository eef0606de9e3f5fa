"""The package's shape: domain subpackages, a report layer, views apart; physics and reports free of drawing libraries."""

from __future__ import annotations

import ast
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1] / "suspension"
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


@pytest.mark.parametrize("module", PHYSICS_MODULES)
def test_importing_physics_loads_no_drawing_library(module):
    code = (f"import sys, importlib; importlib.import_module({module!r}); "
            "bad = [m for m in ('matplotlib', 'ipywidgets', 'IPython') if m in sys.modules]; "
            "print(','.join(bad))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "", f"{module} loads {out.stdout.strip()}"
