"""Evaluate one design vector: sizing in the loop with the thermal network (SI units, °C).

A design is a vector (mover radius, winding build, pole pitch, number of poles, magnet proportions);
:func:`evaluate` sizes the armature wall from the pole flux, counts the coils for the stroke, finds the
ampere-turns for the force from the analytical field at the hot-magnet remanence, the copper loss and, with the
thermal network (:mod:`suspension.machine.thermal`), the winding and magnet temperatures, then the constraints
of :data:`~.parameters.CONSTRAINT_NAMES`.
"""

from __future__ import annotations

import math
from typing import Any

from ..._validate import choice, positive
from .. import thermal_materials as mat
from ..design_topology import TOPOLOGIES, Magnetics, axial_magnetics, ring_magnetics
from ..magnets import grade
from ..sizing import COPPER_DENSITY, COPPER_RESISTIVITY_20C, LAMINATION_DENSITY, STEEL_DENSITY, prototype
from ..thermal import COOLINGS, Cooling, ThermalGeometry, ThermalRunaway, iron_loss_bound, steady_state
from .parameters import (
    AMBIENT,
    ARMATURE_FLUX_DENSITY,
    CLEARANCE,
    END_LENGTH,
    FILL_FACTOR,
    FORCE,
    INSULATION,
    LINER,
    MAGNET,
    MAX_DIAMETER,
    MAX_LENGTH,
    PEAK_SPEED,
    STEEL_LIMIT,
    STROKE,
    Design,
)


def _cooling(c: str | Cooling) -> Cooling:
    return Cooling(choice("cooling", c, COOLINGS)) if isinstance(c, str) else c


def _geometry(topology: str, x) -> dict:
    r1, tc, tau, poles, p1, p2 = (float(v) for v in x)
    poles = int(round(poles))
    rwi = r1 + CLEARANCE
    rwo = rwi + tc
    r2 = rwo + LINER
    if topology == "axial":
        hm = p1 * tau
        return dict(r1=r1, ri=0.0, rwi=rwi, rwo=rwo, r2=r2, tau=tau, poles=poles, hm=hm, hp=tau - hm, alpha=1.0)
    ri = r1 * (1 - p1)
    alpha = 1.0 if topology == "radial" else p2      # the radial mover of Fig. 8(a): rings end to end
    return dict(r1=r1, ri=ri, rwi=rwi, rwo=rwo, r2=r2, tau=tau, poles=poles, hm=alpha * tau, hp=(1 - alpha) * tau,
                alpha=alpha)


def magnetics(topology: str, geo: dict, remanence: float) -> Magnetics:
    """The analytical field of the topology for a geometry from ``_geometry``."""
    if topology == "axial":
        return axial_magnetics(geo["r1"], geo["r2"], geo["rwi"], geo["rwo"], geo["hm"], geo["hp"], remanence)
    return ring_magnetics(topology, geo["ri"], geo["r1"], geo["rwi"], geo["rwo"], geo["r2"], geo["tau"], geo["alpha"],
                          remanence)


def _masses(topology: str, geo: dict, r3: float, housing: float, coils: int, magnet: str) -> tuple[float, float, float, float]:
    """Fixed mass, moving mass, active length and the copper volume (kg, kg, m, m³)."""
    L = coils * geo["tau"] / 2
    vw = math.pi * (geo["rwo"] ** 2 - geo["rwi"] ** 2) * L
    winding = vw * (FILL_FACTOR * COPPER_DENSITY + (1 - FILL_FACTOR) * mat.RESIN.rho)
    liner = math.pi * (geo["r2"] ** 2 - geo["rwo"] ** 2) * L * mat.LINER.rho
    armature = math.pi * (r3 ** 2 - geo["r2"] ** 2) * L * LAMINATION_DENSITY
    ro = r3 + housing
    jacket = math.pi * (ro ** 2 - r3 ** 2) * L * mat.ALUMINIUM.rho
    caps = 2 * math.pi * ro ** 2 * END_LENGTH * mat.ALUMINIUM.rho
    fixed = winding + liner + armature + jacket + caps
    rho_m = grade(magnet).density
    n, tau, r1, ri = geo["poles"], geo["tau"], geo["r1"], geo["ri"]
    if topology == "axial":
        moving = n * math.pi * r1 ** 2 * (geo["hm"] * rho_m + geo["hp"] * STEEL_DENSITY)
    elif topology == "radial":
        ring = math.pi * (r1 ** 2 - ri ** 2)
        moving = n * tau * (ring * (geo["alpha"] * rho_m + (1 - geo["alpha"]) * mat.ALUMINIUM.rho)
                            + math.pi * ri ** 2 * STEEL_DENSITY)
    else:
        moving = n * tau * (math.pi * (r1 ** 2 - ri ** 2) * rho_m + math.pi * ri ** 2 * mat.ALUMINIUM.rho)
    return fixed, moving, L, vw * FILL_FACTOR


