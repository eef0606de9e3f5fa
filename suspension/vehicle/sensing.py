"""Skyhook with a realistic absolute-velocity estimate, a delay, sampling and a force bandwidth.

The paper's law (6), ``F_A = -b_s(ż_s - ż_u) - C ż_s``, needs the body's *absolute* velocity, which no
sensor measures directly. A common estimate integrates a body accelerometer through a leaky
integrator (a first-order high-pass at ``f_hp`` removes the drift of the integral),
``v̂_s = a_s / (s + ω_hp)``. The command then reaches the actuator after a delay (computation, and
half a sample period for the zero-order hold of a controller sampled at ``f_s``) and through the
current loop, modelled as a first-order lag of bandwidth ``f_F``:

``F_A = L(s) e^{-sτ} [-b_s (ż_s - ż_u) - C v̂_s]``, ``L = 1/(1 + s/ω_F)``, ``τ = delay + 1/(2 f_s)``.

The delay enters the state space through a Padé approximant (scipy.interpolate.pade), so every
response stays exact and linear (phasors, Parseval); :func:`exact_frequency_response` evaluates the
same loop with the true ``e^{-jωτ}`` for checking. SI units: Hz, s, N·s/m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import pade

from .._validate import non_negative
from .comfort import weighting_gain
from .quarter_car import OUTPUTS, TABLE_I, QuarterCar, StateSpace, state_space
from .response import frequency_response
from .ride import G as g
from .ride import check_road
from .road import iso8608_road


@dataclass(frozen=True)
class SkyhookSensing:
    """How the skyhook law is measured and applied.

    Parameters
    ----------
    high_pass : float
        Corner of the accelerometer's leaky integrator, Hz (0: a perfect integrator, i.e. the ideal
        absolute velocity).
    delay : float
        Computation and transport delay, s.
    sample_rate : float
        Controller sample rate, Hz (``inf``: continuous); its zero-order hold adds ``1/(2 f_s)`` of delay.
    force_bandwidth : float
        Bandwidth of the current (force) loop, Hz (``inf``: ideal force source).
    pade_order : int
        Order of the Padé approximant of the delay (1–8).
    """

    high_pass: float = 0.3
    delay: float = 0.002
    sample_rate: float = 1000.0
    force_bandwidth: float = 50.0
    pade_order: int = 4

    def __post_init__(self) -> None:
        non_negative("high_pass", self.high_pass)
        non_negative("delay", self.delay)
        for name in ("sample_rate", "force_bandwidth"):
            x = getattr(self, name)
            if not (isinstance(x, (int, float)) and (x == math.inf or (math.isfinite(x) and x > 0))):
                raise ValueError(f"{name} must be positive (inf allowed), got {x!r}")
        if self.high_pass > 10 or self.delay > 0.1:
            raise ValueError("high_pass must be at most 10 Hz and delay at most 0.1 s")
        if isinstance(self.pade_order, bool) or not isinstance(self.pade_order, int) or not 1 <= self.pade_order <= 8:
            raise ValueError(f"pade_order must be an integer in 1..8, got {self.pade_order!r}")

    @property
    def total_delay(self) -> float:
        """``delay + 1/(2 f_s)``, s."""
        return self.delay + (0.0 if self.sample_rate == math.inf else 0.5 / self.sample_rate)


IDEAL = SkyhookSensing(high_pass=0.0, delay=0.0, sample_rate=math.inf, force_bandwidth=math.inf)
"""The paper's idealisation — perfect absolute velocity, no delay, ideal force."""


def _delay_ss(tau: float, order: int):
    if tau == 0:
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1))
    # Padé of e^{-x} in x = sτ (well conditioned), then x^k -> τ^k s^k
    taylor = [(-1.0) ** k / math.factorial(k) for k in range(2 * order + 1)]
    p, q = pade(taylor, order, order)
    scale = tau ** np.arange(order, -1, -1)
    from scipy.signal import tf2ss  # imported on use: scipy.signal is most of the package's import time

    return tf2ss(p.coeffs * scale, q.coeffs * scale)


