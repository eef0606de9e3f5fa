"""Road inputs ``z_r(t)`` for the quarter car (SI units: m, Hz, rad, s).

A road is a sum of sines ``z_r(t) = Σ a_k sin(2π f_k t + φ_k)``: exact
steady states follow from phasors, and exact responses from rest from the
matrix exponential (see :mod:`suspension.vehicle.response`). The paper's road inputs
are provided as :func:`table_ii_road` (1.2 Hz, 1 in) and
:func:`table_iii_road` (1.2 Hz + 9 Hz, three amplitude sets).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from .._validate import finite, non_negative, positive

INCH = 0.0254
"""One inch in metres — the paper's 1-in amplitude is 25.4 mm."""
MAX_COMPONENTS = 100_000
"""Most sines one road may hold."""
MAX_FREQUENCY = 1e6
"""Highest road frequency accepted, Hz (far above any vehicle dynamics)."""


@dataclass(frozen=True)
class Sine:
    """One sinusoidal road component ``a sin(2π f t + φ)``.

    Parameters
    ----------
    amplitude : float
        ``a``, m (zero-to-peak), >= 0.
    frequency : float
        ``f``, Hz, >= 0.
    phase : float
        ``φ``, rad.
    """

    amplitude: float
    frequency: float
    phase: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "amplitude", non_negative("amplitude", self.amplitude))
        object.__setattr__(self, "frequency", non_negative("frequency", self.frequency))
        object.__setattr__(self, "phase", finite("phase", self.phase))
        if self.amplitude > 1e3:
            raise ValueError(f"amplitude must be at most 1000 m, got {self.amplitude!r}")
        if self.frequency > MAX_FREQUENCY:
            raise ValueError(f"frequency must be at most {MAX_FREQUENCY:g} Hz, got {self.frequency!r}")

    @property
    def omega(self) -> float:
        """Angular frequency ``2π f``, rad/s."""
        return 2.0 * math.pi * self.frequency

    def displacement(self, t: np.ndarray | float) -> np.ndarray:
        """``z_r(t)``, m."""
        return self.amplitude * np.sin(self.omega * np.asarray(t, dtype=float) + self.phase)

    def velocity(self, t: np.ndarray | float) -> np.ndarray:
        """``ż_r(t)``, m/s."""
        return self.amplitude * self.omega * np.cos(self.omega * np.asarray(t, dtype=float) + self.phase)


@dataclass(frozen=True)
class SumOfSines:
    """A road made of several :class:`Sine` components.

    ``SumOfSines.of((a1, f1), (a2, f2))`` builds one from (amplitude m, frequency Hz)
    pairs (optionally a third item, the phase in rad).
    """

    components: tuple[Sine, ...]

    def __post_init__(self) -> None:
        try:
            comps = tuple(self.components)
        except TypeError:
            raise ValueError("components must be a non-empty sequence of Sine") from None
        if not comps or not all(isinstance(c, Sine) for c in comps):
            raise ValueError("components must be a non-empty sequence of Sine")
        if len(comps) > MAX_COMPONENTS:
            raise ValueError(f"components: at most {MAX_COMPONENTS} sines, got {len(comps)}")
        object.__setattr__(self, "components", comps)

    @classmethod
    def of(cls, *pairs: Iterable[float]) -> SumOfSines:
        """Build from ``(amplitude, frequency[, phase])`` tuples (m, Hz, rad)."""
        if len(pairs) > MAX_COMPONENTS:
            raise ValueError(f"pairs: at most {MAX_COMPONENTS} components, got {len(pairs)}")
        sines = []
        for k, p in enumerate(pairs):
            try:
                items = tuple(p)
            except TypeError:
                items = None
            if items is None or len(items) not in (2, 3):
                raise ValueError(f"pairs[{k}] must be (amplitude m, frequency Hz[, phase rad]), got {p!r}")
            sines.append(Sine(*items))
        return cls(tuple(sines))

    def displacement(self, t: np.ndarray | float) -> np.ndarray:
        """``z_r(t)``, m."""
        return sum(c.displacement(t) for c in self.components)

    def velocity(self, t: np.ndarray | float) -> np.ndarray:
        """``ż_r(t)``, m/s."""
        return sum(c.velocity(t) for c in self.components)


Road = Sine | SumOfSines


def as_sum(road: Road) -> SumOfSines:
    """Any road as a :class:`SumOfSines`; raises ``ValueError`` for anything else."""
    if isinstance(road, SumOfSines):
        return road
    if isinstance(road, Sine):
        return SumOfSines((road,))
    if isinstance(road, RandomRoad):
        return road.as_sines()
    raise ValueError(f"road must be a Sine or SumOfSines, got {type(road).__name__}")


TABLE_III_CASES = {
    1: ((0.015, 1.2), (0.0005, 9.0)),
    2: ((0.035, 1.2), (0.0015, 9.0)),
    3: ((0.085, 1.2), (0.0025, 9.0)),
}
"""Table III road inputs — (amplitude m, frequency Hz) of the body- and wheel-resonance sines."""


