"""The recording workflow of the compared notebook outputs (tools/nbval_record.py), on a small notebook
made here: it stores exactly the compared outputs, is byte-for-byte reproducible, shows a changed
number as old → new, refuses rich compared outputs, and nbval (with the repository's sanitizer file)
passes on what it recorded and fails when a compared number changes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import nbval_record  # noqa: E402
from nbval_exec import SANITIZE, is_compared  # noqa: E402


def make(path: Path, value: str, compared_extra: str = "") -> None:
    cells = [
        new_markdown_cell("# A chapter"),
        new_code_cell(f"import numpy as np\nforce = {value}  # N"),
        new_code_cell("# NBVAL_CHECK_OUTPUT\n"
                      "print(f'RMS force (N)   {force:8.1f}')\n"
                      "print(f'peak force (N)  {np.sqrt(2) * force:8.1f}')" + compared_extra),
        new_code_cell("print('a figure would be here')"),
    ]
    for i, c in enumerate(cells):
        c["id"] = f"t{i:02d}"
    # a stale output and execution timing that recording must clear
    cells[3]["outputs"] = [nbformat.v4.new_output("stream", name="stdout", text="stale\n")]
    cells[3]["execution_count"] = 7
    cells[3]["metadata"]["execution"] = {"iopub.status.busy": "2026-01-01T00:00:00Z"}
    nb = new_notebook(cells=cells, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                            "language": "python"}})
    path.write_text(nbformat.writes(nb) + "\n", encoding="utf-8")


def nbval(path: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env",
                           "--nbval-sanitize-with", str(SANITIZE), "-p", "no:cacheprovider", "-q", str(path)],
                          cwd=path.parent, capture_output=True, text=True, timeout=240,
                          env={**__import__("os").environ, "MPLBACKEND": "Agg"})


@pytest.mark.slow  # five notebook executions in fresh kernels (two recordings, two nbval runs, one check)
def test_record_stores_only_compared_outputs_reproducibly_and_nbval_checks_them(tmp_path, capsys):
    nb_path = tmp_path / "chapter.ipynb"
    make(nb_path, "294.04")
    assert nbval_record.main([str(nb_path)]) == 0
    first = nb_path.read_bytes()
    nb = json.loads(first)
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    compared = [c for c in code if is_compared(c)]
    assert [c["id"] for c in compared] == ["t02"]
    text = "".join(compared[0]["outputs"][0]["text"])
    assert text == "RMS force (N)      294.0\npeak force (N)     415.8\n"
    assert compared[0]["execution_count"] == 2  # nbval compares only cells with a stored count
    for c in code:
        if c not in compared:
            assert c["outputs"] == [] and c["execution_count"] is None
        assert "execution" not in c["metadata"]
    assert first.endswith(b"}\n") and "widgets" not in nb["metadata"]

    # a second recording changes nothing, byte for byte
    capsys.readouterr()
    assert nbval_record.main([str(nb_path)]) == 0
    assert nb_path.read_bytes() == first
    assert "unchanged" in capsys.readouterr().out

    # nbval passes on what was recorded ...
    ok = nbval(nb_path)
    assert ok.returncode == 0, ok.stdout + ok.stderr

    # ... and fails when the compared number moves by 0.2 N in its last printed digit
    make(nb_path, "294.24")
    nb2 = json.loads(nb_path.read_text())
    nb2["cells"][2]["outputs"] = compared[0]["outputs"]  # keep the old record, change the computation
    nb2["cells"][2]["execution_count"] = 2
    nb_path.write_text(json.dumps(nb2, indent=1, sort_keys=True, ensure_ascii=False) + "\n")
    bad = nbval(nb_path)
    assert bad.returncode != 0
    assert "Cell outputs differ" in bad.stdout and "294.2" in bad.stdout

    # --check reports the change number by number and writes nothing
    before = nb_path.read_bytes()
    capsys.readouterr()
    assert nbval_record.main(["--check", str(nb_path)]) == 1
    out = capsys.readouterr().out
    assert "294.0 → 294.2" in out and "415.8 → 416.1" in out
    assert nb_path.read_bytes() == before


def test_record_refuses_rich_or_missing_compared_outputs(tmp_path, capsys):
    nb_path = tmp_path / "chapter.ipynb"
    make(nb_path, "294.04", "\nimport pandas as pd\npd.DataFrame({'F (N)': [force]})")
    before = nb_path.read_bytes()
    assert nbval_record.main([str(nb_path)]) == 2
    out = capsys.readouterr().out
    assert "rich output text/html" in out and "Nothing was written" in out
    assert nb_path.read_bytes() == before


def test_describe_pairs_changed_numbers_on_their_line():
    old = "case  F_rms (N)  P (W)\n1        294.1   40.2\n2        310.0   55.0\n"
    new = "case  F_rms (N)  P (W)\n1        320.4   40.2\n2        310.0   55.0\nnew line\n"
    lines = nbval_record.describe(old, new)
    assert any("line 2: 294.1 → 320.4" in x for x in lines)
    assert not any("40.2 →" in x for x in lines)
    assert any(x.strip() == "+ new line" for x in lines)
