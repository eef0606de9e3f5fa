"""The closed loop of paper Fig. 5: skyhook force law → reference current (K = 1/KΦ) → commutation
from the LVDT → hysteresis-controlled H-bridges → actuator → quarter car, with the DC link (SI units).

State ``x = [z_s, z_u, ż_s, ż_u, i_A, i_B, w…]`` with two road-oscillator states per sine
(``ẇ1 = w2``, ``ẇ2 = -ω² w1``, ``z_r = Σ w1``).

:func:`simulate_loop` (default ``method="compiled"``) runs the compiled event loop of
:mod:`suspension.system.loop_kernel`: between two switchings the loop is a smooth ODE with the
commutation angle ``θ = π(z_s - z_u)/τ + π/2`` following the state continuously, integrated by
RK4 with steps of at most ``max_step`` (5 µs), and each band crossing is located by a bracketed
Newton iteration. ``method="held-theta"`` is a pure-numpy alternative: θ held over each
interval (refreshed at every event and at least every ``max_interval``), the then-linear system
solved in closed form by its eigen-decomposition. Holding θ for up to 0.2 ms makes the reference
jump by ``I Δθ`` at each refresh (≈ 0.37 A at 60 A and 1 m/s, against a ±0.5 A band), which makes
devices switch up to 16 % faster than eq. (25) allows; with θ continuous the bound holds.
:func:`simulate_loop_fixed_step` integrates the same loop with RK4 at fixed steps and checks the
bands after every step, as an independent reference.

The DC link (:class:`DCLink`): the battery (EMF ``U``, resistance ``R_b``, inductance ``L_b`` of
battery and cables) feeds a capacitor ``C`` across the bridges, which draw
``i_dc = (u_A i_A + u_B i_B)/U``. The bridges see the ideal bus ``U`` (the capacitor's ripple is a
fraction of a volt); the capacitor absorbs the switching-frequency exchange and the battery
carries the filtered current.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .._validate import choice, positive
from ..drive.converter import HysteresisBridge, TwoPhaseActuator, max_switching_frequency
from ..drive.losses import Device, switching_loss
from ..vehicle.comfort import rms
from ..vehicle.quarter_car import TABLE_I, QuarterCar, force_law, state_space
from ..vehicle.requirements import paper_run
from ..vehicle.road import Road, as_sum, table_ii_road


@dataclass(frozen=True)
class DCLink:
    """The DC link between the battery and the two bridges (design values, not from the paper).

    Parameters
    ----------
    capacitance : float
        ``C``, F, across the bridges (default 4.7 mF: an electrolytic bank for ≈ 30 A RMS ripple).
    battery_resistance : float
        ``R_b``, Ω: battery internal resistance plus cables (default 20 mΩ, a 48–50 V pack).
    battery_inductance : float
        ``L_b``, H: battery and cable loop inductance (default 5 µH). With ``C`` it filters the
        switching exchange: corner ``1/(2π√(L_b C))`` ≈ 1 kHz.
    """

    capacitance: float = 4.7e-3
    battery_resistance: float = 0.02
    battery_inductance: float = 5e-6

    def __post_init__(self) -> None:
        for name in ("capacitance", "battery_resistance", "battery_inductance"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))

    @property
    def corner_frequency(self) -> float:
        """``1/(2π√(L_b C))``, Hz."""
        return 1.0 / (2 * math.pi * math.sqrt(self.battery_inductance * self.capacitance))


@dataclass(frozen=True)
class LoopResult:
    """Time histories of a closed-loop run (SI units); ``power_*`` in W."""

    t: np.ndarray
    z_s: np.ndarray
    z_u: np.ndarray
    v_s: np.ndarray
    v_u: np.ndarray
    i_a: np.ndarray
    i_b: np.ndarray
    u_a: np.ndarray
    u_b: np.ndarray
    road: np.ndarray
    theta: np.ndarray
    force: np.ndarray
    force_reference: np.ndarray
    a_s: np.ndarray
    switch_times: tuple[np.ndarray, np.ndarray]
    actuator: TwoPhaseActuator
    battery_intervals: np.ndarray | None = None
    """DC-side energy of each interval between switchings, ``∫(u_A i_A + u_B i_B) dt`` (J), when known."""
    quadratures: dict | None = None
    """Running integrals over the whole run (compiled path; see :mod:`suspension.system.loop_kernel`)."""
    switch_currents: tuple[np.ndarray, np.ndarray] | None = None
    """Phase current at each switching instant, A (compiled path)."""
    i_bat: np.ndarray | None = None
    """Battery-branch current of the DC link, A (compiled path)."""
    v_c: np.ndarray | None = None
    """DC-link capacitor voltage, V (compiled path)."""
    supply_voltage: float | None = None
    """Bus voltage ``U``, V."""
    device: Device | None = None
    """The semiconductors whose drops acted in the run (``None`` — lossless switches)."""

    @property
    def max_device_frequency(self) -> float:
        """Largest instantaneous device switching frequency ``1/(t_{k+2} - t_k)`` over both bridges, Hz."""
        f = [1.0 / (s[2:] - s[:-2]) for s in self.switch_times if s.size > 2]
        return float(max(x.max() for x in f)) if f else 0.0

    def semiconductor_losses(self, device: Device) -> dict[str, float]:
        """Conduction and switching energy of both bridges over the run, J (compiled path only).

        Conduction: exact integral of the run when ``device`` is the one that acted in it, otherwise
        ``2(v0∫|i| + r_on∫i²)`` over the transistor intervals plus the diode figures over the diode
        intervals (MOSFET: channel throughout). Switching: each switching event of a bridge costs
        ``e_sw (U/v_ref)(|i|/i_ref)`` (one diagonal pair turns on or off), with ``i`` the current then.
        """
        if self.quadratures is None or self.switch_currents is None:
            raise ValueError("semiconductor_losses needs a run of the compiled loop (method='compiled')")
        if not isinstance(device, Device):
            raise ValueError(f"device must be a Device, got {device!r}")
        Q = self.quadratures
        if self.device == device:
            cond = float(Q["conduction"])
        elif device.kind == "MOSFET":
            cond = 2.0 * (device.v0 * (Q["transistor_abs"] + Q["diode_abs"])
                          + device.r_on * (Q["transistor_i2"] + Q["diode_i2"]))
        else:
            cond = 2.0 * (device.v0 * Q["transistor_abs"] + device.r_on * Q["transistor_i2"]
                          + device.vf0 * Q["diode_abs"] + device.rf * Q["diode_i2"])
        U = self.supply_voltage
        i_sw = np.concatenate(self.switch_currents)
        # per event: e_sw scaled, i.e. half of one on+off cycle for each of the two devices switching
        sw = float(np.sum(switching_loss(i_sw, 0.5, U, device)))
        return {"conduction": float(cond), "switching": sw}

    def dc_link_rms(self) -> dict[str, float]:
        """RMS currents of the DC link over the run, A: capacitor, battery, and the bridges' DC side."""
        if self.quadratures is None:
            raise ValueError("dc_link_rms needs a run of the compiled loop (method='compiled')")
        T = float(self.t[-1] - self.t[0])
        return {"capacitor": math.sqrt(self.quadratures["capacitor_i2"] / T),
                "battery": math.sqrt(self.quadratures["battery_i2"] / T)}

    @property
    def deflection(self) -> np.ndarray:
        return self.z_s - self.z_u

    @property
    def v_rel(self) -> np.ndarray:
        return self.v_s - self.v_u

    @property
    def supply_power(self) -> np.ndarray:
        """Power drawn on the DC side by both bridges (lossless switches), W; negative = regeneration.

        This is what the DC-link capacitor and battery together deliver; the battery alone carries
        ``U i_bat`` (see :attr:`i_bat`)."""
        return self.u_a * self.i_a + self.u_b * self.i_b

    def supply_current(self, supply_voltage: float) -> np.ndarray:
        """Current drawn from the DC supply of ``supply_voltage`` (V) by both bridges, A (negative = charging)."""
        return self.supply_power / positive("supply_voltage", supply_voltage)

    @property
    def copper_loss(self) -> np.ndarray:
        """``R (i_A² + i_B²)``, W."""
        return self.actuator.resistance * (self.i_a ** 2 + self.i_b ** 2)

    @property
    def mechanical_power(self) -> np.ndarray:
        """``F (ż_s - ż_u)``, W."""
        return self.force * self.v_rel

    def energy(self) -> dict[str, float]:
        """Energy over the run, J.

        ``battery_*``: on the DC side of the bridges, per interval between switchings (what the
        paper's lossless converter would draw from an ideal source); ``copper_loss``, ``mechanical``.
        With the compiled path these are exact integrals, and ``battery_cell_*`` give what the battery
        itself exchanges behind the DC-link capacitor.
        """
        t = self.t
        if self.quadratures is not None:
            Q = self.quadratures
            e = self.battery_intervals
            out = {"battery_net": float(Q["dc_energy"]), "battery_drawn": float(e[e > 0].sum()),
                   "battery_regenerated": float(-e[e < 0].sum()),
                   "copper_loss": float(self.actuator.resistance * Q["i2"]), "mechanical": float(Q["mechanical"]),
                   "battery_cell_drawn": float(Q["battery_drawn"]),
                   "battery_cell_regenerated": float(Q["battery_regenerated"])}
            out["battery_cell_net"] = out["battery_cell_drawn"] - out["battery_cell_regenerated"]
            return out
        if self.battery_intervals is not None:  # exact: the switched supply power integrated interval by interval
            e = self.battery_intervals
            net, drawn, regen = float(e.sum()), float(e[e > 0].sum()), float(-e[e < 0].sum())
        else:
            p = self.supply_power
            net = float(np.trapezoid(p, t))
            drawn, regen = float(np.trapezoid(np.maximum(p, 0), t)), float(-np.trapezoid(np.minimum(p, 0), t))
        return {"battery_net": net, "battery_drawn": drawn, "battery_regenerated": regen,
                "copper_loss": float(np.trapezoid(self.copper_loss, t)),
                "mechanical": float(np.trapezoid(self.mechanical_power, t))}

    def window(self, start: float, stop: float) -> LoopResult:
        m = (self.t >= start) & (self.t <= stop)
        arrays = {k: getattr(self, k)[m] for k in ("t", "z_s", "z_u", "v_s", "v_u", "i_a", "i_b", "u_a", "u_b",
                                                    "road", "theta", "force", "force_reference", "a_s")}
        sw = tuple(s[(s >= start) & (s <= stop)] for s in self.switch_times)
        extra = {k: (None if getattr(self, k) is None else getattr(self, k)[m]) for k in ("i_bat", "v_c")}
        return LoopResult(**arrays, switch_times=sw, actuator=self.actuator, supply_voltage=self.supply_voltage,
                          **extra)  # the exact energy integrals are not windowed


