"""The lightest feasible design of a topology and cooling by batched search (SI units, °C).

:func:`search_designs` samples the bounds with a Latin hypercube and refines the lightest feasible samples by
:func:`pattern_search`, a batched compass-and-random-direction search that stops on the constraint boundary.
Every candidate is evaluated with :func:`~.batch.evaluate_many`, many designs per call.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..._validate import choice, positive
from ..design_topology import TOPOLOGIES
from ..thermal import Cooling
from .batch import DesignBatch, evaluate_many
from .parameters import BOUNDS, CONSTRAINT_NAMES

START_STEP = 0.05
"""First relative step of the pattern search, as a fraction of each bound's span (design choice)."""
MIN_STEP = 1e-4
"""Last relative step of the pattern search, as a fraction of each bound's span (a design choice; on six topology
and cooling pairs the lightest mass found lay within 0.1 % of a search down to 1e-6, with a third fewer
evaluations)."""
CAP_NAME = "demagnetisation"
"""Name of the extra constraint ``T_magnet ≤ magnet_cap`` a search may carry; the cap stands for the FEA
demagnetisation limit (:func:`~.refine.refine_cooling`)."""
ACTIVE = 1e-3
"""A constraint within this of zero binds (normalised as the constraints are, so 0.1 K for the thermal ones)."""


def admissible(b: DesignBatch, magnet_cap: float | None = None) -> np.ndarray:
    """Which designs of a batch keep every constraint and, with ``magnet_cap`` (°C), have magnets no hotter."""
    if magnet_cap is None:
        return b.feasible
    return b.feasible & (b.magnet_temperature <= magnet_cap)


def binding(b: DesignBatch, magnet_cap: float | None = None, i: int = 0) -> tuple[str, float]:
    """The constraints of design ``i`` that bind and the largest constraint value.

    The names (of :data:`~.parameters.CONSTRAINT_NAMES`, or :data:`CAP_NAME` for ``(T_magnet - magnet_cap)/100
    K``, the normalisation of the thermal constraints) of every constraint within :data:`ACTIVE` of the largest
    value, joined by ``" + "``, closest first.
    """
    g = list(b.constraints[i])
    names = list(CONSTRAINT_NAMES)
    if magnet_cap is not None:
        g.append((float(b.magnet_temperature[i]) - magnet_cap) / 100)
        names.append(CAP_NAME)
    top = max(g)
    order = sorted((j for j in range(len(g)) if g[j] >= top - ACTIVE), key=lambda j: -g[j])
    return " + ".join(names[j] for j in order), float(top)


@dataclass(frozen=True)
class Search:
    """A design found by :func:`search_designs`: its vector ``x``, the batch of one that evaluates it (``design``),
    the binding constraint (of :data:`~suspension.machine.design.CONSTRAINT_NAMES`) and its value ``margin``
    (≤ 0), the sampled start ``start`` (kg: ``start_mass``), the final relative step of the local search and the
    number of evaluations."""

    x: np.ndarray
    design: DesignBatch
    binding: str
    margin: float
    start: np.ndarray
    start_mass: float
    step: float
    evaluations: int

    @property
    def total_mass(self) -> float:
        return float(self.design.total_mass[0])


