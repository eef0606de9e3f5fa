"""Actuator requirements from a simulated response (Section II-B of the paper).

The paper sizes the actuator from the stroke, the relative velocity, the
peak and RMS force and the peak and RMS power over a simulated run
(Tables II and III). :func:`actuator_requirements` computes them over a chosen
time window; :func:`paper_run` gives the two windows the book compares: a
short run from rest (``"start-up"``) and the exact periodic steady state
(``"steady-state"``). In steady state the RMS and mean values come from the exact
closed form over the distinct frequencies of the response (:func:`steady_state_requirements`).

The paper does not state its run length. :data:`START_UP_DURATION` (1.5 s) is a least-squares
*fit* to Table III's six RMS rows; :func:`window_identifiability` shows how weakly the tables
identify it (several run lengths fit within the printing precision of the tables) and
:func:`alternative_readings` what else the numbers could come from.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from fractions import Fraction
from functools import lru_cache

import numpy as np

from .. import paper
from .._validate import choice, positive
from .quarter_car import TABLE_I, QuarterCar, state_space
from .response import MAX_SAMPLES, Response, check_samples, from_rest, respond, state_phasors, steady_state
from .road import TABLE_III_CASES, Road, SumOfSines, as_sum, table_iii_road

WINDOWS = ("start-up", "steady-state")
START_UP_DURATION = 1.5
"""Length of the run from rest used for the book's start-up window, s — the least-squares fit to the
six RMS rows of paper Table III (basis *fitted*; see :func:`window_identifiability` for the range of
lengths the tables are consistent with)."""
STEADY_STATE_SAMPLES = 200_000
"""Sample budget of one steady-state window (the peaks are read from it)."""


@dataclass(frozen=True)
class ActuatorRequirements:
    """What an actuator must deliver over one run (SI units).

    Attributes
    ----------
    max_stroke : float
        Peak-to-peak suspension deflection ``max(z_s-z_u) - min(z_s-z_u)``, m.
    max_velocity : float
        Largest ``|ż_s - ż_u|``, m/s.
    peak_force : float
        Largest ``|F_A|``, N.
    rms_force : float
        RMS of ``F_A``, N.
    peak_power : float
        Largest ``|F_A (ż_s-ż_u)|``, W.
    rms_power : float
        RMS of the power, W.
    mean_power : float
        Mean power, W: negative when the actuator absorbs more than it delivers.
    max_delivered_power : float
        Largest positive power (actuator works as a motor), W.
    max_absorbed_power : float
        Largest power absorbed (generator/damper), W, reported positive.
    """

    max_stroke: float
    max_velocity: float
    peak_force: float
    rms_force: float
    peak_power: float
    rms_power: float
    mean_power: float
    max_delivered_power: float
    max_absorbed_power: float

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


def _rms(x: np.ndarray, t: np.ndarray) -> float:
    """RMS over time by the trapezoidal rule (uniform or not)."""
    if t.size < 2 or t[-1] == t[0]:
        return float(np.sqrt(np.mean(x * x)))
    return float(math.sqrt(np.trapezoid(x * x, t) / (t[-1] - t[0])))


def _mean(x: np.ndarray, t: np.ndarray) -> float:
    if t.size < 2 or t[-1] == t[0]:
        return float(np.mean(x))
    return float(np.trapezoid(x, t) / (t[-1] - t[0]))


def actuator_requirements(response: Response, window: tuple[float, float] | None = None) -> ActuatorRequirements:
    """Stroke, velocity, force and power figures of ``response`` over ``window`` (s)."""
    if not isinstance(response, Response):
        raise ValueError("response must be a Response")
    r = response if window is None else response.window(*window)
    d, v, f, p, t = r["deflection"], r["v_rel"], r["force"], r.power, r.t
    return ActuatorRequirements(
        max_stroke=float(d.max() - d.min()),
        max_velocity=float(np.abs(v).max()),
        peak_force=float(np.abs(f).max()),
        rms_force=_rms(f, t),
        peak_power=float(np.abs(p).max()),
        rms_power=_rms(p, t),
        mean_power=_mean(p, t),
        max_delivered_power=float(max(p.max(), 0.0)),
        max_absorbed_power=float(max(-p.min(), 0.0)),
    )


def common_period(road: Road, max_period: float | None = 60.0) -> float:
    """Smallest time after which every component of ``road`` repeats, s.

    Each frequency is read as the simplest fraction within 1e-12 of it (denominator up to 10⁶), so
    decimal frequencies such as 1.0005 Hz are exact (2001/2000 Hz: the period of 1 Hz + 1.0005 Hz
    is 2000 s). If no such fraction exists (incommensurate frequencies) or the common period exceeds
    ``max_period`` (s; ``None``: no cap), ``max_period`` is returned (``inf`` without a cap).
    """
    cap = math.inf if max_period is None else positive("max_period", max_period)
    freqs = [c.frequency for c in as_sum(road).components if c.frequency > 0 and c.amplitude > 0]
    if not freqs:
        return 1.0 if max_period is None else min(1.0, cap)
    fr = []
    for f in freqs:
        x = Fraction(f).limit_denominator(10 ** 6)
        if abs(float(x) - f) > 1e-12 * f or x.numerator == 0:
            return cap
        fr.append(x)
    # period = 1 / gcd(f_k): gcd of fractions = gcd(numerators)/lcm(denominators)
    num, den = 0, 1
    for x in fr:
        num = math.gcd(num, x.numerator)
        den = den * x.denominator // math.gcd(den, x.denominator)
    period = den / num
    return min(period, cap)


def time_grid(road: Road, duration: float, samples_per_period: int = 1000) -> np.ndarray:
    """Uniform grid over ``[0, duration]`` s resolving the fastest road component.

    ``samples_per_period`` samples per period of the fastest component (at least one period per
    second counted); raises ``ValueError`` before any work if the grid would exceed
    :data:`suspension.vehicle.response.MAX_SAMPLES`.
    """
    duration = positive("duration", duration)
    spp = samples_per_period
    if isinstance(spp, bool) or not isinstance(spp, (int, np.integer)) or spp < 4:
        raise ValueError(f"samples_per_period must be an integer >= 4, got {samples_per_period!r}")
    fmax = max([c.frequency for c in as_sum(road).components] + [1.0])
    n = math.ceil(duration * fmax * spp) + 1
    if n > MAX_SAMPLES:
        raise ValueError(f"duration={duration!r} s at {fmax:g} Hz with {spp} samples per period needs {n:,} samples, "
                         f"more than the limit of {MAX_SAMPLES:,}: shorten the duration below "
                         f"{(MAX_SAMPLES - 1) / (fmax * spp):.4g} s or lower the road frequency")
    return np.linspace(0.0, duration, check_samples(n))


def _steady_window(road: Road) -> tuple[float, int, bool]:
    """(length s, samples, whether it is a whole common period) of the steady-state window."""
    fmax = max([c.frequency for c in as_sum(road).components] + [1e-300])
    T = common_period(road, max_period=None)
    spp = 1000
    whole = True
    if not math.isfinite(T) or T * fmax * spp > STEADY_STATE_SAMPLES:
        spp = 200
        if not math.isfinite(T) or T * fmax * spp > STEADY_STATE_SAMPLES:
            T, whole = STEADY_STATE_SAMPLES / (fmax * spp), False
    if fmax < 1e-299:  # a constant road
        return 1.0, 2, True
    return T, int(math.ceil(T * fmax * spp)) + 1, whole


def line_spectrum(road: Road, params: QuarterCar = TABLE_I, kind: str = "electromagnetic",
                  output: str = "force") -> tuple[np.ndarray, np.ndarray]:
    """Distinct frequencies (Hz) and phasors of one output's steady state.

    ``y(t) = Σ_k Im(Y_k e^{j2πf_k t})``; components of ``road`` at the same frequency are merged
    (their phasors add). The zero-frequency line, if any, carries the constant ``Im(Y_0)``.
    """
    ss = state_space(params, kind)
    omega, X = state_phasors(ss, road)
    i = ss.output_index(output)
    comps = as_sum(road).components
    coef = np.array([c.amplitude * np.exp(1j * c.phase) for c in comps])
    Y = X @ ss.C[i] + coef * ss.D[i, 0]
    f, inv = np.unique(omega / (2 * math.pi), return_inverse=True)
    out = np.zeros(f.size, dtype=complex)
    np.add.at(out, inv, Y)
    return f, out


def _rms_of_lines(f: np.ndarray, Y: np.ndarray) -> float:
    dc = float(np.sum(Y[f == 0].imag))
    return math.sqrt(dc * dc + float(np.sum(np.abs(Y[f > 0]) ** 2)) / 2)


def _product_lines(fa, A, fb, B) -> tuple[np.ndarray, np.ndarray]:
    """Lines ``Re(c e^{j2πνt})`` (ν >= 0) of ``Σ Im(A_k e^{..}) · Σ Im(B_l e^{..})``, merged by frequency.

    ``Im a · Im b = ½ Re(a b̄) - ½ Re(a b)``.
    """
    diff = fa[:, None] - fb[None, :]
    summ = fa[:, None] + fb[None, :]
    c_diff = 0.5 * A[:, None] * np.conj(B)[None, :]
    c_sum = -0.5 * A[:, None] * B[None, :]
    nu = np.r_[diff.ravel(), summ.ravel()]
    c = np.r_[c_diff.ravel(), c_sum.ravel()]
    neg = nu < 0
    nu[neg], c[neg] = -nu[neg], np.conj(c[neg])
    nu = np.round(nu, 12)
    u, inv = np.unique(nu, return_inverse=True)
    out = np.zeros(u.size, dtype=complex)
    np.add.at(out, inv, c)
    return u, out


def steady_state_requirements(road: Road, params: QuarterCar = TABLE_I,
                              kind: str = "electromagnetic") -> ActuatorRequirements:
    """Requirements of the periodic (or almost periodic) steady state under ``road`` (SI units).

    RMS force, RMS power and mean power are the exact long-run values over the distinct
    frequencies of the response: ``F_rms² = F_0² + Σ|F_k|²/2`` and, for ``P = F v`` with lines at
    ``f_k ± f_l``, ``P_rms² = P_0² + Σ|P_ν|²/2`` — independent of any window. A finite window of
    length ``T`` differs from them by cross terms of relative size ``~1/(π T Δf)`` for two lines
    ``Δf`` apart (1 Hz + 1.0005 Hz over 1 s gives 221.6 N instead of 156.7 N). The peaks (stroke,
    velocity, force, power) are read from one whole common period sampled finely; when the
    common period does not fit :data:`STEADY_STATE_SAMPLES` the peaks cover the longest window
    that fits (a lower bound of the long-run peaks).
    """
    road = as_sum(road)
    fF, F = line_spectrum(road, params, kind, "force")
    fv, Vl = line_spectrum(road, params, kind, "v_rel")
    nu, P = _product_lines(fF, F, fv, Vl)
    p0 = float(np.sum(P[nu == 0].real))
    rms_p = math.sqrt(p0 * p0 + float(np.sum(np.abs(P[nu > 0]) ** 2)) / 2)
    T, n, _ = _steady_window(road)
    run = steady_state(state_space(params, kind), road, np.linspace(0.0, T, n))
    peaks = actuator_requirements(run)
    return ActuatorRequirements(max_stroke=peaks.max_stroke, max_velocity=peaks.max_velocity,
                                peak_force=peaks.peak_force, rms_force=_rms_of_lines(fF, F),
                                peak_power=peaks.peak_power, rms_power=rms_p, mean_power=p0,
                                max_delivered_power=peaks.max_delivered_power,
                                max_absorbed_power=peaks.max_absorbed_power)


def paper_run(road: Road, window: str = "start-up", params: QuarterCar = TABLE_I,
              kind: str = "electromagnetic", duration: float = START_UP_DURATION) -> Response:
    """The response the paper's tables are computed from.

    ``"start-up"``: from rest over ``[0, duration]`` s (default 1.5 s).
    ``"steady-state"``: the exact periodic steady state over one common period
    of the road components (phasors), or the longest window within
    :data:`STEADY_STATE_SAMPLES` samples.
    """
    choice("window", window, WINDOWS)
    if not isinstance(params, QuarterCar):
        raise ValueError("params must be a QuarterCar")
    road = as_sum(road)
    if window == "start-up":
        return respond(params, kind, road, time_grid(road, duration))
    T, n, _ = _steady_window(road)
    return steady_state(state_space(params, kind), road, np.linspace(0.0, T, n))


def requirements_for(road: Road, window: str = "start-up", params: QuarterCar = TABLE_I,
                     kind: str = "electromagnetic", duration: float = START_UP_DURATION) -> ActuatorRequirements:
    """:func:`actuator_requirements` of :func:`paper_run`; in steady state the RMS and mean values are
    the exact long-run ones of :func:`steady_state_requirements`."""
    choice("window", window, WINDOWS)
    if window == "steady-state":
        if not isinstance(params, QuarterCar):
            raise ValueError("params must be a QuarterCar")
        return steady_state_requirements(road, params, kind)
    return actuator_requirements(paper_run(road, window, params, kind, duration))


def window_sweep(road: Road, durations: np.ndarray, params: QuarterCar = TABLE_I,
                 kind: str = "electromagnetic") -> dict[str, np.ndarray]:
    """Requirements over ``[0, T]`` from rest for each ``T`` in ``durations`` (s).

    One long exact run is cut at each ``T``; the result maps each field of
    :class:`ActuatorRequirements` to an array over ``durations``.
    """
    durations = np.atleast_1d(np.asarray(durations, dtype=float))
    if durations.size == 0 or np.any(~np.isfinite(durations)) or np.any(durations <= 0):
        raise ValueError("durations must be positive and finite")
    resp = respond(params, kind, road, time_grid(road, float(durations.max())))
    rows = [actuator_requirements(resp, (0.0, T)).as_dict() for T in durations]
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


RMS_ROWS = (("rms_force", "N"), ("rms_power", "W"))
"""The Table III rows the start-up window is fitted to — RMS force and RMS power of cases 1–3."""


def printing_noise(values: list[float], half_unit: float = 0.5) -> float:
    """RMS relative error that printing ``values`` to whole units adds, -.

    Each printed value is taken as uniformly distributed within ± ``half_unit`` of the true one
    (standard deviation ``half_unit/√3``); the result is the RMS of the relative errors,
    ``√(mean((h/√3/v)²))``. For Table III's 186, 451, 1041 N and 21, 139, 615 W it is 0.57 %,
    dominated by the 21 W printed with two digits.
    """
    v = np.asarray(values, dtype=float)
    if v.size == 0 or np.any(~np.isfinite(v)) or np.any(v <= 0):
        raise ValueError("values must be positive finite numbers")
    return float(math.sqrt(np.mean((positive("half_unit", half_unit) / math.sqrt(3) / v) ** 2)))


def _cumulative_rms(x: np.ndarray, t: np.ndarray, T: np.ndarray) -> np.ndarray:
    """RMS of ``x`` over ``[t_0, T_i]`` for each ``T_i`` (trapezoid rule on the grid ``t``)."""
    c = np.r_[0.0, np.cumsum(0.5 * (x[1:] ** 2 + x[:-1] ** 2) * np.diff(t))]
    k = np.clip(np.searchsorted(t, T - 1e-12), 1, t.size - 1)
    return np.sqrt(c[k] / (t[k] - t[0]))


def table_iii_rms_deviation(durations: np.ndarray, params: QuarterCar = TABLE_I, kind: str = "electromagnetic",
                            phases: tuple[float, float] = (0.0, 0.0), start: str = "rest") -> np.ndarray:
    """RMS over Table III's six RMS rows of the relative deviation ours/paper − 1, for each run length (s).

    ``phases`` are the start phases of the 1.2 Hz and 9 Hz sines (rad); ``start`` is ``"rest"`` (the run
    starts with the car at rest) or ``"steady"`` (the window ``[0, T]`` is cut from the periodic steady
    state). One exact run per case, sampled at 4 kHz, is cut at every length.
    """

    choice("start", start, ("rest", "steady"))
    T = np.atleast_1d(np.asarray(durations, dtype=float))
    if T.size == 0 or np.any(~np.isfinite(T)) or np.any(T <= 0) or T.max() > 60:
        raise ValueError("durations must be positive, finite and at most 60 s")
    ph = [float(x) for x in phases]
    if len(ph) != 2 or not all(math.isfinite(x) for x in ph):
        raise ValueError("phases must be two finite angles (rad)")
    ss = state_space(params, kind)
    t = np.linspace(0.0, T.max(), int(math.ceil(T.max() * 4000)) + 1)
    err = np.zeros(T.size)
    for case, ((a1, f1), (a2, f2)) in TABLE_III_CASES.items():
        road = SumOfSines.of((a1, f1, ph[0]), (a2, f2, ph[1]))
        r = from_rest(ss, road, t) if start == "rest" else steady_state(ss, road, t)
        for q, (series) in (("rms_force", r["force"]), ("rms_power", r.power)):
            err += (_cumulative_rms(series, t, T) / paper.TABLE_III[case][q] - 1.0) ** 2
    return np.sqrt(err / 6)


@dataclass(frozen=True)
class WindowFit:
    """How well paper Table III identifies the length of the run from rest.

    Attributes
    ----------
    durations : ndarray
        Swept run lengths, s.
    deviation : ndarray
        RMS relative deviation of the six RMS rows (-) at each run length.
    best : float
        Length with the smallest deviation, s (the fitted :data:`START_UP_DURATION`).
    minima : tuple of float
        Every local minimum below ``threshold``: (length s, deviation -), by increasing deviation.
    threshold : float
        Deviation accepted as consistent with the tables: the printing noise of the six values
        (:func:`printing_noise`), -.
    consistent : tuple of float
        Intervals of lengths (s) whose deviation is within ``threshold``.
    """

    durations: np.ndarray
    deviation: np.ndarray
    best: float
    minima: tuple[tuple[float, float], ...]
    threshold: float
    consistent: tuple[tuple[float, float], ...]

    @property
    def consistent_range(self) -> tuple[float, float]:
        """Shortest and longest consistent length, s."""
        return self.consistent[0][0], self.consistent[-1][1]


@lru_cache(maxsize=4)
def _window_fit(lo: float, hi: float, step: float, threshold: float | None) -> WindowFit:
    T = np.arange(lo, hi + step / 2, step)
    e = table_iii_rms_deviation(T)
    thr = threshold if threshold is not None else printing_noise(
        [paper.TABLE_III[c][q] for c in (1, 2, 3) for q, _ in RMS_ROWS])
    k = np.flatnonzero((e[1:-1] <= e[:-2]) & (e[1:-1] <= e[2:])) + 1
    minima = tuple(sorted(((round(float(T[i]), 4), float(e[i])) for i in k if e[i] <= thr), key=lambda m: m[1]))
    ok = e <= thr
    intervals, start = [], None
    for i, flag in enumerate(ok):
        if flag and start is None:
            start = i
        if start is not None and (not flag or i == ok.size - 1):
            stop = i if flag else i - 1
            intervals.append((round(float(T[start]), 4), round(float(T[stop]), 4)))
            start = None
    return WindowFit(T, e, float(T[np.argmin(e)]), minima, float(thr), tuple(intervals))


def window_identifiability(lo: float = 0.8, hi: float = 4.0, step: float = 0.005,
                           threshold: float | None = None) -> WindowFit:
    """Sweep the run length ``T`` over ``[lo, hi]`` s and report every length consistent with Table III.

    The deviation at each ``T`` is :func:`table_iii_rms_deviation`; ``threshold`` (default: the printing
    noise of the six published values, 0.57 %) decides which lengths are consistent.
    """
    lo, hi, step = positive("lo", lo), positive("hi", hi), positive("step", step)
    if not lo < hi <= 60 or (hi - lo) / step > 20_000:
        raise ValueError("need lo < hi <= 60 s and at most 20 000 steps")
    if threshold is not None:
        threshold = positive("threshold", threshold)
    return _window_fit(float(lo), float(hi), float(step), threshold)


def alternative_readings(durations: np.ndarray | None = None, phases: int = 8) -> list[dict]:
    """What else could produce Table III's RMS rows: the best length and deviation of each hypothesis.

    Hypotheses: the book's (both sines start at zero, from rest); the 9 Hz sine started at each of
    ``phases`` phases (from rest); both sines shifted by the same phase (from rest); windows ``[0, T]``
    of the periodic steady state (no start-up at all). Returns rows ``{"hypothesis", "phase_rad",
    "best_T_s", "deviation"}``.
    """
    T = np.arange(0.8, 4.0, 0.005) if durations is None else np.asarray(durations, dtype=float)
    if isinstance(phases, bool) or not isinstance(phases, int) or not 1 <= phases <= 64:
        raise ValueError(f"phases must be an integer in 1..64, got {phases!r}")
    rows = []

    def add(name, ph, e):
        i = int(np.argmin(e))
        rows.append({"hypothesis": name, "phase_rad": round(ph, 4), "best_T_s": round(float(T[i]), 4),
                     "deviation": float(e[i])})

    add("from rest, sines start at zero (the book)", 0.0, table_iii_rms_deviation(T))
    for ph in np.arange(1, phases) * 2 * math.pi / phases:
        add("from rest, 9 Hz sine phase shifted", float(ph), table_iii_rms_deviation(T, phases=(0.0, float(ph))))
    for ph in np.arange(1, phases) * 2 * math.pi / phases:
        add("from rest, both sines phase shifted", float(ph), table_iii_rms_deviation(T, phases=(float(ph), float(ph))))
    add("window of the periodic steady state", 0.0, table_iii_rms_deviation(T, start="steady"))
    return rows


def design_envelope(window: str = "start-up", params: QuarterCar = TABLE_I,
                    kind: str = "electromagnetic") -> dict[str, float]:
    """The worst case over the three Table III roads: what Table IV should hold (SI units).

    Returns the largest stroke (m), relative velocity (m/s), RMS force (N),
    peak force (N) and RMS power (W) over the cases, with the case number
    that set each in ``"<name>_case"``.
    """

    reqs = {c: requirements_for(table_iii_road(c), window, params, kind) for c in (1, 2, 3)}
    out: dict[str, float] = {}
    for name in ("max_stroke", "max_velocity", "rms_force", "peak_force", "rms_power"):
        case = max(reqs, key=lambda c: getattr(reqs[c], name))
        out[name] = getattr(reqs[case], name)
        out[f"{name}_case"] = case
    return out
