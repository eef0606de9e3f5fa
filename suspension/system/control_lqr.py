"""Linear-quadratic regulator (LQR) for the active quarter car, with python-control (SI units).

The design model is the plant of paper eqs (4)–(5) in the states
``x' = [z_s - z_u, z_u - z_r, ż_s, ż_u]`` (m, m, m/s, m/s), the actuator force ``F`` (N) as the
control and the road *velocity* ``ż_r`` (m/s) as the disturbance. An ISO 8608 road of waviness
``w = 2`` has a displacement PSD ∝ ``n⁻²``, i.e. a white road velocity: for such roads this LQR is
exactly the controller that minimises the expected cost

    J = E[ q_a a_s² + q_t (z_s - z_u)² + q_w F_t² + r F² ]

with body acceleration ``a_s`` (m/s²), suspension travel, dynamic tyre load ``F_t = k_t(z_r - z_u)``
(N) and actuator force (Hrovat 1997). Because ``a_s`` contains ``F`` the cost has a cross term
``N``; ``R = q_a/m_s² + r > 0`` even for ``r = 0``.

:func:`lqr_design` solves the Riccati equation with :func:`control.lqr` (python-control,
Fuller et al. 2021); the tests check it against :func:`scipy.linalg.solve_continuous_are`.
The state feedback assumes every state is measured (the tyre deflection ``z_u - z_r`` in practice
comes from an observer); the actuator lag is not in the design model and is added when the loop is
closed (:func:`suspension.system.control_laws.closed_loop`).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
from scipy.linalg import solve_continuous_are, solve_continuous_lyapunov

from .._extras import ensure
from .._validate import non_negative, positive
from ..vehicle.quarter_car import TABLE_I, QuarterCar, state_space
from .control_laws import Controller, static_law
from .corner_static import PAYLOAD, static_sag

ensure("control", extra="control")

DESIGN_STATES = ("z_s - z_u", "z_u - z_r", "v_s", "v_u")

# x' = T x + t_r z_r
_T = np.array([[1.0, -1.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
_T_R = np.array([0.0, -1.0, 0.0, 0.0])


@dataclass(frozen=True)
class LQRWeights:
    """Weights of the LQR cost, each per square of its quantity's SI unit.

    Parameters
    ----------
    comfort : float
        ``q_a`` on body acceleration, 1/(m/s²)².
    travel : float
        ``q_t`` on suspension travel, 1/m².
    tyre : float
        ``q_w`` on dynamic tyre load, 1/N².
    force : float
        ``r`` on actuator force, 1/N².

    Notes
    -----
    The defaults are our design (not from the paper): acceleration counted per 1 m/s², travel
    per 80 mm, tyre load per 1.5 kN and force per 2 kN — on a class C road at 72 km/h this lowers
    ``a_w`` by about a quarter against the passive car for about a quarter more tyre load.
    """

    comfort: float = 1.0
    travel: float = 1.0 / 0.08 ** 2
    tyre: float = 1.0 / 1500.0 ** 2
    force: float = 1.0 / 2000.0 ** 2

    def __post_init__(self) -> None:
        for name in ("comfort", "travel", "tyre", "force"):
            object.__setattr__(self, name, non_negative(name, getattr(self, name)))
        if self.comfort == 0 and self.force == 0:
            raise ValueError("comfort and force weights cannot both be zero: the force would be unbounded")


@dataclass(frozen=True)
class LQRDesign:
    """Result of :func:`lqr_design` (matrices in the design states :data:`DESIGN_STATES`, SI units).

    ``A, B, G`` the design model (``ẋ' = A x' + B F + G ż_r``), ``Q, R, N`` the cost,
    ``K`` the gain (``F = -K x'``, N per state unit), ``P`` the Riccati solution, ``poles`` of ``A - BK``.
    """

    A: np.ndarray
    B: np.ndarray
    G: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    N: np.ndarray
    K: np.ndarray
    P: np.ndarray
    poles: np.ndarray
    weights: LQRWeights


def design_model(params: QuarterCar = TABLE_I) -> tuple[np.ndarray, ...]:
    """``(A', B', G, Cz, Dz)`` of the LQR design model: dynamics in :data:`DESIGN_STATES` and the
    unweighted cost outputs ``[a_s, z_s - z_u, F_t, F] = Cz x' + Dz F``."""
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    p = state_space(params, "plant")
    Ti = np.linalg.inv(_T)
    A = _T @ p.A @ Ti
    road = _T @ (p.B[:, 0] - p.A @ Ti @ _T_R)
    if not np.allclose(road, 0.0, atol=1e-9 * max(1.0, np.abs(p.A).max())):
        raise RuntimeError("the road should enter the design model through ż_r only")  # model invariant
    B = (_T @ p.B[:, 1])[:, None]
    G = _T_R[:, None].copy()
    rows = [p.output_index(o) for o in ("a_s", "deflection", "tyre_load")]
    Cz = np.vstack([p.C[rows] @ Ti, np.zeros((1, 4))])
    Dz = np.vstack([p.D[rows, 1:2], [[1.0]]])
    return A, B, G, Cz, Dz


def cost_matrices(params: QuarterCar, weights: LQRWeights) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(Q, R, N)`` of ``J = E[x'ᵀQx' + 2x'ᵀN F + F R F]`` for the weights (SI units)."""
    _, _, _, Cz, Dz = design_model(params)
    W = np.diag([weights.comfort, weights.travel, weights.tyre, weights.force])
    return Cz.T @ W @ Cz, Dz.T @ W @ Dz, Cz.T @ W @ Dz


@lru_cache(maxsize=256)
def lqr_design(params: QuarterCar = TABLE_I, weights: LQRWeights = LQRWeights()) -> LQRDesign:
    """Solve the LQR problem with :func:`control.lqr` (python-control); see the module docstring."""
    import control as ct

    if not isinstance(weights, LQRWeights):
        raise ValueError("weights must be an LQRWeights")
    A, B, G, _, _ = design_model(params)
    Q, R, N = cost_matrices(params, weights)
    try:
        with warnings.catch_warnings():
            # slycot flags a solution it could not scale well (light wheel, soft spring, little damping):
            # then SciPy's Schur-method solver answers instead, and either way the residual is checked below
            warnings.simplefilter("error", UserWarning)
            K, P, poles = ct.lqr(A, B, Q, R, N)
    except UserWarning:
        P = solve_continuous_are(A, B, Q, R, s=N)
        K = np.linalg.solve(R, B.T @ P + N.T)
        poles = np.linalg.eigvals(A - B @ K)
    P = np.asarray(P, float)
    K = np.asarray(K, float)
    residual = A.T @ P + P @ A - (P @ B + N) @ K + Q
    if not np.all(np.isfinite(P)) or np.abs(residual).max() > 1e-6 * max(1.0, np.abs(Q).max(), np.abs(A.T @ P).max()):
        raise ValueError(f"the LQR Riccati equation has no accurate solution for this car and weights "
                         f"(relative residual {np.abs(residual).max() / max(1.0, np.abs(A.T @ P).max()):.1e})")
    return LQRDesign(A=A, B=B, G=G, Q=Q, R=R, N=N, K=np.asarray(K, float), P=np.asarray(P, float),
                     poles=np.asarray(poles), weights=weights)


def lqr(params: QuarterCar = TABLE_I, weights: LQRWeights = LQRWeights()) -> Controller:
    """The LQR state feedback as a :class:`~suspension.system.control_laws.Controller`, ``F* = -K x'`` (N)."""
    d = lqr_design(params, weights)
    Dx = -d.K[0] @ _T
    Dr = float(-d.K[0] @ _T_R)
    gains = {"z_s": Dx[0], "z_u": Dx[1], "v_s": Dx[2], "v_u": Dx[3], "z_r": Dr}
    k = d.K[0]
    desc = (f"F* = -K x', K = [{k[0]:.0f} N/m, {k[1]:.0f} N/m, {k[2]:.0f} N·s/m, {k[3]:.0f} N·s/m] on "
            f"[z_s-z_u, z_u-z_r, ż_s, ż_u]")
    return static_law("lqr", gains, desc, {"design": d})


def expected_cost(params: QuarterCar, weights: LQRWeights, K: np.ndarray, intensity: float = 1.0) -> float:
    """``J`` of the feedback ``F = -K x'`` (ideal actuator) under white ``ż_r`` of two-sided intensity
    ``intensity`` (m²/s), from the closed-loop Lyapunov equation ``A_c Σ + Σ A_cᵀ + G W Gᵀ = 0``:
    ``J = tr((Cz - Dz K) Σ (Cz - Dz K)ᵀ diag(q))``. Raises ``ValueError`` for an unstable loop."""
    A, B, G, Cz, Dz = design_model(params)
    K = np.atleast_2d(np.asarray(K, dtype=float))
    if K.shape != (1, 4) or not np.all(np.isfinite(K)):
        raise ValueError("K must be 4 finite gains")
    Ac = A - B @ K
    if np.max(np.linalg.eigvals(Ac).real) >= 0:
        raise ValueError("the feedback K does not stabilise the quarter car")
    S = solve_continuous_lyapunov(Ac, -G @ G.T * positive("intensity", intensity))
    Ce = Cz - Dz @ K
    W = np.diag([weights.comfort, weights.travel, weights.tyre, weights.force])
    return float(np.trace(Ce @ S @ Ce.T @ W))


LEVELLING_SAG = 0.09
"""Largest static sag under :data:`~suspension.system.corner_static.PAYLOAD` a levelled LQR may have, m — half the
prototype's 180 mm stroke (paper Table VI), so that a loaded car keeps half its travel each way (*design*)."""


def levelled_weights(params: QuarterCar = TABLE_I, weights: LQRWeights = LQRWeights(), payload: float = PAYLOAD,
                     max_sag: float = LEVELLING_SAG) -> LQRWeights:
    """``weights`` with the travel weight raised just enough that the LQR's static sag under ``payload`` (kg)
    is at most ``max_sag`` (m); ``weights`` unchanged if they already keep it.

    The deflection gain of an LQR tuned for comfort is negative (it cancels part of ``k_s``, so the body sags
    more under a load); a larger travel weight ``q_t`` raises it. The factor on ``q_t`` is bracketed by decades
    from 1 up (at most 10⁸), then found by bisection on its logarithm within its decade (to 0.1 % of the
    factor), so that no Riccati equation is solved at a weight far beyond the one needed (at 10⁸ some cars have
    no accurate solution).
    """
    if not isinstance(weights, LQRWeights):
        raise ValueError("weights must be an LQRWeights")
    limit = positive("max_sag", max_sag)
    non_negative("payload", payload)

    def sag(factor: float) -> float:
        w = replace(weights, travel=max(weights.travel, 1.0) * factor) if factor > 1 else weights
        return static_sag(params, lqr(params, w), payload)

    if sag(1.0) <= limit:
        return weights
    hi = 1.0
    while sag(10 ** hi) > limit:
        if hi >= 8.0:
            raise ValueError(f"no travel weight up to 10⁸ times the given one keeps the static sag under "
                             f"{payload:g} kg within {1e3 * limit:g} mm")
        hi += 1.0
    lo = hi - 1.0
    while hi - lo > 4.3e-4:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if sag(10 ** mid) > limit else (lo, mid)
    return replace(weights, travel=max(weights.travel, 1.0) * 10 ** hi)


def levelled_lqr(params: QuarterCar = TABLE_I, weights: LQRWeights = LQRWeights(), payload: float = PAYLOAD,
                 max_sag: float = LEVELLING_SAG) -> Controller:
    """The LQR of :func:`levelled_weights`: the static sag under ``payload`` (kg) kept within ``max_sag`` (m)."""
    return lqr(params, levelled_weights(params, weights, payload, max_sag))
