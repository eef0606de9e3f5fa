"""H∞ output-feedback controllers for the active quarter car, with python-control and SLICOT
(SI units; the controller's own output is in kN, as in the MathWorks example).

The design problem is the one of MathWorks' "Robust Control of an Active Suspension" example
(MathWorks, Robust Control Toolbox): the controller measures suspension deflection ``sd`` (m)
and body acceleration ``ab`` (m/s²) and commands the actuator ``u`` (kN) through its first-order
lag. The generalised plant weights

* the road ``r = 0.07 d1`` (m per unit disturbance),
* the actuator effort ``e1 = 0.8 (s + 50)/(s + 500) u``,
* the travel ``e2 = β / H(s) · sd`` with the handling target ``H(s) = 0.04 (s/8 + 1)/(s/80 + 1)``,
* the comfort ``e3 = (1 - β) / C(s) · ab`` with the comfort target ``C(s) = 0.4 (s/0.45 + 1)/(s/150 + 1)``,
* sensor noises ``0.01 d2`` on ``sd`` and ``0.5 d3`` on ``ab``;

``β`` = 0.01 favours comfort, 0.99 handling (road holding and travel), 0.5 balances them.

Synthesis. python-control's :func:`control.hinfsyn` calls SLICOT ``SB10AD``; on this problem
(python-control 0.10.2, slycot 0.7.1) the ``γ`` it reports and the H∞ norm of the closed loop its
controller actually gives disagree (for β = 0.01 it reports 0.30 and the loop has 1.88). We
therefore bisect on ``γ`` ourselves with SLICOT ``SB10FD`` (the controller for a *fixed* ``γ``)
and accept a ``γ`` only when the closed loop it gives is stable and its H∞ norm, computed by
:func:`control.system_norm`, is at most ``γ``: the reported ``γ`` is the verified norm.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .._extras import ensure
from .._validate import finite, positive
from ..vehicle.quarter_car import TABLE_I, QuarterCar, state_space
from .control_laws import Controller

ensure("control", "slycot", extra="control")

ROAD_WEIGHT = 0.07
SD_NOISE = 0.01
AB_NOISE = 0.5
KN = 1000.0


def _tf(num, den):
    import control as ct

    return ct.tf(num, den)


def weights(beta: float):
    """The example's weights for trade-off ``β`` (0 < β < 1): ``(Wact, Wsd, Wab)`` as transfer functions."""
    b = finite("beta", beta)
    if not 0.0 < b < 1.0:
        raise ValueError(f"beta must lie strictly between 0 and 1, got {beta!r}")
    handling = 0.04 * _tf([1 / 8, 1], [1 / 80, 1])
    comfort = 0.4 * _tf([1 / 0.45, 1], [1 / 150, 1])
    return 0.8 * _tf([1, 50], [1, 500]), b / handling, (1 - b) / comfort


def inner_plant(params: QuarterCar, plant_kind: str, bandwidth: float, inner_damping: float = 0.0):
    """The quarter car with its actuator as a python-control system, inputs ``[r (m), u (kN)]``,
    outputs ``[sd (m), ab (m/s²)]``.

    The actuator force follows ``Ḟ = ω_a (F* - F)`` with ``F* = 1000 u - b_i (ż_s - ż_u)``: ``b_i`` =
    ``inner_damping`` (N·s/m) is a damping the drive adds in an inner loop (the electromagnetic
    suspension has no physical damper, paper eqs (4)–(6)); ``plant_kind`` ``"passive"`` has a physical
    damper ``b_s`` instead (the MathWorks quarter car).
    """
    import control as ct

    w = positive("bandwidth", bandwidth)
    p = state_space(params, plant_kind)
    A = np.zeros((5, 5)); B = np.zeros((5, 2))
    A[:4, :4] = p.A
    A[:4, 4] = p.B[:, 1]
    A[4, 2], A[4, 3] = -w * inner_damping, w * inner_damping
    A[4, 4] = -w
    B[:4, 0] = p.B[:, 0]
    B[4, 1] = w * KN
    C = np.zeros((2, 5)); D = np.zeros((2, 2))
    C[0, 0], C[0, 1] = 1.0, -1.0
    C[1] = A[2]
    return ct.ss(A, B, C, D, inputs=["r", "u"], outputs=["sd", "ab"], name="car")


