"""The controllers when the drive runs out of voltage: time integration of the saturated loop (SI units).

Inside its limits every loop of :mod:`suspension.system.control` is linear and is solved exactly in the
frequency domain. Beyond them it is not: a phase of the drive cannot apply more than the usable bus
voltage ``U_b``. Without the inductance the steady phase equation ``u = R F/K_Φ + K_Φ v`` would bound the
force to ``K_Φ(±U_b - K_Φ v)/R``, an interval that slides with the relative speed ``v`` and no longer
contains zero once ``K_Φ|v| > U_b`` (the bridge's diodes then force a braking current whatever the
reference asks); :func:`force_range` adds the inductive voltage ``ω_e L I`` of the commutated phases. The current loop
then follows the *clipped* reference: ``Ḟ = ω_a (clip(F*) - F)``.

:func:`simulate_saturated` integrates this loop over one period of an ISO 8608 road with
:func:`scipy.integrate.solve_ivp`, starting from the linear loop's exact periodic state, so that
without saturation it reproduces the linear result (the tests check it) and with saturation shows
what the limit costs in comfort.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from .._validate import positive
from ..drive.losses import DEVICES
from ..vehicle.comfort import weighted_rms_spectral
from ..vehicle.quarter_car import TABLE_I, QuarterCar
from ..vehicle.road import RandomRoad
from .control_energy import Drive
from .control_laws import Controller, closed_loop

MAX_STEPS = 2_000_000
"""Largest number of output samples one simulation may produce (period × rate)."""


def force_range(v_rel: np.ndarray, drive: Drive) -> tuple[np.ndarray, np.ndarray]:
    """The forces the drive can produce at relative speed ``v_rel`` (m/s): ``(F_lo, F_hi)``, N.

    The commutated phases carry ``I sin θ`` and ``I cos θ`` with ``θ`` advancing at ``ω_e = π v/τ``; in
    steady state the phase-voltage amplitude is ``|u| = √((R I + K_Φ v)² + (ω_e L I)²)``. Requiring
    ``|u| ≤ U_b`` (the bus less two device knee voltages) gives a quadratic in ``I`` whose roots bound the
    current, ``F = K_Φ I``. Where no current satisfies it (the back-EMF alone exceeds the bus) both bounds
    are the current of least voltage, ``-R K_Φ v/(R² + ω_e² L²)``: the diodes conduct and brake.
    """
    dev = DEVICES[drive.device]
    ub = drive.bus_voltage - 2 * dev.v0
    v = np.asarray(v_rel, dtype=float)
    e = drive.force_constant * v
    R = drive.resistance
    X = math.pi * v / drive.pole_pitch * drive.inductance
    z2 = R * R + X * X
    disc = np.clip(z2 * ub * ub - X * X * e * e, 0.0, None)
    lo = (-R * e - np.sqrt(disc)) / z2
    hi = (-R * e + np.sqrt(disc)) / z2
    return drive.force_constant * lo, drive.force_constant * hi


def simulate_saturated(ctrl: Controller, road: RandomRoad, params: QuarterCar = TABLE_I, drive: Drive | None = None,
                       rate: float = 1000.0, saturate: bool = True, rtol: float = 1e-7) -> dict:
    """One road period of the loop with the voltage-limited force, by time integration.

    Parameters
    ----------
    ctrl : Controller
    road : RandomRoad
        Its period ``1/(Δn V)`` is the simulated time.
    params : QuarterCar
    drive : Drive
        Default: the prototype's (:func:`suspension.system.control.default_drive`).
    rate : float
        Output samples per second, Hz (200–20 000).
    saturate : bool
        Clip the reference to :func:`force_range` (``False``: the linear loop, for checks).
    rtol : float
        Relative tolerance of the integrator.

    Returns
    -------
    dict
        ``t`` (s), ``a_s`` (m/s²), ``force`` (N), ``force_reference`` (N), ``v_rel`` (m/s), ``deflection`` (m)
        arrays; ``a_w`` (m/s², W_k, frequency domain over the period), ``force_rms`` (N), ``stroke`` (m),
        ``saturated_share`` (share of samples where the reference lay outside the drive's range).
    """
    from .control import default_drive

    if not isinstance(ctrl, Controller):
        raise ValueError("ctrl must be a Controller")
    if not isinstance(road, RandomRoad):
        raise ValueError("road must be a RandomRoad")
    drive = default_drive() if drive is None else drive
    fs = positive("rate", rate)
    if not 200 <= fs <= 20_000:
        raise ValueError(f"rate must lie between 200 and 20 000 Hz, got {rate!r}")
    T = road.period
    n = int(round(T * fs))
    if n > MAX_STEPS:
        raise ValueError(f"one road period ({T:.1f} s) at {fs:g} Hz needs {n} samples, over the {MAX_STEPS} limit: "
                         "lower the rate or raise the speed")
    ss = closed_loop(params, ctrl, drive.bandwidth)
    w = drive.bandwidth
    A, B = ss.A, ss.B[:, 0]
    iref = ss.outputs.index("force_reference")
    cref, dref = ss.C[iref], ss.D[iref, 0]
    om = 2 * math.pi * road.frequencies
    amp, ph = road.amplitude, road.phase
    # exact periodic state of the linear loop at t = 0: x(0) = Σ Im(a e^{jφ} X_k)
    n_x = A.shape[0]
    s = 1j * om
    X = np.linalg.solve(s[:, None, None] * np.eye(n_x)[None] - A[None], np.broadcast_to(B, (om.size, n_x))[..., None])[..., 0]
    x0 = np.imag((amp * np.exp(1j * ph))[:, None] * X).sum(axis=0)

    def zr(t):
        return float(np.dot(amp, np.sin(om * t + ph)))

    def rhs(t, x):
        z = zr(t)
        dx = A @ x + B * z
        if saturate:
            ref = cref @ x + dref * z
            lo, hi = force_range(x[2] - x[3], drive)
            dx[4] = w * (min(max(ref, float(lo)), float(hi)) - x[4])
        return dx

    t = np.arange(n) * (T / n)
    sol = solve_ivp(rhs, (0.0, t[-1]), x0, t_eval=t, rtol=positive("rtol", rtol), atol=1e-10, method="LSODA",
                    max_step=0.5 / road.frequencies.max())
    if not sol.success:
        raise RuntimeError(f"the saturated loop did not integrate: {sol.message}")
    x = sol.y.T
    zrs = road.profile(road.speed * t)
    y = x @ ss.C.T + zrs[:, None] * ss.D[:, 0][None]
    out = {name: y[:, k] for k, name in enumerate(ss.outputs)}
    ref = out["force_reference"]
    lo, hi = force_range(out["v_rel"], drive)
    return {"t": t, "a_s": out["a_s"], "force": out["force"], "force_reference": ref, "v_rel": out["v_rel"],
            "deflection": out["deflection"], "a_w": weighted_rms_spectral(out["a_s"], fs),
            "force_rms": float(np.sqrt(np.mean(out["force"] ** 2))), "stroke": float(np.ptp(out["deflection"])),
            "saturated_share": float(np.mean((ref < lo) | (ref > hi))) if saturate else 0.0}
