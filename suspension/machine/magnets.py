"""Permanent-magnet grades, working points and demagnetization checks (SI units).

The catalogue (``data/magnet_grades.csv``) holds room-temperature values (20 °C) of sintered
NdFeB N35…N52 with their M/H/SH/UH/EH coercivity classes, bonded NdFeB, SmCo5, Sm2Co17 and
hard ferrite, with a source per row: ``B_r`` is the middle of the grade's band, the
coercivities ``H_cB`` and ``H_cJ`` are datasheet *minima*.

The magnet is modelled by its straight recoil line ``B = B_r + μ0 μ_r H`` in the second
quadrant. The datasheet knee ``H_k`` is the field at which the polarization ``J`` has fallen
to ``0.9·J_r``; the squareness ``H_k/H_cJ`` is taken as 0.9 (a usual figure for sintered
magnets). Irreversible loss starts before the knee: :func:`intrinsic_polarization` gives a
smooth intrinsic curve through ``(H_k, 0.9 J_r)`` and ``(-H_cJ, 0)`` for the finite-element
demagnetization check. Temperature moves ``B_r`` and ``H_cJ`` by their reversible
coefficients, which hold over the range ``T_valid_min…T_valid_max`` of the data file;
temperatures outside it are refused.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

from .._validate import finite, non_negative, positive

MU0 = 4e-7 * math.pi
"""Vacuum permeability, H/m (the classical value; the 2019 SI value differs by 1e-10)."""

SQUARENESS = 0.9
"""Knee field over intrinsic coercivity, ``H_k/H_cJ``."""


@dataclass(frozen=True)
class MagnetGrade:
    """One permanent-magnet grade at 20 °C.

    Attributes
    ----------
    name : str
    material : str
    remanence : float
        ``B_r``, T.
    coercivity_b : float
        Normal coercivity ``H_cB``, A/m.
    coercivity_j : float
        Intrinsic coercivity ``H_cJ``, A/m.
    energy_product : float
        ``(BH)_max``, J/m³.
    recoil_permeability : float
        ``μ_r``, dimensionless.
    density : float
        kg/m³.
    max_temperature : float
        Datasheet maximum working temperature, °C.
    alpha_br : float
        Reversible temperature coefficient of ``B_r``, 1/K.
    beta_hcj : float
        Reversible temperature coefficient of ``H_cJ``, 1/K.
    source : str
        Where the values come from.
    """

    name: str
    material: str
    remanence: float
    coercivity_b: float
    coercivity_j: float
    energy_product: float
    recoil_permeability: float
    density: float
    max_temperature: float
    alpha_br: float
    beta_hcj: float
    source: str
    valid_min: float = -60.0
    valid_max: float = 200.0

    def check_temperature(self, temperature: float) -> float:
        """``temperature`` (°C) as a float if it lies in the grade's validity range, else ``ValueError``."""
        T = _temperature(temperature)
        if not self.valid_min <= T <= self.valid_max:
            raise ValueError(f"temperature must be within {self.valid_min:g}…{self.valid_max:g} °C for {self.name} "
                             f"(the range where its linear temperature coefficients hold), got {temperature!r}")
        return T

    def remanence_at(self, temperature: float) -> float:
        """``B_r(T) = B_r(20 °C)·(1 + α (T - 20))``, T; ``temperature`` in °C within the validity range."""
        T = self.check_temperature(temperature)
        return self.remanence * (1.0 + self.alpha_br * (T - 20.0))

    def coercivity_j_at(self, temperature: float) -> float:
        """``H_cJ(T) = H_cJ(20 °C)·(1 + β (T - 20))``, A/m; ``temperature`` in °C within the validity range."""
        T = self.check_temperature(temperature)
        return max(self.coercivity_j * (1.0 + self.beta_hcj * (T - 20.0)), 0.0)

    def knee_field_at(self, temperature: float) -> float:
        """Field of the knee, ``-SQUARENESS·H_cJ(T)``, A/m (negative)."""
        return -SQUARENESS * self.coercivity_j_at(temperature)


