"""An actuator of the corner: a sized design of chapter 6 (or the prototype) with its winding chosen for
the bus (SI units: m, kg, N, A, Ω, V, °C).

A design of :mod:`suspension.machine.design` fixes the geometry and the ampere-turns; the number of
turns per coil ``N`` is free and sets the trade between current and voltage without changing the
copper loss (at a given fill factor). With per-turn force constant ``k₁ = n_p · (F/NI)`` (N/A per
turn; ``n_p`` poles, the analytical force per ampere-turn corrected by the design's FEA ratio) and
per-turn phase resistance ``r₁ = ρ(T) (n_c/2) 2π r_m /(k_f A_w)`` (Ω per turn²; ``n_c`` coils, two phases
in series, mean turn radius ``r_m``, window ``A_w``), the phase needs ``N (k₁ v + r₁ F/k₁)`` volts at force
``F`` and speed ``v``. As in :func:`suspension.machine.sizing.size_actuator` the turns are the largest
whole number that meets the bus at the design force and Table IV's peak speed (1.2 m/s) with the
winding at its rated temperature, so ``K_Φ = N k₁`` and ``R = N² r₁``. The prototype keeps its own 34
turns (paper Table VI).

The demagnetisation margin is the FEA margin of :func:`suspension.machine.design.verify.demag_margin` (at twice
the verified design current, at the temperature of its verification), shifted to another magnet
temperature by the change of the grade's knee field (*predicted*, first order in temperature).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

from .._validate import choice, finite, positive
from ..machine.design import FILL_FACTOR, PEAK_SPEED, STROKE, Design, load_study, reevaluate
from ..machine.magnets import grade
from ..machine.sizing import COPPER_RESISTIVITY_20C, COPPER_TEMPERATURE_COEFFICIENT, prototype
from ..machine.thermal import COOLINGS

DESIGNS = ("prototype", "natural", "forced-air", "water")
"""Actuators a corner can carry — the paper's prototype (natural convection) and chapter 6's lightest
verified design per cooling."""

EXTERNAL_INDUCTANCE = 5e-3
"""H per phase, the paper's external inductor (Section IV), kept for every design (*given* for the prototype,
*design* for the others)."""


@dataclass(frozen=True)
class Actuator:
    """A design with its winding (see the module docstring).

    Parameters
    ----------
    name : str
        Key of :data:`DESIGNS`.
    design : Design
        The design as rated, at its cooling (force ``design.force`` N, its temperatures °C): chapter 6's designs
        at 1000 N, the prototype at its continuous rating with natural convection.
    turns : int
        Turns per coil.
    stroke : float
        Peak-to-peak travel, m.
    verified_force : float
        Force (N) at which the FEA demagnetisation margin was computed (at twice its current).
    demag_margin : float
        That margin, A/m (positive: the magnets stay clear of the knee).
    demag_temperature : float
        Magnet temperature of that FEA check, °C.
    """

    name: str
    design: Design
    turns: int
    stroke: float
    verified_force: float
    demag_margin: float
    demag_temperature: float
    inductance: float = EXTERNAL_INDUCTANCE

    @property
    def mass(self) -> float:
        """Fixed + moving mass, kg."""
        return self.design.total_mass

    @property
    def peak_force(self) -> float:
        """Largest instantaneous force with a verified demagnetisation margin — twice ``verified_force``, N."""
        return 2.0 * self.verified_force

    def per_turn_resistance(self, temperature: float) -> float:
        """``r₁`` at the winding temperature (°C), Ω per turn² of one phase."""
        return per_turn_resistance(self.design, temperature)

    def resistance(self, temperature: float) -> float:
        """Phase resistance at the winding temperature (°C), Ω."""
        return self.turns ** 2 * self.per_turn_resistance(temperature)

    def force_constant(self, duty: Design) -> float:
        """``K_Φ`` (N/A per phase-current amplitude) with the magnets at the temperature of ``duty``
        (the design re-evaluated at a duty)."""
        return self.turns * duty.poles * duty.force_per_ampere_turn

    def demag_margin_at(self, magnet_temperature: float) -> float:
        """The FEA demagnetisation margin moved to ``magnet_temperature`` (°C), A/m."""
        g = grade(self.design.magnet)
        t = min(finite("magnet_temperature", magnet_temperature), 200.0)
        return self.demag_margin - (g.knee_field_at(t) - g.knee_field_at(min(self.demag_temperature, 200.0)))


def per_turn_resistance(d: Design, temperature: float) -> float:
    """``r₁ = ρ(T)(n_c/2) 2π r_m/(k_f A_w)``, Ω per turn², of a design's phase at ``temperature`` (°C)."""
    area = (d.winding_outer - d.winding_inner) * d.pitch / 2
    rm = 0.5 * (d.winding_inner + d.winding_outer)
    rho = COPPER_RESISTIVITY_20C * (1 + COPPER_TEMPERATURE_COEFFICIENT * (finite("temperature", temperature) - 20.0))
    return rho * (d.coils / 2) * 2 * math.pi * rm / (FILL_FACTOR * area)


def bus_turns(d: Design, bus_voltage: float, speed: float = PEAK_SPEED) -> int:
    """Largest turns per coil with ``N (k₁ v + r₁ F/k₁) ≤ U`` at the design's force and winding temperature."""
    U = positive("bus_voltage", bus_voltage)
    k1 = d.poles * d.force_per_ampere_turn
    per_turn = k1 * positive("speed", speed) + per_turn_resistance(d, d.winding_temperature) * d.force / k1
    n = math.floor(U / per_turn)
    if n < 1:
        raise ValueError(f"bus_voltage {U:g} V is too low for one turn per coil ({per_turn:.1f} V needed)")
    return n


def _fea_corrected(d: Design) -> Design:
    """A stored design with its FEA force ratio folded into the force per ampere-turn (force exactly as rated)."""
    if d.fea_ratio is None or d.fea_ratio == 1.0:
        return d
    return reevaluate(d, force_scale=d.force_scale / d.fea_ratio)


@lru_cache(maxsize=32)
def actuator(name: str, bus_voltage: float = 50.0, cooling: str | None = None) -> Actuator:
    """The actuator ``name`` (:data:`DESIGNS`) wound for ``bus_voltage`` (V), with its own cooling unless
    ``cooling`` is given (then the same geometry and winding are re-rated with that cooling).

    Chapter 6's designs come from the stored design study (:func:`~suspension.machine.design.load_study`),
    corrected by their FEA force ratio; the prototype is its FEA-corrected re-analysis with its 34 turns.
    """
    choice("design", name, DESIGNS)
    U = positive("bus_voltage", bus_voltage)
    if cooling is not None:
        choice("cooling", cooling, COOLINGS)
    study = load_study()
    if name == "prototype":
        p = study["prototype"]
        base = p if cooling in (None, p.cooling) else reevaluate(p, cooling=cooling)
        turns = prototype().turns if U == 50.0 else max(1, math.floor(prototype().turns * U / 50.0))
        return Actuator(name, base, turns, prototype().stroke, p.force,
                        1e3 * (p.demag_margin if p.demag_margin is not None else math.nan), p.magnet_temperature)
    best = study["best"]
    if name not in best:
        raise ValueError(f"the design study holds no verified design for cooling {name!r}")
    d = best[name]
    base = _fea_corrected(d)
    if cooling is not None and cooling != d.cooling:
        base = reevaluate(base, cooling=cooling)
    return Actuator(name, base, bus_turns(_fea_corrected(d), U), STROKE, d.force,
                    1e3 * (d.demag_margin if d.demag_margin is not None else math.nan), d.magnet_temperature)
