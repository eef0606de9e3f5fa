"""Materials of the axisymmetric magnetostatics (SI units: T, A/m, °C).

* :class:`SteelCurve` — a non-linear anhysteretic B–H curve, with its reluctivity ``ν(|B|²)`` tabulated;
* :class:`Linear` — a linear material of relative permeability ``μ_r`` (air, copper, aluminium, ideal iron);
* :class:`Magnet` — a magnet grade at a temperature, magnetised along ``e_r`` or ``e_z`` (either sign), on its
  linear recoil line ``H = ν_m (B - B_r)`` or on its non-linear intrinsic curve along the easy axis
  (:func:`suspension.machine.magnets.intrinsic_polarization`) with ``ν_m`` across it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.interpolate import PchipInterpolator

from ..._validate import choice, finite, positive
from ..magnets import MU0, MagnetGrade, grade, intrinsic_polarization, knee_width

NU0 = 1.0 / MU0
"""Reluctivity of vacuum, m/H."""


@dataclass(frozen=True)
class SteelCurve:
    """Anhysteretic B–H curve ``B = μ0 H + J_s (2/π) atan(π (μ_i - 1) μ0 H / (2 J_s))``.

    It starts with relative permeability ``μ_i``, saturates at polarization ``J_s`` (T) and
    tends to slope μ0, so it never goes below vacuum (the plain Brauer fit does, above 2.5 T).
    """

    saturation: float = 2.0
    initial_permeability: float = 3000.0
    name: str = "steel"

    def b_of_h(self, h: np.ndarray) -> np.ndarray:
        """B (T) for H (A/m)."""
        js, mu = self.saturation, self.initial_permeability
        return MU0 * h + js * (2 / np.pi) * np.arctan(np.pi * (mu - 1) * MU0 * h / (2 * js))

    def reluctivity_table(self, b_max: float = 6.0, n: int = 600):
        """Interpolants of ``ν(b²)`` (m/H) and ``dν/d(b²)`` from the inverse curve (H by bisection); cached."""
        return _reluctivity_table(self, b_max, n)


@lru_cache(maxsize=32)
def _reluctivity_table(curve: SteelCurve, b_max: float, n: int):
    b = np.linspace(0.0, b_max, n)
    lo, hi = np.zeros_like(b), b / MU0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        below = curve.b_of_h(mid) < b
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    h = 0.5 * (lo + hi)
    nu = np.empty_like(b)
    nu[1:] = h[1:] / b[1:]
    nu[0] = 1.0 / (MU0 * curve.initial_permeability)
    spline = PchipInterpolator(b ** 2, nu, extrapolate=True)
    return spline, spline.derivative()


LAMINATION = SteelCurve(saturation=1.95, initial_permeability=5000.0, name="laminated Si steel")
SOLID_STEEL = SteelCurve(saturation=2.05, initial_permeability=1500.0, name="low-carbon steel")


@dataclass(frozen=True)
class Linear:
    """A linear, isotropic material of relative permeability ``relative_permeability`` (air: 1)."""

    relative_permeability: float = 1.0

    def __post_init__(self) -> None:
        positive("relative_permeability", self.relative_permeability)

    @property
    def reluctivity(self) -> float:
        """``1/(μ0 μ_r)``, m/H."""
        return 1.0 / (MU0 * self.relative_permeability)


AIR_MATERIAL = Linear(1.0)


@dataclass(frozen=True)
class Magnet:
    """A permanent magnet: ``grade`` (name or :class:`MagnetGrade`) at ``temperature`` (°C), magnetised along
    ``direction`` (``"axial"``: ``sign·e_z``, ``"radial"``: ``sign·e_r``); ``model`` ``"linear"`` (recoil line)
    or ``"nonlinear"`` (intrinsic curve along the easy axis)."""

    grade: str | MagnetGrade = "N35"
    direction: str = "axial"
    sign: float = 1.0
    temperature: float = 20.0
    model: str = "linear"

    def __post_init__(self) -> None:
        choice("direction", self.direction, ("axial", "radial"))
        choice("model", self.model, ("linear", "nonlinear"))
        if finite("sign", self.sign) not in (1.0, -1.0):
            raise ValueError(f"sign must be +1 or -1, got {self.sign!r}")
        g = grade(self.grade)
        g.check_temperature(self.temperature)
        if self.model == "nonlinear" and g.coercivity_j_at(self.temperature) <= 0:
            raise ValueError(f"temperature {self.temperature:g} °C leaves {g.name} without coercivity: the non-linear "
                             "magnet model needs H_cJ > 0 (use model='linear' or a cooler magnet)")

    @property
    def easy_axis(self) -> tuple[float, float]:
        """Unit magnetisation direction ``(e_r, e_z)``."""
        return (self.sign, 0.0) if self.direction == "radial" else (0.0, self.sign)


@lru_cache(maxsize=64)
def _magnet_table(magnet: MagnetGrade, temperature: float, n: int = 1500):
    """``H(B)`` along the easy axis (A/m) and its derivative for the intrinsic curve at ``temperature``."""
    hcj = magnet.coercivity_j_at(temperature)
    H = np.linspace(-6 * hcj - 1e6, 6 * hcj + 1e6, n)
    H = np.union1d(H, np.linspace(-hcj - 12 * knee_width(magnet, temperature), -hcj + 12 * knee_width(magnet, temperature), 600))
    B = MU0 * H + intrinsic_polarization(magnet, H, temperature)
    spline = PchipInterpolator(B, H, extrapolate=False)
    return spline, spline.derivative(), (B[0], H[0], B[-1], H[-1])


def magnet_h(magnet: MagnetGrade, temperature: float, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``H`` (A/m) along the easy axis on the intrinsic curve for ``B`` (T) along it, and ``dH/dB`` (m/H)."""
    spline, dspline, (b0, h0, b1, h1) = _magnet_table(magnet, temperature)
    inside = (b >= b0) & (b <= b1)
    bc = np.clip(b, b0, b1)
    h = np.where(inside, spline(bc), np.where(b < b0, h0 + (b - b0) * NU0, h1 + (b - b1) * NU0))
    dh = np.where(inside, dspline(bc), NU0)
    return h, dh


def clear_tables() -> None:
    """Forget the cached B–H tables (for benchmarks)."""
    _reluctivity_table.cache_clear()
    _magnet_table.cache_clear()