def table_ii_road() -> SumOfSines:
    """The Table II input: a 1.2 Hz sine of 1 in (25.4 mm) amplitude."""
    return SumOfSines.of((INCH, 1.2))


def table_iii_road(case: int) -> SumOfSines:
    """Table III input ``case`` (1, 2 or 3): 1.2 Hz and 9 Hz sines added."""
    if isinstance(case, bool) or not isinstance(case, (int, np.integer)) or int(case) not in TABLE_III_CASES:
        raise ValueError(f"case must be 1, 2 or 3, got {case!r}")
    case = int(case)
    return SumOfSines.of(*TABLE_III_CASES[case])


DRUM_HARMONICS = ((2, 0.12), (3, 0.05), (4, 0.02), (5, 0.015))
"""Harmonics of the drum profile, (order, amplitude relative to the fundamental).

The paper's Fig. 17 (the measured spectrum of the drum) is not reproduced in its text; it
shows an almost sinusoidal input with "some frequency components" besides 3.28 Hz. These
values are our assumption of a typical cam-like drum profile; a lab with its own profile
should build the road from its measured spectrum (:func:`suspension.rig.spectrum.amplitude_spectrum`).
"""


def drum_road(frequency: float = 3.28, amplitude: float = 0.008,
              harmonics: tuple[tuple[int, float], ...] = DRUM_HARMONICS) -> SumOfSines:
    """The workbench drum of Section V: ``amplitude`` (m) at ``frequency`` (Hz) plus harmonics.

    ``harmonics`` holds ``(order, relative amplitude)`` pairs; phases alternate 0 and π/2 so that
    the profile is not symmetric (a drum bump rises faster than it falls).
    """
    f = positive("frequency", frequency)
    a = non_negative("amplitude", amplitude)
    comps = [Sine(a, f)]
    try:
        harmonics = [tuple(h) for h in harmonics]
    except TypeError:
        raise ValueError("harmonics must be a sequence of (order, relative amplitude) pairs") from None
    for k, h in enumerate(harmonics):
        if len(h) != 2:
            raise ValueError(f"harmonics[{k}] must be (order, relative amplitude), got {h!r}")
        order, rel = h
        if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or not 2 <= order <= 1000:
            raise ValueError(f"harmonic orders must be integers in 2..1000, got {order!r}")
        comps.append(Sine(a * non_negative("relative amplitude", rel), f * int(order), (k % 2) * math.pi / 2))
    return SumOfSines(tuple(comps))


# ---------------------------------------------------------------- ISO 8608 random roads

ISO8608_CLASSES = {c: 16e-6 * 4 ** k for k, c in enumerate("ABCDEFGH")}
"""ISO 8608 displacement PSD ``G_d(n0)`` at ``n0 = 0.1`` cycle/m (m³), geometric mean of each class."""
ISO8608_N0 = 0.1