def evaluate(topology: str, cooling: str | Cooling, x, force: float = FORCE, ambient: float = AMBIENT,
             magnet: str = MAGNET, insulation: str = INSULATION, force_scale: float = 1.0,
             speed: float = PEAK_SPEED, armature_radius: float | None = None) -> Design:
    """Size and thermally check one design vector ``x`` (see :data:`BOUNDS`) for ``force`` (N) at ``ambient`` (°C).

    ``force_scale`` divides the analytical force per ampere-turn (the FEA correction of
    :func:`~suspension.machine.design.verify.verify` and :func:`~suspension.machine.design.refine.refine_cooling`);
    ``speed`` (m/s) bounds the armature's iron loss (:func:`~suspension.machine.thermal.iron_loss_bound`);
    ``armature_radius`` (m) replaces the wall sized for :data:`ARMATURE_FLUX_DENSITY` (the prototype's is given).
    The magnet remanence is taken at the magnet's computed temperature (two fixed-point passes). A water
    cooling's ``cooler_mass_per_kw`` (kg/kW) charges the fixed mass with the pump and radiator for the loss.
    """
    choice("topology", topology, TOPOLOGIES)
    cool = _cooling(cooling)
    force = positive("force", force)
    limit = mat.INSULATION_CLASSES[choice("insulation", insulation, tuple(mat.INSULATION_CLASSES))]
    m = grade(magnet)
    geo = _geometry(topology, x)
    housing = cool.jacket_thickness if cool.kind == "water" else 0.0
    t_mag = 100.0
    runaway = False
    unit = magnetics(topology, geo, 1.0)   # the field models are linear in the remanence
    for _ in range(2):
        br = m.remanence_at(min(t_mag, getattr(m, "valid_max", 200.0)))
        mg = Magnetics(unit.force_per_ampere_turn * br, unit.pole_flux * br, unit.rod_flux * br, unit.gap_field * br)
        fpa = mg.force_per_ampere_turn / force_scale
        r3 = math.sqrt(geo["r2"] ** 2 + mg.pole_flux / (2 * math.pi * ARMATURE_FLUX_DENSITY)) \
            if armature_radius is None else positive("armature_radius", armature_radius)
        # solid steel is checked with the magnets at the ambient, their coldest and strongest state in the duty
        cold = m.remanence_at(min(ambient, getattr(m, "valid_max", 200.0)))
        if topology == "axial":
            steel = unit.pole_flux * cold / (2 * math.pi * geo["r1"] * geo["hp"])
        elif topology == "radial":
            steel = unit.rod_flux * cold / (math.pi * geo["ri"] ** 2)
        else:
            steel = 0.0
        coils = math.ceil((geo["poles"] * geo["tau"] + STROKE) / (geo["tau"] / 2) - 1e-9)
        coils += coils % 2
        fixed, moving, L, vcu = _masses(topology, geo, r3, housing, coils, magnet)
        ni = force / (geo["poles"] * fpa)
        area = (geo["rwo"] - geo["rwi"]) * geo["tau"] / 2
        rm = 0.5 * (geo["rwi"] + geo["rwo"])
        p20 = coils / 2 * COPPER_RESISTIVITY_20C * 2 * math.pi * rm * ni ** 2 / (FILL_FACTOR * area)
        j_rms = ni / (FILL_FACTOR * area) / math.sqrt(2)
        arm_mass = math.pi * (r3 ** 2 - geo["r2"] ** 2) * L * LAMINATION_DENSITY
        pfe = iron_loss_bound(arm_mass, speed, geo["tau"], ARMATURE_FLUX_DENSITY)
        tg = _thermal_geometry(topology, geo, r3, L)
        try:
            st = steady_state(tg, cool, p20, ambient, 20.0, pfe)
            tw, ths, tm, ploss = st.winding, st.temperatures["hot spot"], st.magnet, st.copper_loss
        except ThermalRunaway:
            runaway = True
            tw = ths = tm = ploss = math.inf
            break
        t_mag = tm
    if cool.kind == "water" and cool.cooler_mass_per_kw > 0 and not runaway:
        fixed += cool.cooler_mass_per_kw * (ploss + pfe) / 1000   # the pump and radiator that reject the loss
    od = 2 * (r3 + housing)
    length = L + 2 * END_LENGTH
    g = (od / MAX_DIAMETER - 1, length / MAX_LENGTH - 1, (tw - mat.winding_limit(insulation)) / 100,
         (ths - limit) / 100, (tm - m.max_temperature) / 100, steel / STEEL_LIMIT - 1,
         (0.003 - geo["ri"]) / 0.003 if topology == "radial" else (0.002 - geo["ri"]) / 0.002 if topology == "halbach"
         else -1.0)
    return Design(topology=topology, cooling=cool.kind, x=tuple(float(v) for v in x), poles=geo["poles"], coils=coils,
                  mover_radius=geo["r1"], rod_radius=geo["ri"], winding_inner=geo["rwi"], winding_outer=geo["rwo"],
                  bore_radius=geo["r2"], armature_radius=r3, outer_diameter=od, length=length, pitch=geo["tau"],
                  magnet_length=geo["hm"], pole_length=geo["hp"], alpha=geo["alpha"], ampere_turns=ni,
                  current_density_rms=j_rms, copper_loss=ploss, iron_loss=pfe, fixed_mass=fixed, moving_mass=moving,
                  total_mass=fixed + moving, force=force, winding_temperature=tw, hot_spot=ths, magnet_temperature=tm,
                  insulation_limit=limit, magnet_limit=m.max_temperature, steel_flux_density=steel,
                  force_per_ampere_turn=fpa, constraints=tuple(float(v) for v in g),
                  feasible=bool(max(g) <= 0), magnet=magnet, force_scale=force_scale, armature_given=armature_radius,
                  copper_loss_20=p20, runaway=runaway, insulation=insulation)