def _temperature(value: float) -> float:
    T = finite("temperature", value)
    if T < -273.15:
        raise ValueError(f"temperature must be above absolute zero (-273.15 °C), got {value!r}")
    return T


@lru_cache(maxsize=1)
def catalogue() -> dict[str, MagnetGrade]:
    """All grades of the data file, by name."""
    text = resources.files("suspension").joinpath("data/magnet_grades.csv").read_text(encoding="utf-8")
    lines = [ln for ln in text.splitlines() if ln and not ln.startswith("#")]
    out: dict[str, MagnetGrade] = {}
    for row in csv.DictReader(lines):
        out[row["grade"]] = MagnetGrade(
            name=row["grade"], material=row["material"], remanence=float(row["Br_T"]),
            coercivity_b=1e3 * float(row["HcB_kA_m"]), coercivity_j=1e3 * float(row["HcJ_kA_m"]),
            energy_product=1e3 * float(row["BHmax_kJ_m3"]), recoil_permeability=float(row["mu_r"]),
            density=float(row["density_kg_m3"]), max_temperature=float(row["T_max_C"]),
            alpha_br=float(row["alpha_Br_pct_K"]) / 100.0, beta_hcj=float(row["beta_HcJ_pct_K"]) / 100.0,
            source=row["source"], valid_min=float(row["T_valid_min_C"]), valid_max=float(row["T_valid_max_C"]))
    return out


def grade(name: str | MagnetGrade) -> MagnetGrade:
    """The grade called ``name`` (e.g. ``"N42SH"``), or ``name`` itself if it is a :class:`MagnetGrade`.

    Anything else raises ``ValueError`` listing the known grades.
    """
    if isinstance(name, MagnetGrade):
        return name
    cat = catalogue()
    if not isinstance(name, str) or name not in cat:
        raise ValueError(f"unknown magnet grade {name!r}; known grades: {', '.join(cat)}")
    return cat[name]


@dataclass(frozen=True)
class WorkingPoint:
    """Magnet operating point on its recoil line (SI units).

    Attributes
    ----------
    flux_density : float
        ``B_m``, T.
    field : float
        ``H_m``, A/m (negative in the second quadrant).
    knee_field : float
        ``H_k`` at the temperature, A/m.
    margin : float
        ``1 - H_m/H_k``: positive is safe, negative means irreversible loss.
    safe : bool
    """

    flux_density: float
    field: float
    knee_field: float
    margin: float
    safe: bool


def working_point(magnet: MagnetGrade | str, permeance_coefficient: float, temperature: float = 20.0,
                  opposing_field: float = 0.0) -> WorkingPoint:
    """Operating point for the load line ``B = -μ0 P_c H`` shifted by an opposing field.

    Parameters
    ----------
    magnet : MagnetGrade or str
    permeance_coefficient : float
        ``P_c = -B/(μ0 H)`` of the magnetic circuit, > 0 (about ``h_m/g`` for a
        magnet of length ``h_m`` driving a gap ``g`` of equal area).
    temperature : float
        °C.
    opposing_field : float
        Armature-reaction field that pushes the magnet towards demagnetization, A/m, >= 0.

    Returns
    -------
    WorkingPoint
        From ``B_r(T) + μ0 μ_r H = -μ0 P_c (H + H_a)``.
    """
    m = grade(magnet)
    pc = positive("permeance_coefficient", permeance_coefficient)
    ha = non_negative("opposing_field", opposing_field)
    br = m.remanence_at(temperature)
    # B = br + mu0 mu_r H and B = -mu0 pc (H + ha)
    H = -(br + MU0 * pc * ha) / (MU0 * (m.recoil_permeability + pc))
    B = br + MU0 * m.recoil_permeability * H
    hk = m.knee_field_at(temperature)
    margin = 1.0 - H / hk if hk < 0 else -math.inf
    return WorkingPoint(flux_density=B, field=H, knee_field=hk, margin=margin, safe=margin > 0)


