"""Execute each chapter twice and show every output that differs between the two runs.

By default only the outputs nbval compares (cells tagged ``nbval-check-output``) are diffed, in
nbval's environment (``MPLBACKEND=Agg``): they must be identical, or ``make record`` would store noise
and nbval would fail at random. ``--all`` diffs every cell in the book's environment (inline figures):
text and HTML line by line, images by content hash, SVG line by line (random ids show), and each
widget view as the tree of widgets it shows (the state the book page embeds, with the random model ids
replaced by the models they name). Timings, progress bars at a random percentage,
memory addresses and random ids are what this finds.

    .venv/bin/python tools/nbval_determinism.py [--all] [notebook.ipynb ...]

Both executions of a chapter run the same notebook text and the same snapshot of the package, so an
edit made meanwhile is not reported as non-determinism.

Exit status 1 when any diffed output differs.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parent))

from nbval_exec import BOOK_ENV, NBVAL_ENV, NOTEBOOKS, ROOT, coalesce, execute, first_code_line, is_compared, plain  # noqa: E402
from nbval_record import describe  # noqa: E402

MODEL_REF = "IPY_MODEL_"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
BINARY = ("image/png", "image/jpeg", "image/gif", "application/pdf")


def _digest(value: str) -> str:
    return "sha256 " + hashlib.sha256(value.encode()).hexdigest()[:16]


def inline(model_id: str, state: dict, depth: int = 0) -> object:
    """A widget and everything it references as one tree, without the random model ids: each
    ``IPY_MODEL_<id>`` reference and each nested widget view is replaced by the referenced model;
    images by a hash."""
    model = state.get(model_id)
    if model is None or depth > 50:
        return "<missing model>"

    def walk(x: object) -> object:
        if isinstance(x, str) and x.startswith(MODEL_REF):
            return inline(x[len(MODEL_REF):], state, depth + 1)
        if isinstance(x, list):
            return [walk(v) for v in x]
        if isinstance(x, dict):
            if "model_id" in x and set(x) <= {"model_id", "version_major", "version_minor"}:
                return inline(x["model_id"], state, depth + 1)
            return {k: (_digest("".join(v) if isinstance(v, list) else str(v)) if k in BINARY else walk(v))
                    for k, v in x.items()}
        return x

    st = {k: v for k, v in model.get("state", {}).items() if k != "msg_id"}  # msg_id: the capturing request
    return {"model": model.get("model_name"), "state": walk(st)}


def flatten(x: object, path: str = "") -> dict[str, str]:
    if isinstance(x, dict):
        out: dict[str, str] = {}
        for k in sorted(x):
            out.update(flatten(x[k], f"{path}.{k}" if path else str(k)))
        return out
    if isinstance(x, list):
        out = {}
        for i, v in enumerate(x):
            out.update(flatten(v, f"{path}[{i}]"))
        return out or {path: "[]"}
    return {path: json.dumps(x, ensure_ascii=False)}


def view(outputs: list[dict], state: dict) -> list[tuple[str, str]]:
    """Each output as (label, comparable text): text as is, binary data as a hash, a widget view as
    the flattened tree of the widgets it shows."""
    items = []
    for k, o in enumerate(coalesce(outputs)):
        kind = o.get("output_type")
        if kind == "stream":
            items.append((f"#{k} {o['name']}", o["text"]))
        elif kind == "error":
            items.append((f"#{k} error", f"{o.get('ename')}: {o.get('evalue')}"))
        else:
            for mime, value in sorted(o.get("data", {}).items()):
                if mime == WIDGET_VIEW:
                    tree = flatten(inline(value.get("model_id", ""), state))
                    items.append((f"#{k} widget", "\n".join(f"{p} = {v[:200]}" for p, v in tree.items())))
                    continue
                value = "".join(value) if isinstance(value, list) else value
                if not isinstance(value, str):
                    value = json.dumps(value, sort_keys=True)
                if mime in BINARY:
                    value = _digest(value)
                items.append((f"#{k} {mime}", value))
    return items


def widget_state(nb: dict) -> dict:
    return nb.get("metadata", {}).get("widgets", {}).get("application/vnd.jupyter.widget-state+json", {}).get("state", {})


def differences(a: dict, b: dict, everything: bool) -> list[str]:
    """Readable differences between two executions of one notebook."""
    lines: list[str] = []
    sa, sb = widget_state(a), widget_state(b)
    for ca, cb in zip(a["cells"], b["cells"]):
        if ca["cell_type"] != "code" or not (everything or is_compared(ca)):
            continue
        va, vb = view(ca.get("outputs", []), sa), view(cb.get("outputs", []), sb)
        if va == vb:
            continue
        lines.append(f"  cell {ca.get('id')} ({first_code_line(ca)}){' [compared]' if is_compared(ca) else ''}")
        la, lb = dict(va), dict(vb)
        for key in sorted(set(la) | set(lb)):
            x, y = la.get(key), lb.get(key)
            if x == y:
                continue
            if x is None or y is None:
                lines.append(f"    {key}: only in run {'2' if x is None else '1'}")
                continue
            diff = describe(x, y)  # changed numbers as "run 1 → run 2" on their line, other lines as -/+
            shown = diff[:12] + ([f"    … {len(diff) - 12} more differing lines"] if len(diff) > 12 else [])
            lines.append(f"    {key}:")
            lines += [f"  {d[:200]}" for d in shown]
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("notebooks", nargs="*", type=Path, help="default: every chapter in notebooks/")
    ap.add_argument("--all", action="store_true", help="every cell and the widget state, in the book's environment")
    args = ap.parse_args(argv)
    status = 0
    # Both runs use one snapshot of the package (first on the kernel's PYTHONPATH), so that an edit of
    # the package between the runs is not mistaken for non-determinism.
    snapshot = tempfile.TemporaryDirectory(prefix="nbval-determinism-")
    shutil.copytree(ROOT / "suspension", Path(snapshot.name) / "suspension", ignore=shutil.ignore_patterns("__pycache__"))
    env = {**(BOOK_ENV if args.all else NBVAL_ENV), "PYTHONPATH": snapshot.name}
    for path in [p.resolve() for p in args.notebooks] or NOTEBOOKS:
        name = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
        runs, times = [], []
        source = nbformat.read(path, as_version=4)  # both runs execute the same cells
        for _ in range(2):
            t0 = time.perf_counter()
            nb, _client = execute(path, env, widgets=args.all, source=source)
            times.append(time.perf_counter() - t0)
            runs.append(plain(nb))
        n = sum(is_compared(c) for c in runs[0]["cells"])
        diff = differences(runs[0], runs[1], args.all)
        print(f"{name}: runs of {times[0]:.1f} s and {times[1]:.1f} s, {n} compared cells: "
              + ("identical" if not diff else "DIFFERENT"))
        if diff:
            status = 1
            print("\n".join(diff))
    return status


if __name__ == "__main__":
    sys.exit(main())