def _thermal_geometry(topology: str, geo: dict, r3: float, L: float) -> ThermalGeometry:
    return ThermalGeometry(mover_radius=geo["r1"], clearance=CLEARANCE, bore_radius=geo["r2"], armature_radius=r3,
                           active_length=L, mover_length=min(geo["poles"] * geo["tau"], L), end_length=END_LENGTH,
                           fill_factor=FILL_FACTOR, liner=LINER, housing_thickness=0.0,
                           rod_radius=geo["ri"] if topology != "axial" else 0.0, **_mover_conduction(topology, geo))


def thermal_geometry(d: Design) -> ThermalGeometry:
    """The :class:`~suspension.machine.thermal.ThermalGeometry` of an evaluated design (without its water jacket,
    which :func:`~suspension.machine.thermal.with_cooling` adds)."""
    geo = _geometry(d.topology, d.x)
    return _thermal_geometry(d.topology, geo, d.armature_radius, d.coils * d.pitch / 2)


def reevaluate(d: Design, **changes) -> Design:
    """:func:`evaluate` again with a design's own topology, cooling, vector, magnet, correction and armature,
    changing only ``changes`` (e.g. ``force``, ``ambient``, ``cooling``)."""
    args: dict[str, Any] = dict(topology=d.topology, cooling=d.cooling, x=d.x, force=d.force, magnet=d.magnet,
                force_scale=d.force_scale, armature_radius=d.armature_given, insulation=d.insulation)
    args.update(changes)
    return evaluate(**args)


def _mover_conduction(topology: str, geo: dict) -> dict:
    """Effective conductivities and heat capacity of the mover (W/(m K), J/(m³ K))."""
    if topology == "axial":
        fm = geo["hm"] / geo["tau"]
        kr = fm * mat.NDFEB.k + (1 - fm) * mat.STEEL.k
        kz = 1 / (fm / mat.NDFEB.k + (1 - fm) / mat.STEEL.k)
        return dict(mover_k_radial=kr, mover_k_axial=kz,
                    mover_heat=fm * mat.NDFEB.volumetric_heat + (1 - fm) * mat.STEEL.volumetric_heat)
    return dict(mover_k_radial=mat.NDFEB.k, mover_k_axial=mat.NDFEB.k, mover_heat=mat.NDFEB.volumetric_heat)



def prototype_design(cooling: str = "natural", force: float = FORCE, ambient: float = AMBIENT,
                     magnet: str | None = None) -> Design:
    """The paper's prototype as re-sized by the book (:func:`~suspension.machine.sizing.prototype`), evaluated here.

    Its geometry (mover, winding, pitch, seven poles) and its N35 magnets (unless ``magnet`` is given) are kept;
    the coil count follows this module's rule for the Table IV stroke.
    """
    p = prototype()
    x = (p.d1 / 2, p.coil_radial - LINER, p.pole_pitch, p.poles, p.hm / p.pole_pitch, 0.0)
    return evaluate("axial", cooling, x, force=force, ambient=ambient, magnet=p.magnet if magnet is None else magnet,
                    armature_radius=p.d3 / 2)