def pattern_search(topology: str, cooling: str | Cooling, X, seed: int = 16, min_step: float = MIN_STEP,
                   start_step: float = START_STEP, magnet_cap: float | None = None,
                   **kwargs) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """Refine feasible design vectors ``X`` (``(k, 6)``) to their constraint boundary, all starts in the same batches.

    Each round evaluates, around every start still moving, the compass points ``x ± s σ_j e_j`` (``σ_j`` the
    bound's span; ``s``, ``s/2``, ``s/4``, ``s/8``), one pole more and less, and 64 random directions at radius
    ``s``; a start moves to its lightest feasible lighter candidate, else its ``s`` halves, from ``start_step``
    down to ``min_step``. At the end every lighter neighbour at the last step violates a constraint (with
    ``magnet_cap``, °C, also ``T_magnet ≤ magnet_cap``: :func:`admissible`). ``kwargs`` go to
    :func:`~.batch.evaluate_many`. Returns the final vectors, their total masses (kg), their last steps and the
    number of evaluations. Deterministic for a ``seed``.
    """
    lo, hi = (np.array(b, dtype=float) for b in BOUNDS[topology])
    xs = np.array(X, dtype=float).reshape(-1, 6).copy()
    first = evaluate_many(topology, cooling, xs, **kwargs)
    if not admissible(first, magnet_cap).all():
        raise ValueError("X must hold feasible design vectors only")
    mass, evaluations = first.total_mass.copy(), len(first)
    span = hi - lo
    rng = np.random.default_rng(seed)
    step = np.full(len(xs), positive("start_step", start_step))
    min_step = positive("min_step", min_step)
    scales = np.array([1.0, 0.5, 0.25, 0.125])
    poles = np.zeros((2, 6))
    poles[:, 3] = (1.0, -1.0)
    while np.any(step >= min_step):
        moving = np.flatnonzero(step >= min_step)
        groups = []
        for k in moving:
            compass = (np.eye(6)[None, :, :] * (step[k] * scales[:, None, None] * span)).reshape(-1, 6)
            directions = rng.normal(size=(64, 6))
            directions *= step[k] * span / np.linalg.norm(directions, axis=1, keepdims=True)
            groups.append(np.clip(xs[k] + np.vstack([compass, -compass, poles, directions]), lo, hi))
        b = evaluate_many(topology, cooling, np.vstack(groups), **kwargs)
        evaluations += len(b)
        ok = admissible(b, magnet_cap)
        size = len(groups[0])
        for g, k in enumerate(moving):
            part = slice(g * size, (g + 1) * size)
            better = ok[part] & (b.total_mass[part] < mass[k] * (1 - 1e-12))
            if better.any():
                j = int(np.flatnonzero(better)[np.argmin(b.total_mass[part][better])])
                xs[k], mass[k] = groups[g][j], b.total_mass[part][j]
            else:
                step[k] /= 2
    return xs, mass, step, evaluations


def search_designs(topology: str, cooling: str | Cooling, n: int = 4096, seed: int = 16, refine: bool = True,
                   starts: int = 4, min_step: float = MIN_STEP, seeds=None, magnet_cap: float | None = None,
                   **kwargs) -> Search:
    """The lightest feasible design by sampling the bounds, then refined to its constraint boundary.

    ``n`` design vectors of a Latin hypercube (``scipy.stats.qmc``, ``seed``) over
    :data:`~suspension.machine.design.BOUNDS`, and any ``seeds`` (design vectors ``(k, 6)``, e.g. an earlier
    optimum), are evaluated at once; the ``starts`` lightest feasible ones are refined by :func:`pattern_search`
    (with ``refine``) and the lightest refined start is returned; ``magnet_cap`` (°C) adds ``T_magnet ≤
    magnet_cap`` to the constraints (:func:`admissible`). ``kwargs`` go to
    :func:`~.batch.evaluate_many` (force, ambient, magnet, force_scale, …). Deterministic for a ``seed``.
    """
    from scipy.stats import qmc

    choice("topology", topology, TOPOLOGIES)
    n = int(positive("n", n))
    if n > 1_000_000:
        raise ValueError(f"n must be at most 1 000 000, got {n}")
    starts = int(positive("starts", starts))
    min_step = positive("min_step", min_step)
    lo, hi = (np.array(b, dtype=float) for b in BOUNDS[topology])
    X = np.clip(qmc.scale(qmc.LatinHypercube(d=6, seed=seed).random(n), lo, hi), lo, hi)
    if seeds is not None:
        extra = np.array(seeds, dtype=float).reshape(-1, 6)
        if not np.all(np.isfinite(extra)):
            raise ValueError("seeds must be finite design vectors")
        X = np.vstack([np.clip(extra, lo, hi), X])
    batch = evaluate_many(topology, cooling, X, **kwargs)
    ok = admissible(batch, magnet_cap)
    if not ok.any():
        raise ValueError(f"n: no feasible design among {len(X)} samples of {topology} with this cooling; sample more")
    order = np.flatnonzero(ok)[np.argsort(batch.total_mass[ok], kind="stable")][:starts]
    xs, mass, evaluations = X[order].copy(), batch.total_mass[order].copy(), len(X)
    start, start_mass = xs[0].copy(), float(mass[0])
    step = np.full(len(xs), START_STEP)
    if refine:
        xs, mass, step, more = pattern_search(topology, cooling, xs, seed=seed, min_step=min_step,
                                              magnet_cap=magnet_cap, **kwargs)
        evaluations += more
    best = int(np.argmin(mass))
    final = evaluate_many(topology, cooling, xs[best][None, :], **kwargs)
    name, margin = binding(final, magnet_cap)
    return Search(x=xs[best].copy(), design=final, binding=name, margin=margin, start=start,
                  start_mass=start_mass, step=2 * float(step[best]), evaluations=evaluations + 1)
