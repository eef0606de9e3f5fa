"""Record, on purpose, the outputs that nbval compares: ``make record``.

For each chapter this executes the notebook (nbclient, the venv's kernel, in the chapter's folder,
``MPLBACKEND=Agg`` as ``make test-notebooks`` runs it) and writes back into the notebook file

* the outputs and execution count of every cell that ``pytest --nbval-lax`` compares (tagged
  ``nbval-check-output``; nbval skips a cell whose stored execution count is empty, so it is kept);
* no output and no execution count in every other cell; no execution timing in cell metadata and no
  widget state in the notebook metadata. Everything else (sources, ids, tags, captions) is untouched.

Before writing it prints every change of a compared output, number by number (``old → new``), so that
changing a key result is a visible, reviewed decision; unchanged notebooks are not rewritten, and a
second run gives byte-identical files. ``--check`` writes nothing and exits 1 when a recording would
change a file (for a review or CI step). It refuses (exit 2) to store a compared output that is not
plain text (an image, HTML, a widget, a traceback, stderr): the chapters print rounded tables for
nbval to compare; figures are checked by the book build, not by nbval.

    .venv/bin/python tools/nbval_record.py [--check] [--allow-rich] [notebook.ipynb ...]
"""

from __future__ import annotations

import argparse
import difflib
import json
import re
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from nbval_exec import (  # noqa: E402
    NBVAL_ENV,
    NOTEBOOKS,
    ROOT,
    coalesce,
    dumps,
    execute,
    first_code_line,
    is_compared,
    output_text,
    plain,
)

NUMBER = re.compile(r"[-+]?(?:\d+(?:[.,]\d+)*(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?%?")
TEXT_TYPES = {"text/plain"}


def problems(outputs: list[dict]) -> list[str]:
    """Why these outputs are not plain text that nbval can compare robustly (empty list: fine)."""
    found = []
    for o in outputs:
        kind = o.get("output_type")
        if kind == "error":
            found.append(f"an error ({o.get('ename')})")
        elif kind == "stream" and o.get("name") == "stderr":
            found.append("text on stderr (a warning? its file path differs between clones)")
        elif kind in ("display_data", "execute_result"):
            # myst-nb's glue() stores a value as "application/papermill.record/text/plain": text too
            extra = sorted(m for m in o.get("data", {}) if m not in TEXT_TYPES and not m.endswith("/text/plain"))
            if extra:
                found.append("rich output " + ", ".join(extra))
    return found


def recorded(executed: dict, original: dict) -> dict:
    """The original notebook with the compared outputs of ``executed`` and everything else cleared."""
    new = json.loads(json.dumps(original))
    new.get("metadata", {}).pop("widgets", None)
    ran = {c.get("id"): c for c in executed["cells"]}
    for i, cell in enumerate(new["cells"]):
        cell.get("metadata", {}).pop("execution", None)
        if cell["cell_type"] != "code":
            cell.pop("outputs", None)
            cell.pop("execution_count", None)
            continue
        source = ran.get(cell.get("id")) or executed["cells"][i]
        if is_compared(cell):
            outs = coalesce(plain(source.get("outputs", [])))
            for o in outs:
                o.get("metadata", {}).pop("execution", None)
            cell["outputs"] = outs
            cell["execution_count"] = source.get("execution_count")
        else:
            cell["outputs"] = []
            cell["execution_count"] = None
    return new


def _numbers(line: str) -> tuple[list[str], str]:
    return NUMBER.findall(line), NUMBER.sub("#", line)


