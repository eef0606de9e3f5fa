"""Ride comfort: the ISO 2631 exposure boundaries the paper uses, and ISO 2631-1:1997 weighting
and evaluation (SI units: m/s², Hz, s; exposure times in hours).

**ISO 2631 (1978, amended 1982/1985), vertical vibration.** The *fatigue-decreased proficiency*
(FDP) boundary gives, for each exposure time, the RMS acceleration allowed at 4–8 Hz; below 4 Hz
it rises as ``(4/f)^½`` and above 8 Hz as ``f/8`` (range 1–80 Hz). The *exposure limit* is twice
the FDP boundary and the *reduced comfort* boundary is the FDP boundary divided by 3.15. The
allowed exposure for a set of discrete components is judged band by band: each component against
the boundary at its own frequency, the shortest time governing.

**ISO 2631-1:1997.** Frequency weightings ``W_k`` (vertical, seated) and ``W_d`` (horizontal) are
products of a band limit (Butterworth high-pass at 0.4 Hz and low-pass at 100 Hz), an
acceleration–velocity transition and, for ``W_k``, an upward step; they are applied in the
frequency domain (exactly) or in the time domain (bilinear transform with each section
pre-warped at its own corner frequency). The evaluation quantities are the weighted RMS
``a_w``, the running RMS and its maximum (MTVV), the vibration dose value (VDV) and the
crest factor; Annex C gives the comfort reactions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validate import choice, finite, positive

# ---------------------------------------------------------------- ISO 2631 (1985) boundaries

FDP_DURATIONS_H = np.array([1 / 60, 16 / 60, 25 / 60, 1.0, 2.5, 4.0, 8.0, 16.0, 24.0])
FDP_4_8_HZ = np.array([2.80, 2.12, 1.80, 1.18, 0.71, 0.53, 0.315, 0.212, 0.14])
"""Fatigue-decreased proficiency boundary at 4–8 Hz (m/s² RMS) for each exposure time (h), vertical."""

BOUNDARIES = {"fatigue": 1.0, "exposure": 2.0, "reduced-comfort": 1.0 / 3.15}
"""Level of each ISO 2631 boundary relative to the fatigue-decreased proficiency boundary."""


def frequency_allowance(frequency: np.ndarray) -> np.ndarray:
    """Vertical boundary shape: ``(4/f)^½`` below 4 Hz, 1 at 4–8 Hz, ``f/8`` above 8 Hz (1–80 Hz)."""
    f = np.asarray(frequency, dtype=float)
    if np.any(~np.isfinite(f)) or np.any(f < 1.0) or np.any(f > 80.0):
        raise ValueError("frequency must lie in the 1–80 Hz range of ISO 2631 (1985)")
    return np.where(f < 4.0, np.sqrt(4.0 / f), np.where(f > 8.0, f / 8.0, 1.0))


def boundary(frequency: float, duration_h: float, kind: str = "reduced-comfort") -> float:
    """The ISO 2631 (1985) vertical boundary (m/s² RMS) at ``frequency`` (Hz) for an exposure of ``duration_h`` hours.

    Between the tabulated exposure times the boundary is interpolated linearly in log–log.
    """
    choice("kind", kind, BOUNDARIES)
    T = positive("duration_h", duration_h)
    if not FDP_DURATIONS_H[0] <= T <= FDP_DURATIONS_H[-1]:
        raise ValueError(f"duration_h must lie between 1 min and 24 h, got {duration_h!r}")
    a48 = math.exp(np.interp(math.log(T), np.log(FDP_DURATIONS_H), np.log(FDP_4_8_HZ)))
    return float(a48 * frequency_allowance(frequency) * BOUNDARIES[kind])


def _time_for_level(a48: float) -> float:
    """Exposure time (h) at which the FDP boundary at 4–8 Hz equals ``a48``, log–log, extrapolated beyond the table."""
    la, lt = np.log(FDP_4_8_HZ[::-1]), np.log(FDP_DURATIONS_H[::-1])
    x = math.log(a48)
    if x <= la[0]:
        k = 0
    elif x >= la[-1]:
        k = la.size - 2
    else:
        k = int(np.searchsorted(la, x)) - 1
    slope = (lt[k + 1] - lt[k]) / (la[k + 1] - la[k])
    y = lt[k] + slope * (x - la[k])
    if not math.log(1e-20) <= y <= math.log(1e20):
        raise ValueError(f"rms acceleration gives an exposure time of e^{y:.0f} h, outside 1e-20 to 1e20 h: beyond "
                         "any meaningful extrapolation of the ISO 2631 table (1 min to 24 h)")
    return float(math.exp(y))


@dataclass(frozen=True)
class Exposure:
    """Result of :func:`exposure_time`: allowed time (h), governing frequency (Hz), and whether it is
    outside the 1 min – 24 h table (then log–log extrapolated)."""

    hours: float
    governing_frequency: float
    extrapolated: bool


def exposure_time(components: list[tuple[float, float]], kind: str = "reduced-comfort", level: float = 1.0) -> Exposure:
    """Allowed exposure (h) to discrete vertical components ``[(frequency Hz, RMS m/s²), …]``, band by band.

    ``level`` scales the boundary (1 = the standard's); it is what :func:`fit_boundary_level` adjusts.
    """
    choice("kind", kind, BOUNDARIES)
    lv = positive("level", level)
    try:
        components = [tuple(c) for c in components]
    except TypeError:
        raise ValueError("components must be a list of (frequency Hz, rms m/s²) pairs") from None
    if not components:
        raise ValueError("components must hold at least one (frequency, rms) pair")
    if any(len(c) != 2 for c in components):
        raise ValueError("components must be a list of (frequency Hz, rms m/s²) pairs")
    best = None
    for f, a in components:
        a = positive("rms acceleration", a)
        f = finite("frequency", f)
        a48 = a / (float(frequency_allowance(f)) * BOUNDARIES[kind] * lv)
        T = _time_for_level(a48)
        if best is None or T < best[0]:
            best = (T, float(f))
    T, f = best
    return Exposure(hours=T, governing_frequency=f, extrapolated=not FDP_DURATIONS_H[0] <= T <= FDP_DURATIONS_H[-1])


def fit_boundary_level(cases: list[list[tuple[float, float]]], hours: list[float], kind: str = "reduced-comfort") -> float:
    """The boundary level (× the standard's) that best reproduces given exposure times, least squares in log time."""
    from scipy.optimize import minimize_scalar

    try:
        h = np.asarray(hours, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("hours must be positive numbers") from None
    if h.ndim != 1 or h.size != len(cases) or h.size == 0 or np.any(~np.isfinite(h)) or np.any(h <= 0):
        raise ValueError("hours must be one positive exposure time per case")
    target = np.log(h)

    def cost(log_level: float) -> float:
        got = np.log([exposure_time(c, kind, math.exp(log_level)).hours for c in cases])
        return float(np.sum((got - target) ** 2))

    return float(math.exp(minimize_scalar(cost, bounds=(-3, 3), method="bounded").x))


# ---------------------------------------------------------------- ISO 2631-1:1997 weightings

WEIGHTINGS = {
    # f1, f2 (band limits), f3, f4, Q4 (a-v transition), f5, Q5, f6, Q6 (upward step) — Hz
    "Wk": dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, Q4=0.63, f5=2.37, Q5=0.91, f6=3.35, Q6=0.91),
    "Wd": dict(f1=0.4, f2=100.0, f3=2.0, f4=2.0, Q4=0.63),
}

ISO2631_1_TABLE = {
    # one-third-octave centre (Hz): (Wk, Wd) weighting factors ×1000, ISO 2631-1:1997 Table 3
    0.1: (31.2, 62.4), 0.125: (48.6, 97.3), 0.16: (79.0, 158), 0.2: (121, 243), 0.25: (182, 365),
    0.315: (263, 530), 0.4: (352, 713), 0.5: (418, 853), 0.63: (459, 944), 0.8: (477, 992), 1.0: (482, 1011),
    1.25: (484, 1008), 1.6: (494, 968), 2.0: (531, 890), 2.5: (631, 776), 3.15: (804, 642), 4.0: (967, 512),
    5.0: (1039, 409), 6.3: (1054, 323), 8.0: (1036, 253), 10.0: (988, 202), 12.5: (902, 161), 16.0: (768, 125),
    20.0: (636, 100), 25.0: (513, 80.0), 31.5: (405, 63.2), 40.0: (314, 49.4), 50.0: (246, 38.8),
    63.0: (186, 29.5), 80.0: (132, 21.1), 100.0: (88.7, 14.1), 125.0: (54.0, 8.63), 160.0: (28.5, 4.55),
    200.0: (15.2, 2.43), 250.0: (7.90, 1.26), 315.0: (3.98, 0.64), 400.0: (1.95, 0.31),
}
"""The standard's tabulated weighting factors, for checking the filter definitions."""


def _sections(name: str, warp=lambda w: w):
    """Analog second-order sections (b, a) in s of the weighting, corner frequencies passed through ``warp``."""
    choice("weighting", name, WEIGHTINGS)
    p = WEIGHTINGS[name]
    w = {k: warp(2 * math.pi * v) for k, v in p.items() if k.startswith("f")}
    q = 1 / math.sqrt(2)
    secs = [([1.0, 0.0, 0.0], [1.0, w["f1"] / q, w["f1"] ** 2]),                       # high-pass
            ([0.0, 0.0, w["f2"] ** 2], [1.0, w["f2"] / q, w["f2"] ** 2]),              # low-pass
            ([0.0, 1.0 / w["f3"], 1.0], [1.0 / w["f4"] ** 2, 1.0 / (p["Q4"] * w["f4"]), 1.0])]  # a-v transition
    if "f5" in w:
        k = (w["f5"] / w["f6"]) ** 2
        secs.append(([k / w["f5"] ** 2, k / (p["Q5"] * w["f5"]), k],
                     [1.0 / w["f6"] ** 2, 1.0 / (p["Q6"] * w["f6"]), 1.0]))             # upward step
    return secs


def weighting_gain(frequency: np.ndarray, name: str = "Wk") -> np.ndarray:
    """``|W(j2πf)|`` of the ISO 2631-1 weighting ``name`` at ``frequency`` (Hz), from the analog definition.

    Each second-order section ``b(s)/a(s)`` is evaluated in ``s`` below 1 rad/s and in ``1/s`` above
    (numerator and denominator divided by ``s²``), so that no power of ``s`` overflows at any
    finite frequency.
    """
    try:
        f = np.asarray(frequency, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("frequency must be finite and non-negative numbers") from None
    if np.any(~np.isfinite(f)) or np.any(f < 0):
        raise ValueError("frequency must be finite and non-negative")
    s = 2j * math.pi * f
    big = np.abs(s) > 1.0
    with np.errstate(all="ignore"):
        r = np.where(big, 1.0 / np.where(big, s, 1.0), 0.0)
    s_low = np.where(big, 0.0, s)
    H = np.ones_like(s)
    with np.errstate(all="ignore"):
        for b, a in _sections(name):
            low = np.polyval(b, s_low) / np.polyval(a, s_low)
            high = np.polyval(b[::-1], r) / np.polyval(a[::-1], r)
            H = H * np.where(big, high, low)
    return np.abs(H)


def weighting_sos(name: str, fs: float) -> np.ndarray:
    """Digital second-order sections of the weighting at sample rate ``fs`` (Hz).

    Each analog section goes through the bilinear transform with its corner frequencies
    pre-warped, ``ω → 2 f_s tan(ω / 2 f_s)``, so that the digital filter matches the analog one
    at every corner; ``fs`` should be at least a few times the 100 Hz band limit.
    """
    fs = _fs(fs)
    if fs <= 2 * WEIGHTINGS[choice("weighting", name, WEIGHTINGS)]["f2"]:
        raise ValueError(f"fs must exceed twice the {WEIGHTINGS[name]['f2']} Hz band limit, got {fs!r}")
    warp = lambda w: 2 * fs * math.tan(w / (2 * fs))  # noqa: E731
    from scipy import signal  # imported on use: with scipy.stats it is most of the package's import time

    sos = []
    for b, a in _sections(name, warp):
        bz, az = signal.bilinear(b, a, fs)
        bz, az = np.pad(bz, (3 - bz.size, 0)), np.pad(az, (3 - az.size, 0))
        sos.append(np.r_[bz, az] / az[0])
    return np.array(sos)


def weight(x: np.ndarray, fs: float, name: str = "Wk") -> np.ndarray:
    """Frequency-weighted acceleration in the time domain (m/s²), causal filtering from rest."""
    sos = weighting_sos(name, fs)
    from scipy import signal  # imported on use: with scipy.stats it is most of the package's import time

    return signal.sosfilt(sos, _signal(x))


def _signal(x: np.ndarray) -> np.ndarray:
    try:
        x = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("the signal must be a 1-D array of finite numbers") from None
    if x.ndim != 1 or x.size < 2 or not np.all(np.isfinite(x)):
        raise ValueError("the signal must be a 1-D array of at least 2 finite samples")
    if np.abs(x).max() > 1e60:
        raise ValueError("the signal's samples must be below 1e60 m/s² in magnitude (powers would overflow)")
    return x


def _fs(fs: float) -> float:
    fs = positive("fs", fs)
    if fs > 1e7:
        raise ValueError(f"fs must be at most 1e7 Hz, got {fs!r}")
    return fs


def weighted_rms_spectral(x: np.ndarray, fs: float, name: str = "Wk") -> float:
    """``a_w`` computed in the frequency domain: the FFT of ``x`` times ``|W|``, by Parseval (m/s²)."""
    x = _signal(x)
    X = np.fft.rfft(x - x.mean())
    f = np.fft.rfftfreq(x.size, 1.0 / _fs(fs))
    P = np.abs(X * weighting_gain(f, name)) ** 2
    P[1:-1 if x.size % 2 == 0 else None] *= 2
    return float(math.sqrt(P.sum()) / x.size)


def rms(x: np.ndarray) -> float:
    """Root mean square."""
    x = _signal(x)
    return float(math.sqrt(np.mean(x * x)))


def running_rms(x: np.ndarray, fs: float, tau: float = 1.0) -> np.ndarray:
    """ISO 2631-1 running RMS with exponential averaging, integration time ``tau`` (s)."""
    x = _signal(x)
    tau = positive("tau", tau)
    if tau > 1e6:
        raise ValueError(f"tau must be at most 1e6 s, got {tau!r}")
    a = math.exp(-1.0 / (_fs(fs) * tau))
    from scipy import signal  # imported on use: with scipy.stats it is most of the package's import time

    y = signal.lfilter([1 - a], [1, -a], x * x)
    return np.sqrt(y)


def mtvv(x: np.ndarray, fs: float, tau: float = 1.0) -> float:
    """Maximum transient vibration value: the largest running RMS (m/s²)."""
    return float(running_rms(x, fs, tau).max())


def vdv(x: np.ndarray, fs: float) -> float:
    """Vibration dose value ``(∫ a⁴ dt)^¼``, m/s^1.75."""
    x = _signal(x)
    return float((np.sum(x ** 4) / _fs(fs)) ** 0.25)


def crest_factor(x: np.ndarray) -> float:
    """Peak over RMS of a (weighted) signal."""
    x = _signal(x)
    r = rms(x)
    if r == 0:
        raise ValueError("the signal is identically zero: its crest factor is undefined")
    return float(np.abs(x).max() / r)


COMFORT_SCALE = [(0.315, "not uncomfortable"), (0.63, "a little uncomfortable"), (1.0, "fairly uncomfortable"),
                 (1.6, "uncomfortable"), (2.5, "very uncomfortable"), (math.inf, "extremely uncomfortable")]
"""ISO 2631-1 Annex C, upper ends of the (overlapping) bands taken as limits."""


def comfort_reaction(aw: float) -> str:
    """Likely reaction of passengers to an overall weighted RMS ``a_w`` (m/s²), ISO 2631-1 Annex C."""
    a = finite("aw", aw)
    if a < 0:
        raise ValueError(f"aw must be non-negative, got {aw!r}")
    return next(label for limit, label in COMFORT_SCALE if a < limit)
