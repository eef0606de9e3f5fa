"""Designs refined to their constraint boundary and corrected by the FEA to their force (SI units, °C).

The analytical field models of :mod:`.evaluate` are close to the nonlinear FEA but not equal to it (a few per cent
on the force per ampere-turn, the field's saturation and end effects). :func:`refine_cooling` therefore alternates
two stages until they agree:

1. **refine** — :func:`~.search.search_designs` (a Latin hypercube and a batched pattern search) finds, for every
   topology, the lightest design that keeps every constraint at the correction ``force_scale = 1`` (which divides
   the analytical force per ampere-turn); the lightest topology is taken. Later rounds refine *locally*
   (:func:`local_refine`) from the previous design at the new correction, so that the design moves continuously
   with the correction (a fresh global search may land in another local minimum, whose FEA ratio differs);
2. **correct** — :func:`~.verify.fea_force` re-solves that design by the FEA at its hot-magnet temperature; the
   correction becomes ``force_scale ← force_scale · F/F_FEA`` (the analytical force over the FEA force at the same
   ampere-turns), and the design is refined again at it.

It stops when the FEA force of the refined design is within :data:`FORCE_TOLERANCE` of the duty ``F``. The final
design is reported by the per-design path (:func:`~.evaluate.evaluate`: its thermal constraints), and its
demagnetisation margin at twice its current is computed by the FEA (:func:`~.verify.demag_margin`), as
:func:`~.verify.verify_one` does.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

from ..._validate import choice, positive
from ..design_topology import TOPOLOGIES
from ..thermal import COOLINGS, Cooling
from .batch import evaluate_many
from .evaluate import evaluate
from .parameters import BOUNDS, CONSTRAINT_NAMES, FORCE, Design
from .search import pattern_search, search_designs
from .verify import demag_margin, fea_force

FORCE_TOLERANCE = 0.005
"""Largest relative deviation of the refined design's FEA force from the duty's force (a *design* choice of
0.5 %, well above the FEA solver's own tolerance)."""
MAX_ROUNDS = 6
"""Refine-and-correct rounds before :func:`refine_cooling` gives up (it raises a ``ValueError``)."""


@dataclass(frozen=True)
class Round:
    """One refine-and-correct round: the correction it refined at, the design found (topology, total mass kg,
    binding constraint) and that design's FEA force (N)."""

    force_scale: float
    topology: str
    total_mass: float
    binding: str
    fea_force: float

    def as_dict(self) -> dict:
        return {"force_scale": self.force_scale, "topology": self.topology, "total_mass": self.total_mass,
                "binding": self.binding, "fea_force": self.fea_force}


@dataclass(frozen=True)
class Refined:
    """The refined, FEA-corrected design of one cooling (``design``: the per-design report with ``fea_force``,
    ``fea_ratio``, ``corrected`` and ``demag_margin``), its binding constraint and margin (≤ 0), the rounds it took,
    the analytic evaluations made and the wall time (s)."""

    cooling: str
    design: Design
    binding: str
    margin: float
    rounds: tuple
    evaluations: int
    seconds: float

    def as_dict(self) -> dict:
        return {"cooling": self.cooling, "binding": self.binding, "margin": self.margin,
                "rounds": [r.as_dict() for r in self.rounds], "evaluations": self.evaluations,
                "seconds": self.seconds}


LOCAL_RADIUS = 0.03
"""Half-width of the cloud around the previous design that :func:`local_refine` samples, as a fraction of each
bound's span (design choice)."""


def local_refine(topology: str, cooling: str | Cooling, x, force_scale: float, force: float = FORCE,
                 radius: float = LOCAL_RADIUS, samples: int = 1024, seed: int = 16) -> tuple[np.ndarray, str, float, int]:
    """The lightest feasible design near ``x`` at correction ``force_scale``, refined to its constraint boundary.

    ``samples`` vectors uniformly within ``x ± radius σ`` (``σ`` the bounds' spans, clipped to
    :data:`~.parameters.BOUNDS`) and ``x`` itself are evaluated (:func:`~.batch.evaluate_many`); the lightest
    feasible one starts :func:`~.search.pattern_search` with the step ``radius/2``. With no feasible sample the
    radius doubles (up to the whole span). Returns the vector, the binding constraint's name, its value (≤ 0) and
    the evaluations made (deterministic for a ``seed``).
    """
    lo, hi = (np.array(b, dtype=float) for b in BOUNDS[topology])
    x = np.asarray(x, dtype=float)
    rng = np.random.default_rng(seed)
    evaluations = 0
    while True:
        cloud = np.clip(x + radius * (hi - lo) * rng.uniform(-1, 1, size=(samples, 6)), lo, hi)
        X = np.vstack([x[None, :], cloud])
        b = evaluate_many(topology, cooling, X, force=force, force_scale=force_scale)
        evaluations += len(b)
        if b.feasible.any():
            break
        if radius >= 1:
            raise ValueError(f"x: no feasible {topology} design near it at force_scale {force_scale:.4f}")
        radius = min(2 * radius, 1.0)
    start = X[np.flatnonzero(b.feasible)[np.argmin(b.total_mass[b.feasible])]]
    xs, _, _, more = pattern_search(topology, cooling, start[None, :], seed=seed, start_step=radius / 2,
                                    force=force, force_scale=force_scale)
    final = evaluate_many(topology, cooling, xs, force=force, force_scale=force_scale)
    g = final.constraints[0]
    j = int(np.argmax(g))
    return xs[0], CONSTRAINT_NAMES[j], float(g[j]), evaluations + more + 1


def _lightest(cooling, topologies, scale: float, n: int, seed: int, seeds: dict, force: float):
    """The lightest boundary design over ``topologies`` at correction ``scale``: ``(topology, Search)``, plus the
    evaluations made. A topology with no feasible sample is skipped."""
    found, evaluations = [], 0
    for t in topologies:
        try:
            s = search_designs(t, cooling, n=n, seed=seed, seeds=seeds.get(t), force=force, force_scale=scale)
        except ValueError:
            continue
        evaluations += s.evaluations
        found.append((s.total_mass, t, s))
    if not found:
        raise ValueError(f"cooling: no feasible design of {tuple(topologies)} at force_scale {scale:.4f}")
    _, t, s = min(found, key=lambda f: f[0])
    return t, s, evaluations


def refine_cooling(cooling: str | Cooling, topologies=TOPOLOGIES, force: float = FORCE, n: int = 4096,
                   seed: int = 16, seeds: dict | None = None, tolerance: float = FORCE_TOLERANCE,
                   max_rounds: int = MAX_ROUNDS, demag: bool = True) -> Refined:
    """The lightest design of a cooling on its constraint boundary, FEA-corrected to ``force`` within ``tolerance``.

    Parameters
    ----------
    cooling : str or Cooling
        One of :data:`~suspension.machine.thermal.COOLINGS` or a :class:`~suspension.machine.thermal.Cooling`.
    topologies : sequence of str
        The topologies searched (:data:`~suspension.machine.design_topology.TOPOLOGIES`).
    force : float
        Continuous (RMS) force of the duty, N.
    n, seed
        Latin-hypercube samples per topology and search, and the seed (deterministic).
    seeds : dict, optional
        Extra starting vectors per topology (e.g. the optimiser's front), ``{topology: (k, 6) array}``.
    tolerance : float
        Largest ``|F_FEA/F - 1|`` accepted (relative).
    max_rounds : int
        Refine-and-correct rounds at most.
    demag : bool
        Compute the final design's demagnetisation margin (kA/m) at twice its current.

    Returns
    -------
    Refined
        The final design (``force_scale`` its correction, ``fea_force`` N within ``tolerance`` of ``force``) and
        every round.
    """
    t0 = time.perf_counter()
    kind = choice("cooling", cooling if isinstance(cooling, str) else str(getattr(cooling, "kind", "")), COOLINGS)
    topologies = tuple(choice("topologies", t, TOPOLOGIES) for t in topologies)
    if not topologies:
        raise ValueError("topologies must name at least one topology")
    force = positive("force", force)
    tolerance = positive("tolerance", tolerance)
    max_rounds = int(positive("max_rounds", max_rounds))
    seeds = {t: np.asarray(v, dtype=float).reshape(-1, 6) for t, v in (seeds or {}).items() if len(v)}
    scale, rounds, evaluations = 1.0, [], 0
    chosen: tuple | None = None
    topology, s, used = _lightest(cooling, topologies, scale, n, seed, seeds, force)
    x, binding, margin = s.x, s.binding, s.margin
    evaluations += used
    for k in range(max_rounds):
        if k:
            x, binding, margin, used = local_refine(topology, cooling, x, scale, force=force, seed=seed)
            evaluations += used
        d = evaluate(topology, cooling, x, force=force, force_scale=scale)
        f = fea_force(d)
        rounds.append(Round(scale, topology, d.total_mass, binding, f))
        if abs(f / force - 1) <= tolerance:
            chosen = (d, binding, margin, f)
            break
        scale *= force / f
    if chosen is None:
        raise ValueError(f"max_rounds: the FEA force of {kind} did not come within {tolerance:.1%} of {force:g} N "
                         f"in {max_rounds} rounds (last {rounds[-1].fea_force:.1f} N)")
    d, binding, margin, f = chosen
    d = replace(d, fea_force=f, fea_ratio=f / force, corrected=d.force_scale != 1.0)
    if demag:
        d = replace(d, demag_margin=demag_margin(d))
    return Refined(cooling=kind, design=d, binding=binding, margin=margin, rounds=tuple(rounds),
                   evaluations=evaluations, seconds=time.perf_counter() - t0)