def _layout(params: QuarterCar, act: TwoPhaseActuator, road: Road):
    """The loop's constant part: the plant of eqs (4)–(5) (its road input driven by oscillator
    states), the two RL circuits, and the initial oscillator states."""
    plant = state_space(params, "plant")
    comps = [c for c in as_sum(road).components]
    n = 6 + 2 * len(comps)
    A0 = np.zeros((n, n))
    A0[:4, :4] = plant.A
    A0[4, 4] = A0[5, 5] = -act.resistance / act.inductance
    x0 = np.zeros(n)
    for k, c in enumerate(comps):
        j = 6 + 2 * k
        A0[j, j + 1] = 1.0
        A0[j + 1, j] = -c.omega ** 2
        A0[:4, j] = plant.B[:, 0]  # z_r = Σ w1
        x0[j] = c.amplitude * math.sin(c.phase)
        x0[j + 1] = c.amplitude * c.omega * math.cos(c.phase)
    return A0, x0, comps, plant.B[:, 1]


def _a_theta(A0: np.ndarray, force_input: np.ndarray, act: TwoPhaseActuator, s: float, c: float) -> np.ndarray:
    """``A`` with the commutation angle held: force ``KΦ(s i_A + c i_B)`` into the plant, back-EMF into the circuits."""
    A = A0.copy()
    k, L = act.force_constant, act.inductance
    A[:4, 4] = force_input * k * s
    A[:4, 5] = force_input * k * c
    A[4, 2], A[4, 3] = -k * s / L, k * s / L
    A[5, 2], A[5, 3] = -k * c / L, k * c / L
    return A


