"""Static equilibrium of a controlled quarter car under a payload (SI units: kg, m, N, N/m).

A payload ``Δm`` on the body adds its weight ``W = Δm g`` to the sprung mass. At rest every speed and
acceleration is zero, so a controller acts through its static (DC) gains only:

    −k_s (z_s − z_u) + F − W = 0,     k_s (z_s − z_u) − F − k_t (z_u − z_r) = 0,     z_r = 0,

with ``F = g_s z_s + g_u z_u`` for a law's DC gains on the body and wheel positions (N/m). A law that
feeds the deflection back with a negative gain cancels part of ``k_s`` and the body sags further; a
law with integral action on the deflection holds it at zero (``F = W``, all the weight on the actuator).

For the H∞ laws, whose measured body acceleration is synthesised from the states, the DC gain is taken
from the controller's own ``[sd, ab] → u`` system with ``ab = 0`` (an accelerometer at rest reads zero).
"""

from __future__ import annotations

import numpy as np

from .._validate import non_negative
from ..vehicle.quarter_car import QuarterCar
from .control_laws import MEASUREMENTS, Controller

GRAVITY = 9.80665
"""Standard gravity, m/s² (ISO 80000-3)."""
PAYLOAD = 100.0
"""Payload per corner of the levelling check, kg (*design* — a passenger and luggage on one corner)."""


def dc_gains(ctrl: Controller) -> tuple[float, float]:
    """The law's static gains ``(∂F/∂z_s, ∂F/∂z_u)`` at rest (N/m); ``inf`` for integral action."""
    if not isinstance(ctrl, Controller):
        raise ValueError("ctrl must be a Controller")
    res = ctrl.info.get("result")
    if res is not None and hasattr(res, "K"):
        K = res.K
        A, B, C, D = (np.atleast_2d(np.asarray(X, dtype=float)) for X in (K.A, K.B, K.C, K.D))
        g = D - C @ np.linalg.solve(A, B) if A.size else D
        kd = 1000.0 * float(g[0, 0])   # kN per m of deflection sd = z_s - z_u
        return kd, -kd
    if ctrl.order:
        if abs(np.linalg.det(ctrl.A)) < 1e-12 * max(1.0, np.abs(ctrl.A).max()) ** ctrl.order:
            return float("inf"), float("-inf")
        g = ctrl.D - ctrl.C @ np.linalg.solve(ctrl.A, ctrl.B)
    else:
        g = ctrl.D
    gf = float(g[0, MEASUREMENTS.index("F")])
    if abs(1 - gf) < 1e-12:
        raise ValueError("the law's static gain on the measured force is 1: no static equilibrium")
    return (float(g[0, 0]) / (1 - gf), float(g[0, 1]) / (1 - gf))


def static_state(params: QuarterCar, ctrl: Controller, payload: float = PAYLOAD) -> dict[str, float]:
    """Static response to ``payload`` (kg) on the body: ``sag`` (m, compression of the suspension, positive
    down), ``tyre_deflection`` (m) and ``holding_force`` (N, the actuator's static force)."""
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    W = non_negative("payload", payload) * GRAVITY
    gs, gu = dc_gains(ctrl)
    zu = -W / params.tyre_stiffness
    if not np.isfinite(gs):
        return {"sag": 0.0, "tyre_deflection": -zu, "holding_force": W}
    ks = params.spring_stiffness
    # -ks(zs - zu) + gs zs + gu zu = W
    denom = gs - ks
    if abs(denom) < 1e-9 * ks:
        raise ValueError("the law cancels the spring: no static equilibrium under a payload")
    zs = (W - (ks + gu) * zu) / denom
    if zs - zu > 0 and W > 0:
        raise ValueError("the law's static stiffness is negative: the body would rise under a payload")
    return {"sag": float(zu - zs), "tyre_deflection": float(-zu), "holding_force": float(gs * zs + gu * zu)}


def static_sag(params: QuarterCar, ctrl: Controller, payload: float = PAYLOAD) -> float:
    """Compression of the suspension under ``payload`` (kg), m (:func:`static_state`)."""
    return static_state(params, ctrl, payload)["sag"]
