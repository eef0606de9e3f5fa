"""Execute chapters back to back, as the book build does, and count the cells that stalled.

A *stall* is a cell whose reply reached the client long after the kernel had finished it: the
client's wall time of the cell minus the kernel's own busy time (from the ``status: busy`` and
``status: idle`` messages' timestamps) exceeds ``--lag`` seconds. With nbclient's stock Output-widget
stand-in about one widget cell in a hundred stalls until the cell timeout (the reply sits in the shell
socket while asyncio waits for a wake-up that a synchronous send consumed; see tools/nbval_exec.py).

    .venv/bin/python tools/nbval_stall.py [--runs 30] [--timeout 60] [--hardened] [--views-only] [notebook.ipynb ...]

Default: the stock nbclient client (what jupyter-cache runs in ``make book``), the book's inline
figures, each chapter ``--runs`` times in a fresh kernel. Prints each execution's wall time, every
stall (chapter, run, cell, lag) and per chapter the distribution of wall times. Exit 1 on any stall.

``--views-only`` is the fast representative path: only a cell that shows a live ``*_explorer()`` view
writes into an ipywidgets Output, and only such a cell makes nbclient send to the kernel (the cause of
the stall), so each chapter is reduced to its first code cell (the imports) and its view cells.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from nbval_exec import BOOK_ENV, NOTEBOOKS, ROOT, dumps, execute, first_code_line  # noqa: E402

VIEW = re.compile(r"\b\w+_explorer\(")


def views_only(path: Path, folder: Path) -> Path:
    """A copy of the chapter with its first code cell and the cells that show a live view, in ``folder``
    (executed with the chapter's own folder as working directory)."""
    nb = json.loads(path.read_text(encoding="utf-8"))
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    keep = [code[0]] + [c for c in code[1:] if VIEW.search("".join(c["source"]))]
    nb["cells"] = keep
    out = folder / path.name
    out.write_text(dumps(nb), encoding="utf-8")
    return out


def _t(stamp: str | None) -> float | None:
    if not stamp:
        return None
    return dt.datetime.fromisoformat(str(stamp).replace("Z", "+00:00")).timestamp()


def lags(nb, client) -> list[tuple[int, str, float, float]]:
    """(cell index, first line, client wall time, client time minus kernel busy time) of each code cell."""
    rows = []
    for i, wall in client.cell_times.items():
        cell = nb.cells[i]
        timing = cell.get("metadata", {}).get("execution", {})
        busy, idle = _t(timing.get("iopub.status.busy")), _t(timing.get("iopub.status.idle"))
        kernel = idle - busy if busy is not None and idle is not None else 0.0
        rows.append((i, first_code_line(cell), wall, wall - kernel))
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("notebooks", nargs="*", type=Path, help="default: every chapter in notebooks/")
    ap.add_argument("--runs", type=int, default=30)
    ap.add_argument("--timeout", type=int, default=60, help="cell timeout, s (a stall ends there)")
    ap.add_argument("--lag", type=float, default=3.0, help="client minus kernel time that counts as a stall, s")
    ap.add_argument("--hardened", action="store_true", help="use the fixed Output-widget stand-in of tools/nbval_exec.py")
    ap.add_argument("--views-only", action="store_true", help="each chapter reduced to its imports and its view cells")
    args = ap.parse_args(argv)
    paths = [p.resolve() for p in args.notebooks] or NOTEBOOKS
    if args.views_only:
        tmp = tempfile.TemporaryDirectory(prefix="nbval-stall-")
        cwd = {views_only(p, Path(tmp.name)): p.parent for p in paths}
    else:  # a copy, so that every run executes the same cells even while someone edits the chapter
        tmp = tempfile.TemporaryDirectory(prefix="nbval-stall-")
        cwd = {}
        for p in paths:
            (Path(tmp.name) / p.name).write_text(p.read_text(encoding="utf-8"), encoding="utf-8")
            cwd[Path(tmp.name) / p.name] = p.parent
    paths = list(cwd)
    walls: dict[Path, list[float]] = {p: [] for p in paths}
    stalls = []
    cells = 0
    for run in range(1, args.runs + 1):
        for path in paths:
            name = path.relative_to(ROOT) if path.is_relative_to(ROOT) else path
            t0 = time.perf_counter()
            try:
                nb, client = execute(path, BOOK_ENV, widgets=True, hardened=args.hardened, timeout=args.timeout,
                                     cwd=cwd[path])
            except Exception as err:  # noqa: BLE001 - report and go on with the next execution
                print(f"run {run:2d} {name}: FAILED {type(err).__name__}: {str(err).splitlines()[0][:200]}", flush=True)
                stalls.append((name, run, None, "failed", float("nan")))
                continue
            wall = time.perf_counter() - t0
            walls[path].append(wall)
            found = [(i, line, lag) for i, line, _w, lag in lags(nb, client) if lag > args.lag]
            cells += len(client.cell_times)
            for i, line, lag in found:
                stalls.append((name, run, i, line, lag))
            note = "; ".join(f"STALL cell {i} ({line[:40]}) +{lag:.1f} s" for i, line, lag in found)
            print(f"run {run:2d} {name}: {wall:6.1f} s {note}", flush=True)
    print(f"\n{args.runs} runs x {len(paths)} chapters, {cells} cells executed, "
          f"{'hardened' if args.hardened else 'stock'} nbclient, cell timeout {args.timeout} s")
    print(f"{'chapter':<36} {'n':>3} {'min':>7} {'median':>7} {'p90':>7} {'max':>7}  (s per execution)")
    for path, ws in walls.items():
        if ws:
            q = sorted(ws)
            p90 = q[min(len(q) - 1, int(round(0.9 * (len(q) - 1))))]
            print(f"{path.name:<36} {len(ws):>3} {q[0]:7.1f} {statistics.median(q):7.1f} {p90:7.1f} {q[-1]:7.1f}")
    print(f"stalls: {len(stalls)}")
    for s in stalls:
        print(f"  {s[0]} run {s[1]} cell {s[2]} ({s[3]}): +{s[4]:.1f} s")
    return 1 if stalls else 0


if __name__ == "__main__":
    sys.exit(main())