def _switching_rows(n: int, params: QuarterCar, act: TwoPhaseActuator, s: float, c: float) -> np.ndarray:
    """Rows ``r`` with ``i - i* = r·x`` for phases A and B (force law (6), commutation)."""
    k = act.force_constant
    fref = np.zeros(n)
    fref[:4] = force_law(params, "electromagnetic")  # F* of eq (6)
    rows = np.zeros((2, n))
    rows[0, 4], rows[1, 5] = 1.0, 1.0
    rows[0] -= s / k * fref
    rows[1] -= c / k * fref
    return rows


MAX_SAMPLES = 2_000_000
"""Largest number of output samples of one loop run (memory — samples × state size × 8 bytes)."""
MAX_EVENTS = 4_000_000
"""Largest number of switching events (both phases) of one loop run."""
MAX_FIXED_LOOP_STEPS = 2_000_000
"""Largest number of steps of one :func:`simulate_loop_fixed_step` run."""


def _check_work(duration: float, sample_time: float, bridge: HysteresisBridge, actuator: TwoPhaseActuator) -> int:
    """Sample count and event estimate checked against the limits before any work; returns the event budget."""
    n_samples = int(duration / sample_time) + 2
    if n_samples > MAX_SAMPLES:
        raise ValueError(f"duration/sample_time = {n_samples} output samples exceeds the limit of {MAX_SAMPLES}: "
                         f"raise sample_time or shorten duration")
    f_max = max_switching_frequency(bridge.supply_voltage, bridge.band, actuator.inductance)
    events = 4.0 * f_max * duration  # eq. (25) bounds each device's frequency: 2 switchings per period per phase
    if events > MAX_EVENTS:
        raise ValueError(f"eq. (25) allows up to {events:.3g} switching events in {duration} s (f_max = {f_max:.3g} Hz), "
                         f"above the limit of {MAX_EVENTS}: widen the band, raise the inductance or shorten duration")
    return int(1.25 * events / 2) + 1000  # per phase, with margin