def iso8608_psd(n: np.ndarray, road_class: str = "C", waviness: float = 2.0) -> np.ndarray:
    """``G_d(n) = G_d(n0) (n/n0)^-w``, m³ (displacement PSD per cycle/m), ``n`` in cycles/m."""
    if not isinstance(road_class, str) or road_class not in ISO8608_CLASSES:
        raise ValueError(f"road_class must be one of {', '.join(ISO8608_CLASSES)}, got {road_class!r}")
    try:
        n = np.asarray(n, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("spatial frequencies n must be positive numbers") from None
    if np.any(~np.isfinite(n)) or np.any(n <= 0):
        raise ValueError("spatial frequencies n must be positive")
    w = non_negative("waviness", waviness)
    if w > 10:
        raise ValueError(f"waviness must lie in [0, 10], got {waviness!r}")
    with np.errstate(all="ignore"):
        out = ISO8608_CLASSES[road_class] * (n / ISO8608_N0) ** (-w)
    if not np.all(np.isfinite(out)):
        raise ValueError("spatial frequencies n are too far from 0.1 cycle/m for this waviness (overflow)")
    return out


@dataclass(frozen=True)
class RandomRoad:
    """An ISO 8608 profile as a sum of sines on a uniform spatial-frequency grid.

    ``z(x) = Σ a_i sin(2π n_i x + φ_i)`` with ``n_i = i Δn``, ``a_i = √(2 G_d(n_i) Δn)`` and
    random phases (fixed seed). Driven over at ``speed`` (m/s) it becomes the time input
    ``z_r(t) = z(V t)``, with frequencies ``f_i = n_i V``; its period is ``1/(Δn V)``.
    """

    road_class: str
    speed: float
    n: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray

    @property
    def frequencies(self) -> np.ndarray:
        """Temporal frequencies ``n V`` (Hz)."""
        return self.n * self.speed

    @property
    def period(self) -> float:
        """Time after which the input repeats, s."""
        return 1.0 / ((self.n[1] - self.n[0]) * self.speed)

    def as_sines(self) -> SumOfSines:
        """The same road as a :class:`SumOfSines` (for the exact response functions)."""
        return SumOfSines(tuple(Sine(float(a), float(f), float(p))
                                for a, f, p in zip(self.amplitude, self.frequencies, self.phase)))

    def profile(self, x: np.ndarray) -> np.ndarray:
        """Height ``z(x)`` (m) at distances ``x`` (m)."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if x.ndim != 1 or not np.all(np.isfinite(x)):
            raise ValueError("x must be a 1-D array of finite distances (m)")
        if x.size * self.n.size > 50_000_000:
            raise ValueError(f"x: {x.size:,} distances × {self.n.size} lines exceeds 50 000 000 terms; "
                             "evaluate in blocks or use fewer points")
        return np.sum(self.amplitude[:, None] * np.sin(2 * math.pi * self.n[:, None] * x[None] + self.phase[:, None]), axis=0)


def iso8608_road(road_class: str = "C", speed: float = 20.0, n_min: float = 0.011, n_max: float = 2.83,
                 count: int = 400, seed: int = 8608, waviness: float = 2.0) -> RandomRoad:
    """A random ISO 8608 road of ``road_class`` driven at ``speed`` (m/s).

    ``count`` sines on ``n_i = i Δn`` covering ``[n_min, n_max]`` cycles/m (the standard's band
    is 0.011–2.83 cycles/m), amplitudes from the class PSD, phases uniform with ``seed``.
    ``count`` is an integer from 2 to :data:`MAX_COMPONENTS`, ``seed`` a non-negative integer, and the
    band must hold at least two lines (the road's period is ``1/(Δn V)``).
    """
    V = positive("speed", speed)
    if V > 1000:
        raise ValueError(f"speed must be at most 1000 m/s, got {speed!r}")
    lo, hi = positive("n_min", n_min), positive("n_max", n_max)
    if lo >= hi:
        raise ValueError("n_min must be below n_max")
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or not 2 <= count <= MAX_COMPONENTS:
        raise ValueError(f"count must be an integer from 2 to {MAX_COMPONENTS}, got {count!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    count = int(count)
    dn = hi / count
    i = np.arange(max(1, math.ceil(lo / dn - 1e-9)), count + 1)
    if i.size < 2:
        raise ValueError(f"the band n_min={n_min!r} to n_max={n_max!r} cycles/m holds {i.size} line(s) with "
                         f"count={count}: raise count or widen the band (at least two lines are needed)")
    n = i * dn
    if np.max(n) * V > MAX_FREQUENCY:
        raise ValueError(f"n_max × speed = {np.max(n) * V:g} Hz exceeds {MAX_FREQUENCY:g} Hz")
    amp = np.sqrt(2.0 * iso8608_psd(n, road_class, waviness) * dn)
    phase = np.random.default_rng(seed).uniform(0.0, 2 * math.pi, n.size)
    return RandomRoad(road_class, V, n, amp, phase)


def band_psd(road: RandomRoad, dx: float = 0.02, bands_per_octave: int = 3) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """PSD of one generated profile period averaged in fractional-octave bands, beside the class PSD.

    The profile is sampled over exactly one period (``1/Δn`` m) so that the periodogram with a
    rectangular window resolves every line. Returns band centres (cycles/m), the generated PSD
    and the ISO 8608 class PSD averaged over the same bands (m³).
    """
    dx = positive("dx", dx)
    if not isinstance(road, RandomRoad):
        raise ValueError("road must be a RandomRoad")
    if (isinstance(bands_per_octave, bool) or not isinstance(bands_per_octave, (int, np.integer))
            or not 1 <= bands_per_octave <= 24):
        raise ValueError(f"bands_per_octave must be an integer in 1..24, got {bands_per_octave!r}")
    L = 1.0 / (road.n[1] - road.n[0])
    N = int(round(L / dx))
    if N > 2 ** 24 or N < 2 * road.n.size:
        raise ValueError(f"dx={dx!r} m gives {N:,} samples over the {L:.4g} m period: choose dx so that "
                         f"{2 * road.n.size} <= L/dx <= {2 ** 24:,}")
    x = np.arange(N) * (L / N)
    z = road.profile(x)
    Z = np.fft.rfft(z) / N
    G = 2 * np.abs(Z) ** 2 * L  # one-sided PSD, m³ (power per cycle/m)
    edges = road.n[0] * 2.0 ** (np.arange(0, 64) / bands_per_octave)
    edges = edges[edges <= road.n[-1] * 1.0001]
    idx = np.rint(road.n * L).astype(int)  # the FFT bin of each line
    centres, gen, ref = [], [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        k = (road.n >= lo) & (road.n < hi)
        if k.sum() >= 2:
            centres.append(math.sqrt(lo * hi))
            gen.append(G[idx[k]].mean())
            ref.append(iso8608_psd(road.n[k], road.road_class).mean())
    return np.array(centres), np.array(gen), np.array(ref)
