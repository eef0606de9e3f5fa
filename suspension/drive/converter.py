"""The drive of Section IV: two-phase actuator, two IGBT H-bridges with hysteresis
(sliding-mode) current control, commutation from the LVDT (SI units throughout).

* :class:`TwoPhaseActuator` — per phase ``L di/dt = u - R i - e``, back-EMF
  ``e_A = KΦ v sin θ``, ``e_B = KΦ v cos θ``, force ``F = KΦ (i_A sin θ + i_B cos θ)``.
* :func:`lvdt_deflection`, :func:`electrical_angle` — eqs (26)–(27).
* :func:`phase_references` — ``i_A* = I sin θ``, ``i_B* = I cos θ`` with ``I = F*/KΦ``
  (``K = 1/KΦ`` of Fig. 5): then ``F = KΦ I`` at every position.
* :class:`HysteresisBridge` — eq. (24) with the band stated correctly:
  ``u = +U`` when ``i* - i > Δi``, ``u = -U`` when ``i* - i < -Δi``, otherwise unchanged
  (the paper prints the second condition as ``δi < Δi``).
* :func:`max_switching_frequency` — eq. (25), ``f_max = U/(4 Δi L)``.
* :func:`simulate_drive` — event-driven and exact between switchings at an imposed
  constant speed: each phase is an RL circuit driven by a constant voltage and a
  sinusoidal back-EMF, solved in closed form; each band crossing is found by root finding.
* :func:`simulate_fixed_step` — a plain fixed-step reference of the same circuit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .._validate import finite, positive
from ..machine.sizing import prototype


@dataclass(frozen=True)
class TwoPhaseActuator:
    """Electrical model of the two-phase tubular actuator.

    Parameters
    ----------
    force_constant : float
        ``KΦ``, N/A (eq. (23)): force per ampere of phase-current amplitude, and back-EMF per m/s.
    resistance : float
        Phase resistance, Ω.
    inductance : float
        Phase inductance including the external inductor, H (the paper's ``L1 = L2 = 5 mH``).
    pole_pitch : float
        ``τ``, m: the electrical angle advances by π per pole pitch.
    """

    force_constant: float = 31.57
    resistance: float = 0.341
    inductance: float = 5e-3
    pole_pitch: float = 0.05185

    def __post_init__(self) -> None:
        for name in ("force_constant", "resistance", "inductance", "pole_pitch"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))

    @classmethod
    def from_design(cls, design=None, inductance: float = 5e-3) -> TwoPhaseActuator:
        """From a sized actuator (default: :func:`suspension.machine.sizing.prototype`)."""
        if design is None:
            design = prototype()
        return cls(force_constant=design.force_constant, resistance=design.phase_resistance,
                   inductance=inductance, pole_pitch=design.pole_pitch)

    @property
    def time_constant(self) -> float:
        """``L/R``, s."""
        return self.inductance / self.resistance

    def back_emf(self, speed: np.ndarray, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(e_A, e_B) = KΦ v (sin θ, cos θ)``, V, for relative speed ``v`` (m/s)."""
        e = self.force_constant * np.asarray(speed, dtype=float)
        return e * np.sin(theta), e * np.cos(theta)

    def force(self, i_a: np.ndarray, i_b: np.ndarray, theta: np.ndarray) -> np.ndarray:
        """``F = KΦ (i_A sin θ + i_B cos θ)``, N."""
        return self.force_constant * (np.asarray(i_a) * np.sin(theta) + np.asarray(i_b) * np.cos(theta))


def lvdt_deflection(voltage: np.ndarray, gain: float) -> np.ndarray:
    """Eq. (26): ``z_s - z_u = U_LVDT K_LVDT``, m (``gain`` in m/V)."""
    return np.asarray(voltage, dtype=float) * finite("gain", gain)


def electrical_angle(deflection: np.ndarray, pole_pitch: float, offset: float = math.pi / 2) -> np.ndarray:
    """Eq. (27): ``θ = π (z_s - z_u)/τ + π/2``, rad.

    The paper writes the denominator as ``2h`` with ``h`` "the pole length": one pole pitch
    ``τ = h_m + h_p`` must advance the angle by π, so its ``2h`` is the pole pitch.
    """
    return math.pi * np.asarray(deflection, dtype=float) / positive("pole_pitch", pole_pitch) + offset


def phase_references(force_reference: np.ndarray, theta: np.ndarray, force_constant: float) -> tuple[np.ndarray, np.ndarray]:
    """Commutated current references (Fig. 15): ``I = F*/KΦ``, ``(I sin θ, I cos θ)``, A."""
    amp = np.asarray(force_reference, dtype=float) / positive("force_constant", force_constant)
    return amp * np.sin(theta), amp * np.cos(theta)


@dataclass(frozen=True)
class HysteresisBridge:
    """An IGBT full bridge with a hysteresis current controller, eq. (24).

    Parameters
    ----------
    supply_voltage : float
        ``U``, V: the bridge applies ``+U`` or ``-U`` to its phase.
    band : float
        ``Δi``, A: the current is kept within ``i* ± Δi``.
    """

    supply_voltage: float = 50.0
    band: float = 0.5

    def __post_init__(self) -> None:
        object.__setattr__(self, "supply_voltage", positive("supply_voltage", self.supply_voltage))
        object.__setattr__(self, "band", positive("band", self.band))

    def voltage(self, error: float, previous: float) -> float:
        """Eq. (24) with hysteresis: ``error = i* - i`` (A), ``previous`` the voltage applied so far (V)."""
        if error > self.band:
            return self.supply_voltage
        if error < -self.band:
            return -self.supply_voltage
        return previous


def max_switching_frequency(supply_voltage: float, band: float, inductance: float) -> float:
    """Eq. (25): ``f_max = U / (4 Δi L)``, Hz.

    At zero back-EMF and zero current the phase current ramps at ``±U/L`` across the
    ``2Δi`` band: up in ``2ΔiL/U`` and down in the same time, a period of ``4ΔiL/U``;
    each device of the bridge turns on once per period.
    """
    return positive("supply_voltage", supply_voltage) / (4 * positive("band", band) * positive("inductance", inductance))


@dataclass(frozen=True)
class DriveResult:
    """Output of :func:`simulate_drive` (SI units).

    Attributes
    ----------
    t : ndarray
        Sample times, s.
    i_a : ndarray
        Phase A current, A.
    i_b : ndarray
        Phase B current, A.
    i_a_ref : ndarray
        Phase A current reference, A.
    i_b_ref : ndarray
        Phase B current reference, A.
    u_a : ndarray
        Phase A bridge voltage, V.
    u_b : ndarray
        Phase B bridge voltage, V.
    theta : ndarray
        Electrical angle, rad.
    force : ndarray
        Force, N.
    force_reference : float
        Constant force reference ``F*``, N (as given to :func:`simulate_drive`).
    switch_times : tuple of ndarray
        Switching instants of phase A and phase B, s.
    """

    t: np.ndarray
    i_a: np.ndarray
    i_b: np.ndarray
    i_a_ref: np.ndarray
    i_b_ref: np.ndarray
    u_a: np.ndarray
    u_b: np.ndarray
    theta: np.ndarray
    force: np.ndarray
    force_reference: float
    switch_times: tuple[np.ndarray, np.ndarray]

    def device_frequencies(self, phase: int = 0) -> np.ndarray:
        """Instantaneous switching frequency of each device of a bridge, Hz: ``1/(t_{k+2} - t_k)``."""
        ts = self.switch_times[phase]
        return 1.0 / (ts[2:] - ts[:-2]) if ts.size > 2 else np.zeros(0)

    def mean_voltage(self, phase: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Bridge voltage averaged over each switching period ``[t_k, t_{k+2}]`` of a phase:
        ``(mid-times (s), mean voltage (V))``. The mean is ``(2d − 1) U`` for a duty cycle ``d``; it is
        what the phase needs, ``e + R i + L di/dt``, averaged over the period."""
        if phase not in (0, 1):
            raise ValueError(f"phase must be 0 (A) or 1 (B), got {phase!r}")
        ts = self.switch_times[phase]
        if ts.size < 3:
            return np.zeros(0), np.zeros(0)
        u = self.u_a if phase == 0 else self.u_b
        # u is constant between two switchings: its value in each interval, read at the interval's middle
        mid = 0.5 * (ts[1:] + ts[:-1])
        level = u[np.clip(np.searchsorted(self.t, mid, side="right") - 1, 0, u.size - 1)]
        dur = np.diff(ts)
        area = level[:-1] * dur[:-1] + level[1:] * dur[1:]
        return 0.5 * (ts[2:] + ts[:-2]), area / (ts[2:] - ts[:-2])

    @property
    def max_device_frequency(self) -> float:
        """Largest instantaneous device switching frequency over both bridges, Hz."""
        f = np.concatenate([self.device_frequencies(0), self.device_frequencies(1)])
        return float(f.max()) if f.size else 0.0

    @property
    def mean_device_frequency(self) -> float:
        """Average device switching frequency (events / 2 / duration, both bridges), Hz."""
        T = self.t[-1] - self.t[0]
        return float((self.switch_times[0].size + self.switch_times[1].size) / 4 / T) if T > 0 else 0.0

    @property
    def tracking_error(self) -> float:
        """Largest ``|i* - i|`` over both phases, A."""
        return float(max(np.abs(self.i_a_ref - self.i_a).max(), np.abs(self.i_b_ref - self.i_b).max()))

    @property
    def current_ripple(self) -> float:
        """RMS of ``i - i*`` over both phases, A."""
        return float(np.sqrt(np.mean(np.r_[self.i_a - self.i_a_ref, self.i_b - self.i_b_ref] ** 2)))

    @property
    def force_ripple(self) -> float:
        """Peak-to-peak force divided by the mean force (0 when the mean is 0)."""
        m = float(np.mean(self.force))
        return float((self.force.max() - self.force.min()) / abs(m)) if m else float("inf")


def _phase_solution(act: TwoPhaseActuator, emf_amp: float, omega: float, psi: float):
    """Closed-form pieces of ``L di/dt = u - R i - E sin(ω t + ψ)``: returns ``p(t, u)``."""
    R, L = act.resistance, act.inductance
    Z = complex(R, omega * L)
    mag, ang = abs(Z), math.atan2(omega * L, R)

    def particular(t: np.ndarray, u: float) -> np.ndarray:
        return u / R - emf_amp / mag * np.sin(omega * t + psi - ang)

    return particular


MAX_SCAN = 300_000
"""Largest number of crossing-scan evaluations of one :func:`simulate_drive` run."""
MAX_DRIVE_EVENTS = 40_000
"""Largest number of switching events (both phases, bounded by eq. (25)) of one :func:`simulate_drive` run."""
MAX_FIXED_STEPS = 5_000_000
"""Largest number of steps of one :func:`simulate_fixed_step` run (memory ≈ 40 bytes per step)."""


def simulate_drive(actuator: TwoPhaseActuator = TwoPhaseActuator(), bridge: HysteresisBridge = HysteresisBridge(),
                   force_reference: float = 500.0, speed: float = 0.0, duration: float = 0.02,
                   theta0: float = math.pi / 2, samples_per_interval: int = 8) -> DriveResult:
    """Event-driven simulation of both phases at a constant relative speed, exact between switchings.

    Between two switching events of a phase its voltage ``u`` is constant and the back-EMF is
    ``KΦ v sin(ω_e t + ψ)`` with ``ω_e = π v/τ``; the current is then
    ``i(t) = p(t) + (i(t_0) - p(t_0)) e^{-(t - t_0)R/L}`` with ``p`` the sum of the DC and sinusoidal
    steady states. The reference ``I sin(ω_e t + ψ)`` is also a sinusoid, so the band crossing
    ``i - i* = ±Δi`` is a scalar root, found by bracketing and Brent's method. Both phases start
    on their reference.

    Parameters
    ----------
    actuator, bridge : TwoPhaseActuator, HysteresisBridge
    force_reference : float
        Constant force reference ``F*``, N (``I = F*/KΦ``).
    speed : float
        Imposed relative speed, m/s (back-EMF ``KΦ v``).
    duration : float
        s.
    theta0 : float
        Electrical angle at ``t = 0``, rad.
    samples_per_interval : int
        Output samples per switching interval (the solution is exact at each).
    """
    finite("force_reference", force_reference)
    finite("speed", speed)
    duration = positive("duration", duration)
    finite("theta0", theta0)
    if not isinstance(actuator, TwoPhaseActuator) or not isinstance(bridge, HysteresisBridge):
        raise ValueError("actuator must be a TwoPhaseActuator and bridge a HysteresisBridge")
    spi = samples_per_interval
    if isinstance(spi, bool) or not isinstance(spi, (int, np.integer)) or not 1 <= spi <= 1000:
        raise ValueError(f"samples_per_interval must be an integer from 1 to 1000, got {spi!r}")
    act, br = actuator, bridge
    R, L, U, di = act.resistance, act.inductance, br.supply_voltage, br.band
    I = force_reference / act.force_constant
    E = act.force_constant * speed
    w = math.pi * speed / act.pole_pitch
    decay = R / L
    # time scale of one ramp across the band, for bracketing
    slope_max = (U + abs(E) + R * (abs(I) + di)) / L
    step = 2 * di / slope_max / 4
    scans = 2 * duration / step
    events = 4 * max_switching_frequency(U, di, L) * duration
    if scans > MAX_SCAN or events > MAX_DRIVE_EVENTS:
        raise ValueError(
            f"this run needs about {scans:.3g} crossing-scan steps and up to {events:.3g} switching events "
            f"(limits {MAX_SCAN:.0e} and {MAX_DRIVE_EVENTS:.0e}): the current ramps across the band Δi = {di:g} A "
            f"at up to {slope_max:.3g} A/s (supply_voltage {U:g} V, back-EMF {abs(E):.3g} V from speed, "
            f"R·I = {R * abs(I):.3g} V from force_reference, inductance {L:g} H). Widen band, raise inductance, "
            f"lower force_reference or speed, or shorten duration")

    ts_all, is_all, refs_all, us_all, switches = [], [], [], [], []
    for phase_shift in (0.0, math.pi / 2):
        psi = theta0 + phase_shift
        particular = _phase_solution(act, E, w, psi)

        def ref(t: np.ndarray, psi=psi) -> np.ndarray:
            return I * np.sin(w * t + psi)

        t0, i0 = 0.0, float(ref(0.0))
        # start by pushing towards the reference's derivative sign (either works: the band is symmetric)
        u = U if (I * w * math.cos(psi) + (R * i0 + E * math.sin(psi)) / L) >= 0 else -U
        times, currents, refs, volts, sw = [], [], [], [], []
        while t0 < duration:
            p0 = particular(np.array(t0), u)
            c0 = i0 - p0

            def g(t: float, u=u, c0=c0, t0=t0, particular=particular, ref=ref) -> float:
                return float(particular(np.array(t), u) + c0 * math.exp(-decay * (t - t0)) - ref(np.array(t))
                             - math.copysign(di, u))

            t_hit = None
            a, ga = t0, g(t0)
            while a < duration:
                b = min(a + step, duration)
                gb = g(b)
                if ga < 0 <= gb if u > 0 else ga > 0 >= gb:
                    t_hit = brentq(g, a, b, xtol=1e-13, rtol=1e-12) if gb != 0 else b
                    break
                a, ga = b, gb
            t1 = duration if t_hit is None else t_hit
            tt = np.linspace(t0, t1, samples_per_interval, endpoint=False) if t1 > t0 else np.array([t0])
            ii = particular(tt, u) + c0 * np.exp(-decay * (tt - t0))
            times.append(tt)
            currents.append(ii)
            refs.append(ref(tt))
            volts.append(np.full(tt.size, u))
            i0 = float(particular(np.array(t1), u) + c0 * math.exp(-decay * (t1 - t0)))
            t0 = t1
            if t_hit is not None:
                sw.append(t_hit)
                u = -u
        # final sample
        times.append(np.array([duration]))
        currents.append(np.array([i0]))
        refs.append(ref(np.array([duration])))
        volts.append(np.array([u]))
        ts_all.append(np.concatenate(times))
        is_all.append(np.concatenate(currents))
        refs_all.append(np.concatenate(refs))
        us_all.append(np.concatenate(volts))
        switches.append(np.array(sw))

    # common time base: union of both phases' samples, exact values interpolated only for plotting
    t = np.union1d(ts_all[0], ts_all[1])
    i_a = np.interp(t, ts_all[0], is_all[0])
    i_b = np.interp(t, ts_all[1], is_all[1])
    theta = theta0 + w * t
    ra, rb = I * np.sin(theta), I * np.cos(theta)
    # the bridge voltages are piecewise constant: hold each phase's last value (no interpolation across a switching)
    ua = us_all[0][np.clip(np.searchsorted(ts_all[0], t, side="right") - 1, 0, us_all[0].size - 1)]
    ub = us_all[1][np.clip(np.searchsorted(ts_all[1], t, side="right") - 1, 0, us_all[1].size - 1)]
    return DriveResult(t=t, i_a=i_a, i_b=i_b, i_a_ref=ra, i_b_ref=rb, u_a=ua, u_b=ub, theta=theta,
                       force=act.force(i_a, i_b, theta), force_reference=force_reference,
                       switch_times=(switches[0], switches[1]))


def simulate_fixed_step(actuator: TwoPhaseActuator = TwoPhaseActuator(), bridge: HysteresisBridge = HysteresisBridge(),
                        force_reference: float = 500.0, speed: float = 0.0, duration: float = 0.02,
                        theta0: float = math.pi / 2, dt: float = 1e-6) -> DriveResult:
    """The same circuit integrated with fixed steps ``dt`` (s), checking the band after each step.

    Used to check :func:`simulate_drive`; a switching instant is only known to within ``dt``.
    Each step is the exact RL update for a constant voltage and the back-EMF at mid-step.
    """
    act, br = actuator, bridge
    dt = positive("dt", dt)
    duration = positive("duration", duration)
    finite("force_reference", force_reference)
    finite("speed", speed)
    finite("theta0", theta0)
    if duration / dt > MAX_FIXED_STEPS:
        raise ValueError(f"duration/dt = {duration / dt:.3g} steps exceeds the limit of {MAX_FIXED_STEPS:.0e} "
                         f"(about {40 * duration / dt / 2**30:.3g} GiB): raise dt or shorten duration")
    n = max(1, int(round(duration / dt)))
    t = np.arange(n + 1) * dt
    I = force_reference / act.force_constant
    E = act.force_constant * speed
    w = math.pi * speed / act.pole_pitch
    R, L, di = act.resistance, act.inductance, br.band
    k = math.exp(-R * dt / L)
    out_i, out_u, sw = [], [], []
    for shift in (0.0, math.pi / 2):
        psi = theta0 + shift
        ref = I * np.sin(w * t + psi)
        emf = E * np.sin(w * (t + dt / 2) + psi)
        i = np.empty(n + 1)
        u = np.empty(n + 1)
        i[0] = ref[0]
        ui = br.supply_voltage if (I * w * math.cos(psi) + (R * i[0] + E * math.sin(psi)) / L) >= 0 else -br.supply_voltage
        times = []
        for j in range(n):
            u[j] = ui
            target = (ui - emf[j]) / R
            i[j + 1] = target + (i[j] - target) * k
            err = ref[j + 1] - i[j + 1]
            if (ui > 0 and err < -di) or (ui < 0 and err > di):
                ui = -ui
                times.append(t[j + 1])
        u[n] = ui
        out_i.append(i)
        out_u.append(u)
        sw.append(np.array(times))
    theta = theta0 + w * t
    return DriveResult(t=t, i_a=out_i[0], i_b=out_i[1], i_a_ref=I * np.sin(theta), i_b_ref=I * np.cos(theta),
                       u_a=out_u[0], u_b=out_u[1], theta=theta, force=act.force(out_i[0], out_i[1], theta),
                       force_reference=force_reference, switch_times=(sw[0], sw[1]))


def switching_frequency(supply_voltage: float, band: float, inductance: float,
                        opposing_voltage: float | np.ndarray = 0.0) -> float | np.ndarray:
    """Device switching frequency with a slowly varying opposing voltage ``e' = e + R i`` (V), Hz.

    Rising at ``(U - e')/L`` and falling at ``(U + e')/L`` across ``2Δi`` gives
    ``f = (U² - e'²) / (4 Δi L U)``: eq. (25) at ``e' = 0`` is the maximum. Zero where
    ``|e'| ≥ U`` (the bridge can no longer hold the current in the band). A float for a scalar
    ``opposing_voltage``, an array of its shape for an array (the local frequency along a waveform).
    """
    U = positive("supply_voltage", supply_voltage)
    scale = 4 * positive("band", band) * positive("inductance", inductance) * U
    if np.ndim(opposing_voltage) == 0:
        e = finite("opposing_voltage", opposing_voltage)
        return 0.0 if abs(e) >= U else (U * U - e * e) / scale
    e = np.asarray(opposing_voltage, dtype=float)
    if not np.all(np.isfinite(e)):
        raise ValueError("opposing_voltage must be finite")
    return np.clip((U * U - e * e) / scale, 0.0, None)
