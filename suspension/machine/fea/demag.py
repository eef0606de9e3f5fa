"""Demagnetization check of the magnets in a finite-element field (SI units: A/m, °C)."""

from __future__ import annotations

from dataclasses import dataclass

from ..magnets import MU0, SQUARENESS, MagnetGrade, grade, intrinsic_polarization
from .pitch import Solution


@dataclass(frozen=True)
class Demagnetization:
    """Demagnetization check of the magnets in a finite-element field (SI units).

    Attributes
    ----------
    temperature : float
        Magnet temperature, °C.
    knee_field : float
        ``H_k`` (A/m): ``J`` has fallen to ``0.9 J_r`` (datasheet knee, ``-0.9 H_cJ(T)``).
    onset_field : float
        Field (A/m) at which the intrinsic curve has left the recoil line by 1 % of ``J_r``: irreversible
        loss starts about here.
    min_field : float
        Most negative ``H`` along the easy axis in the magnets, A/m.
    fraction_beyond_knee : float
        Magnet volume fraction (0–1) with ``H`` below ``H_k``.
    fraction_beyond_onset : float
        Magnet volume fraction (0–1) with ``H`` below the onset field.
    """

    temperature: float
    knee_field: float
    onset_field: float
    min_field: float
    fraction_beyond_knee: float
    fraction_beyond_onset: float

    @property
    def safe(self) -> bool:
        """No magnet volume beyond the onset of irreversible loss."""
        return self.fraction_beyond_onset == 0.0


def onset_field(magnet: MagnetGrade | str, temperature: float, loss: float = 0.01) -> float:
    """Field (A/m) at which :func:`~suspension.machine.magnets.intrinsic_polarization` lies ``loss·J_r``
    below the recoil line (bisection to 1 A/m)."""
    g = grade(magnet)
    jr, hcj = g.remanence_at(temperature), g.coercivity_j_at(temperature)
    chi = MU0 * (g.recoil_permeability - 1.0)
    gap = lambda H: (jr + chi * H) - float(intrinsic_polarization(g, H, temperature)) - loss * jr  # noqa: E731
    lo, hi = -hcj, 0.0
    while hi - lo > 1.0:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if gap(mid) < 0 else (mid, hi)
    return 0.5 * (lo + hi)


def demagnetization(solution: Solution) -> Demagnetization:
    """Volume fractions of the magnets beyond the knee and beyond the onset of irreversible loss, from the FEA field."""
    m = solution.model
    g = grade(m.magnet)
    T = m.magnet_temperature
    H, _, vol = solution.magnet_field()
    if g.coercivity_j_at(T) <= 0:   # no coercivity left: the whole magnet is lost
        return Demagnetization(T, 0.0, 0.0, float(H.min()) if H.size else 0.0, 1.0, 1.0)
    hk = -SQUARENESS * g.coercivity_j_at(T)
    h_on = onset_field(g, T)
    if H.size == 0:
        return Demagnetization(T, hk, h_on, 0.0, 0.0, 0.0)
    total = vol.sum()
    return Demagnetization(temperature=T, knee_field=hk, onset_field=h_on, min_field=float(H.min()),
                           fraction_beyond_knee=float(vol[H < hk].sum() / total),
                           fraction_beyond_onset=float(vol[H < h_on].sum() / total))