def sensed_state_space(params: QuarterCar = TABLE_I, sensing: SkyhookSensing = SkyhookSensing()) -> StateSpace:
    """Closed loop of the plant (eqs (4)–(5)) with the sensed, delayed and lagged skyhook law.

    Returns a :class:`~suspension.vehicle.quarter_car.StateSpace` with the plant's inputs ``[z_r, F]``
    and outputs (:data:`~suspension.vehicle.quarter_car.OUTPUTS`; ``force`` is the applied actuator
    force), whose state is ``[z_s, z_u, ż_s, ż_u, v̂_s, delay states…, F_A]``. Raises ``ValueError``
    if the loop is unstable.
    """
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    if not isinstance(sensing, SkyhookSensing):
        raise ValueError("sensing must be a SkyhookSensing")
    plant = state_space(params, "plant")
    Ap, Bp = plant.A, plant.B
    ia, iv = plant.output_index("a_s"), plant.output_index("v_rel")
    Ca, Da = plant.C[ia], plant.D[ia]
    Cv = plant.C[iv]
    b, C = params.damping, params.skyhook_gain
    Ad, Bd, Cd, Dd = _delay_ss(sensing.total_delay, sensing.pade_order)
    nd = Ad.shape[0]
    ideal_force = sensing.force_bandwidth == math.inf
    ideal_velocity = sensing.high_pass == 0
    wc = 2 * math.pi * sensing.high_pass
    # states: x (4), w (estimator, 1), xd (nd), f (1, if lagged)
    nf = 0 if ideal_force else 1
    n = 4 + 1 + nd + nf
    A = np.zeros((n, n))
    B = np.zeros((n, 2))
    iw, idl, i_f = 4, slice(5, 5 + nd), 5 + nd
    # command u = -C v_hat - b v_rel, with v_hat = w (estimator) or the true v_s when ideal
    u_x = -b * Cv + (-C * np.eye(4)[2] if ideal_velocity else 0.0)
    u_w = 0.0 if ideal_velocity else -C
    # delayed command u_d = Cd xd + Dd u
    ud_x = Dd[0, 0] * u_x
    ud_w = Dd[0, 0] * u_w
    ud_d = Cd[0]
    # applied force F: the lag state, or u_d itself
    if ideal_force:
        F_x, F_w, F_d = ud_x, ud_w, ud_d
    else:
        F_x, F_w, F_d = np.zeros(4), 0.0, np.zeros(nd)
    bF = Bp[:, 1]
    # plant rows
    A[:4, :4] = Ap + np.outer(bF, F_x)
    A[:4, iw] += bF * F_w
    A[:4, idl] += np.outer(bF, F_d)
    if not ideal_force:
        A[:4, i_f] += bF
    B[:4] = Bp
    # estimator: w' = -wc w + a_s, a_s = Ca x + Da_r z_r + Da_F (F + F_ext)
    if ideal_velocity:
        A[iw, iw] = -1.0  # decoupled, unused state (keeps the layout fixed)
    else:
        A[iw, :4] = Ca[:4] + Da[1] * F_x
        A[iw, iw] = -wc + Da[1] * F_w
        A[iw, idl] += Da[1] * F_d
        if not ideal_force:
            A[iw, i_f] += Da[1]
        B[iw] = Da
    # delay: xd' = Ad xd + Bd u
    if nd:
        A[idl, :4] += np.outer(Bd[:, 0], u_x)
        A[idl, iw] += Bd[:, 0] * u_w
        A[idl, idl] += Ad
    # force lag: f' = wF (u_d - f)
    if not ideal_force:
        wF = 2 * math.pi * sensing.force_bandwidth
        A[i_f, :4] = wF * ud_x
        A[i_f, iw] = wF * ud_w
        A[i_f, idl] = wF * ud_d
        A[i_f, i_f] = -wF
    lam = np.linalg.eigvals(A)
    if np.max(lam.real) >= 0:
        raise ValueError(f"the skyhook loop is unstable with {sensing} (largest eigenvalue real part "
                         f"{np.max(lam.real):.3g} 1/s): reduce the delay or the gain C, or raise the bandwidth")
    # outputs: the plant's with F = applied force
    Cp, Dp = plant.C, plant.D
    Cout = np.zeros((len(OUTPUTS), n))
    Dout = np.zeros((len(OUTPUTS), 2))
    Fx_full = np.zeros(n)
    Fx_full[:4] += F_x
    Fx_full[iw] += F_w
    Fx_full[idl] += F_d
    if not ideal_force:
        Fx_full[i_f] = 1.0
    for k in range(len(OUTPUTS)):
        Cout[k, :4] = Cp[k]
        Cout[k] += Dp[k, 1] * Fx_full
        Dout[k] = Dp[k]
    names = ("z_s", "z_u", "v_s", "v_u", "v_hat") + tuple(f"delay_{i}" for i in range(nd)) + (() if ideal_force else ("F_A",))
    return StateSpace(A=A, B=B, C=Cout, D=Dout, kind="skyhook-sensed", states=names)