def simulate_loop(params: QuarterCar = TABLE_I, actuator: TwoPhaseActuator = TwoPhaseActuator(),
                  bridge: HysteresisBridge = HysteresisBridge(), road: Road | None = None, duration: float = 1.5,
                  sample_time: float = 2e-5, max_interval: float = 2e-4, method: str = "compiled",
                  max_step: float = 5e-6, dc_link: DCLink = DCLink(), device: Device | None = None) -> LoopResult:
    """Simulation of the closed loop from rest (see the module docstring).

    Parameters
    ----------
    params : QuarterCar
        Masses, stiffnesses and the force-law gains ``b_s``, ``C`` of eq. (6).
    actuator, bridge : TwoPhaseActuator, HysteresisBridge
    road : Sine or SumOfSines
        Default: the Table II road.
    duration : float
        s.
    sample_time : float
        Output sampling, s (every sample is an integration point).
    max_interval : float
        ``method="held-theta"`` only: longest interval over which θ is held, s.
    method : {"compiled", "held-theta"}
        The compiled event loop with continuous θ (default), or the pure-numpy loop with θ held.
    max_step : float
        ``method="compiled"``: longest RK4 step, s (5 µs: the switching instants then agree with
        1.25 µs steps to better than 1 ns, see the tests).
    dc_link : DCLink
        Battery and capacitor of the DC link (compiled path).
    device : Device, optional
        Semiconductors of the bridges (e.g. ``DEVICES["igbt"]``, compiled path): their on-state drops
        act in the circuit and their conduction loss is integrated. ``None``: lossless switches.

    Raises
    ------
    ValueError
        For bad input, or when the run would exceed :data:`MAX_SAMPLES` or :data:`MAX_EVENTS`.
    """
    choice("method", method, ("compiled", "held-theta"))
    road = table_ii_road() if road is None else road
    duration = positive("duration", duration)
    sample_time = positive("sample_time", sample_time)
    budget = _check_work(duration, sample_time, bridge, actuator)
    if method == "held-theta":
        return _simulate_loop_held(params, actuator, bridge, road, duration, sample_time,
                                   positive("max_interval", max_interval))
    from .loop_kernel import NQ, loop_kernel

    max_step = positive("max_step", max_step)
    if not isinstance(dc_link, DCLink):
        raise ValueError(f"dc_link must be a DCLink, got {dc_link!r}")
    act, br = actuator, bridge
    A0, x0, comps, f_in = _layout(params, act, road)
    n = A0.shape[0]
    U = br.supply_voltage
    y0 = np.zeros(n + 2 + NQ)
    y0[:n] = x0
    y0[n + 1] = U  # capacitor charged, no battery current
    ts = np.arange(0.0, duration + 0.5 * sample_time, sample_time)
    ts[-1] = min(ts[-1], duration) if ts.size > 1 else ts[-1]
    g = np.ascontiguousarray(force_law(params, "electromagnetic"), dtype=float)
    from scipy.sparse import csr_matrix

    if device is None:
        dev = np.zeros(4)
    elif isinstance(device, Device):
        dev = np.array([device.v0, device.r_on, device.vf0, device.rf], dtype=float)
    else:
        raise ValueError(f"device must be None (lossless bridges) or a Device, got {device!r}")

    A0s = csr_matrix(A0)
    args = (y0, A0s.data.astype(float), A0s.indices.astype(np.int64), A0s.indptr.astype(np.int64),
            np.ascontiguousarray(f_in, dtype=float), g, act.force_constant,
            act.inductance, act.pole_pitch, U, br.band, dc_link.battery_resistance, dc_link.battery_inductance,
            dc_link.capacitance, dev, ts, max_step)
    status, Y, UA, UB, sw_t, sw_i, n_sw, ivl, n_ivl = loop_kernel(*args, budget)
    if status != 0:  # the estimate was short (should not happen: eq. (25) bounds the frequency)
        status, Y, UA, UB, sw_t, sw_i, n_sw, ivl, n_ivl = loop_kernel(*args, 8 * budget)
        if status != 0:
            raise ValueError(f"more than {8 * budget} switchings per phase: the loop does not settle into "
                             f"hysteresis operation; check band, inductance and supply_voltage")
    q = n + 2
    qv = Y[-1, q:q + NQ]
    quad = {"dc_energy": qv[0], "i2": qv[1], "mechanical": qv[2], "transistor_abs": qv[3], "transistor_i2": qv[4],
            "diode_abs": qv[5], "diode_i2": qv[6], "battery_drawn": qv[7], "battery_regenerated": qv[8],
            "capacitor_i2": qv[9], "battery_i2": qv[10], "conduction": qv[11]}
    sw = [list(sw_t[ph, :n_sw[ph]]) for ph in (0, 1)]
    res = _result(ts, Y[:, :n], UA, UB, params, act, comps, sw, ivl[:n_ivl].copy())
    from dataclasses import replace

    return replace(res, device=device, quadratures=quad, switch_currents=(sw_i[0, :n_sw[0]].copy(), sw_i[1, :n_sw[1]].copy()),
                   i_bat=Y[:, n].copy(), v_c=Y[:, n + 1].copy(), supply_voltage=U)


