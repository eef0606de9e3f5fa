"""The MathWorks active-suspension benchmark reproduced in Python (SI units; actuator command in kN).

MathWorks' Robust Control Toolbox example "Robust Control of an Active Suspension" designs three
H∞ controllers for a quarter car with ``m_b`` = 300 kg, ``m_w`` = 60 kg, ``b_s`` = 1000 N·s/m,
``k_s`` = 16 000 N/m, ``k_t`` = 190 000 N/m and a hydraulic actuator ``1/(s/60 + 1)`` in parallel with
the spring and damper, for ``β`` = 0.01 (comfort), 0.5 (balanced) and 0.99 (handling); see
:mod:`suspension.system.control_hinf` for the weights. Here the same problem is built with
python-control and solved with SLICOT; the functions return what the example plots:

* :func:`designs` — the three controllers and their verified ``γ``;
* :func:`gains` — closed-loop gains road → body acceleration and road → suspension deflection
  against the open loop (passive suspension), at frequencies in rad/s;
* :func:`bump_response` — the response to the example's bump ``r(t) = 0.025 (1 - cos 8πt)`` for
  ``0 ≤ t ≤ 0.25`` s (5 cm high), zero afterwards, computed exactly (matrix exponentials).

MATLAB cannot be run here; the example's published numbers we compare with are collected in
:data:`PUBLISHED` with their source.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.linalg import expm

from .._validate import positive
from ..vehicle.quarter_car import QuarterCar, StateSpace
from .control_hinf import as_controller, generalized_plant, synthesize
from .control_laws import Controller, closed_loop, frequency_responses, static_law

BENCHMARK_CAR = QuarterCar(sprung_mass=300.0, unsprung_mass=60.0, spring_stiffness=16_000.0,
                           tyre_stiffness=190_000.0, damping=1000.0, skyhook_gain=0.0)
"""The example's quarter car (its ``m_b, m_w, k_s, k_t, b_s``)."""

ACTUATOR_BANDWIDTH = 60.0
"""rad/s — the example's nominal actuator ``1/(s/60 + 1)``."""

BETAS = (0.01, 0.5, 0.99)

PUBLISHED = {
    "gamma": {0.01: 0.94, 0.5: 0.67, 0.99: 0.89},
    "gamma_lmi_forum": {0.01: 0.9402, 0.5: 0.6774, 0.99: 1.0306},
    "tyre_hop_zero_rad_s": 56.27,
    "rattlespace_zero_rad_s": 22.97,
}
"""What the example states, as far as it is known here without MATLAB.

``gamma``: the three ``γ`` of the example's ``hinfsyn`` run as its own script states them, "The three
controllers achieve closed-loop H∞ norms of 0.94, 0.67 and 0.89, respectively" (MathWorks, Robust Control
Toolbox example "Robust Control of an Active Suspension", the comment after its ``hinfsyn`` loop; MATLAB
cannot be run here to print more digits). ``gamma_lmi_forum``: the values a user
reports for the same script run with ``hinfsyn(...,'METHOD','lmi')`` on MATLAB Answers (question
436176, "What is the purpose of Gmin and Gmax value in Hinfinty controller", 2018): an
independent, citable record. The two zeros (rad/s) are those the example quotes: the road → body
acceleration channel cannot be improved by feedback at the tyre-hop frequency ``√(k_t/m_w)`` and the
road → deflection channel at the rattle-space frequency ``√(k_t/(m_b + m_w))``.
"""


@dataclass(frozen=True)
class BenchmarkDesign:
    """One β design: the controller (measurements → N), its verified ``γ`` and the number of SB10FD calls."""

    beta: float
    controller: Controller
    gamma: float
    calls: int
    hinfsyn_gamma: float
    hinfsyn_norm: float


def design(beta: float, compare_hinfsyn: bool = False) -> BenchmarkDesign:
    """The example's H∞ design for one ``β`` on :data:`BENCHMARK_CAR` (0 < β < 1)."""
    from .control_hinf import weights

    weights(beta)  # validates beta
    return _design(float(beta), bool(compare_hinfsyn))


@lru_cache(maxsize=8)
def _design(beta: float, compare_hinfsyn: bool) -> BenchmarkDesign:
    P = generalized_plant(BENCHMARK_CAR, "passive", ACTUATOR_BANDWIDTH, beta, 0.0)
    res = synthesize(P, compare_hinfsyn=compare_hinfsyn)
    ctrl = as_controller(res, BENCHMARK_CAR, "passive", 0.0, f"β = {beta:g}",
                         f"MathWorks benchmark H∞, β = {beta:g}, γ = {res.gamma:.3f}")
    return BenchmarkDesign(beta, ctrl, res.gamma, res.calls, res.hinfsyn_gamma, res.hinfsyn_norm)


def designs(compare_hinfsyn: bool = False) -> list[BenchmarkDesign]:
    """The three designs, β = 0.01, 0.5, 0.99."""
    return [design(b, compare_hinfsyn) for b in BETAS]


def open_loop() -> StateSpace:
    """The benchmark car with no active force (spring and damper only), as a closed loop with a zero law."""
    return closed_loop(BENCHMARK_CAR, static_law("open loop", {}), ACTUATOR_BANDWIDTH, "passive")


