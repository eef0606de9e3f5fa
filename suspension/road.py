"""Road inputs ``z_r(t)`` for the quarter car (SI units: m, Hz, rad, s).

A road is a sum of sines ``z_r(t) = Σ a_k sin(2π f_k t + φ_k)``: exact
steady states follow from phasors, and exact responses from rest from the
matrix exponential (see :mod:`suspension.response`). The paper's road inputs
are provided as :func:`table_ii_road` (1.2 Hz, 1 in) and
:func:`table_iii_road` (1.2 Hz + 9 Hz, three amplitude sets).
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Iterable

import numpy as np

from ._validate import finite, non_negative

INCH = 0.0254
"""One inch in metres: the paper's 1-in amplitude is 25.4 mm."""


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
        comps = tuple(self.components)
        if not comps or not all(isinstance(c, Sine) for c in comps):
            raise ValueError("components must be a non-empty sequence of Sine")
        object.__setattr__(self, "components", comps)

    @classmethod
    def of(cls, *pairs: Iterable[float]) -> "SumOfSines":
        """Build from ``(amplitude, frequency[, phase])`` tuples (m, Hz, rad)."""
        return cls(tuple(Sine(*p) for p in pairs))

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
    raise ValueError(f"road must be a Sine or SumOfSines, got {type(road).__name__}")


TABLE_III_CASES = {
    1: ((0.015, 1.2), (0.0005, 9.0)),
    2: ((0.035, 1.2), (0.0015, 9.0)),
    3: ((0.085, 1.2), (0.0025, 9.0)),
}
"""Table III road inputs: (amplitude m, frequency Hz) of the body- and wheel-resonance sines."""


def table_ii_road() -> SumOfSines:
    """The Table II input: a 1.2 Hz sine of 1 in (25.4 mm) amplitude."""
    return SumOfSines.of((INCH, 1.2))


def table_iii_road(case: int) -> SumOfSines:
    """Table III input ``case`` (1, 2 or 3): 1.2 Hz and 9 Hz sines added."""
    if case not in TABLE_III_CASES:
        raise ValueError(f"case must be 1, 2 or 3, got {case!r}")
    return SumOfSines.of(*TABLE_III_CASES[case])


DRUM_HARMONICS = ((2, 0.12), (3, 0.05), (4, 0.02), (5, 0.015))
"""Harmonics of the drum profile, (order, amplitude relative to the fundamental).

The paper's Fig. 17 (the measured spectrum of the drum) is not reproduced in its text; it
shows an almost sinusoidal input with "some frequency components" besides 3.28 Hz. These
values are our assumption of a typical cam-like drum profile; a lab with its own profile
should build the road from its measured spectrum (:func:`suspension.spectrum.amplitude_spectrum`).
"""


def drum_road(frequency: float = 3.28, amplitude: float = 0.008,
              harmonics: tuple[tuple[int, float], ...] = DRUM_HARMONICS) -> SumOfSines:
    """The workbench drum of Section V: ``amplitude`` (m) at ``frequency`` (Hz) plus harmonics.

    ``harmonics`` holds ``(order, relative amplitude)`` pairs; phases alternate 0 and π/2 so that
    the profile is not symmetric (a drum bump rises faster than it falls).
    """
    from ._validate import positive

    f = positive("frequency", frequency)
    a = non_negative("amplitude", amplitude)
    comps = [Sine(a, f)]
    for k, (order, rel) in enumerate(harmonics):
        if int(order) < 2:
            raise ValueError(f"harmonic orders must be integers >= 2, got {order!r}")
        comps.append(Sine(a * non_negative("relative amplitude", rel), f * int(order), (k % 2) * math.pi / 2))
    return SumOfSines(tuple(comps))
