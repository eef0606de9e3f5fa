"""The chapters' stored outputs are exactly what nbval compares, in the form ``make record`` writes.

Static checks of the notebook files (nothing is executed; ``make test-notebooks`` does the comparison):
each chapter has at least three compared cells (tagged ``nbval-check-output``) whose outputs are
stored with an execution count (nbval silently skips a compared cell stored without one) and are plain
text; every other cell is stored without outputs; no execution timing, widget state, progress bar or
memory address is stored. When this fails after a chapter changed, run ``make record`` and review the
numbers it prints.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

from nbval_exec import NOTEBOOKS, dumps, first_code_line, is_compared, output_text  # noqa: E402
from nbval_record import problems  # noqa: E402

MIN_COMPARED = 3
NOISE = re.compile(r"\d+(?:\.\d+)?\s?it/s|s/it\b|\r|\b0x[0-9a-fA-F]{8,}\b|\b\d+%\|")


@pytest.fixture(params=NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def chapter(request) -> tuple[Path, str, dict]:
    text = request.param.read_text(encoding="utf-8")
    return request.param, text, json.loads(text)


def test_each_chapter_has_enough_compared_cells(chapter):
    path, _, nb = chapter
    compared = [c.get("id") for c in nb["cells"] if is_compared(c)]
    assert len(compared) >= MIN_COMPARED, (
        f"{path.name}: {len(compared)} cells tagged nbval-check-output ({compared}); "
        f"at least {MIN_COMPARED} key-result cells must be compared")


def test_compared_outputs_are_recorded_plain_text(chapter):
    path, _, nb = chapter
    bad = []
    for c in nb["cells"]:
        if not is_compared(c):
            continue
        where = f"cell {c.get('id')} ({first_code_line(c)})"
        if c.get("execution_count") is None or not c.get("outputs"):
            bad.append(f"{where}: not recorded (nbval would compare nothing)")
            continue
        why = problems(c["outputs"])
        if why:
            bad.append(f"{where}: " + "; ".join(why))
        noise = NOISE.findall(output_text(c["outputs"]))
        if noise:
            bad.append(f"{where}: varies between runs: {noise[:3]}")
    assert not bad, f"{path.name} (run `make record`):\n" + "\n".join(bad)


def test_nothing_else_is_stored(chapter):
    path, text, nb = chapter
    bad = [f"cell {c.get('id')} ({first_code_line(c)}): stored outputs or execution count"
           for c in nb["cells"] if c["cell_type"] == "code" and not is_compared(c)
           and (c.get("outputs") or c.get("execution_count") is not None)]
    bad += [f"cell {c.get('id')}: execution timing in its metadata" for c in nb["cells"]
            if "execution" in c.get("metadata", {})]
    if "widgets" in nb.get("metadata", {}):
        bad.append("widget state in the notebook metadata")
    if dumps(nb) != text:
        bad.append("not in the layout nbformat writes (indent 1, sorted keys, trailing newline)")
    assert not bad, f"{path.name} (run `make record`):\n" + "\n".join(bad)
