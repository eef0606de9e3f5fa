"""The actuator design evaluation over arrays of designs (SI units, °C).

:func:`evaluate_many` runs the one sizing, :func:`~.evaluate.size_designs`, over ``N`` design vectors at once
(the per-design :func:`~.evaluate.evaluate` is its case ``N = 1``), with the thermal network's batched steady
state (:func:`~suspension.machine.thermal.steady_state_many`), in chunks over threads: the analytic stage of
the optimiser and the search.

The batch path *finds*, the per-design path *reports*: :func:`to_design` re-evaluates one row with
:func:`~.evaluate.evaluate`. Where the two differ it is in the thermal fixed point's continuation only: the
batch settles an iterate without a physical solution on the converged fixed point of
:mod:`suspension.machine.thermal.batch` (below 400 °C), the per-design path by
:func:`~suspension.machine.thermal.steady_state`'s own continuation; a runaway design carries infinite
temperatures and copper loss (its thermal constraints are violated), never a sentinel value.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

from ..._validate import choice, finite, non_negative, positive
from .. import thermal_materials as mat
from ..design_topology import TOPOLOGIES
from ..magnets import grade
from ..thermal import BatchGeometry, BatchState, Cooling, steady_state_many
from .evaluate import AXIAL_RECOIL, _cooling, axial_field, evaluate, ring_field, size_designs
from .parameters import (
    AMBIENT,
    BOUNDS,
    CLEARANCE,
    END_LENGTH,
    FILL_FACTOR,
    FORCE,
    INSULATION,
    LINER,
    MAGNET,
    PEAK_SPEED,
    Design,
)

__all__ = ["AXIAL_RECOIL", "CHUNK", "DesignBatch", "axial_field", "evaluate_many", "ring_field", "to_design"]

CHUNK = 4096
"""Designs evaluated together (bounds the memory of the stacked conductance matrices)."""


@dataclass(frozen=True)
class DesignBatch:
    """``N`` evaluated designs: the fields of :class:`~suspension.machine.design.Design` as arrays of shape
    ``(N,)`` (``x`` ``(N, 6)``, ``constraints`` ``(N, 7)``), with the same names and units (m, kg, W, N, °C,
    A·turns), plus the inputs (``ambient`` °C, ``insulation``, ``speed`` m/s, the ``cooling_model``).

    ``runaway``: the converged fixed point of the thermal network has no steady state below 400 °C (the
    temperatures and the copper loss are then ``inf``); ``out_of_range``: an iterate of the fixed point had
    no physical solution (where the per-design path's first-iterate test stops); ``converged``: the fixed
    point met its tolerance.
    """

    topology: str
    cooling: str
    x: np.ndarray
    poles: np.ndarray
    coils: np.ndarray
    mover_radius: np.ndarray
    rod_radius: np.ndarray
    winding_inner: np.ndarray
    winding_outer: np.ndarray
    bore_radius: np.ndarray
    armature_radius: np.ndarray
    outer_diameter: np.ndarray
    length: np.ndarray
    pitch: np.ndarray
    magnet_length: np.ndarray
    pole_length: np.ndarray
    alpha: np.ndarray
    ampere_turns: np.ndarray
    current_density_rms: np.ndarray
    copper_loss: np.ndarray
    iron_loss: np.ndarray
    fixed_mass: np.ndarray
    moving_mass: np.ndarray
    total_mass: np.ndarray
    force: float
    winding_temperature: np.ndarray
    hot_spot: np.ndarray
    magnet_temperature: np.ndarray
    insulation_limit: float
    magnet_limit: float
    steel_flux_density: np.ndarray
    force_per_ampere_turn: np.ndarray
    constraints: np.ndarray
    feasible: np.ndarray
    magnet: str
    force_scale: float
    copper_loss_20: np.ndarray
    runaway: np.ndarray
    out_of_range: np.ndarray
    converged: np.ndarray
    ambient: float
    insulation: str
    speed: float
    cooling_model: Cooling

    def __len__(self) -> int:
        return int(self.x.shape[0])


_SCALARS = {"topology", "cooling", "force", "insulation_limit", "magnet_limit", "magnet", "force_scale", "ambient",
            "insulation", "speed", "cooling_model"}


def _concat(parts: list[DesignBatch]) -> DesignBatch:
    if len(parts) == 1:
        return parts[0]
    kw: dict[str, Any] = {f.name: (getattr(parts[0], f.name) if f.name in _SCALARS
                           else np.concatenate([getattr(p, f.name) for p in parts])) for f in fields(DesignBatch)}
    return DesignBatch(**kw)


def _design_vectors(topology: str, X) -> np.ndarray:
    """``X`` as an ``(N, 6)`` float array of finite vectors within :data:`~suspension.machine.design.BOUNDS`."""
    try:
        X = np.array(X, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("X must be an (N, 6) array of design vectors") from None
    if X.ndim == 1 and X.size == 6:
        X = X[None, :]
    if X.ndim != 2 or X.shape[1] != 6 or X.shape[0] == 0:
        raise ValueError(f"X must be an (N, 6) array of design vectors with N ≥ 1, got shape {X.shape}")
    if not np.all(np.isfinite(X)):
        raise ValueError("X must be finite")
    lo, hi = (np.array(b, dtype=float) for b in BOUNDS[topology])
    bad = np.flatnonzero(np.any((X < lo) | (X > hi), axis=1))
    if bad.size:
        raise ValueError(f"X must lie within BOUNDS[{topology!r}]; row {int(bad[0])} does not: {X[bad[0]].tolist()}")
    return X


def evaluate_many(topology: str, cooling: str | Cooling, X, force: float = FORCE, ambient: float = AMBIENT,
                  magnet: str = MAGNET, insulation: str = INSULATION, force_scale: float = 1.0,
                  speed: float = PEAK_SPEED, tol: float = 1e-6, max_iter: int = 200, workers: int = 1) -> DesignBatch:
    """Size and thermally check ``N`` design vectors at once (:func:`~suspension.machine.design.evaluate` over arrays).

    Parameters
    ----------
    topology : str
        One of :data:`~suspension.machine.design_topology.TOPOLOGIES`.
    cooling : str or Cooling
        One of :data:`~suspension.machine.thermal.COOLINGS` or a :class:`~suspension.machine.thermal.Cooling`.
    X : array_like
        N design vectors, shape (N, 6), ``[r_1 (m), t_c (m), τ (m), poles, p_1, p_2]`` within
        :data:`~suspension.machine.design.BOUNDS` (the pole count is rounded).
    force : float
        Continuous (RMS) force, N.
    ambient : float
        Air around the actuator, °C.
    magnet, insulation : str
        Magnet grade of the catalogue; insulation class (IEC 60085).
    force_scale : float
        Divides the analytical force per ampere-turn (the FEA correction).
    speed : float
        Bound of the mean speed for the iron loss, m/s.
    tol, max_iter
        The thermal fixed point's tolerance (K) and iteration limit (the per-design path's).
    workers : int
        Threads over chunks of designs (NumPy and SciPy's kernels release the GIL); results do not depend on it.

    Returns
    -------
    DesignBatch
        Per design: the armature ``r_3 = √(r_2² + Φ_pole/(2π B_a))`` (``B_a`` = 1.5 T), the coils
        ``⌈(n τ + stroke)/(τ/2)⌉`` rounded up to even, the ampere-turns ``N I = F/(n F'/(N I))``, the copper loss at
        20 °C ``P_20 = (coils/2) ρ_20 2π r_m (N I)²/(k_f A_slot)``, the iron-loss bound
        ``m_arm p_50 (v/(2τ)/50)``, the steady temperatures at the remanence ``B_r(T_magnet)`` (two passes from
        100 °C) and the constraints ``g ≤ 0``.
    """
    choice("topology", topology, TOPOLOGIES)
    cool = _cooling(cooling)
    force = positive("force", force)
    ambient = finite("ambient", ambient)
    if not -40 <= ambient <= 80:
        raise ValueError(f"ambient must be within -40…80 °C, got {ambient!r}")
    choice("insulation", insulation, tuple(mat.INSULATION_CLASSES))
    m = grade(magnet)
    force_scale = positive("force_scale", force_scale)
    speed = non_negative("speed", speed)
    positive("tol", tol)
    max_iter = int(positive("max_iter", max_iter))
    workers = int(positive("workers", workers))
    X = _design_vectors(topology, X)
    size = min(CHUNK, -(-X.shape[0] // workers))
    chunks = [X[i:i + size] for i in range(0, X.shape[0], size)]

    def run(chunk):
        return _evaluate_chunk(topology, cool, chunk, force, ambient, m, insulation, force_scale, speed, tol,
                               max_iter)

    if workers == 1 or len(chunks) == 1:
        return _concat([run(c) for c in chunks])
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return _concat(list(pool.map(run, chunks)))


def _evaluate_chunk(topology, cool, X, force, ambient, m, insulation, force_scale, speed, tol, max_iter):
    housing = cool.jacket_thickness if cool.kind == "water" else 0.0

    def thermal(tg: dict, p20: np.ndarray, pfe: np.ndarray) -> BatchState:
        g = BatchGeometry(winding_inner=tg["mover_radius"] + CLEARANCE, winding_outer=tg["bore_radius"] - LINER,
                          housing_thickness=housing, end_length=END_LENGTH, fill_factor=FILL_FACTOR, **tg)
        return steady_state_many(g, cool, p20, ambient, 20.0, pfe, tol=tol, max_iter=max_iter)

    r = size_designs(topology, cool, X, force, ambient, m, insulation, force_scale, speed, None, thermal)
    return DesignBatch(topology=topology, cooling=cool.kind, x=X, force=force, magnet=m.name, force_scale=force_scale,
                       ambient=ambient, insulation=insulation, speed=speed, cooling_model=cool, **r)


def to_design(batch: DesignBatch, i: int) -> Design:
    """Row ``i`` of a batch as the per-design path reports it: :func:`~suspension.machine.design.evaluate` on its
    vector with the batch's inputs (the batch finds, the per-design path reports)."""
    n = len(batch)
    if not isinstance(i, (int, np.integer)) or not -n <= int(i) < n:
        raise ValueError(f"i must be an integer row index within the batch of {n}, got {i!r}")
    return evaluate(batch.topology, batch.cooling_model, batch.x[int(i)], force=batch.force, ambient=batch.ambient,
                    magnet=batch.magnet, insulation=batch.insulation, force_scale=batch.force_scale,
                    speed=batch.speed)
