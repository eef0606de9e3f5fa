"""The package as a new user installs it: ``pip install`` of a clean clone, not editable, in a fresh venv.

* ``pip install ".[all]"``: every module imports and every ``python -m suspension`` subcommand (read from
  the installed ``suspension.__main__.COMMANDS``, so a new one is covered) prints a JSON list of rows.
* ``pip install .`` alone: the physics subpackages import, and what needs an extra raises ``ImportError``
  saying ``pip install "suspension[<extra>]"``, never a bare ``ModuleNotFoundError``.

The clone is built into a wheel once (``pip wheel --no-deps``) and both venvs install that wheel, side by
side, against the exact versions of requirements.txt (as constraints), through pip's own cache (filled by
``make setup``) and the configured indexes. They take minutes: they are ``slow`` (tests/conftest.py); under
pytest-xdist they need ``--dist loadfile`` (one worker builds the venvs once).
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


@pytest.fixture(scope="module")
def wheel(tmp_path_factory, clone) -> Path:
    """The package built once from the clean clone (``pip wheel --no-deps``), as a user's ``pip install .``
    builds it; both venvs install this one wheel."""
    out = tmp_path_factory.mktemp("wheel")
    r = _run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--wheel-dir", str(out), str(clone)],
             cwd=clone)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    (built,) = out.glob("suspension-*.whl")
    return built


def _venv_with(tmp: Path, target: str, constraints: Path) -> tuple[Path, float]:
    """A fresh venv in ``tmp`` with ``pip install <target>`` (a built wheel, never editable); its python and
    the install time (s). ``--no-compile``: the tests import a fraction of what ``[all]`` installs, and
    Python compiles what is imported on first import anyway."""
    venv = tmp / "venv"
    r = _run([sys.executable, "-m", "venv", str(venv)], cwd=tmp)
    assert r.returncode == 0, r.stderr
    python = venv / "bin" / "python"
    start = time.perf_counter()
    r = _run([str(python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "--no-compile",
              "-c", str(constraints), target], cwd=tmp)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return python, time.perf_counter() - start


@pytest.fixture(scope="module")
def installs(tmp_path_factory, wheel, constraints) -> dict[str, tuple[Path, Path]]:
    """Both fresh venvs, installed side by side (two cores): ``"all"`` with ``<wheel>[all]``, ``"core"``
    with the wheel alone; each as (its python, its folder)."""
    targets = {"all": f"{wheel}[all]", "core": str(wheel)}
    tmps = {name: tmp_path_factory.mktemp(name) for name in targets}
    with ThreadPoolExecutor(max_workers=2) as pool:
        done = dict(zip(targets, pool.map(lambda n: _venv_with(tmps[n], targets[n], constraints), targets)))
    for name, (_, seconds) in done.items():
        print(f"\npip install {targets[name].rsplit('/', 1)[-1]} into a fresh venv: {seconds:.0f} s")
    return {name: (python, tmps[name]) for name, (python, _) in done.items()}


def _import_all(python: Path, cwd: Path) -> dict:
    r = _run([str(python), "-c", IMPORT_ALL], cwd=cwd, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.splitlines()[-1])


@pytest.fixture(scope="module")
def full_install(installs):
    return installs["all"]


@pytest.fixture(scope="module")
def core_install(installs):
    return installs["core"]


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
