"""The actuator's temperatures under the duties of the requirements chapter (SI units, °C).

A duty is an RMS force and a peak relative speed: paper Table III's roads (the exact periodic steady
state, :func:`~suspension.vehicle.requirements.requirements_for`, *predicted*) and ISO 8608 random roads
driven at a speed (:func:`~suspension.vehicle.ride.ride_metrics`). With the two phases in quadrature the
copper loss follows the force squared at every position, so its mean over the duty is set by the RMS
force alone: ``P = R (F_rms/KΦ)²``, at the winding's temperature, with ``KΦ ∝ B_r(T_magnet)``
(:func:`~suspension.machine.design.evaluate` closes both loops). The thermal time constants are hours,
far longer than a road's period, so the steady state of the mean loss is the continuous temperature.
"""

from __future__ import annotations

import math

import numpy as np

from .._validate import choice, finite, positive
from ..machine.design import (
    AMBIENT,
    THERMAL_CONSTRAINTS,
    Design,
    FeaRating,
    binding_thermal_limit,
    continuous_rating,
    fea_thermal_rating,
    load_study,
    prototype_design,
    reevaluate,
    thermal_geometry,
)
from ..machine.magnets import grade
from ..machine.thermal import COOLANT_RISE, COOLING_PRESETS, COOLINGS, Cooling, steady_state, transient
from ..machine.thermal_materials import NATURAL_CORRELATIONS, G, air
from ..vehicle.requirements import requirements_for
from ..vehicle.ride import ride_metrics
from ..vehicle.road import iso8608_road, table_iii_road

ROAD_CLASSES = ("A", "B", "C", "D")


def prototype_corrected(cooling: str = "natural", ambient: float = AMBIENT, magnet: str | None = None) -> Design:
    """The prototype (:func:`~suspension.machine.design.prototype_design`) with the FEA's force correction.

    The analytical axial-magnet circuit neglects leakage; the stored design study's FEA check of the prototype at
    its natural-convection rating gives the factor, which is applied at every cooling and grade here.
    """
    scale = load_study()["prototype"].force_scale
    return reevaluate(prototype_design(cooling, ambient=ambient, magnet=magnet), force_scale=scale)


def table_iii_duty(case: int) -> dict[str, float]:
    """RMS force (N) and peak relative speed (m/s) of paper Table III's road ``case`` (1–3), steady state."""

    if case not in (1, 2, 3):
        raise ValueError(f"case must be 1, 2 or 3 (paper Table III), got {case!r}")
    r = requirements_for(table_iii_road(case), "steady-state")
    return {"rms_force": r.rms_force, "max_velocity": r.max_velocity}


def road_duty(road_class: str = "C", speed_kmh: float = 90.0) -> dict[str, float]:
    """RMS force (N) and peak relative speed (m/s) of the electromagnetic suspension on an ISO 8608 road."""

    choice("road_class", road_class, ROAD_CLASSES)
    v = positive("speed_kmh", speed_kmh)
    if v > 250:
        raise ValueError(f"speed_kmh must be at most 250 km/h, got {speed_kmh!r}")
    m = ride_metrics(road=iso8608_road(road_class, v / 3.6))
    return {"rms_force": m["rms_force"], "max_velocity": m["max_velocity"]}


def under_duty(design: Design, rms_force: float, max_velocity: float, cooling: str | None = None,
               ambient: float = AMBIENT) -> Design:
    """A design's steady temperatures at a duty (the design re-evaluated at that force, speed and cooling)."""
    return reevaluate(design, force=positive("rms_force", rms_force), speed=finite("max_velocity", max_velocity),
                      ambient=finite("ambient", ambient), **({} if cooling is None else {"cooling": cooling}))


def prototype_duties(cooling: str = "natural", ambient: float = AMBIENT,
                     roads=(("C", 50.0), ("C", 90.0), ("D", 50.0), ("D", 90.0))) -> list[dict]:
    """The prototype's temperatures under Table III's three roads and some ISO 8608 roads (one row each)."""
    choice("cooling", cooling, COOLINGS)
    base = prototype_corrected(cooling, ambient)
    duties = [(f"Table III case {c}", table_iii_duty(c)) for c in (1, 2, 3)]
    duties += [(f"ISO 8608 class {k} at {v:g} km/h", road_duty(k, v)) for k, v in roads]
    rows = []
    for name, duty in duties:
        d = under_duty(base, duty["rms_force"], duty["max_velocity"], cooling, ambient)
        steady = not d.runaway
        rows.append({"duty": name, "rms_force_N": duty["rms_force"], "copper_loss_W": d.copper_loss if steady else None,
                     "winding_C": d.winding_temperature if steady else None,
                     "hot_spot_C": d.hot_spot if steady else None,
                     "magnet_C": d.magnet_temperature if steady else None,
                     "within_limits": bool(steady and max(d.constraints[THERMAL_CONSTRAINTS]) <= 0)})
    return rows


