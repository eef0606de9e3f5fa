"""How light can the actuator be? Design optimisation of the tubular actuator per cooling (SI units, °C).

The paper's prototype (110 mm × 600 mm, 19 kg fixed + 9 kg moving, paper Table VI) ends on an open
question: better cooling "could significantly reduce the dimension and weight". This module answers
it for the continuous duty of paper Table IV (1000 N, 160 mm stroke, ≤ 150 mm diameter, ≤ 600 mm
length) with three coolings (natural convection, forced air, a water jacket) and three topologies
(:mod:`.design_topology`):

* **sizing in the loop** — a design is a vector (mover radius, winding build, pole pitch, number of
  poles, magnet proportions); :func:`evaluate` sizes the armature wall from the pole flux, counts the
  coils for the stroke, finds the ampere-turns for the force from the analytical field at the hot-magnet
  remanence, the copper loss and, with the thermal network (:mod:`.thermal`), the winding and magnet
  temperatures; the constraints are the envelope, the insulation class (mean ≤ class - 10 K by
  resistance, hot spot ≤ class), the magnet grade's maximum temperature and the steel flux densities;
* **optimiser** — pymoo's NSGA-II (blank2020) for the Pareto front of total mass against copper loss,
  with a fixed seed (deterministic); the minimum-mass design is the front's lightest feasible member;
* **verification** — the lightest front designs per cooling are re-solved by the nonlinear axisymmetric FEA
  (:func:`~suspension.machine.fea.pitch.solve` for the axial and radial movers, :mod:`.fea.halbach` for the
  quasi-Halbach one) at their hot-magnet temperature, the force averaged over commutated positions; a design
  more than 5 % off is corrected (its ampere-turns scaled and its temperatures recomputed) and re-verified,
  and its demagnetisation margin is computed at twice its current. The table's design per cooling is the
  lightest verified one that keeps every limit.
  :func:`verify` runs the sweep on a local process pool, or on a Dask cluster given a scheduler address.

``python -m suspension design [--json]`` prints :func:`main`'s table.
"""

from __future__ import annotations

import json
import math
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, replace

import numpy as np

from .._extras import require
from .._validate import choice, positive
from . import thermal_materials as mat
from .design_topology import TOPOLOGIES, Magnetics, axial_magnetics, ring_magnetics
from .magnets import grade
from .sizing import COPPER_DENSITY, COPPER_RESISTIVITY_20C, LAMINATION_DENSITY, STEEL_DENSITY
from .thermal import COOLINGS, Cooling, ThermalGeometry, ThermalRunaway, iron_loss_bound, steady_state

FORCE = 1000.0
"""Continuous (RMS) force, N — paper Table IV's steady-state force (*given*)."""
STROKE = 0.160
"""m, paper Table IV (*given*)."""
MAX_DIAMETER = 0.150
MAX_LENGTH = 0.600
"""Envelope, m — paper Table IV (*given*)."""
PEAK_SPEED = 1.2
"""m/s, paper Table IV; bounds the iron loss (*given*)."""
AMBIENT = 40.0
"""°C around the actuator in the wheel arch (*design*)."""
INSULATION = "F"
"""Winding insulation class (IEC 60085), *design*."""
MAGNET = "N38UH"
"""Magnet grade of the new designs (180 °C rated, high coercivity for hot magnets), *design*; the prototype keeps N35."""
CLEARANCE = 0.001
LINER = 3e-4
END_LENGTH = 0.028
"""Mechanical clearance, slot liner and each end cap, m (*design*, as the prototype's sizing)."""
FILL_FACTOR = 0.6
ARMATURE_FLUX_DENSITY = 1.5
"""Laminated armature wall sized for this peak flux density, T (*design*)."""
STEEL_LIMIT = 1.8
"""Largest flux density allowed in solid steel poles or rods, T (*design*)."""
FEA_TOLERANCE = 0.05
"""Largest FEA/analytical force deviation accepted before a design is corrected."""
FEA_H = 0.004
"""Mesh size of the verification solves, m (the Lorentz force is converged to 0.1 % there, see chapter 2)."""