def generalized_plant(params: QuarterCar, plant_kind: str, bandwidth: float, beta: float, inner_damping: float = 0.0):
    """The weighted interconnection: inputs ``[d1, d2, d3, u]``, outputs ``[e1, e2, e3, y1, y2]``."""
    import control as ct

    car = inner_plant(params, plant_kind, bandwidth, inner_damping)
    wact, wsd, wab = weights(beta)
    blocks = [car,
              ct.ss([], [], [], [[ROAD_WEIGHT]], inputs="d1", outputs="r", name="Wroad"),
              ct.tf2ss(wact, inputs="u", outputs="e1", name="Wact"),
              ct.tf2ss(wsd, inputs="sd", outputs="e2", name="Wsd"),
              ct.tf2ss(wab, inputs="ab", outputs="e3", name="Wab"),
              ct.ss([], [], [], [[SD_NOISE]], inputs="d2", outputs="n2", name="Wd2"),
              ct.ss([], [], [], [[AB_NOISE]], inputs="d3", outputs="n3", name="Wd3"),
              ct.summing_junction(["sd", "n2"], "y1"), ct.summing_junction(["ab", "n3"], "y2")]
    return ct.interconnect(blocks, inplist=["d1", "d2", "d3", "u"], outlist=["e1", "e2", "e3", "y1", "y2"])


@dataclass(frozen=True)
class HinfResult:
    """A verified H∞ design: controller ``K`` (python-control StateSpace, ``[sd, ab] → u`` kN),
    the generalised plant ``P``, the verified closed-loop H∞ norm ``gamma``, the bisection's number of
    ``SB10FD`` calls, and for comparison the ``γ`` :func:`control.hinfsyn` reports with the norm its
    own controller achieves (``nan`` unless requested)."""

    K: object
    P: object
    gamma: float
    calls: int
    hinfsyn_gamma: float = float("nan")
    hinfsyn_norm: float = float("nan")


def closed_loop_norm(P, K) -> float:
    """H∞ norm of the lower LFT of ``P`` and ``K`` (``inf`` if unstable), by :func:`control.system_norm`."""
    import control as ct

    cl = P.lft(K)
    if cl.nstates and np.max(cl.poles().real) >= 0:
        return float("inf")
    return float(ct.system_norm(cl, p="inf"))