def ratings(design: Design, ambient: float = AMBIENT) -> dict[str, Design]:
    """The continuous rating of a design's geometry with each cooling (``{cooling: Design at its rating}``)."""
    return {c: continuous_rating(reevaluate(design, cooling=c, ambient=ambient), ambient) for c in COOLINGS}


EMISSIVITIES = (0.9, 0.5, 0.2)
"""Surface emissivities of the sensitivity of the rating — a painted or anodised skin (0.9, the default of
:class:`~suspension.machine.thermal.Cooling`, incropera2007 Table A.11), a weathered or oxidised metal (0.5) and
a bare, lightly oxidised aluminium or steel skin (0.2) — *design* values spanning what a strut may have."""


def rating_sensitivity(magnet: str | None = "N35", ambient: float = AMBIENT, emissivities=EMISSIVITIES) -> list[dict]:
    """The prototype's continuous rating with natural convection for each surface emissivity and each form of
    the natural-convection correlation (:data:`~suspension.machine.thermal_materials.NATURAL_CORRELATIONS`).

    One row per (correlation, emissivity): ``rating_N`` (N), its change from the default cooling (all-range
    correlation, ε 0.9) in ``change_pct``, the side's convection and radiation coefficients at the rating
    (``h_convection``, ``h_radiation``, W/(m² K)), the Rayleigh number on the strut's height (``rayleigh``) and
    the limit that binds (``limited_by``).
    """
    eps = [float(e) for e in emissivities]
    if not eps or any(not 0 <= e <= 1 for e in eps):
        raise ValueError(f"emissivities must be values within 0…1, got {emissivities!r}")
    base = prototype_corrected("natural", ambient, magnet)
    rows: list[dict] = []
    for corr in NATURAL_CORRELATIONS:
        for e in eps:
            cool = Cooling("natural", emissivity=e, correlation=corr)
            rated = continuous_rating(base, ambient, cooling=cool)
            geo = thermal_geometry(rated)
            st = steady_state(geo, cool, float(rated.copper_loss_20 or 0.0), ambient, 20.0, rated.iron_loss)
            rows.append({"correlation": corr, "emissivity": e, "rating_N": rated.force,
                         "h_convection": st.coefficients["side"], "h_radiation": st.coefficients["side_radiation"],
                         "rayleigh": _rayleigh(st.temperatures["surface"], ambient, geo.length),
                         "limited_by": binding_thermal_limit(rated)})
    ref = next((r["rating_N"] for r in rows if r["correlation"] == "all-range" and r["emissivity"] == 0.9),
               rows[0]["rating_N"])
    for r in rows:
        r["change_pct"] = 100 * (r["rating_N"] / ref - 1)
    return rows


def _rayleigh(surface: float, ambient: float, height: float) -> float:
    """Rayleigh number of natural convection on a vertical surface of ``height`` m (film properties, β = 1/T)."""
    film = 0.5 * (surface + ambient)
    f = air(film)
    return G * abs(surface - ambient) * height ** 3 / ((film + 273.15) * f.nu * (f.nu / f.pr))


def prototype_fea_rating(magnet: str | None = "N35", cooling: str = "natural", ambient: float = AMBIENT) -> FeaRating:
    """The prototype's continuous rating checked by the heat-conduction FEA
    (:func:`~suspension.machine.design.fea_thermal_rating`): the network's rating, the FEA's magnet and hot-spot
    temperatures there, and the rating with the FEA's temperatures."""
    choice("cooling", cooling, COOLINGS)
    return fea_thermal_rating(prototype_corrected(cooling, ambient, magnet), ambient)


CONTACT_GAPS = (0.0, 1e-5, 2e-5, 3e-5)
"""Equivalent still-air gaps of the armature–jacket contact in m — perfect contact, then 0.01–0.03 mm (*design*
values: a shrink fit leaves micrometres, a slip fit with a bonding compound a few hundredths of a millimetre)."""
COOLER_MASS_PER_KW = 1.5
"""kg of pump, radiator and coolant per kW rejected (*design*, an assumed figure for a small automotive loop: a
pump of about 0.4 kg and a radiator with its fan and coolant of about 1 kg per kW at a 20–30 K approach)."""


