"""Lumped-parameter thermal network of the tubular actuator (SI units; temperatures in °C).

The actuator is a body of revolution symmetric about its mid-plane, so the network models one half
(``0 ≤ z ≤ L/2``) and every half-length result holds for the whole. Its parts, from the axis out:

* the **mover** (magnets and pole pieces, or magnet rings on a rod), with no loss of its own;
* the **clearance** between mover and winding: still air, by conduction (a conservative bound: the
  mover's motion only stirs it);
* the **winding**, a cylindrical shell of copper wires in impregnating resin, with the transverse
  conductivity of :func:`~suspension.machine.thermal_materials.winding_conductivity` (fill factor and
  resin) and the copper loss ``P(T) = P_ref ρ_Cu(T)/ρ_Cu(T_ref)``;
* the **slot liner** (ground-wall insulation) between winding and armature;
* the slotless laminated **armature** (it carries an iron-loss bound, :func:`iron_loss_bound`);
* a **housing** tube (an aluminium water jacket, or none when the armature is the outer skin);
* the **end caps** (aluminium), which collect heat axially from winding, armature and housing.

Each cylindrical part is the exact "T-equivalent" of a shell with uniform generation: radially
(Mellor, Roberts and Turner 1991: ``R1 = [1 - 2 r_i² ln(r_o/r_i)/(r_o² - r_i²)]/(4πkℓ)`` to the outer face,
``R2 = [2 r_o² ln(r_o/r_i)/(r_o² - r_i²) - 1]/(4πkℓ)`` to the inner face and a negative
``R3 = -[r_o² + r_i² - 4 r_o² r_i² ln(r_o/r_i)/(r_o² - r_i²)]/(8πkℓ(r_o² - r_i²))`` to the node that carries
the *mean* temperature, the loss and the heat capacity) and axially (``ℓ/(2kA)`` to the cap-side face,
``-ℓ/(6kA)`` to the mean node; the mid-plane face is adiabatic). Heat leaves by convection and
radiation from the outer surface and the caps: natural convection (Churchill–Chu), forced air in
cross flow (Churchill–Bernstein) or a water jacket (Gnielinski), see :mod:`.thermal_materials`.

:func:`steady_state` iterates the temperature-dependent coefficients to convergence (the copper
loss is linear in the winding temperature and enters the matrix exactly); :func:`transient`
integrates ``C dT/dt = -G T + P`` by matrix exponentials over steps in which the coefficients are
updated, after condensing the mass-less face nodes; :func:`time_constants` are the eigenvalues of
that system.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.linalg import expm

from .._validate import choice, finite, non_negative, positive
from . import thermal_materials as mat
from .sizing import COPPER_DENSITY, COPPER_TEMPERATURE_COEFFICIENT, ActuatorDesign

COOLINGS = ("natural", "forced-air", "water")
PARTS = ("mover", "winding", "armature", "housing", "end cap")


# ------------------------------------------------------------------ geometry and cooling

@dataclass(frozen=True)
class ThermalGeometry:
    """Geometry and materials of the actuator for the thermal network (m, W/(m K), J/(m³ K)).

    Radii from the axis: ``rod_radius`` (inner radius of the mover's solid, 0 for a solid mover),
    ``mover_radius`` (``d1/2``), ``mover_radius + clearance`` (winding bore), ``bore_radius`` (``d2/2``,
    armature bore; the liner of thickness ``liner`` lies just inside it), ``armature_radius`` (``d3/2``),
    then a housing of ``housing_thickness``. ``active_length`` is the coil stack, ``mover_length`` the
    magnet stack, ``end_length`` each end cap.
    """

    mover_radius: float
    clearance: float
    bore_radius: float
    armature_radius: float
    active_length: float
    mover_length: float
    end_length: float = 0.028
    fill_factor: float = 0.6
    liner: float = 3e-4
    housing_thickness: float = 0.0
    rod_radius: float = 0.0
    mover_k_radial: float = 30.0
    mover_k_axial: float = 15.0
    mover_heat: float = 3.5e6
    lamination: mat.Material = mat.LAMINATION
    housing: mat.Material = mat.ALUMINIUM
    cap: mat.Material = mat.ALUMINIUM
    resin: mat.Material = mat.RESIN
    liner_material: mat.Material = mat.LINER

    def __post_init__(self) -> None:
        for name in ("mover_radius", "clearance", "bore_radius", "armature_radius", "active_length", "mover_length",
                     "mover_k_radial", "mover_k_axial", "mover_heat", "liner"):
            positive(name, getattr(self, name))
        for name in ("end_length", "housing_thickness", "rod_radius"):
            non_negative(name, getattr(self, name))
        if not 0 < self.fill_factor < 1:
            raise ValueError(f"fill_factor must be between 0 and 1, got {self.fill_factor!r}")
        if not self.rod_radius < self.mover_radius < self.winding_inner < self.winding_outer < self.bore_radius \
                < self.armature_radius:
            raise ValueError("radii must increase: rod_radius < mover_radius < mover_radius + clearance < "
                             "bore_radius - liner < bore_radius < armature_radius")
        if self.mover_length > self.active_length * (1 + 1e-9):
            raise ValueError(f"mover_length ({self.mover_length} m) must not exceed active_length ({self.active_length} m)")

    @property
    def winding_inner(self) -> float:
        return self.mover_radius + self.clearance

    @property
    def winding_outer(self) -> float:
        return self.bore_radius - self.liner

    @property
    def outer_radius(self) -> float:
        """Radius of the outer surface (housing or armature), m."""
        return self.armature_radius + self.housing_thickness

    @property
    def length(self) -> float:
        """Overall length of the fixed part, m."""
        return self.active_length + 2 * self.end_length

    @property
    def copper_volume(self) -> float:
        """m³ of copper in the whole winding."""
        return math.pi * (self.winding_outer ** 2 - self.winding_inner ** 2) * self.active_length * self.fill_factor

    @property
    def winding_conductivity(self) -> float:
        return mat.winding_conductivity(self.fill_factor, mat.COPPER.k, self.resin.k)


def geometry_from_design(design: ActuatorDesign, liner: float = 3e-4, housing_thickness: float = 0.0,
                         **kw) -> ThermalGeometry:
    """The :class:`ThermalGeometry` of a sized axial-magnet design (:func:`~suspension.machine.sizing.size_actuator`).

    The coil stack is ``coils × coil_axial``, the end caps take the rest of ``fixed_length``; the fill
    factor is recovered from the copper mass. The mover alternates NdFeB (``h_m``) and steel (``h_p``):
    in parallel radially, in series axially.
    """
    if not isinstance(design, ActuatorDesign):
        raise ValueError("design must be an ActuatorDesign")
    L = design.coils * design.coil_axial
    window = design.coil_radial * design.coil_axial
    kf = design.copper_mass / (COPPER_DENSITY * window * math.pi * design.mean_turn_diameter * design.coils)
    fm = design.hm / design.pole_pitch
    k_r = fm * mat.NDFEB.k + (1 - fm) * mat.STEEL.k
    k_z = 1.0 / (fm / mat.NDFEB.k + (1 - fm) / mat.STEEL.k)
    heat = fm * mat.NDFEB.volumetric_heat + (1 - fm) * mat.STEEL.volumetric_heat
    args = dict(mover_radius=design.d1 / 2, clearance=design.air_gap - design.coil_radial, bore_radius=design.d2 / 2,
                armature_radius=design.d3 / 2, active_length=L, mover_length=min(design.moving_length, L),
                end_length=max((design.fixed_length - L) / 2, 0.0), fill_factor=kf, liner=liner,
                housing_thickness=housing_thickness, mover_k_radial=k_r, mover_k_axial=k_z, mover_heat=heat)
    args.update(kw)
    return ThermalGeometry(**args)


@dataclass(frozen=True)
class Cooling:
    """How heat leaves the actuator.

    ``kind``: ``"natural"`` (Churchill–Chu on the outer surface, ``orientation`` of the axis),
    ``"forced-air"`` (Churchill–Bernstein cross flow at ``air_speed``, m/s, the air speed met in the wheel
    arch: a design value) or ``"water"`` (a jacket on the active length: turbulent channel flow at
    ``channel_speed`` m/s in channels of ``hydraulic_diameter`` m covering ``coverage`` of the surface,
    Gnielinski, coolant at ``coolant_temperature`` °C; the caps then cool naturally). Radiation with
    ``emissivity`` from every air-side surface (0.9: painted or anodised, incropera2007 Table A.11).
    """

    kind: str = "natural"
    orientation: str = "vertical"
    air_speed: float = 5.0
    emissivity: float = 0.9
    channel_speed: float = 1.0
    hydraulic_diameter: float = 4.6e-3
    coverage: float = 0.8
    coolant_temperature: float | None = None
    jacket_thickness: float = 0.005

    def __post_init__(self) -> None:
        choice("kind", self.kind, COOLINGS)
        choice("orientation", self.orientation, ("vertical", "horizontal"))
        positive("air_speed", self.air_speed)
        positive("channel_speed", self.channel_speed)
        positive("hydraulic_diameter", self.hydraulic_diameter)
        positive("jacket_thickness", self.jacket_thickness)
        if not 0 <= self.emissivity <= 1:
            raise ValueError(f"emissivity must be within 0…1, got {self.emissivity!r}")
        if not 0 < self.coverage <= 1:
            raise ValueError(f"coverage must be within (0, 1], got {self.coverage!r}")
        if self.coolant_temperature is not None:
            finite("coolant_temperature", self.coolant_temperature)


COOLING_PRESETS = {k: Cooling(k) for k in COOLINGS}
COOLANT_RISE = 10.0
"""Coolant above ambient when no coolant temperature is given, K (design — a low-temperature loop)."""


def with_cooling(geometry: ThermalGeometry, cooling: Cooling) -> ThermalGeometry:
    """The geometry with the housing that the cooling needs (a jacket of ``cooling.jacket_thickness`` for water)."""
    if cooling.kind == "water" and geometry.housing_thickness < cooling.jacket_thickness:
        return replace(geometry, housing_thickness=cooling.jacket_thickness)
    return geometry


def surface_coefficients(geometry: ThermalGeometry, cooling: Cooling, surface: float, cap_surface: float,
                         ambient: float) -> dict[str, float]:
    """Heat-transfer coefficients (W/(m² K)) of the outer surface and the caps at their temperatures (°C).

    Returns ``side`` (convection of the active outer surface, to ambient or to the coolant),
    ``side_radiation``, ``cap`` (cap convection) and ``cap_radiation``, plus ``sink`` (the temperature
    the side exchanges with, °C).
    """
    D, Lf = 2 * geometry.outer_radius, geometry.length
    h_nat = lambda T: mat.natural_convection(T, ambient, D, Lf, cooling.orientation)  # noqa: E731
    if cooling.kind == "forced-air":
        side = mat.cross_flow(cooling.air_speed, 0.5 * (surface + ambient), D)
        cap = side
    else:
        cap = h_nat(cap_surface)
        side = h_nat(surface)
    out = {"side": side, "side_radiation": mat.radiation(surface, ambient, cooling.emissivity), "cap": cap,
           "cap_radiation": mat.radiation(cap_surface, ambient, cooling.emissivity), "sink": ambient}
    if cooling.kind == "water":
        tc = ambient + COOLANT_RISE if cooling.coolant_temperature is None else cooling.coolant_temperature
        out.update(side=cooling.coverage * mat.gnielinski(cooling.channel_speed, cooling.hydraulic_diameter, tc),
                   side_radiation=0.0, sink=tc)
    return out


# ------------------------------------------------------------------ network assembly

def shell_resistances(r_in: float, r_out: float, k: float, length: float) -> tuple[float, float, float]:
    """Radial T-equivalent of a cylindrical shell with uniform generation, K/W (Mellor et al. 1991).

    Returns ``(R_outer, R_inner, R_mean)``: from the junction to the outer face, to the inner face, and
    (negative) from the junction to the mean-temperature node. ``r_in = 0`` is a solid cylinder (its inner
    resistance is then infinite and returned as ``math.inf``).
    """
    ro, k, L = positive("r_out", r_out), positive("k", k), positive("length", length)
    ri = non_negative("r_in", r_in)
    if ri >= ro:
        raise ValueError(f"r_in ({ri}) must be below r_out ({ro})")
    c = 1.0 / (4 * math.pi * k * L)
    if ri == 0:
        return c, math.inf, -c / 2
    lg = math.log(ro / ri)
    d = ro ** 2 - ri ** 2
    r_outer = c * (1 - 2 * ri ** 2 * lg / d)
    r_inner = c * (2 * ro ** 2 * lg / d - 1)
    r_mean = -(ro ** 2 + ri ** 2 - 4 * ro ** 2 * ri ** 2 * lg / d) / (8 * math.pi * k * L * d)
    return r_outer, r_inner, r_mean


@dataclass
class _Net:
    names: list = field(default_factory=list)
    cap: list = field(default_factory=list)
    edges: list = field(default_factory=list)      # (i, j, G) ; j = -1 ambient, -2 side sink
    loss: dict = field(default_factory=dict)

    def node(self, name: str, capacity: float = 0.0) -> int:
        self.names.append(name)
        self.cap.append(capacity)
        return len(self.names) - 1

    def link(self, i: int, j: int, resistance: float) -> None:
        if math.isfinite(resistance) and resistance != 0:
            self.edges.append((i, j, 1.0 / resistance))


def _element(net: _Net, name: str, r_in: float, r_out: float, k_r: float, k_z: float, half: float,
             heat: float) -> dict[str, int]:
    """Add one cylindrical part (half length ``half``) with its mean, inner, outer and cap-side face nodes."""
    vol = math.pi * (r_out ** 2 - r_in ** 2) * half
    m = net.node(name, heat * vol)
    j = net.node(name + ":radial")
    ro, ri, r3 = shell_resistances(r_in, r_out, k_r, half)
    net.link(m, j, r3)
    outer = net.node(name + ":outer")
    net.link(j, outer, ro)
    nodes = {"mean": m, "outer": outer}
    if r_in > 0:
        inner = net.node(name + ":inner")
        net.link(j, inner, ri)
        nodes["inner"] = inner
    area = math.pi * (r_out ** 2 - r_in ** 2)
    x = net.node(name + ":axial")
    net.link(m, x, -half / (6 * k_z * area))
    face = net.node(name + ":end")
    net.link(x, face, half / (2 * k_z * area))
    nodes["end"] = face
    nodes["end_area"] = area
    return nodes


def _build(g: ThermalGeometry, coeff: dict[str, float]) -> tuple[_Net, dict]:
    net = _Net()
    hl, hm = g.active_length / 2, g.mover_length / 2
    kw = g.winding_conductivity
    mover = _element(net, "mover", g.rod_radius, g.mover_radius, g.mover_k_radial, g.mover_k_axial, hm, g.mover_heat)
    wind = _element(net, "winding", g.winding_inner, g.winding_outer, kw, kw, hl, mat.winding_volumetric_heat(g.fill_factor))
    arm = _element(net, "armature", g.bore_radius, g.armature_radius, g.lamination.k, g.lamination.k, hl,
                   g.lamination.volumetric_heat)
    parts = {"mover": mover, "winding": wind, "armature": arm}
    k_air = mat.air(40.0).k
    # clearance: still air over the mover's length
    net.link(mover["outer"], wind["inner"], math.log(g.winding_inner / g.mover_radius) / (2 * math.pi * k_air * hm))
    # liner
    net.link(wind["outer"], arm["inner"], math.log(g.bore_radius / g.winding_outer) / (2 * math.pi * g.liner_material.k * hl))
    outer = arm["outer"]
    if g.housing_thickness > 0:
        hous = _element(net, "housing", g.armature_radius, g.outer_radius, g.housing.k, g.housing.k, hl,
                        g.housing.volumetric_heat)
        net.edges.append((arm["outer"], hous["inner"], 1e6))  # shrink-fitted: a negligible contact resistance
        parts["housing"] = hous
        outer = hous["outer"]
    ro = g.outer_radius
    # outer side surface (half length)
    side_area = 2 * math.pi * ro * hl
    h_side = coeff["side"] + coeff["side_radiation"]
    net.edges.append((outer, -2, h_side * side_area))
    # end cap: a disc of the outer radius, lumped; its faces half a cap away from its centre
    if g.end_length > 0:
        vol = math.pi * ro ** 2 * g.end_length
        cap = net.node("end cap", g.cap.volumetric_heat * vol)
        for name, p in parts.items():
            if name == "mover":
                continue
            net.link(p["end"], cap, g.end_length / (2 * g.cap.k * p["end_area"]))
        # the mover end faces the cap through still air over the stroke gap
        gap_len = max(hl - hm, 1e-3)
        net.link(mover["end"], cap, gap_len / (k_air * mover["end_area"]))
        cap_area = 2 * math.pi * ro * g.end_length + math.pi * ro ** 2
        net.edges.append((cap, -1, (coeff["cap"] + coeff["cap_radiation"]) * cap_area))
        parts["end cap"] = {"mean": cap}
    else:
        cap_area = math.pi * ro ** 2
        for name, p in parts.items():
            if name != "mover":
                net.edges.append((p["end"], -1, (coeff["cap"] + coeff["cap_radiation"]) * p["end_area"]))
    info = {"parts": parts, "outer": outer, "side_area": side_area, "cap_area": cap_area}
    return net, info


def _matrices(net: _Net, ambient: float, sink: float):
    n = len(net.names)
    Gm = np.zeros((n, n))
    b = np.zeros(n)
    for i, j, gij in net.edges:
        if j < 0:
            Gm[i, i] += gij
            b[i] += gij * (ambient if j == -1 else sink)
        else:
            Gm[i, i] += gij
            Gm[j, j] += gij
            Gm[i, j] -= gij
            Gm[j, i] -= gij
    return Gm, b


# ------------------------------------------------------------------ losses

def copper_loss_at(loss_ref: float, temperature: float, reference: float = 20.0) -> float:
    """Copper loss at a winding temperature from its value at ``reference``: ``P ρ(T)/ρ(T_ref)``, W (°C)."""
    a = COPPER_TEMPERATURE_COEFFICIENT
    return non_negative("loss_ref", loss_ref) * (1 + a * (finite("temperature", temperature) - 20)) / (
        1 + a * (finite("reference", reference) - 20))


IRON_LOSS_REFERENCE = 2.5
"""W/kg at 50 Hz and 1.5 T — a bound for 0.5 mm non-oriented steel grades (EN 10106 M250-50A to M270-50A)."""


def iron_loss_bound(armature_mass: float, speed_rms: float, pole_pitch: float, flux_density: float = 1.5) -> float:
    """Upper bound of the armature iron loss, W.

    The armature flux alternates at ``f = v/(2τ)``. Below 50 Hz hysteresis dominates and eddy loss falls
    as ``f²``, so scaling the 50 Hz catalogue loss linearly, ``p ≤ p_50 (f/50)(B/1.5)²``, bounds it from above.
    ``speed_rms`` (m/s) bounds the mean ``|v|``.
    """
    m = non_negative("armature_mass", armature_mass)
    f = non_negative("speed_rms", speed_rms) / (2 * positive("pole_pitch", pole_pitch))
    return m * IRON_LOSS_REFERENCE * (f / 50.0) * (positive("flux_density", flux_density) / 1.5) ** 2


# ------------------------------------------------------------------ solutions

@dataclass(frozen=True)
class ThermalState:
    """A steady state of the network (°C, W, W/(m² K)).

    ``temperatures`` holds the mean temperature of each part (``PARTS``) and ``surface`` (outer side);
    ``copper_loss`` is the loss at the winding's temperature, ``iron_loss`` the armature's;
    ``coefficients`` the surface coefficients used; ``heat_to_side``/``heat_to_caps`` where the heat went.
    """

    temperatures: dict
    copper_loss: float
    iron_loss: float
    ambient: float
    coefficients: dict
    heat_to_side: float
    heat_to_caps: float
    iterations: int

    @property
    def winding(self) -> float:
        return self.temperatures["winding"]

    @property
    def magnet(self) -> float:
        return self.temperatures["mover"]


class ThermalRunaway(ValueError):
    """The copper loss grows faster with temperature than the cooling can remove it: no steady state."""


def _solve_linear(g, cooling, loss_ref, reference, ambient, iron_loss, coeff):
    net, info = _build(g, coeff)
    Gm, b = _matrices(net, ambient, coeff["sink"])
    w = info["parts"]["winding"]["mean"]
    a = COPPER_TEMPERATURE_COEFFICIENT
    p_half = 0.5 * loss_ref / (1 + a * (reference - 20))    # P = p (1 + a (T - 20)) for the half model
    Gm[w, w] -= p_half * a
    b[w] += p_half * (1 - 20 * a)
    b[info["parts"]["armature"]["mean"]] += 0.5 * iron_loss
    T = np.linalg.solve(Gm, b)
    return net, info, T, Gm


def _hot_spot(info: dict, T: np.ndarray, g: ThermalGeometry, loss: float, sink: float) -> float:
    """Winding hot-spot estimate, °C: the hotter radial face plus the mid-plane excess of a fin with generation.

    Along ``z`` the winding behaves as a fin with uniform generation, axial conductance ``k A`` and a
    radial conductance ``G'`` per unit length to the sink: ``T(z) - T_∞ = (T_end - T_∞) cosh(mz)/cosh(mℓ)``
    with ``m = √(G'/(kA))``. Then ``T(0) - T_mean = (T_mean - T_end)(φ - sech mℓ)/(1 - φ)``, ``φ = tanh(mℓ)/(mℓ)``
    (0.5 × the drop when all heat leaves axially). ``G'`` comes from the network's radial heat flow.
    """
    w = info["parts"]["winding"]
    tm, te = T[w["mean"]], T[w["end"]]
    radial = max(T[w["inner"]], T[w["outer"]], tm)
    ell = g.active_length / 2
    area = math.pi * (g.winding_outer ** 2 - g.winding_inner ** 2)
    kA = g.winding_conductivity * area
    q_ax = (tm - te) / (ell / (3 * kA))
    q_rad = max(0.5 * loss - q_ax, 1e-12)
    gp = q_rad / (ell * max(tm - sink, 1e-9))
    ml = ell * math.sqrt(gp / kA)
    if ml < 1e-3:
        ratio = 0.5
    else:
        phi = math.tanh(ml) / ml
        ratio = (phi - 1 / math.cosh(ml)) / (1 - phi)
    return float(radial + ratio * max(tm - te, 0.0))


def steady_state(geometry: ThermalGeometry, cooling: Cooling | str = "natural", copper_loss: float = 100.0,
                 ambient: float = 40.0, loss_temperature: float = 20.0, iron_loss: float = 0.0,
                 tol: float = 1e-6, max_iter: int = 200) -> ThermalState:
    """Steady temperatures of the actuator.

    Parameters
    ----------
    geometry : ThermalGeometry
    cooling : Cooling or str
        One of :data:`COOLINGS` or a :class:`Cooling`; water adds its jacket (:func:`with_cooling`).
    copper_loss : float
        Copper loss of the whole winding at ``loss_temperature``, W (it follows ``ρ_Cu(T)``).
    ambient : float
        Air temperature, °C.
    loss_temperature : float
        Winding temperature at which ``copper_loss`` is given, °C.
    iron_loss : float
        Armature loss, W (see :func:`iron_loss_bound`).

    Raises
    ------
    ThermalRunaway
        A ``ValueError``: when no steady state exists below 400 °C.
    """
    if not isinstance(geometry, ThermalGeometry):
        raise ValueError("geometry must be a ThermalGeometry")
    cooling = COOLING_PRESETS[choice("cooling", cooling, COOLINGS)] if isinstance(cooling, str) else cooling
    g = with_cooling(geometry, cooling)
    P = non_negative("copper_loss", copper_loss)
    Ta = finite("ambient", ambient)
    if not -40 <= Ta <= 80:
        raise ValueError(f"ambient must be within -40…80 °C, got {ambient!r}")
    Tref = finite("loss_temperature", loss_temperature)
    Pfe = non_negative("iron_loss", iron_loss)
    ts, tc = Ta + 20.0, Ta + 10.0
    coeff = surface_coefficients(g, cooling, ts, tc, Ta)
    net, info, T, Gm = _solve_linear(g, cooling, P, Tref, Ta, Pfe, coeff)
    b = Gm @ T
    outer = info["outer"]
    cap = info["parts"].get("end cap")
    cap_node = cap["mean"] if cap else None
    h_now = (coeff["side"] + coeff["side_radiation"], coeff["cap"] + coeff["cap_radiation"])
    for it in range(1, max_iter + 1):
        if it > 1 and cap_node is None:
            net, info, T, Gm = _solve_linear(g, cooling, P, Tref, Ta, Pfe, coeff)
        elif it > 1:
            # only the two surface conductances change: update them in place
            h_new = (coeff["side"] + coeff["side_radiation"], coeff["cap"] + coeff["cap_radiation"])
            d_side = (h_new[0] - h_now[0]) * info["side_area"]
            Gm[outer, outer] += d_side
            b[outer] += d_side * coeff["sink"]
            d_cap = (h_new[1] - h_now[1]) * info["cap_area"]
            if cap_node is not None:
                Gm[cap_node, cap_node] += d_cap
                b[cap_node] += d_cap * Ta
            h_now = h_new
            T = np.linalg.solve(Gm, b)
        w = T[info["parts"]["winding"]["mean"]]
        if not np.all(np.isfinite(T)) or w > 400 or w < Ta - 1e-6:
            raise ThermalRunaway(f"copper_loss {P:.4g} W at {Tref:g} °C has no steady state below 400 °C with "
                                 f"{cooling.kind} cooling: reduce the loss or improve the cooling")
        ts_new = float(T[outer])
        tc_new = float(T[cap_node]) if cap_node is not None else ts_new
        done = abs(ts_new - ts) < tol and abs(tc_new - tc) < tol
        ts, tc = 0.5 * (ts + ts_new), 0.5 * (tc + tc_new)
        if done:
            break
        coeff = surface_coefficients(g, cooling, ts, tc, Ta)
    net, info, T, Gm = _solve_linear(g, cooling, P, Tref, Ta, Pfe, coeff)
    temps = {name: float(T[p["mean"]]) for name, p in info["parts"].items()}
    temps["surface"] = float(T[info["outer"]])
    p_now = copper_loss_at(P, temps["winding"], Tref)
    temps["hot spot"] = _hot_spot(info, T, g, p_now, coeff["sink"])
    side = 2 * sum(gij * (T[i] - coeff["sink"]) for i, j, gij in net.edges if j == -2)
    caps = 2 * sum(gij * (T[i] - Ta) for i, j, gij in net.edges if j == -1)
    return ThermalState(temperatures=temps, copper_loss=copper_loss_at(P, temps["winding"], Tref), iron_loss=Pfe,
                        ambient=Ta, coefficients=dict(coeff), heat_to_side=float(side), heat_to_caps=float(caps),
                        iterations=it)


def _condensed(Gm: np.ndarray, b: np.ndarray, cap: np.ndarray):
    """Eliminate mass-less nodes: ``C_m dT_m/dt = -G_r T_m + b_r`` and the map back to all nodes."""
    m = cap > 0
    s = ~m
    Gss_inv = np.linalg.inv(Gm[np.ix_(s, s)])
    Gr = Gm[np.ix_(m, m)] - Gm[np.ix_(m, s)] @ Gss_inv @ Gm[np.ix_(s, m)]
    br = b[m] - Gm[np.ix_(m, s)] @ Gss_inv @ b[s]
    return m, Gr, br, Gss_inv


def time_constants(geometry: ThermalGeometry, cooling: Cooling | str = "natural", copper_loss: float = 100.0,
                   ambient: float = 40.0, loss_temperature: float = 20.0) -> np.ndarray:
    """Thermal time constants (s, longest first): ``1/λ`` for the eigenvalues ``λ`` of ``C⁻¹ G``.

    The network is linearised at the steady state of ``copper_loss`` (its surface coefficients), and the
    copper loss's growth with temperature is included (it lengthens the slowest constant).
    """
    st = steady_state(geometry, cooling, copper_loss, ambient, loss_temperature)
    cooling = COOLING_PRESETS[cooling] if isinstance(cooling, str) else cooling
    g = with_cooling(geometry, cooling)
    net, info, T, Gm = _solve_linear(g, cooling, copper_loss, loss_temperature, ambient, 0.0, st.coefficients)
    cap = np.array(net.cap)
    m, Gr, _, _ = _condensed(Gm, np.zeros(len(cap)), cap)
    lam = np.linalg.eigvals(np.diag(1 / cap[m]) @ Gr)
    return np.sort(1.0 / np.real(lam))[::-1]


@dataclass(frozen=True)
class Transient:
    """Temperatures over time (s, °C) of each part in ``PARTS`` present, and the copper loss (W)."""

    t: np.ndarray
    temperatures: dict
    copper_loss: np.ndarray


MAX_TRANSIENT_STEPS = 20000


def transient(geometry: ThermalGeometry, cooling: Cooling | str, t: np.ndarray, copper_loss, ambient: float = 40.0,
              loss_temperature: float = 20.0, iron_loss: float = 0.0, initial: float | None = None) -> Transient:
    """Temperatures from a uniform start (``initial``, default ``ambient``) under a loss history.

    ``t`` is an increasing time grid (s, from 0, at most :data:`MAX_TRANSIENT_STEPS` points); ``copper_loss``
    a scalar or one value per interval (W at ``loss_temperature``, held over ``[t_k, t_k+1)``). Each step is
    exact for the network frozen at the step's start (matrix exponential); the surface coefficients and the
    copper resistance follow the temperatures from step to step.
    """
    cooling = COOLING_PRESETS[choice("cooling", cooling, COOLINGS)] if isinstance(cooling, str) else cooling
    g = with_cooling(geometry, cooling)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise ValueError("t must be a 1-D increasing array of at least two finite times")
    if t.size > MAX_TRANSIENT_STEPS:
        raise ValueError(f"t has {t.size} points; the limit is {MAX_TRANSIENT_STEPS}: use a coarser grid")
    P = np.broadcast_to(np.asarray(copper_loss, dtype=float), (t.size - 1,)) if np.ndim(copper_loss) == 0 else \
        np.asarray(copper_loss, dtype=float)
    if P.shape != (t.size - 1,) or np.any(~np.isfinite(P)) or np.any(P < 0):
        raise ValueError("copper_loss must be a non-negative scalar or one finite value per interval of t")
    Ta = finite("ambient", ambient)
    T0 = Ta if initial is None else finite("initial", initial)
    coeff = surface_coefficients(g, cooling, T0, T0, Ta)
    net, info, T0s, G0 = _solve_linear(g, cooling, 0.0, loss_temperature, Ta, 0.0, coeff)
    cap = np.array(net.cap)
    mass = cap > 0
    Tm = np.full(int(mass.sum()), T0)
    idx = {name: int(np.flatnonzero(np.flatnonzero(mass) == p["mean"])[0]) for name, p in info["parts"].items()}
    out = {name: [T0] for name in idx}
    loss = []
    # the network is built once at unit loss; per step only the loss (right-hand side) and the two surface
    # conductances change
    b0 = G0 @ T0s                        # sinks only
    w = info["parts"]["winding"]["mean"]
    arm = info["parts"]["armature"]["mean"]
    a = COPPER_TEMPERATURE_COEFFICIENT
    unit = 0.5 / (1 + a * (loss_temperature - 20))   # half model, per watt at loss_temperature
    outer = info["outer"]
    cap_node = info["parts"]["end cap"]["mean"] if "end cap" in info["parts"] else None
    h_ref = (coeff["side"] + coeff["side_radiation"], coeff["cap"] + coeff["cap_radiation"])
    s_nodes = ~mass
    for k in range(t.size - 1):
        Tw = Tm[idx["winding"]]
        pk = float(P[k]) * unit
        Gm = G0.copy()
        bvec = b0.copy()
        d_side = (coeff["side"] + coeff["side_radiation"] - h_ref[0]) * info["side_area"]
        Gm[outer, outer] += d_side
        bvec[outer] += d_side * coeff["sink"]
        if cap_node is not None:
            d_cap = (coeff["cap"] + coeff["cap_radiation"] - h_ref[1]) * info["cap_area"]
            Gm[cap_node, cap_node] += d_cap
            bvec[cap_node] += d_cap * Ta
        Gm[w, w] -= pk * a
        bvec[w] += pk * (1 - 20 * a)
        bvec[arm] += 0.5 * iron_loss
        m, Gr, br, Gss_inv = _condensed(Gm, bvec, cap)
        A = -np.diag(1 / cap[m]) @ Gr
        dt = t[k + 1] - t[k]
        T_eq = np.linalg.solve(Gr, br)
        Tm = T_eq + expm(A * dt) @ (Tm - T_eq)
        Ts_all = Gss_inv @ (bvec[s_nodes] - Gm[np.ix_(s_nodes, m)] @ Tm)
        full = np.empty(cap.size)
        full[m], full[s_nodes] = Tm, Ts_all
        Tsurf = float(full[outer])
        tcap = float(full[cap_node]) if cap_node is not None else Tsurf
        coeff = surface_coefficients(g, cooling, Tsurf, tcap, Ta)
        loss.append(copper_loss_at(float(P[k]), Tw, loss_temperature))
        for name, i in idx.items():
            out[name].append(float(Tm[i]))
    return Transient(t=t, temperatures={k: np.array(v) for k, v in out.items()}, copper_loss=np.array(loss))