def exact_frequency_response(params: QuarterCar, sensing: SkyhookSensing, frequencies, output: str = "a_s") -> np.ndarray:
    """Road-to-``output`` response of the same loop with the exact delay ``e^{-jωτ}`` (a check of the
    Padé state space), for ``output`` in ``a_s``, ``z_s``, ``z_u``, ``deflection``, ``tyre_load``, ``force``."""
    f = np.atleast_1d(np.asarray(frequencies, dtype=float))
    if np.any(~np.isfinite(f)) or np.any(f <= 0):
        raise ValueError("frequencies must be positive and finite")
    s = 2j * math.pi * f
    ms, mu, ks, kt = params.sprung_mass, params.unsprung_mass, params.spring_stiffness, params.tyre_stiffness
    b, C = params.damping, params.skyhook_gain
    hp = s / (s + 2 * math.pi * sensing.high_pass)
    lag = 1.0 if sensing.force_bandwidth == math.inf else 1 / (1 + s / (2 * math.pi * sensing.force_bandwidth))
    G = lag * np.exp(-s * sensing.total_delay)
    # F = G (-b s (Zs - Zu) - C hp s Zs)
    a11 = ms * s**2 + ks + G * (b * s + C * hp * s)
    a12 = -ks - G * b * s
    a21 = -ks - G * (b * s + C * hp * s)
    a22 = mu * s**2 + ks + kt + G * b * s
    det = a11 * a22 - a12 * a21
    Zs = -a12 * kt / det
    Zu = a11 * kt / det
    F = G * (-b * s * (Zs - Zu) - C * hp * s * Zs)
    table = {"a_s": s**2 * Zs, "z_s": Zs, "z_u": Zu, "deflection": Zs - Zu, "tyre_load": kt * (1 - Zu), "force": F}
    if output not in table:
        raise ValueError(f"output must be one of {', '.join(table)}, got {output!r}")
    return table[output]


def sensed_ride_metrics(params: QuarterCar = TABLE_I, sensing: SkyhookSensing = SkyhookSensing(), road=None) -> dict[str, float]:
    """``a_w`` (m/s²), RMS tyre load ratio (-), RMS travel (m) and RMS force (N) on a random road, exact (Parseval)."""
    road = iso8608_road() if road is None else check_road(road)
    ss = sensed_state_space(params, sensing)
    f = road.frequencies
    base = road.amplitude * np.exp(1j * road.phase)
    rms = lambda o, w=1.0: float(math.sqrt(np.sum(np.abs(base * w * frequency_response(ss, f, o)) ** 2) / 2))  # noqa: E731
    static = (params.sprung_mass + params.unsprung_mass) * g
    return {"a_w": rms("a_s", weighting_gain(f, "Wk")), "tyre_load_ratio": rms("tyre_load") / static,
            "travel_rms": rms("deflection"), "rms_force": rms("force")}
