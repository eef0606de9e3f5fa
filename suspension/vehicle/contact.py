"""Tyre contact: how often the linear tyre model would pull on the road, and a unilateral tyre
that lets the wheel leave it (SI units: N, m, s).

The linear quarter car lets the tyre force ``k_t (z_r - z_u)`` go below minus the static wheel load,
i.e. the road would pull the wheel down. Where the RMS dynamic tyre load is a large fraction of the
static load that happens for a noticeable share of the time and the linear results (comfort, tyre
load, actuator figures) no longer hold. :func:`lift_off` measures it on the linear model;
:func:`simulate_unilateral` integrates the model with a tyre that can only push.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.special import ndtr

from .._validate import positive
from .quarter_car import TABLE_I, QuarterCar, state_space
from .ride import phasors, synthesize
from .road import RandomRoad, Road, as_sum, iso8608_road

G = 9.81
"""Gravity, m/s²."""
LIFT_OFF_FLAG = 1 / 3
"""RMS dynamic tyre load / static load above which a result is flagged — a Gaussian load then
leaves the road more than 0.13 % of the time (three standard deviations)."""


def static_load(params: QuarterCar = TABLE_I) -> float:
    """Static wheel load ``(m_s + m_u) g``, N."""
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    return (params.sprung_mass + params.unsprung_mass) * G


def lift_off(params: QuarterCar = TABLE_I, kind: str = "electromagnetic", road: RandomRoad | None = None) -> dict[str, float]:
    """Share of time the linear model's tyre load is tensile (the wheel would leave the road).

    Returns ``ratio`` (RMS dynamic tyre load / static load, -), ``fraction`` (share of one road period
    with ``k_t(z_r - z_u) < -(m_s+m_u)g``, sampled exactly by inverse FFT, -), ``gaussian_fraction``
    (``Φ(-1/ratio)``, the same for a Gaussian load, -) and ``flagged`` (1.0 if ``ratio`` exceeds
    :data:`LIFT_OFF_FLAG`, else 0.0).
    """

    road = iso8608_road() if road is None else road
    Y = phasors(params, kind, road, ("tyre_load",))["tyre_load"]
    _, load = synthesize(road, Y)
    static = static_load(params)
    sigma = float(math.sqrt(np.sum(np.abs(Y) ** 2) / 2))
    ratio = sigma / static
    return {"ratio": ratio, "fraction": float(np.mean(load < -static)),
            "gaussian_fraction": float(ndtr(-1.0 / ratio)) if ratio > 0 else 0.0,
            "flagged": float(ratio > LIFT_OFF_FLAG)}


@dataclass(frozen=True)
class ContactRun:
    """Result of :func:`simulate_unilateral`: times (s), and histories in SI units.

    ``outputs`` holds ``z_s``, ``z_u``, ``v_s``, ``v_u`` (m, m/s), ``a_s`` (m/s²), ``deflection`` (m),
    ``force`` (the suspension element's force, N), ``tyre_load`` (dynamic contact force, N, ≥ −static)
    and ``contact`` (1 in contact, 0 airborne).
    """

    t: np.ndarray
    outputs: dict[str, np.ndarray] = field(repr=False)
    static: float = 0.0

    @property
    def airborne_fraction(self) -> float:
        """Share of the run with the tyre off the road, -."""
        return float(1.0 - np.mean(self.outputs["contact"]))


def simulate_unilateral(params: QuarterCar, kind: str, road: Road | RandomRoad, duration: float,
                        sample_rate: float = 2000.0, rtol: float = 1e-7, unilateral: bool = True) -> ContactRun:
    """Integrate the quarter car from rest with a tyre that can push but not pull.

    The contact force is ``max(0, (m_s+m_u)g + k_t(z_r - z_u))``; its dynamic part
    ``max(-(m_s+m_u)g, k_t(z_r - z_u))`` replaces the linear ``k_t(z_r - z_u)``. Integration by
    scipy's RK45 (adaptive, ``rtol``; the kink at lift-off is resolved by step control, with the
    step capped at a quarter period of the fastest road line). ``unilateral=False`` gives the linear model
    through the same integrator (a check). ``duration`` (s) × ``sample_rate`` (Hz) is capped at
    200 000 output samples.
    """
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    T = positive("duration", duration)
    fs = positive("sample_rate", sample_rate)
    rtol = positive("rtol", rtol)
    if not 1e-12 <= rtol <= 1e-2:
        raise ValueError(f"rtol must lie in [1e-12, 1e-2], got {rtol!r}")
    n = int(math.ceil(T * fs)) + 1
    if n > 200_000:
        raise ValueError(f"duration × sample_rate = {n:,} samples exceeds 200 000: shorten the run or lower sample_rate")
    sines = as_sum(road.as_sines() if isinstance(road, RandomRoad) else road)
    amp = np.array([c.amplitude for c in sines.components])
    om = np.array([c.omega for c in sines.components])
    ph = np.array([c.phase for c in sines.components])
    if om.max() / (2 * math.pi) > fs / 2:
        raise ValueError(f"sample_rate={fs!r} Hz is below twice the road's highest frequency {om.max() / (2 * math.pi):.4g} Hz")
    ss = state_space(params, kind)
    static = static_load(params)
    kt, mu = params.tyre_stiffness, params.unsprung_mass
    A = ss.A.copy()
    A[3, 1] += kt / mu            # remove the linear tyre; it is added back below
    zr = lambda tt: float(amp @ np.sin(om * tt + ph))  # noqa: E731

    def tyre(zr_t, zu):
        f = kt * (zr_t - zu)
        return max(-static, f) if unilateral else f

    def rhs(tt, x):
        dx = A @ x
        dx[3] += tyre(zr(tt), x[1]) / mu
        return dx

    t = np.linspace(0.0, T, n)
    sol = solve_ivp(rhs, (0.0, T), np.zeros(4), method="RK45", t_eval=t, rtol=rtol, atol=1e-10,
                    max_step=0.25 / (om.max() / (2 * math.pi)))
    if not sol.success:
        raise ValueError(f"the contact integration failed ({sol.message}); loosen rtol or shorten the run")
    x = sol.y.T
    z_r = amp @ np.sin(om[:, None] * t[None] + ph[:, None])
    load = kt * (z_r - x[:, 1])
    if unilateral:
        load = np.maximum(load, -static)
    force = x @ ss.C[ss.output_index("force")]
    a_s = x @ A[2]
    out = {"z_s": x[:, 0], "z_u": x[:, 1], "v_s": x[:, 2], "v_u": x[:, 3], "a_s": a_s,
           "deflection": x[:, 0] - x[:, 1], "force": force, "tyre_load": load,
           "contact": (load > -static).astype(float)}
    return ContactRun(t, out, static)
