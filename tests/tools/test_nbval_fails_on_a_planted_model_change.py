"""nbval must notice a wrong model: plant a 1 % change in a Table I constant and check that nbval fails on
a compared cell of chapter 1, while it passes with the package unchanged.

Nothing in the repository is edited: the chapter is copied (up to its second compared cell) into a
temporary folder and recorded there with the real package (tools/nbval_record.py, the same recording
as ``make record``); then ``pytest --nbval-lax`` with the repository's sanitizer file runs the copy
twice, once as is and once with a copied, mutated package put first on the kernel's ``PYTHONPATH``.
Three executions of the first cells of chapter 1: about 20 s on a quiet 2-core machine. It is a plain test in
tests/, so ``make test`` runs it once (in ``test-package``; ``test-notebooks`` collects notebooks only).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import nbval_record  # noqa: E402
from nbval_exec import SANITIZE, is_compared  # noqa: E402

CHAPTER = ROOT / "notebooks" / "01-requirements.ipynb"
N_COMPARED = 2  # compared cells kept in the copy
#: The planted change: the sprung mass m_s of Table I, 290 kg -> 292.9 kg (+1 %).
MUTATED_FILE = Path("suspension") / "vehicle" / "quarter_car.py"
ORIGINAL = "sprung_mass: float = 290.0"
PLANTED = "sprung_mass: float = 292.9"


def truncated_copy(dest: Path) -> Path:
    """The chapter up to and including its second compared cell (the state matrix and the modes of
    Table I's quarter car in chapter 1): later cells cannot change these comparisons, and the test
    stays fast."""
    nb = json.loads(CHAPTER.read_text(encoding="utf-8"))
    compared = [i for i, c in enumerate(nb["cells"]) if is_compared(c)]
    assert len(compared) >= N_COMPARED, f"{CHAPTER.name} has fewer than {N_COMPARED} cells tagged nbval-check-output"
    nb["cells"] = nb["cells"][: compared[N_COMPARED - 1] + 1]
    path = dest / CHAPTER.name
    path.write_text(nbformat.writes(nbformat.from_dict(nb)) + "\n", encoding="utf-8")
    return path


def mutated_package(dest: Path) -> Path:
    shutil.copytree(ROOT / "suspension", dest / "suspension", ignore=shutil.ignore_patterns("__pycache__"))
    target = dest / MUTATED_FILE
    text = target.read_text(encoding="utf-8")
    assert text.count(ORIGINAL) == 1, f"the planted change expects one '{ORIGINAL}' in {MUTATED_FILE}"
    target.write_text(text.replace(ORIGINAL, PLANTED), encoding="utf-8")
    return dest


def nbval(notebook: Path, pythonpath: Path | None) -> subprocess.CompletedProcess:
    env = {**os.environ, "MPLBACKEND": "Agg"}
    env.pop("PYTHONPATH", None)
    if pythonpath is not None:
        env["PYTHONPATH"] = str(pythonpath)
    return subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env",
                           "--nbval-sanitize-with", str(SANITIZE), "-p", "no:cacheprovider", "-q",
                           "-o", "addopts=", str(notebook)],
                          cwd=notebook.parent, env=env, capture_output=True, text=True, timeout=600)


@pytest.mark.slow  # three executions of chapter 1's first cells in fresh kernels (a recording, two nbval runs)
def test_planted_model_change_fails_nbval_and_unchanged_passes(tmp_path):
    notebook = truncated_copy(tmp_path)
    assert nbval_record.main(["--allow-rich", str(notebook)]) == 0
    recorded = json.loads(notebook.read_text(encoding="utf-8"))
    assert any(is_compared(c) and c["outputs"] and c["execution_count"] for c in recorded["cells"])

    pkg = mutated_package(tmp_path / "planted")
    where = subprocess.run([sys.executable, "-c", "import suspension; print(suspension.__file__)"],
                           cwd=notebook.parent, env={**os.environ, "PYTHONPATH": str(pkg)},
                           capture_output=True, text=True, check=True)
    assert where.stdout.strip().startswith(str(pkg)), "the kernel would not import the planted copy"

    unchanged = nbval(notebook, None)
    assert unchanged.returncode == 0, unchanged.stdout[-3000:] + unchanged.stderr[-2000:]

    planted = nbval(notebook, pkg)
    report = planted.stdout
    assert planted.returncode == 1, report[-3000:] + planted.stderr[-2000:]
    assert "Cell outputs differ" in report, report[-3000:]
    assert "Cell execution caused an exception" not in report, report[-3000:]