def closed(beta: float) -> StateSpace:
    """The benchmark car with the H∞ design for ``β`` and the nominal actuator."""
    return closed_loop(BENCHMARK_CAR, design(beta).controller, ACTUATOR_BANDWIDTH, "passive")


def gains(omega: np.ndarray | None = None) -> dict[str, dict[str, np.ndarray]]:
    """``|road → ab|`` ((m/s²)/m) and ``|road → sd|`` (m/m) at ``omega`` (rad/s, default 1–100 rad/s as in the
    example's plots) for the open loop and each β design; keys ``"open loop"``, ``"β = 0.01"``, ..."""
    w = np.logspace(0, 2, 300) if omega is None else np.asarray(omega, dtype=float)
    if w.ndim != 1 or w.size == 0 or not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ValueError("omega must be a 1-D array of non-negative frequencies, rad/s")
    if w.size > 100_000:
        raise ValueError("omega may hold at most 100 000 frequencies")
    out = {"omega": {"rad/s": w}}
    systems = {"open loop": open_loop(), **{f"β = {b:g}": closed(b) for b in BETAS}}
    for name, ss in systems.items():
        r = frequency_responses(ss, w / (2 * math.pi), ("a_s", "deflection"))
        out[name] = {"ab": np.abs(r["a_s"]), "sd": np.abs(r["deflection"])}
    return out


def bump_road(t: np.ndarray, height: float = 0.05, duration: float = 0.25) -> np.ndarray:
    """The example's bump, ``(height/2)(1 - cos(2π t/duration))`` for ``0 ≤ t ≤ duration``, else 0 (m)."""
    t = np.asarray(t, dtype=float)
    h, T = positive("height", height), positive("duration", duration)
    return np.where((t >= 0) & (t <= T), 0.5 * h * (1 - np.cos(2 * math.pi * t / T)), 0.0)


def bump_response(ss: StateSpace, t: np.ndarray, height: float = 0.05, duration: float = 0.25) -> dict[str, np.ndarray]:
    """Exact response from rest of a closed loop to :func:`bump_road`, at uniform times ``t`` from 0 (s).

    During the bump the road is the output of an oscillator (states ``cos ωt``, ``sin ωt`` and a
    constant); the augmented system is propagated with its matrix exponential; after the bump the road
    is zero and the loop decays freely from its state at ``duration``. Every output of ``ss`` is returned.
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or t[0] != 0 or not np.all(np.isfinite(t)):
        raise ValueError("t must be a 1-D array of finite times starting at 0 s")
    dt = t[1] - t[0]
    if dt <= 0 or not np.allclose(np.diff(t), dt, rtol=1e-9) or t.size > 200_000:
        raise ValueError("t must be uniformly spaced, increasing and hold at most 200 000 samples")
    h, T = positive("height", height), positive("duration", duration)
    if T % dt > 1e-9 * dt and dt - T % dt > 1e-9 * dt:
        raise ValueError("duration must be a whole number of time steps")
    n = ss.A.shape[0]
    w = 2 * math.pi / T
    a = 0.5 * h
    # augmented state [x, c, s, one]; z_r = a (one - c)
    Aa = np.zeros((n + 3, n + 3))
    Aa[:n, :n] = ss.A
    Aa[:n, n] = -a * ss.B[:, 0]
    Aa[:n, n + 2] = a * ss.B[:, 0]
    Aa[n, n + 1] = -w
    Aa[n + 1, n] = w
    step_on, step_off = expm(Aa * dt), expm(ss.A * dt)
    X = np.zeros((t.size, n))
    xa = np.zeros(n + 3); xa[n] = 1.0; xa[n + 2] = 1.0
    k_end = int(round(T / dt))
    for k in range(t.size):
        if k <= k_end:
            X[k] = xa[:n]
            if k < k_end:
                xa = step_on @ xa
            else:
                x = xa[:n].copy()
        else:
            x = step_off @ x
            X[k] = x
    zr = bump_road(t, h, T)
    y = X @ ss.C.T + zr[:, None] * ss.D[:, 0][None]
    out = {name: y[:, i] for i, name in enumerate(ss.outputs)}
    out["road"] = zr
    out["t"] = t
    return out


def bump_table(t_end: float = 1.0, dt: float = 0.0025) -> list[dict]:
    """Peaks of the bump responses (open loop and the three designs): body travel (mm), body
    acceleration (m/s²), suspension deflection (mm), actuator force (N) and settling time (s) of
    body travel to within 1 mm. ``dt`` = 2.5 ms and 1 s are the example's time grid."""
    t = np.arange(0.0, positive("t_end", t_end) + 0.5 * dt, positive("dt", dt))
    rows = []
    systems = {"open loop": open_loop(), **{f"β = {b:g}": closed(b) for b in BETAS}}
    for name, ss in systems.items():
        r = bump_response(ss, t)
        late = np.nonzero(np.abs(r["z_s"]) > 1e-3)[0]
        rows.append({"design": name, "body travel peak (mm)": 1e3 * float(np.abs(r["z_s"]).max()),
                     "body acceleration peak (m/s²)": float(np.abs(r["a_s"]).max()),
                     "deflection peak (mm)": 1e3 * float(np.abs(r["deflection"]).max()),
                     "force peak (N)": float(np.abs(r["force"]).max()),
                     "settles within 1 mm (s)": float(t[late[-1] + 1]) if late.size and late[-1] + 1 < t.size else float("nan")})
    return rows