def synthesize(P, nmeas: int = 2, ncon: int = 1, rtol: float = 1e-3, gamma_max: float = 100.0,
               compare_hinfsyn: bool = False) -> HinfResult:
    """Bisection on ``γ`` with SLICOT ``SB10FD``, each candidate verified by the closed loop's own norm.

    The search starts at ``γ`` = 10 (raised tenfold while infeasible, up to ``gamma_max`` ≤ 1e6) and halves
    the bracket until its relative width is ``rtol``.
    Raises ``ValueError`` if no stabilising controller exists below ``gamma_max``.
    """
    import control as ct
    from slycot import sb10fd

    rtol = positive("rtol", rtol)
    hi = positive("gamma_max", gamma_max)
    if hi > 1e6 or rtol < 1e-6:
        raise ValueError("gamma_max must be at most 1e6 and rtol at least 1e-6 (the bisection is capped at 60 steps)")
    n, m, p = P.nstates, P.ninputs, P.noutputs

    def attempt(g):
        try:
            out = sb10fd(n, m, p, ncon, nmeas, g, P.A, P.B, P.C, P.D)
        except Exception:  # noqa: BLE001 - SLICOT signals infeasibility by raising
            return None
        K = ct.ss(out[0], out[1], out[2], out[3])
        nrm = closed_loop_norm(P, K)
        return (K, nrm) if nrm <= g * (1 + 1e-6) else None

    top, hi = hi, min(hi, 10.0)
    best, calls = attempt(hi), 1
    while best is None and hi < top:
        lo_fail = hi
        hi = min(top, 10.0 * hi)
        best, calls = attempt(hi), calls + 1
    if best is None:
        raise ValueError(f"no stabilising H∞ controller with γ ≤ {top:g} for this plant and these weights")
    lo = lo_fail if calls > 1 else 0.0
    while hi - lo > rtol * hi and calls < 60:
        g = 0.5 * (lo + hi)
        got = attempt(g)
        calls += 1
        if got is None:
            lo = g
        else:
            hi, best = g, got
    K, nrm = best
    hg = hn = float("nan")
    if compare_hinfsyn:
        K0, _, g0, _ = ct.hinfsyn(P, nmeas, ncon)
        hg, hn = float(g0), closed_loop_norm(P, K0)
    return HinfResult(K=K, P=P, gamma=nrm, calls=calls, hinfsyn_gamma=hg, hinfsyn_norm=hn)


def as_controller(result: HinfResult, params: QuarterCar, plant_kind: str, inner_damping: float = 0.0,
                  name: str = "hinf", description: str = "") -> Controller:
    """The H∞ controller as a :class:`~suspension.system.control_laws.Controller` (output in N).

    Its inputs are the measurement vector ``m = [z_s, z_u, ż_s, ż_u, z_r, F]``: ``sd = z_s - z_u`` and
    ``ab = a_s`` (which contains ``F``); the inner damping is added to ``D``.
    """
    p = state_space(params, plant_kind)
    M = np.zeros((2, 6))
    M[0, 0], M[0, 1] = 1.0, -1.0
    M[1, :4] = p.A[2]
    M[1, 5] = p.B[2, 1]
    K = result.K
    Ak, Bk, Ck, Dk = (np.asarray(X, dtype=float) for X in (K.A, K.B, K.C, K.D))
    D = KN * Dk @ M
    D[0, 2] -= inner_damping
    D[0, 3] += inner_damping
    return Controller(name, Ak, Bk @ M, KN * Ck, D, description, {"gamma": result.gamma, "result": result})


def hinf(params: QuarterCar = TABLE_I, beta: float = 0.5, bandwidth: float | None = None,
         inner_damping: float | None = None) -> Controller:
    """H∞ controller for the paper's electromagnetic suspension (plant eqs (4)–(5), no damper).

    The example's weights (``β``, see the module docstring) on the Table I quarter car; the actuator
    lag is the drive's current loop (``bandwidth`` rad/s, default
    :attr:`suspension.system.control_energy.Drive.bandwidth` of the prototype) and the drive adds
    ``inner_damping`` (default ``b_s`` of Table I) in an inner loop, as force law (6) does. *Design*.
    """
    from .control_energy import Drive

    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    weights(beta)  # validates beta
    w = Drive.from_design().bandwidth if bandwidth is None else positive("bandwidth", bandwidth)
    b = params.damping if inner_damping is None else finite("inner_damping", inner_damping)
    if b < 0:
        raise ValueError(f"inner_damping must be non-negative, got {inner_damping!r}")
    return _hinf(params, float(beta), w, b)


@lru_cache(maxsize=32)
def _hinf(params: QuarterCar, beta: float, w: float, b: float) -> Controller:
    P = generalized_plant(params, "plant", w, beta, b)
    res = synthesize(P)
    return as_controller(res, params, "plant", b, "hinf",
                         f"H∞, MathWorks weights, β = {beta:g}, inner damping {b:.0f} N·s/m, "
                         f"ω_a = {w:.0f} rad/s; verified γ = {res.gamma:.2f}")
