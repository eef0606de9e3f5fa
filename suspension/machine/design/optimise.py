"""The optimiser: pymoo's NSGA-II (blank2020) for the Pareto front of total mass against copper loss.

Each generation is evaluated as one call of :func:`~.batch.evaluate_many` (pymoo's vectorised problem), the front's
members are then reported by the per-design :func:`~.evaluate.evaluate`. Deterministic for a seed; the
minimum-mass design is the front's lightest feasible member.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..._extras import require
from ..._validate import choice, positive
from ..design_topology import TOPOLOGIES
from ..thermal import COOLINGS, Cooling
from ..thermal_materials import winding_limit
from .batch import DesignBatch, evaluate_many
from .evaluate import evaluate
from .parameters import (
    AMBIENT,
    BOUNDS,
    CONSTRAINT_NAMES,
    FORCE,
    RUNAWAY_LOSS_FACTOR,
    RUNAWAY_RANK_TEMPERATURE,
    THERMAL_CONSTRAINTS,
    Design,
)


@dataclass(frozen=True)
class Front:
    """A Pareto front (mass vs copper loss) of one topology and cooling, lightest first, and its run time (s)."""

    topology: str
    cooling: str
    designs: tuple
    seconds: float
    evaluations: int

    @property
    def lightest(self) -> Design | None:
        return self.designs[0] if self.designs else None


def batch_objectives(b: DesignBatch) -> tuple[np.ndarray, np.ndarray]:
    """The optimiser's objectives ``(N, 2)`` (total mass kg, copper loss W) and constraints ``(N, 7)`` of a batch,
    ranked as :func:`~.parameters.ranked_constraints` ranks one design: a runaway design's thermal constraints at
    :data:`~.parameters.RUNAWAY_RANK_TEMPERATURE` against its limits and its loss
    :data:`~.parameters.RUNAWAY_LOSS_FACTOR` times its loss at 20 °C (finite values a ranking can order)."""
    G = b.constraints.copy()
    limits = np.array([winding_limit(b.insulation), b.insulation_limit, b.magnet_limit])
    G[np.ix_(b.runaway, np.arange(G.shape[1])[THERMAL_CONSTRAINTS])] = (RUNAWAY_RANK_TEMPERATURE - limits) / 100
    loss = np.where(b.runaway, RUNAWAY_LOSS_FACTOR * b.copper_loss_20, b.copper_loss)
    return np.column_stack([b.total_mass, loss]), G


def optimise(topology: str, cooling: str | Cooling, pop_size: int = 40, generations: int = 40, seed: int = 16,
             ambient: float = AMBIENT, force: float = FORCE) -> Front:
    """Pareto front of total mass against copper loss by NSGA-II (pymoo), deterministic for a ``seed``.

    The design vector is real-coded (the pole count is rounded inside the evaluation); every generation is one
    :func:`~.batch.evaluate_many` call (:func:`batch_objectives`); constraints are
    those of :data:`CONSTRAINT_NAMES` (a runaway design is ranked by
    :func:`~.parameters.ranked_constraints` and charged :data:`~.parameters.RUNAWAY_LOSS_FACTOR` times its
    loss at 20 °C). ``cooling`` is a name of :data:`~suspension.machine.thermal.COOLINGS` or a
    :class:`~suspension.machine.thermal.Cooling` with other parameters. Returns the feasible non-dominated
    designs, lightest first.
    """
    require("pymoo", extra="design")
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import Problem as PymooProblem
    from pymoo.optimize import minimize

    choice("topology", topology, TOPOLOGIES)
    kind = choice("cooling", cooling if isinstance(cooling, str) else cooling.kind, COOLINGS)
    pop_size = int(positive("pop_size", pop_size))
    generations = int(positive("generations", generations))
    if pop_size * generations > 20000:
        raise ValueError(f"pop_size × generations = {pop_size * generations}; the limit is 20000 evaluations")
    lo, hi = (np.array(b, dtype=float) for b in BOUNDS[topology])
    count = [0]

    class Problem(PymooProblem):
        def __init__(self):
            super().__init__(n_var=6, n_obj=2, n_ieq_constr=len(CONSTRAINT_NAMES), xl=lo, xu=hi)

        def _evaluate(self, X, out, *args, **kwargs):
            b = evaluate_many(topology, cooling, np.clip(X, lo, hi), force=force, ambient=ambient)
            count[0] += len(b)
            out["F"], out["G"] = batch_objectives(b)

    t0 = time.perf_counter()
    res = minimize(Problem(), NSGA2(pop_size=pop_size), ("n_gen", generations), seed=seed, verbose=False)
    seconds = time.perf_counter() - t0
    designs = []
    if res.X is not None:
        X = np.atleast_2d(res.X)
        for x in X:
            d = evaluate(topology, cooling, x, force=force, ambient=ambient)
            if d.feasible:
                designs.append(d)
    designs.sort(key=lambda d: (d.total_mass, d.copper_loss))
    return Front(topology, kind, tuple(designs), seconds, count[0])