# x = [mover radius, winding build, pole pitch, poles, p1, p2]
BOUNDS = {
    "axial": ([0.012, 0.003, 0.02, 2, 0.35, 0.0], [0.060, 0.030, 0.09, 16, 0.85, 1.0]),
    "radial": ([0.012, 0.003, 0.02, 2, 0.10, 0.0], [0.060, 0.030, 0.09, 16, 0.60, 1.0]),
    "halbach": ([0.012, 0.003, 0.02, 2, 0.15, 0.3], [0.060, 0.030, 0.09, 16, 0.90, 0.85]),
}
"""Design-vector bounds per topology — ``p1`` is ``h_m/τ`` (axial) or ring thickness over mover radius (rings);
``p2`` the radial-segment fraction ``α`` of the pitch (quasi-Halbach; unused otherwise)."""


@dataclass(frozen=True)
class Design:
    """One evaluated design (m, kg, W, N, °C, A·turns). ``feasible`` when every constraint holds."""

    topology: str
    cooling: str
    x: tuple
    poles: int
    coils: int
    mover_radius: float
    rod_radius: float
    winding_inner: float
    winding_outer: float
    bore_radius: float
    armature_radius: float
    outer_diameter: float
    length: float
    pitch: float
    magnet_length: float
    pole_length: float
    alpha: float
    ampere_turns: float
    current_density_rms: float
    copper_loss: float
    iron_loss: float
    fixed_mass: float
    moving_mass: float
    total_mass: float
    force: float
    winding_temperature: float
    hot_spot: float
    magnet_temperature: float
    insulation_limit: float
    magnet_limit: float
    steel_flux_density: float
    force_per_ampere_turn: float
    constraints: tuple
    feasible: bool
    magnet: str = MAGNET
    fea_force: float | None = None
    fea_ratio: float | None = None
    corrected: bool = False
    demag_margin: float | None = None
    force_scale: float = 1.0
    armature_given: float | None = None
    copper_loss_20: float | None = None

    def as_dict(self) -> dict:
        return asdict(self)