def max_safe_temperature(magnet: MagnetGrade | str, permeance_coefficient: float, opposing_field: float = 0.0,
                         t_low: float = -40.0, t_high: float = 400.0) -> float:
    """Highest temperature (°C) in ``[t_low, t_high]`` at which :func:`working_point` is still safe.

    The interval is clipped to the grade's validity range.
    For magnets whose ``H_cJ`` rises with temperature (ferrite) the danger is cold, and the
    function returns ``t_high`` if the magnet is safe there. Bisection to 0.01 K.
    """
    m = grade(magnet)
    t_low, t_high = max(finite("t_low", t_low), m.valid_min), min(finite("t_high", t_high), m.valid_max)
    if t_low >= t_high:
        raise ValueError(f"t_low must be below t_high within {m.name}'s validity range {m.valid_min:g}…{m.valid_max:g} °C")
    safe = lambda T: working_point(m, permeance_coefficient, T, opposing_field).safe  # noqa: E731
    if not safe(t_low):
        return -math.inf
    if safe(t_high):
        return t_high
    lo, hi = t_low, t_high
    while hi - lo > 0.01:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if safe(mid) else (lo, mid)
    return lo


def intrinsic_polarization(magnet: MagnetGrade | str, field, temperature: float = 20.0):
    """Polarization ``J(H)`` (T) along the easy axis on a smooth intrinsic curve, ``H`` (A/m, array).

    ``J(H) = J_rec(H)·(1 - 2σ(H))`` with the recoil line ``J_rec = B_r + μ0 (μ_r - 1) H`` and the
    logistic ``σ = 1/(1 + exp((H + H_cJ)/a))``: ``J(-H_cJ) = 0`` exactly, and the width ``a`` is set so that
    ``J(H_k) = 0.9 J_r`` at the datasheet knee ``H_k = -0.9 H_cJ``. ``J`` tends to ``-J_rec`` (reversed
    magnet) far beyond ``H_cJ``. It is an anhysteretic first-quadrant-to-third model: it says where the
    magnet would lose polarization, not what it recovers afterwards.
    """
    import numpy as np

    m = grade(magnet)
    jr, hcj = m.remanence_at(temperature), m.coercivity_j_at(temperature)
    chi = MU0 * (m.recoil_permeability - 1.0)
    H = np.asarray(field, dtype=float)
    a = knee_width(m, temperature)
    sigma = 0.5 * (1.0 - np.tanh((H + hcj) / (2.0 * a)))          # logistic, overflow-free
    return (jr + chi * H) * (1.0 - 2.0 * sigma)


def knee_width(magnet: MagnetGrade | str, temperature: float = 20.0) -> float:
    """Width ``a`` (A/m) of the knee of :func:`intrinsic_polarization` at ``temperature`` (°C)."""
    m = grade(magnet)
    jr, hcj = m.remanence_at(temperature), m.coercivity_j_at(temperature)
    if hcj <= 0:
        raise ValueError(f"temperature {temperature!r} °C leaves {m.name} without coercivity")
    chi = MU0 * (m.recoil_permeability - 1.0)
    hk = -SQUARENESS * hcj
    jrec_k = jr + chi * hk
    sigma_k = 0.5 * (1.0 - 0.9 * jr / jrec_k)
    return (hk + hcj) / math.log(1.0 / sigma_k - 1.0)


def catalogue_frame(names: list[str] | None = None):
    """The catalogue (or some grades) as a table in datasheet units (T, kA/m, °C, %/K), with each row's source."""
    import pandas as pd

    cat = catalogue()
    rows = [{"grade": g.name, "material": g.material, "Br (T)": g.remanence, "HcB (kA/m)": g.coercivity_b / 1e3,
             "HcJ (kA/m)": g.coercivity_j / 1e3, "T_max (°C)": g.max_temperature, "α Br (%/K)": 100 * g.alpha_br,
             "β HcJ (%/K)": 100 * g.beta_hcj, "source": g.source}
            for g in (cat.values() if names is None else [grade(n) for n in names])]
    return pd.DataFrame(rows).set_index("grade")
