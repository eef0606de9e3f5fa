"""The package as a new user installs it: ``pip install`` of a clean clone, not editable, in a fresh venv.

* ``pip install ".[all]"``: every module imports and every ``python -m suspension`` subcommand (read from
  the installed ``suspension.__main__.COMMANDS``, so a new one is covered) prints a JSON list of rows.
* ``pip install .`` alone: the physics subpackages import, and what needs an extra raises ``ImportError``
  saying ``pip install "suspension[<extra>]"``, never a bare ``ModuleNotFoundError``.

Both install against the exact versions of requirements.txt (as constraints), through pip's own cache and
the configured indexes. They take minutes: they are ``slow`` (tests/conftest.py).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PHYSICS = ("vehicle", "machine", "drive", "rig")
CLEAR = 'pip install "suspension['

# Run inside the fresh venv: import every module of the installed package, report each as ok or the error.
IMPORT_ALL = textwrap.dedent("""
    import importlib, json, pkgutil, sys
    import suspension
    out = {"__file__": suspension.__file__, "modules": {}}
    for m in pkgutil.walk_packages(suspension.__path__, "suspension."):
        try:
            importlib.import_module(m.name)
            out["modules"][m.name] = None
        except Exception as exc:
            out["modules"][m.name] = f"{type(exc).__name__}: {exc}"
    print(json.dumps(out))
""")


def _env() -> dict[str, str]:
    """The environment without anything that would import the source tree instead of the install."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["MPLBACKEND"] = "Agg"
    return env


def _run(args, cwd, timeout=2700) -> subprocess.CompletedProcess:
    return subprocess.run(args, cwd=cwd, env=_env(), capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def clone(tmp_path_factory) -> Path:
    """A clean clone of the repository's HEAD (what is committed, nothing else)."""
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("needs git and the repository")
    dest = tmp_path_factory.mktemp("clone") / "suspension"
    r = _run(["git", "clone", "--quiet", "--no-hardlinks", str(ROOT), str(dest)], cwd=dest.parent)
    assert r.returncode == 0, r.stderr
    return dest


@pytest.fixture(scope="module")
def constraints(tmp_path_factory) -> Path:
    """requirements.txt as a pip constraints file (every exact pin, without the editable install)."""
    lines = [ln for ln in (ROOT / "requirements.txt").read_text().splitlines()
             if ln.split("#")[0].strip() and not ln.lstrip().startswith("-e")]
    path = tmp_path_factory.mktemp("constraints") / "constraints.txt"
    path.write_text("\n".join(ln.split("#")[0].strip() for ln in lines) + "\n")
    return path


def _venv_with(tmp: Path, target: str, clone: Path, constraints: Path) -> tuple[Path, float]:
    """A fresh venv in ``tmp`` with ``pip install <target>`` (non-editable); its python and the install time (s)."""
    venv = tmp / "venv"
    r = _run([sys.executable, "-m", "venv", str(venv)], cwd=tmp)
    assert r.returncode == 0, r.stderr
    python = venv / "bin" / "python"
    start = time.perf_counter()
    r = _run([str(python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
              "-c", str(constraints), target], cwd=clone)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return python, time.perf_counter() - start


def _import_all(python: Path, cwd: Path) -> dict:
    r = _run([str(python), "-c", IMPORT_ALL], cwd=cwd, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.splitlines()[-1])


@pytest.fixture(scope="module")
def full_install(tmp_path_factory, clone, constraints):
    tmp = tmp_path_factory.mktemp("all")
    python, seconds = _venv_with(tmp, ".[all]", clone, constraints)
    print(f"\npip install '.[all]' into a fresh venv: {seconds:.0f} s")
    return python, tmp


@pytest.fixture(scope="module")
def core_install(tmp_path_factory, clone, constraints):
    tmp = tmp_path_factory.mktemp("core")
    python, seconds = _venv_with(tmp, ".", clone, constraints)
    print(f"\npip install . into a fresh venv: {seconds:.0f} s")
    return python, tmp


def test_the_full_install_imports_every_module_from_site_packages(full_install):
    python, tmp = full_install
    report = _import_all(python, tmp)
    assert "site-packages" in report["__file__"], report["__file__"]
    failed = {m: e for m, e in report["modules"].items() if e is not None}
    assert not failed, failed
    assert any(m.startswith("suspension.views.") for m in report["modules"])


def test_every_command_line_subcommand_prints_json_rows_after_the_full_install(full_install):
    python, tmp = full_install
    r = _run([str(python), "-c", "import json; from suspension.__main__ import COMMANDS; print(json.dumps(list(COMMANDS)))"],
             cwd=tmp)
    assert r.returncode == 0, r.stderr
    commands = json.loads(r.stdout)
    assert commands
    # two at a time: the commands are independent and the machine has two cores
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = dict(zip(commands, pool.map(
            lambda name: _run([str(python), "-m", "suspension", name, "--json"], cwd=tmp, timeout=900), commands)))
    for name, r in runs.items():
        assert r.returncode == 0, f"{name}: {r.stderr[-3000:]}"
        rows = json.loads(r.stdout)
        assert isinstance(rows, list) and rows and all(isinstance(row, dict) for row in rows), name


def test_the_core_install_imports_the_physics_and_names_the_extra_for_the_rest(core_install):
    python, tmp = core_install
    report = _import_all(python, tmp)
    modules = report["modules"]
    physics = {m: e for m, e in modules.items() if m.split(".")[1] in PHYSICS}
    assert physics and not {m: e for m, e in physics.items() if e is not None}
    unclear = {m: e for m, e in modules.items() if e is not None and not (e.startswith("ImportError") and CLEAR in e)}
    assert not unclear, unclear
    views = {m: e for m, e in modules.items() if m.startswith("suspension.views")}
    assert views and all(e is not None and 'suspension[views]' in e for e in views.values())
    assert 'suspension[control]' in (modules["suspension.system.control_hinf"] or "")


def test_a_subcommand_whose_extra_is_missing_says_which_extra_to_install(core_install):
    python, tmp = core_install
    r = _run([str(python), "-m", "suspension", "control", "--json"], cwd=tmp, timeout=900)
    assert r.returncode != 0
    assert 'pip install "suspension[control]"' in r.stderr
    assert "ModuleNotFoundError: No module named" not in r.stderr.splitlines()[-1]