CONSTRAINT_NAMES = ("diameter", "length", "winding_mean", "hot_spot", "magnet_temperature", "steel", "geometry")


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

    ``force_scale`` divides the analytical force per ampere-turn (the FEA correction of :func:`verify`);
    ``speed`` (m/s) bounds the armature's iron loss (:func:`~suspension.machine.thermal.iron_loss_bound`);
    ``armature_radius`` (m) replaces the wall sized for :data:`ARMATURE_FLUX_DENSITY` (the prototype's is given).
    The magnet remanence is taken at the magnet's computed temperature (two fixed-point passes).
    """
    choice("topology", topology, TOPOLOGIES)
    cool = _cooling(cooling)
    force = positive("force", force)
    limit = mat.INSULATION_CLASSES[choice("insulation", insulation, tuple(mat.INSULATION_CLASSES))]
    m = grade(magnet)
    geo = _geometry(topology, x)
    housing = cool.jacket_thickness if cool.kind == "water" else 0.0
    t_mag = 100.0
    unit = magnetics(topology, geo, 1.0)   # the field models are linear in the remanence
    for _ in range(2):
        br = m.remanence_at(min(t_mag, getattr(m, "valid_max", 200.0)))
        mg = Magnetics(unit.force_per_ampere_turn * br, unit.pole_flux * br, unit.rod_flux * br, unit.gap_field * br)
        fpa = mg.force_per_ampere_turn / force_scale
        r3 = math.sqrt(geo["r2"] ** 2 + mg.pole_flux / (2 * math.pi * ARMATURE_FLUX_DENSITY)) \
            if armature_radius is None else positive("armature_radius", armature_radius)
        if topology == "axial":
            steel = mg.pole_flux / (2 * math.pi * geo["r1"] * geo["hp"])
        elif topology == "radial":
            steel = mg.rod_flux / (math.pi * geo["ri"] ** 2)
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
            tw = ths = tm = 400.0
            ploss = p20 * 10
            break
        t_mag = tm
    od = 2 * (r3 + housing)
    length = L + 2 * END_LENGTH
    g = (od / MAX_DIAMETER - 1, length / MAX_LENGTH - 1, (tw - (limit - mat.HOT_SPOT_ALLOWANCE)) / 100,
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
                  copper_loss_20=p20)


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
    args = dict(topology=d.topology, cooling=d.cooling, x=d.x, force=d.force, magnet=d.magnet,
                force_scale=d.force_scale, armature_radius=d.armature_given)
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


# ------------------------------------------------------------------ optimisation

@dataclass(frozen=True)
class Front:
    """A Pareto front (mass vs copper loss) of one topology and cooling, lightest first, and its run time (s)."""

    topology: str
    cooling: str
    designs: tuple
    seconds: float
    evaluations: int

    @property
    def lightest(self) -> Design | None:
        return self.designs[0] if self.designs else None


def optimise(topology: str, cooling: str, pop_size: int = 40, generations: int = 40, seed: int = 16,
             ambient: float = AMBIENT, force: float = FORCE) -> Front:
    """Pareto front of total mass against copper loss by NSGA-II (pymoo), deterministic for a ``seed``.

    The design vector is real-coded (the pole count is rounded inside :func:`evaluate`); constraints are
    those of :data:`CONSTRAINT_NAMES`. Returns the feasible non-dominated designs, lightest first.
    """
    require("pymoo", extra="design")
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import ElementwiseProblem
    from pymoo.optimize import minimize

    choice("topology", topology, TOPOLOGIES)
    choice("cooling", cooling, COOLINGS)
    pop_size = int(positive("pop_size", pop_size))
    generations = int(positive("generations", generations))
    if pop_size * generations > 20000:
        raise ValueError(f"pop_size × generations = {pop_size * generations}; the limit is 20000 evaluations")
    lo, hi = (np.array(b, dtype=float) for b in BOUNDS[topology])
    cache: dict = {}

    class Problem(ElementwiseProblem):
        def __init__(self):
            super().__init__(n_var=6, n_obj=2, n_ieq_constr=len(CONSTRAINT_NAMES), xl=lo, xu=hi)

        def _evaluate(self, x, out, *args, **kwargs):
            d = evaluate(topology, cooling, x, force=force, ambient=ambient)
            cache[tuple(np.round(x, 12))] = d
            out["F"] = [d.total_mass, d.copper_loss]
            out["G"] = list(d.constraints)

    t0 = time.perf_counter()
    res = minimize(Problem(), NSGA2(pop_size=pop_size), ("n_gen", generations), seed=seed, verbose=False)
    seconds = time.perf_counter() - t0
    designs = []
    if res.X is not None:
        X = np.atleast_2d(res.X)
        for x in X:
            d = cache.get(tuple(np.round(x, 12))) or evaluate(topology, cooling, x, force=force, ambient=ambient)
            if d.feasible:
                designs.append(d)
    designs.sort(key=lambda d: (d.total_mass, d.copper_loss))
    return Front(topology, cooling, tuple(designs), seconds, len(cache))


# ------------------------------------------------------------------ FEA verification

def _fea_model(d: Design, ampere_turns: float):
    """The FEA model of one pitch of a design: :class:`~suspension.machine.fea.PolePitchModel` (axial, radial) or
    :class:`~suspension.machine.fea.HalbachPitch` (quasi-Halbach), magnets at the design's temperature."""
    from .fea import PolePitchModel

    t_mag = min(d.magnet_temperature, getattr(grade(d.magnet), "valid_max", 200.0))
    if d.topology == "axial":
        return PolePitchModel("axial", d1=2 * d.mover_radius, d2=2 * d.bore_radius, d3=2 * d.armature_radius,
                              hp=d.pole_length, hm=d.magnet_length, clearance=CLEARANCE, magnet=d.magnet,
                              magnet_temperature=t_mag, ampere_turns_a=ampere_turns)
    if d.topology == "radial":
        return PolePitchModel("radial", d1=2 * d.mover_radius, d2=2 * d.bore_radius, d3=2 * d.armature_radius,
                              pitch=d.pitch, rod_diameter=2 * d.rod_radius, clearance=CLEARANCE, magnet=d.magnet,
                              magnet_temperature=t_mag, ampere_turns_a=ampere_turns)
    from .fea import HalbachPitch

    return HalbachPitch(rod_radius=d.rod_radius, mover_radius=d.mover_radius, bore_radius=d.bore_radius,
                        armature_radius=d.armature_radius, pitch=d.pitch, alpha=d.alpha, clearance=CLEARANCE,
                        magnet=d.magnet, magnet_temperature=t_mag, ampere_turns_a=ampere_turns)


def fea_force(d: Design, positions: int = 4, h: float = FEA_H) -> float | None:
    """Nonlinear-FEA force of the whole design at its ampere-turns and hot-magnet temperature, N.

    The mean over ``positions`` commutated positions spaced ``τ/(2·positions)`` (the ripple repeats every
    ``τ/2``) times the number of poles (quasi-Halbach movers by :mod:`.fea.halbach`).
    """
    from .fea import force_vs_position

    model = _fea_model(d, d.ampere_turns)
    if d.topology == "halbach":
        from .fea import commutated_force

        return float(d.poles * commutated_force(model, d.ampere_turns, positions, h))
    x = np.arange(positions) * d.pitch / (2 * positions)
    return float(d.poles * np.mean(force_vs_position(model, x, d.ampere_turns, h=h)))


def verify_one(d: Design, demag: bool = True) -> Design:
    """FEA-verify one design; correct it (scale its ampere-turns, recompute its temperatures) if off by > 5 %.

    With ``demag`` the demagnetisation margin (:func:`demag_margin`) of the final design is added.
    """
    f = fea_force(d)
    if f is None:
        return d
    ratio = f / d.force
    nd, corrected = d, False
    if abs(ratio - 1) > FEA_TOLERANCE:
        scale, corrected = d.force_scale, True
        for _ in range(3):
            scale /= ratio
            nd = reevaluate(d, force_scale=scale)
            f = fea_force(nd)
            ratio = f / nd.force
            if abs(ratio - 1) <= FEA_TOLERANCE:
                break
    nd = replace(nd, fea_force=f, fea_ratio=ratio, corrected=corrected)
    if demag:
        nd = replace(nd, demag_margin=demag_margin(nd))
    return nd


def verify(designs, scheduler: str | None = None, workers: int = 2) -> list[Design]:
    """FEA-verify designs in parallel: a local process pool, or a Dask cluster at ``scheduler`` ("tcp://host:port")."""
    designs = list(designs)
    if scheduler is not None:
        Client = require("distributed", extra="design").Client

        with Client(scheduler) as client:
            futures = client.map(verify_one, designs, pure=False)
            return client.gather(futures)
    workers = int(positive("workers", workers))
    if workers == 1 or len(designs) <= 1:
        return [verify_one(d) for d in designs]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(verify_one, designs))