def _simulate_loop_held(params: QuarterCar, actuator: TwoPhaseActuator, bridge: HysteresisBridge, road: Road,
                        duration: float, sample_time: float, max_interval: float) -> LoopResult:
    """The pure-numpy event-driven loop: θ held over each interval, closed form in between.

    Parameters
    ----------
    params : QuarterCar
        Masses, stiffnesses and the force-law gains ``b_s``, ``C`` of eq. (6).
    actuator, bridge : TwoPhaseActuator, HysteresisBridge
    road : Sine or SumOfSines
        Default: the Table II road.
    duration : float
        s.
    sample_time : float
        Output sampling, s (the solution is exact at each sample).
    max_interval : float
        Longest interval over which θ is held, s.
    """
    act, br = actuator, bridge
    A0, x, comps, f_in = _layout(params, act, road)
    n = A0.shape[0]
    U, di, L = br.supply_voltage, br.band, act.inductance
    out_t = np.arange(0.0, duration + 0.5 * sample_time, sample_time)
    X = np.empty((out_t.size, n))
    UA = np.empty(out_t.size)
    UB = np.empty(out_t.size)
    TH = np.empty(out_t.size)
    k_out = 0
    u = np.array([U, U])
    sw: list[list[float]] = [[], []]
    battery: list[float] = []
    t0 = 0.0
    # ramp time across the band sets the scan step for bracketing the crossings
    while t0 < duration:
        theta = math.pi * (x[0] - x[1]) / act.pole_pitch + math.pi / 2
        s, c = math.sin(theta), math.cos(theta)
        rows = _switching_rows(n, params, act, s, c)
        err = rows @ x
        for ph in (0, 1):  # start-of-interval decisions (initial state, or a band already left)
            if u[ph] > 0 and err[ph] > di:
                u[ph] = -U
            elif u[ph] < 0 and err[ph] < -di:
                u[ph] = U
        A = _a_theta(A0, f_in, act, s, c)
        bvec = np.zeros(n)
        bvec[4], bvec[5] = u[0] / L, u[1] / L
        xp = -np.linalg.solve(A, bvec)
        lam, V = np.linalg.eig(A)
        d = np.linalg.solve(V, (x - xp).astype(complex))
        rv = rows @ V  # (2, n)
        base = rows @ xp
        offset = np.sign(u) * di  # crossing when i - i* = +Δi (u > 0) or -Δi (u < 0)

        def g(tau: float, ph: int, base=base, rv=rv, lam=lam, d=d, offset=offset) -> float:
            return float(base[ph] + (rv[ph] @ (np.exp(lam * tau) * d)).real - offset[ph])

        horizon = min(max_interval, duration - t0)
        taus = np.linspace(0.0, horizon, 9)
        G = base[:, None] + (rv @ (np.exp(np.outer(lam, taus)) * d[:, None])).real - offset[:, None]
        hit_tau, hit_ph = horizon, -1
        for ph in (0, 1):
            sgn = G[ph] >= 0 if u[ph] > 0 else G[ph] <= 0
            idx = np.flatnonzero(sgn[1:])
            if idx.size:
                j = idx[0] + 1
                a, b = taus[j - 1], taus[j]
                tau = brentq(g, a, b, args=(ph,), xtol=1e-12, rtol=1e-12) if G[ph, j - 1] != 0 else a
                if tau < hit_tau:
                    hit_tau, hit_ph = tau, ph
        hit_tau = max(hit_tau, 1e-12)
        t1 = t0 + hit_tau
        # samples in [t0, t1)
        k_end = k_out
        while k_end < out_t.size and out_t[k_end] < t1:
            k_end += 1
        if k_end > k_out:
            tt = out_t[k_out:k_end] - t0
            X[k_out:k_end] = xp + (V @ (np.exp(np.outer(lam, tt)) * d[:, None])).real.T
            UA[k_out:k_end], UB[k_out:k_end] = u[0], u[1]
            TH[k_out:k_end] = theta
            k_out = k_end
        x_new = xp + (V @ (np.exp(lam * hit_tau) * d)).real
        # ∫ x dt over the interval in closed form: xp τ + V diag((e^{λτ} - 1)/λ) d
        integral = xp * hit_tau + (V @ (np.expm1(lam * hit_tau) / lam * d)).real
        battery.append(u[0] * integral[4] + u[1] * integral[5])
        x = x_new
        t0 = t1
        if hit_ph >= 0:
            sw[hit_ph].append(t1)
            u[hit_ph] = -u[hit_ph]
    if k_out < out_t.size:  # the last sample
        X[k_out:] = x
        UA[k_out:], UB[k_out:] = u[0], u[1]
        TH[k_out:] = math.pi * (x[0] - x[1]) / act.pole_pitch + math.pi / 2
    return _result(out_t, X, UA, UB, params, act, comps, sw, np.array(battery))


