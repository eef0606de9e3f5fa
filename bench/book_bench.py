"""Benchmark of the book (prints figures, no pass/fail): a clean ``make book`` (built into a temporary
folder, never into ``_build``), each chapter's execution time inside that build, a rebuild from the
execution cache, the nbval run of every chapter (per chapter), and each chapter's widget update
latency; issue 13's targets beside the measured values.

    .venv/bin/python bench/book_bench.py [--skip-build] [--skip-nbval] [--skip-widgets] [--keep DIR]

Measured in one run on this machine; on a shared machine the wall times include other load (the
script prints the load average before and after).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
INLINE = {**os.environ, "MPLBACKEND": "module://matplotlib_inline.backend_inline"}
TARGET_BOOK = 240.0  # s, issue 13: a clean `make book` in at most 4 minutes on 2 cores
TARGET_CHAPTER = 30.0  # s, issue 13: no chapter executes longer than 30 s
BEFORE = "issue 13 measured a clean build of 8 min, chapter 2 at 120-180 s and chapter 3 at 80-110 s"
EXECUTED = re.compile(r"([\w./-]+\.ipynb): Executed notebook in ([\d.]+) seconds")


def run(cmd: list[str], **kw) -> tuple[float, subprocess.CompletedProcess]:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, **kw)
    return time.perf_counter() - t0, proc


def verdict(value: float, target: float) -> str:
    return "meets" if value <= target else "MISSES"


def builds(out: Path) -> dict[str, float]:
    """Clean build into ``out`` (executes every chapter), then the `make book` rebuild (HTML removed,
    execution cache kept). Returns each chapter's execution time from the build log."""
    cmd = [str(BIN / "jupyter-book"), "build", ".", "-W", "-n", "--keep-going", "--path-output", str(out)]
    wall, proc = run(cmd, env=INLINE)
    status = "ok" if proc.returncode == 0 else f"FAILED (exit {proc.returncode}; warnings are errors)"
    print(f"clean book build, executes every chapter     {wall:8.1f} s   target ≤ {TARGET_BOOK:.0f} s: "
          f"{verdict(wall, TARGET_BOOK)}   [{status}]")
    if proc.returncode:
        tail = [x for x in (proc.stdout + proc.stderr).splitlines() if "WARNING" in x or "ERROR" in x][:8]
        print("    " + "\n    ".join(tail))
    chapters = {Path(m.group(1)).name: float(m.group(2)) for m in EXECUTED.finditer(proc.stdout + proc.stderr)}
    shutil.rmtree(out / "_build" / "html", ignore_errors=True)
    wall2, _ = run(cmd, env=INLINE)
    print(f"rebuild with the execution cache (make book)  {wall2:8.1f} s")
    return chapters


def chapter_table(chapters: dict[str, float]) -> None:
    if not chapters:
        print("chapter execution times: none reported by the build (all from cache?)")
        return
    print(f"{'chapter execution in the clean build':<44} {'s':>8}   target ≤ {TARGET_CHAPTER:.0f} s")
    for name, s in sorted(chapters.items()):
        print(f"  {name:<42} {s:8.1f}   {verdict(s, TARGET_CHAPTER)}")


def nbval() -> None:
    """``make test-notebooks`` timed, with each chapter's share from pytest's JUnit report."""
    with tempfile.TemporaryDirectory() as tmp:
        xml = Path(tmp) / "nbval.xml"
        cmd = [sys.executable, "-m", "pytest", "--nbval-lax", "--nbval-current-env", "--nbval-sanitize-with",
               "tests/nbval_sanitize.cfg", "-p", "no:cacheprovider", "-q", f"--junitxml={xml}", "notebooks"]
        wall, proc = run(cmd, env={**os.environ, "MPLBACKEND": "Agg"})
        summary = (proc.stdout.strip().splitlines() or ["?"])[-1]
        print(f"nbval run of every notebook (make test-notebooks) {wall:6.1f} s   [{summary}]")
        per = defaultdict(float)
        if xml.exists():
            for case in ET.parse(xml).getroot().iter("testcase"):
                cls = case.get("classname", "?")  # e.g. "notebooks.01-requirements.ipynb"
                per[cls.removeprefix("notebooks.")] += float(case.get("time", 0))
        for name, s in sorted(per.items()):
            print(f"  {name:<42} {s:8.1f} s")


def latency(make, slider_label: str, values: list[float]) -> np.ndarray:
    from suspension.views.controls import find_sliders

    show = plt.show
    plt.show = lambda *a, **k: [plt.figure(n).canvas.draw() for n in plt.get_fignums()]  # render like the inline backend
    try:
        view = make()
        slider = next(s for s in find_sliders(view) if s.description == slider_label)
        times = []
        for v in values:
            t0 = time.perf_counter()
            slider.value = v
            times.append(time.perf_counter() - t0)
            plt.close("all")
    finally:
        plt.show = show
    return np.array(times)


def widgets() -> None:
    import contextlib
    import importlib
    import io

    cases = [("ch1 requirements explorer (C)", "vehicle_widgets", "requirements_explorer", "C (N·s/m)", (2000, 4000, 12)),
             ("ch1 transmissibility explorer (b_s)", "vehicle_widgets", "transmissibility_explorer", "b_s (N·s/m)",
              (500, 2000, 12)),
             ("ch2 sizing explorer (d3)", "machine_widgets", "sizing_explorer", "d3 (mm)", (90, 130, 12)),
             ("ch2 FEA explorer (coil NI)", "machine_widgets", "fea_explorer", "coil NI (A·turns)", (500, 2000, 8)),
             ("ch3 drive explorer (speed)", "drive_widgets", "drive_explorer", "speed v (m/s)", (-1, 1, 12)),
             ("ch4 workbench explorer (load R_L)", "rig_widgets", "workbench_explorer", "load R_L (Ω)", (0.2, 2.0, 8)),
             ("ch5 ride explorer (speed)", "vehicle_widgets", "ride_explorer", "speed (km/h)", (20, 140, 12))]
    for name, module, func, label, (lo, hi, n) in cases:
        try:
            make = getattr(importlib.import_module(f"suspension.views.{module}"), func)
            with contextlib.redirect_stdout(io.StringIO()):  # the views' tables, printed outside a kernel
                t = latency(make, label, list(np.linspace(lo, hi, n)))
        except Exception as err:  # noqa: BLE001 - a renamed view or slider must not stop the bench
            print(f"{name:<44} not measured: {type(err).__name__}: {err}")
            continue
        print(f"{name:<44} median {1e3 * np.median(t):7.0f} ms   p95 {1e3 * np.percentile(t, 95):7.0f} ms   (n={t.size})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--skip-build", action="store_true")
    ap.add_argument("--skip-nbval", action="store_true")
    ap.add_argument("--skip-widgets", action="store_true")
    ap.add_argument("--keep", type=Path, help="build into this folder and keep it (default: a temporary one)")
    args = ap.parse_args()
    print(f"load average before: {' '.join(f'{x:.1f}' for x in os.getloadavg())}  ({os.cpu_count()} CPUs)")
    print(f"before this work: {BEFORE}")
    if not args.skip_build:
        if args.keep:
            shutil.rmtree(args.keep / "_build", ignore_errors=True)
            chapter_table(builds(args.keep))
        else:
            with tempfile.TemporaryDirectory(prefix="book-bench-") as tmp:
                chapter_table(builds(Path(tmp)))
    if not args.skip_nbval:
        nbval()
    if not args.skip_widgets:
        widgets()
    print(f"load average after:  {' '.join(f'{x:.1f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