DEMAG_QUANTILE = 0.01
"""Volume fraction of the magnets allowed below the reported margin (mesh-scale corner fields are not a verdict)."""


def demag_field(d: Design, peak_factor: float = 2.0, h: float = FEA_H) -> dict | None:
    """Margin to the knee in the magnets at the hot-magnet temperature, by FEA (A/m, volume fractions).

    The coils carry ``peak_factor`` times the design ampere-turns (paper Table III case 3: 2 kN peak for a
    1 kN RMS duty) in both senses; in each magnet element the field along the magnetisation,
    ``H∥ = (B·m̂ - B_r(T))/(μ0 μ_r)``, is compared with the knee ``H_k(T) = -0.9 H_cJ(T)``. Returns the margin
    exceeded by all but :data:`DEMAG_QUANTILE` of the magnet volume (``margin``), the worst element's margin
    (``worst``) and the volume fraction past the knee (``demagnetised_fraction``); ``None`` without an FEA model.
    """
    from .fea import MAGNET as MAGNET_REGION
    from .fea import solve
    from .magnets import MU0

    out = {"margin": math.inf, "worst": math.inf, "demagnetised_fraction": 0.0}
    for sign in (1.0, -1.0):
        model = _fea_model(d, sign * peak_factor * d.ampere_turns)
        g = grade(model.magnet)
        if d.topology == "halbach":
            from .fea import solve_halbach

            h_par, vol = solve_halbach(model, h).magnet_field()
            margin = h_par - g.knee_field_at(model.magnet_temperature)
        else:
            s = solve(model, h)
            mask = s.regions == MAGNET_REGION
            pts = s.mesh.p[:, s.mesh.t[:, mask]]
            c = pts.mean(axis=1)
            area = 0.5 * np.abs((pts[0, 1] - pts[0, 0]) * (pts[1, 2] - pts[1, 0])
                                - (pts[0, 2] - pts[0, 0]) * (pts[1, 1] - pts[1, 0]))
            vol = 2 * np.pi * c[0] * area
            br, bz = s.flux_density_at(c[0], c[1])
            along = bz * -np.sign(c[1]) if model.configuration == "axial" else br
            margin = (along - g.remanence_at(model.magnet_temperature)) / (MU0 * g.recoil_permeability) \
                - g.knee_field_at(model.magnet_temperature)
        order = np.argsort(margin)
        cum = np.cumsum(vol[order]) / vol.sum()
        q = float(margin[order][np.searchsorted(cum, DEMAG_QUANTILE)])
        out["margin"] = min(out["margin"], q)
        out["worst"] = min(out["worst"], float(margin.min()))
        out["demagnetised_fraction"] = max(out["demagnetised_fraction"], float(vol[margin < 0].sum() / vol.sum()))
    return out


