"""Benchmark (prints figures, no pass/fail) of the batched analytic stage of the design evaluation, in one run.

* the per-design path, :func:`suspension.machine.design.evaluate`, on a few hundred random designs spread over
  the three topologies × three coolings;
* :func:`suspension.machine.design.batch.evaluate_many` on 10 000 and 100 000 random designs spread the same
  way, with one and with two worker threads;
* their ratio (evaluations per second of the batch over the per-design path, measured in this run);
* the analytic stage of a study of chapter 6's size: pymoo's NSGA-II with the population evaluated as one batch
  per generation, for every topology × cooling, at the ``LIGHT`` and ``FULL`` settings of
  :mod:`suspension.machine.design` (no FEA verification), and the same number of evaluations as one batch.

Wall-clock (``time.perf_counter``) and process CPU time (``time.process_time``, all threads) are both printed:
on a shared machine the wall figure is a load figure, and CPU seconds per evaluation say what the work costs
(two free cores give about twice the one-core CPU rate). Compare ratios measured in one run.

    PYTHONPATH=. python bench/design_batch_bench.py [--per-design 270] [--sizes 10000 100000] [--no-study]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from suspension.machine import design as dz
from suspension.machine.design.batch import evaluate_many
from suspension.machine.design_topology import TOPOLOGIES
from suspension.machine.thermal import COOLINGS

PAIRS = [(t, c) for t in TOPOLOGIES for c in COOLINGS]


def random_designs(n: int, seed: int = 16) -> dict:
    """``n`` design vectors uniform in the bounds, split evenly over topology × cooling."""
    rng = np.random.default_rng(seed)
    out = {}
    for k, (t, c) in enumerate(PAIRS):
        m = n // len(PAIRS) + (1 if k < n % len(PAIRS) else 0)
        lo, hi = (np.array(b, dtype=float) for b in dz.BOUNDS[t])
        out[(t, c)] = lo + rng.random((m, 6)) * (hi - lo)
    return out


def timed(fn):
    w, c = time.perf_counter(), time.process_time()
    fn()
    return time.perf_counter() - w, time.process_time() - c


def per_design(n: int) -> tuple[float, float]:
    sets = random_designs(n, seed=1)
    wall, cpu = timed(lambda: [dz.evaluate(t, c, x) for (t, c), X in sets.items() for x in X])
    return n / wall, n / cpu


def batched(n: int, workers: int) -> tuple[float, float, int]:
    sets = random_designs(n)
    feasible = []
    wall, cpu = timed(lambda: feasible.extend(int(evaluate_many(t, c, X, workers=workers).feasible.sum())
                                              for (t, c), X in sets.items()))
    return n / wall, n / cpu, sum(feasible)


def nsga_stage(pop_size: int, generations: int, seed: int = 16) -> tuple[float, float, int, dict]:
    """NSGA-II over every topology × cooling with one ``evaluate_many`` call per generation (analytic stage only)."""
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import Problem
    from pymoo.optimize import minimize

    class BatchProblem(Problem):
        """Mass and copper loss, the seven constraints; the population evaluated as one batch."""

        def __init__(self, topology: str, cooling: str):
            self.topology, self.cooling, self.count = topology, cooling, 0
            self.lo, self.hi = (np.array(b, dtype=float) for b in dz.BOUNDS[topology])
            super().__init__(n_var=6, n_obj=2, n_ieq_constr=len(dz.CONSTRAINT_NAMES), xl=self.lo, xu=self.hi)

        def batch(self, X):
            return evaluate_many(self.topology, self.cooling, np.clip(X, self.lo, self.hi))

        def _evaluate(self, X, out, *args, **kwargs):
            b = self.batch(X)
            self.count += len(b)
            big = np.finfo(float).max / 1e6                # runaway (inf): a finite stand-in for pymoo's sorting
            out["F"] = np.minimum(np.column_stack([b.total_mass, b.copper_loss]), big)
            out["G"] = np.minimum(b.constraints, big)

    count = [0]
    lightest: dict = {}

    def run():
        for t, c in PAIRS:
            problem = BatchProblem(t, c)
            res = minimize(problem, NSGA2(pop_size=pop_size), ("n_gen", generations), seed=seed, verbose=False)
            count[0] += problem.count
            if res.X is not None:
                b = problem.batch(np.atleast_2d(res.X))
                if b.feasible.any():
                    lightest[(t, c)] = float(b.total_mass[b.feasible].min())

    wall, cpu = timed(run)
    return wall, cpu, count[0], lightest


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--per-design", type=int, default=270)
    ap.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000])
    ap.add_argument("--no-study", action="store_true")
    a = ap.parse_args()
    print(f"cores visible: {os.cpu_count()}, load average {os.getloadavg()[0]:.1f} (wall figures are load figures)")
    pw, pc = per_design(a.per_design)
    print(f"per-design evaluate, {a.per_design} designs: {pw:8.1f}/s wall, {pc:8.1f}/s CPU")
    for n in a.sizes:
        for workers in (1, 2):
            bw, bc, nf = batched(n, workers)
            print(f"evaluate_many, {n:>6} designs, {workers} thread(s): {bw:9.0f}/s wall ({bw / pw:6.0f}× per-design), "
                  f"{bc:9.0f}/s CPU ({bc / pc:6.0f}×); {nf} feasible")
    print(f"load average now {os.getloadavg()[0]:.1f}")
    if a.no_study:
        return
    for label, args in (("LIGHT", dz.LIGHT), ("FULL", dz.FULL)):
        wall, cpu, count, lightest = nsga_stage(args["pop_size"], args["generations"])
        print(f"NSGA-II analytic stage, {label} {args}: {count} evaluations in {wall:.1f} s wall ({cpu:.1f} s CPU), "
              f"{count / wall:.0f}/s; at the per-design rate of this run: {count / pw:.0f} s")
        print("   lightest feasible front member (kg): " + ", ".join(f"{t}/{c} {m:.2f}"
                                                                    for (t, c), m in sorted(lightest.items())))
        n = args["pop_size"] * args["generations"] * len(PAIRS)
        bw, bc, _ = batched(n, 2)
        print(f"   the same {n} evaluations as one batch per front (2 threads): {n / bw:.2f} s wall, {n / bc:.2f} s CPU")
    print(f"load average now {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