def _result(t, X, UA, UB, params, act, comps, sw, battery=None) -> LoopResult:
    zs, zu, vs, vu, ia, ib = X[:, :6].T
    zr = sum(X[:, 6 + 2 * k] for k in range(len(comps)))
    theta = math.pi * (zs - zu) / act.pole_pitch + math.pi / 2
    F = act.force(ia, ib, theta)
    fref = X[:, :4] @ force_law(params, "electromagnetic")  # eq (6)
    plant = state_space(params, "plant")
    k_a = plant.output_index("a_s")
    a_s = X[:, :4] @ plant.C[k_a] + np.column_stack([zr, F]) @ plant.D[k_a]
    return LoopResult(t=t, z_s=zs, z_u=zu, v_s=vs, v_u=vu, i_a=ia, i_b=ib, u_a=UA, u_b=UB, road=zr, theta=theta,
                      force=F, force_reference=fref, a_s=a_s, switch_times=(np.array(sw[0]), np.array(sw[1])),
                      actuator=act, battery_intervals=battery)


def simulate_loop_fixed_step(params: QuarterCar = TABLE_I, actuator: TwoPhaseActuator = TwoPhaseActuator(),
                             bridge: HysteresisBridge = HysteresisBridge(), road: Road | None = None,
                             duration: float = 0.1, dt: float = 1e-6, sample_time: float = 2e-5) -> LoopResult:
    """The same loop integrated by RK4 with fixed steps ``dt`` (s), θ updated continuously and the
    bands checked after every step (switching instants known to within ``dt``)."""
    road = table_ii_road() if road is None else road
    act, br = actuator, bridge
    A0, x, comps, f_in = _layout(params, act, road)
    U, di, L = br.supply_voltage, br.band, act.inductance
    nsteps = int(round(positive("duration", duration) / positive("dt", dt)))
    if nsteps > MAX_FIXED_LOOP_STEPS:
        raise ValueError(f"duration/dt = {nsteps} steps exceeds the limit of {MAX_FIXED_LOOP_STEPS:.0e} of this "
                         "pure-Python reference (about 40 µs per step): raise dt or shorten duration")
    every = max(1, int(round(sample_time / dt)))
    u = np.array([U, U])
    k, tau = act.force_constant, act.pole_pitch

    def f(x: np.ndarray) -> np.ndarray:
        th = math.pi * (x[0] - x[1]) / tau + math.pi / 2
        s, c = math.sin(th), math.cos(th)
        dx = A0 @ x
        F = k * (s * x[4] + c * x[5])
        vr = x[2] - x[3]
        dx[:4] += f_in * F
        dx[4] += (u[0] - k * s * vr) / L
        dx[5] += (u[1] - k * c * vr) / L
        return dx

    ts, Xs, UA, UB = [], [], [], []
    sw: list[list[float]] = [[], []]
    g = force_law(params, "electromagnetic")
    for j in range(nsteps + 1):
        th = math.pi * (x[0] - x[1]) / tau + math.pi / 2
        fref = g @ x[:4]
        err = np.array([x[4] - fref / k * math.sin(th), x[5] - fref / k * math.cos(th)])
        for ph in (0, 1):
            if u[ph] > 0 and err[ph] > di:
                u[ph] = -U
                sw[ph].append(j * dt)
            elif u[ph] < 0 and err[ph] < -di:
                u[ph] = U
                sw[ph].append(j * dt)
        if j % every == 0:
            ts.append(j * dt)
            Xs.append(x.copy())
            UA.append(u[0])
            UB.append(u[1])
        if j == nsteps:
            break
        k1 = f(x)
        k2 = f(x + 0.5 * dt * k1)
        k3 = f(x + 0.5 * dt * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    # the first "switch" of each phase at t = 0 is the initial decision, not an event
    sw = [[s for s in lst if s > 0] for lst in sw]
    return _result(np.array(ts), np.array(Xs), np.array(UA), np.array(UB), params, act, comps, sw)


def compare_with_ideal(loop: LoopResult, ideal) -> dict[str, float]:
    """The drive against the ideal-force model (a :class:`suspension.vehicle.response.Response` of the same road).

    RMS force and body acceleration of both, force tracking error (RMS and largest), stroke (mm),
    largest device switching frequency (Hz), and the energy of :meth:`LoopResult.energy` (J).
    """
    sw = [s for s in loop.switch_times if s.size > 2]
    fmax = max(float((1.0 / (s[2:] - s[:-2])).max()) for s in sw) if sw else 0.0
    return {"rms_force_drive_N": rms(loop.force), "rms_force_ideal_N": rms(ideal["force"]),
            "force_tracking_rms_N": rms(loop.force - loop.force_reference),
            "force_tracking_max_N": float(np.abs(loop.force - loop.force_reference).max()),
            "rms_body_acc_drive": rms(loop.a_s), "rms_body_acc_ideal": rms(ideal["a_s"]),
            "stroke_drive_mm": 1e3 * float(np.ptp(loop.deflection)), "stroke_ideal_mm": 1e3 * float(np.ptp(ideal["deflection"])),
            "max_device_frequency_Hz": fmax, **{f"{k}_J": v for k, v in loop.energy().items()}}


def compare_on_roads(roads: dict[str, Road], duration: float = 1.5, **loop_kwargs) -> dict[str, dict[str, float]]:
    """:func:`compare_with_ideal` on each road, from rest over ``duration`` s (the paper's window)."""
    return {name: compare_with_ideal(simulate_loop(road=rd, duration=duration, **loop_kwargs),
                                     paper_run(rd, "start-up", duration=duration)) for name, rd in roads.items()}