def demag_margin(d: Design, peak_factor: float = 2.0, h: float = FEA_H) -> float | None:
    """:func:`demag_field`'s ``margin`` in kA/m (positive: at most 1 % of the magnet volume is closer to the knee)."""
    r = demag_field(d, peak_factor, h)
    return None if r is None else r["margin"] / 1e3


# ------------------------------------------------------------------ the report

LIGHT = {"pop_size": 24, "generations": 20}
"""The notebook's light optimisation (deterministic, a few seconds per topology and cooling)."""
FULL = {"pop_size": 60, "generations": 80}
"""The bench's full optimisation."""


def prototype_design(cooling: str = "natural", force: float = FORCE, ambient: float = AMBIENT,
                     magnet: str | None = None) -> Design:
    """The paper's prototype as re-sized by the book (:func:`~suspension.machine.sizing.prototype`), evaluated here.

    Its geometry (mover, winding, pitch, seven poles) and its N35 magnets (unless ``magnet`` is given) are kept;
    the coil count follows this module's rule for the Table IV stroke.
    """
    from .sizing import prototype

    p = prototype()
    x = (p.d1 / 2, p.coil_radial - LINER, p.pole_pitch, p.poles, p.hm / p.pole_pitch, 0.0)
    return evaluate("axial", cooling, x, force=force, ambient=ambient, magnet=p.magnet if magnet is None else magnet,
                    armature_radius=p.d3 / 2)


def prototype_rated(cooling: str = "natural", ambient: float = AMBIENT, magnet: str | None = None,
                    fea: bool = True) -> Design:
    """The prototype at its continuous rating with ``cooling``: rated, FEA-corrected at that current, re-rated."""
    r = continuous_rating(prototype_design(cooling, ambient=ambient, magnet=magnet), ambient)
    if not fea:
        return r
    v = verify_one(r, demag=False)
    r = continuous_rating(v, ambient)
    return replace(r, fea_force=fea_force(r), fea_ratio=None, corrected=v.corrected)


VERIFIED_PER_COOLING = 3
"""How many front designs per cooling the FEA checks in one round."""
VERIFY_ROUNDS = 4
"""Rounds of verification — each moves further along the front (heavier, cooler designs) for the coolings
whose checked designs all failed (force, limits or demagnetisation)."""