def describe(old: str, new: str) -> list[str]:
    """Human-readable changes between two output texts: changed numbers as ``old → new`` on their line,
    otherwise the removed (-) and added (+) lines."""
    a, b = old.splitlines(), new.splitlines()
    lines: list[str] = []
    for tag, i1, i2, j1, j2 in difflib.SequenceMatcher(a=a, b=b, autojunk=False).get_opcodes():
        if tag == "equal":
            continue
        pairs = list(zip(range(i1, i2), range(j1, j2))) if tag == "replace" and i2 - i1 == j2 - j1 else []
        if pairs:
            for i, j in pairs:
                na, sa = _numbers(a[i])
                nb, sb = _numbers(b[j])
                if sa == sb and len(na) == len(nb):
                    changes = [f"{x} → {y}" for x, y in zip(na, nb) if x != y]
                    lines.append(f"    line {j + 1}: {', '.join(changes)}    | {b[j].strip()[:90]}")
                else:
                    lines += [f"    - {a[i]}", f"    + {b[j]}"]
        else:
            lines += [f"    - {x}" for x in a[i1:i2]] + [f"    + {x}" for x in b[j1:j2]]
    return lines


def report(path: Path, old: dict, new: dict) -> list[str]:
    """Every change of a compared cell's output text between the stored and the new notebook."""
    out: list[str] = []
    old_cells = {c.get("id"): c for c in old["cells"] if c["cell_type"] == "code"}
    for cell in new["cells"]:
        if not is_compared(cell):
            continue
        before = old_cells.get(cell.get("id"), {})
        t_old = output_text(before.get("outputs", []))
        t_new = output_text(cell["outputs"])
        head = f"  cell {cell.get('id')} ({first_code_line(cell)})"
        if not before.get("outputs") and before.get("execution_count") is None:
            out.append(head + ": first recording")
            out += [f"    + {x}" for x in t_new.splitlines()]
        elif t_old != t_new:
            out.append(head + ":")
            out += describe(t_old, t_new)
    for cid, cell in old_cells.items():
        if cell.get("outputs") and not any(c.get("id") == cid and is_compared(c) for c in new["cells"]):
            out.append(f"  cell {cid}: no longer compared, its stored outputs are dropped")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("notebooks", nargs="*", type=Path, help="default: every chapter in notebooks/")
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 if a recording would change a file")
    ap.add_argument("--allow-rich", action="store_true", help="store compared outputs that are not plain text")
    args = ap.parse_args(argv)
    paths = [p.resolve() for p in args.notebooks] or NOTEBOOKS
    changed, refused, pending = [], [], []
    for path in paths:
        t0 = time.perf_counter()
        text = path.read_text(encoding="utf-8")
        original = json.loads(text)
        name = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
        try:
            executed, _ = execute(path, NBVAL_ENV, widgets=False)
        except Exception as err:  # noqa: BLE001 - report, record nothing from it, go on with the others
            detail = str(err).strip().splitlines()
            refused.append(f"{name}: execution failed ({type(err).__name__}: {detail[0] if detail else ''})")
            print(f"{name}: FAILED after {time.perf_counter() - t0:.1f} s: {type(err).__name__}")
            print("  " + "\n  ".join(detail[-12:]))
            continue
        new = recorded(plain(executed), original)
        compared = [c for c in new["cells"] if is_compared(c)]
        print(f"{name}: executed in {time.perf_counter() - t0:.1f} s, {len(compared)} compared cells")
        for c in compared:
            why = problems(c["outputs"])
            if not c["outputs"]:
                why.append("no output at all (nothing would be compared)")
            if why and not args.allow_rich:
                refused.append(f"{name} cell {c.get('id')} ({first_code_line(c)}): " + "; ".join(why))
        lines = report(path, original, new)
        body = dumps(new)
        if body != text:
            changed.append(name)
            print("\n".join(lines) if lines else "  (only cleared outputs, execution counts or metadata)")
            pending.append((path, body))
        else:
            print("  unchanged")
    if refused:
        print("\nRefused (a chapter must execute, and a compared cell must print plain, rounded text;"
              " fix the chapter, or pass --allow-rich for rich outputs):")
        print("\n".join("  " + r for r in refused))
        print("Nothing was written.")
        return 2
    if not args.check:
        for path, body in pending:
            path.write_text(body, encoding="utf-8")
    if changed:
        verb = "would change" if args.check else "recorded"
        print(f"\n{verb}: " + ", ".join(map(str, changed)))
        return 1 if args.check else 0
    print("\nevery compared output is as stored")
    return 0


if __name__ == "__main__":
    sys.exit(main())