def water_sensitivity(design: Design, ambient: float = AMBIENT) -> list[dict]:
    """A water-cooled design under the jacket's stated assumptions (:class:`~suspension.machine.thermal.Cooling`):
    the baseline (perfect contact, a uniform sink, no cooler mass), each armature–jacket contact gap of
    :data:`CONTACT_GAPS`, the coolant warming along one channel at the channel speed, the pump and radiator mass of
    :data:`COOLER_MASS_PER_KW`, and all three together (a 0.01 mm gap). One row each: the assumption, the winding,
    hot-spot and magnet temperatures (°C), the coolant's mean rise (K), the total mass (kg), whether every limit
    holds and the thermal limit that binds.
    """
    if design.cooling != "water":
        raise ValueError(f"design must be water-cooled, got {design.cooling!r}")
    one_channel = Cooling("water").channel_flow
    variants = [("baseline: perfect contact, uniform sink, no cooler", Cooling("water"))]
    variants += [(f"contact gap {1e3 * gap:.2f} mm", Cooling("water", contact_gap=gap)) for gap in CONTACT_GAPS[1:]]
    variants += [(f"coolant warms along one channel ({6e4 * one_channel:.2f} L/min)",
                  Cooling("water", coolant_flow=one_channel)),
                 (f"pump and radiator {COOLER_MASS_PER_KW:g} kg/kW", Cooling("water", cooler_mass_per_kw=COOLER_MASS_PER_KW)),
                 ("all three (contact gap 0.01 mm)", Cooling("water", contact_gap=CONTACT_GAPS[1], coolant_flow=one_channel,
                                                        cooler_mass_per_kw=COOLER_MASS_PER_KW))]
    rows = []
    for name, cool in variants:
        d = reevaluate(design, cooling=cool, ambient=ambient)
        st = steady_state(thermal_geometry(d), cool, float(d.copper_loss_20 or 0.0), ambient, 20.0, d.iron_loss)
        rows.append({"assumption": name, "winding_C": d.winding_temperature, "hot_spot_C": d.hot_spot,
                     "magnet_C": d.magnet_temperature, "coolant_rise_K": 2 * (st.coefficients["sink"] - (ambient + COOLANT_RISE)),
                     "total_mass_kg": d.total_mass, "within_limits": bool(max(d.constraints[THERMAL_CONSTRAINTS]) <= 0),
                     "limited_by": binding_thermal_limit(d)})
    return rows


def temperature_curve(design: Design, cooling: str, ambient: float = AMBIENT, forces=None,
                      max_velocity: float = 1.2) -> dict[str, np.ndarray]:
    """Steady winding, hot-spot and magnet temperatures (°C) and RMS current density (A/m²) against RMS force (N).

    Points without a steady state (:attr:`~suspension.machine.design.Design.runaway`) are dropped, so the curves
    hold no infinity, and their forces are listed in ``runaway``.
    """
    choice("cooling", cooling, COOLINGS)
    forces = np.linspace(50.0, 2000.0, 28) if forces is None else np.asarray(forces, dtype=float)
    if forces.ndim != 1 or forces.size == 0 or forces.size > 400 or np.any(~np.isfinite(forces)) or np.any(forces <= 0):
        raise ValueError("forces must be 1 to 400 positive finite RMS forces (N)")
    out: dict[str, list[float]] = {"force": [], "current_density": [], "winding": [], "hot_spot": [], "magnet": [],
                                   "loss": []}
    runaway: list[float] = []
    for f in forces:
        d = under_duty(design, float(f), max_velocity, cooling, ambient)
        if d.runaway:
            runaway.append(float(f))
            continue
        out["force"].append(float(f))
        out["current_density"].append(d.current_density_rms)
        out["winding"].append(d.winding_temperature)
        out["hot_spot"].append(d.hot_spot)
        out["magnet"].append(d.magnet_temperature)
        out["loss"].append(d.copper_loss)
    res = {k: np.array(v) for k, v in out.items()}
    res["runaway"] = np.array(runaway)
    return res


def force_at_current_density(design: Design, current_density: float) -> float:
    """RMS force (N) that a design's winding gives at an RMS current density (A/m²), at its own temperatures."""
    j = positive("current_density", current_density)
    if j > 40e6:
        raise ValueError(f"current_density must be at most 40 A/mm² (4e7 A/m²), got {current_density!r}")
    # force ∝ ampere-turns ∝ current density at fixed geometry; KΦ depends on the magnet temperature, so
    # three passes, each at the temperatures of the previous force
    f = design.force * j / design.current_density_rms
    for _ in range(3):
        d = reevaluate(design, force=f)
        f = f * j / d.current_density_rms
    return float(f)


def exposure_minutes(design: Design, rms_force: float, cooling: str, ambient: float = AMBIENT,
                     t_max: float = 4 * 3600.0) -> float:
    """Minutes from a cold start (ambient) until the mean winding limit
    (:attr:`~suspension.machine.design.Design.winding_limit`) or the magnet limit is reached at ``rms_force`` (N),
    by the network's transient; ``math.inf`` if the steady state keeps every limit. The loss is held at the hot
    magnets' force constant (conservative: cold magnets need less current)."""

    d = under_duty(design, rms_force, 1.2, cooling, ambient)
    if not d.runaway and max(d.constraints[THERMAL_CONSTRAINTS]) <= 0:
        return math.inf
    t = np.linspace(0.0, positive("t_max", t_max), 241)
    loss20 = d.copper_loss_20
    tr = transient(thermal_geometry(d), COOLING_PRESETS[cooling], t, loss20, ambient, 20.0, d.iron_loss)
    over = np.flatnonzero((tr.temperatures["winding"] > d.winding_limit)
                          | (tr.temperatures["mover"] > grade(d.magnet).max_temperature))
    return float(t[over[0]] / 60.0) if over.size else math.inf