def design_study(pop_size: int = LIGHT["pop_size"], generations: int = LIGHT["generations"], seed: int = 16,
                 verify_fea: bool = True, workers: int = 2, scheduler: str | None = None) -> dict:
    """Fronts for every topology and cooling, the lightest FEA-verified design per cooling, and the prototype.

    Returns ``{"fronts": {(topology, cooling): Front}, "best": {cooling: Design}, "prototype": Design,
    "seconds": {"optimisation": s, "verification": s}}``. Deterministic for given arguments.
    """
    t0 = time.perf_counter()
    keys = [(t, c) for c in COOLINGS for t in TOPOLOGIES]
    if workers > 1:
        with ProcessPoolExecutor(max_workers=int(workers)) as pool:
            futures = {k: pool.submit(optimise, k[0], k[1], pop_size, generations, seed) for k in keys}
            fronts = {k: f.result() for k, f in futures.items()}
    else:
        fronts = {k: optimise(k[0], k[1], pop_size, generations, seed) for k in keys}
    t_opt = time.perf_counter() - t0
    t1 = time.perf_counter()
    pools = {c: sorted((d for (t, cc), f in fronts.items() if cc == c for d in f.designs),
                       key=lambda d: d.total_mass) for c in COOLINGS}
    best, checked_all = {}, []
    ok = lambda d: d.feasible and (not verify_fea or (d.fea_force is not None and d.demag_margin is not None  # noqa: E731
                                                       and d.demag_margin >= 0))
    for rnd in range(VERIFY_ROUNDS):
        # round k checks the k-th stride of each unresolved front: the lightest first, then heavier and cooler ones
        batch = [d for c in COOLINGS if c not in best
                 for d in pools[c][rnd * VERIFIED_PER_COOLING * (rnd + 1) // 2:][:VERIFIED_PER_COOLING]]
        if not batch:
            break
        checked = verify(batch, scheduler=scheduler, workers=workers) if verify_fea else batch
        checked_all.extend(checked)
        for c in COOLINGS:
            good = [d for d in checked if d.cooling == c and ok(d)]
            if c not in best and good:
                best[c] = min(good, key=lambda d: d.total_mass)
    proto = prototype_rated("natural", fea=verify_fea)
    if verify_fea:
        proto = replace(proto, demag_margin=demag_margin(proto))
    return {"fronts": fronts, "best": best, "prototype": proto, "checked": checked_all,
            "seconds": {"optimisation": t_opt, "verification": time.perf_counter() - t1}}


ROW_FIELDS = ("cooling", "topology", "outer_diameter_mm", "length_mm", "fixed_mass_kg", "moving_mass_kg", "total_mass_kg",
              "rms_force_N", "fea_force_N", "winding_temperature_C", "magnet_temperature_C", "insulation_limit_C",
              "demag_margin_kA_m")


def row(d: Design, cooling_label: str | None = None) -> dict:
    """One row of the design table with exactly :data:`ROW_FIELDS` (rounded for print)."""
    r2 = lambda v, n=1: None if v is None else round(float(v), n)  # noqa: E731
    return {"cooling": cooling_label or d.cooling, "topology": d.topology,
            "outer_diameter_mm": r2(1e3 * d.outer_diameter), "length_mm": r2(1e3 * d.length),
            "fixed_mass_kg": r2(d.fixed_mass, 2), "moving_mass_kg": r2(d.moving_mass, 2),
            "total_mass_kg": r2(d.total_mass, 2), "rms_force_N": r2(d.force), "fea_force_N": r2(d.fea_force),
            "winding_temperature_C": r2(d.winding_temperature), "magnet_temperature_C": r2(d.magnet_temperature),
            "insulation_limit_C": r2(d.insulation_limit), "demag_margin_kA_m": r2(d.demag_margin)}


def design_rows(study: dict | None = None) -> list[dict]:
    """The table: the lightest design per cooling, then the prototype re-analysed (natural convection)."""
    s = load_study() if study is None else study
    rows = [row(s["best"][c]) for c in COOLINGS if c in s["best"]]
    rows.append(row(s["prototype"], "prototype"))
    return rows


def main(as_json: bool = False) -> str:
    """The ``python -m suspension design`` report: one row per cooling and the prototype."""
    rows = design_rows()
    if as_json:
        return json.dumps(rows, indent=1)
    import pandas as pd

    return pd.DataFrame(rows).set_index("cooling").to_string(na_rep="n/a")


THERMAL_CONSTRAINTS = slice(2, 5)
"""Winding mean, hot spot and magnet temperature in :attr:`Design.constraints`."""


def continuous_rating(d: Design, ambient: float = AMBIENT, f_max: float = 5000.0) -> Design:
    """The largest continuous (RMS) force of a design's geometry with its cooling, N, and the design at it.

    The force at which the first of the thermal limits (mean winding temperature ≤ class - 10 K, hot spot
    ≤ class, magnet ≤ grade maximum) is reached, by Brent's method on the force; the FEA correction
    of the design (``fea_ratio`` of a corrected design) is kept.
    """
    from scipy.optimize import brentq

    margin = lambda f: max(reevaluate(d, force=f, ambient=ambient).constraints[THERMAL_CONSTRAINTS])  # noqa: E731
    if margin(1.0) > 0:
        return reevaluate(d, force=1.0, ambient=ambient)
    if margin(f_max) < 0:
        f = f_max
    else:
        f = brentq(margin, 1.0, f_max, xtol=0.05)
    return reevaluate(d, force=f, ambient=ambient)


# ------------------------------------------------------------------ stored study

STUDY_FILE = "design_study.json"
"""The light study as computed by :func:`design_study` (written by ``bench/design_bench.py --record``)."""
MODEL_VERSION = "771b579fc6610ba3"
"""Version of the models the stored study rests on (design, field models, thermal network, materials, FEA,
sizing, magnets, the magnet catalogue). A developer changes it on purpose when a change alters what the study
computes, then re-records the study with ``python bench/design_bench.py --record``."""


def fingerprint() -> str:
    """The model version the stored study must carry to be current (:data:`MODEL_VERSION`)."""
    return MODEL_VERSION


def _design_from(d: dict) -> Design:
    d = dict(d)
    d["x"] = tuple(d["x"])
    d["constraints"] = tuple(d["constraints"])
    return Design(**d)


def study_to_json(study: dict, seed: int, args: dict) -> str:
    """A study as JSON (fronts keyed ``"topology|cooling"``)."""
    return json.dumps({
        "fingerprint": fingerprint(), "seed": seed, "args": args,
        "fronts": {f"{t}|{c}": {"designs": [d.as_dict() for d in f.designs], "seconds": f.seconds,
                                "evaluations": f.evaluations} for (t, c), f in study["fronts"].items()},
        "best": {c: d.as_dict() for c, d in study["best"].items()},
        "checked": [d.as_dict() for d in study.get("checked", [])],
        "prototype": study["prototype"].as_dict(), "seconds": study["seconds"]}, indent=0)


def study_from_json(text: str) -> dict:
    raw = json.loads(text)
    fronts = {}
    for key, f in raw["fronts"].items():
        t, c = key.split("|")
        fronts[(t, c)] = Front(t, c, tuple(_design_from(d) for d in f["designs"]), f["seconds"], f["evaluations"])
    return {"fronts": fronts, "best": {c: _design_from(d) for c, d in raw["best"].items()},
            "checked": [_design_from(d) for d in raw.get("checked", [])],
            "prototype": _design_from(raw["prototype"]), "seconds": raw["seconds"], "seed": raw["seed"],
            "args": raw["args"], "fingerprint": raw["fingerprint"]}


_LOADED: dict = {}


def load_study(recompute: bool = True) -> dict:
    """The light design study: the stored file when it matches :func:`fingerprint`, otherwise computed afresh.

    The stored file is the output of :func:`design_study` with :data:`LIGHT` and seed 16 — never typed by hand;
    a test recomputes one of its fronts. A stale or missing file is recomputed (about a minute on 2 cores) when
    ``recompute``, else ``ValueError``.
    """
    from pathlib import Path

    if "study" in _LOADED:
        return _LOADED["study"]
    path = Path(__file__).with_name(STUDY_FILE)
    if path.exists():
        study = study_from_json(path.read_text(encoding="utf-8"))
        if study["fingerprint"] == fingerprint():
            _LOADED["study"] = study
            return study
    if not recompute:
        raise ValueError(f"{path} is missing or stale: run `python bench/design_bench.py --record`")
    study = design_study(**LIGHT, seed=16)
    study.update(seed=16, args=dict(LIGHT), fingerprint=fingerprint())
    _LOADED["study"] = study
    return study


def record_study(path=None, workers: int = 2) -> dict:
    """Compute the light study and write it to :data:`STUDY_FILE` (what ``bench/design_bench.py --record`` does)."""
    from pathlib import Path

    study = design_study(**LIGHT, seed=16, workers=workers)
    target = Path(__file__).with_name(STUDY_FILE) if path is None else Path(path)
    target.write_text(study_to_json(study, 16, dict(LIGHT)) + "\n", encoding="utf-8")
    _LOADED.pop("study", None)
    return study


def pitch_solution(d: Design, h: float = FEA_H):
    """The solved FEA pitch of a design at its ampere-turns and hot-magnet temperature (coil A on the pole)."""
    model = _fea_model(d, d.ampere_turns)
    if d.topology == "halbach":
        from .fea import solve_halbach

        return solve_halbach(model, h)
    from .fea import solve

    return solve(model, h)
