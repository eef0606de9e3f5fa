"""The actuator's steady thermal network over arrays of designs (SI units; temperatures in °C).

The same network as :func:`suspension.machine.thermal.steady_state` (half model, T-equivalent shells of
Mellor, Roberts and Turner 1991, end caps, surface coefficients of :mod:`~suspension.machine.thermal_materials`), assembled for
``N`` designs at once as stacked conductance matrices ``G`` (``N × n × n``) and solved with NumPy's batched
``np.linalg.solve``.

**Reduction to two ports.** Only two conductances of the network depend on temperature: the outer side
surface ``g_s = (h_side + h_rad) A_side`` and the end cap ``g_c = (h_cap + h_cap,rad) A_cap``. With the
outer-surface and cap nodes as ports ``P`` and the other nodes ``I``,

``G_II T_I + G_IP T_P = a_I``  and  ``(S + diag(g_s, g_c)) T_P = r + (g_s T_sink, g_c T_a)``,

with the Schur complement ``S = G_PP - G_PI G_II⁻¹ G_IP`` and ``r = a_P - G_PI G_II⁻¹ a_I``. ``G_II`` (which
holds the copper loss's growth with temperature, ``-a P_20/2`` on the winding's diagonal) is factorised once
per design; every iteration of the surface-coefficient fixed point is then a 2 × 2 solve per design and the
read-out ``T_k = (G_II⁻¹ a_I)_k - (G_II⁻¹ G_IP)_k T_P`` of the nodes the design needs. That is algebraically
the system the per-design path solves, so the two agree to rounding.

**Fixed point and runaway.** The coefficients are iterated as in the per-design path (start at
``T_a + 20`` K on the side and ``T_a + 10`` K on the caps, damped update ``t ← (t + T(t))/2``, stop when both
surface temperatures move less than ``tol``), each design with its own convergence mask. An iterate with
no physical solution (non-finite, a winding above ``limit`` or below ambient) is not a verdict: its surface
temperatures are taken at ``limit``, so the next coefficients are those of a hotter surface (continuation
towards the largest cooling the correlations give below the limit). A design is **runaway** when the
converged fixed point itself has no finite solution with the winding between ambient and ``limit``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..._validate import choice, finite, non_negative
from .. import thermal_materials as mat
from ..sizing import COPPER_TEMPERATURE_COEFFICIENT
from .network import COOLANT_RISE, COOLING_PRESETS, COOLINGS, Cooling, ThermalGeometry, with_cooling

LIMIT = 400.0
"""Highest winding temperature of a steady state, °C (the per-design network's range, below the air table's 427 °C)."""
_AIR_TOP = 426.85
"""Top of the air-property table (700 K), °C: correlations are evaluated at most there."""
_K_AIR = mat.air(40.0).k
"""Still air in the clearance and the stroke gap, W/(m K) at 40 °C (as the per-design network)."""


@dataclass(frozen=True)
class BatchGeometry:
    """Geometry of ``N`` actuators for the network (arrays of shape ``(N,)``, m, W/(m K)).

    Field names and meanings are those of :class:`~suspension.machine.thermal.ThermalGeometry`;
    ``winding_outer`` is ``bore_radius - liner``. Materials are the per-design defaults (laminated armature,
    aluminium housing and caps, resin, aramid liner). ``rod_radius`` is 0 for a solid mover.
    """

    mover_radius: np.ndarray
    winding_inner: np.ndarray
    winding_outer: np.ndarray
    bore_radius: np.ndarray
    armature_radius: np.ndarray
    housing_thickness: float
    active_length: np.ndarray
    mover_length: np.ndarray
    end_length: float
    fill_factor: float
    rod_radius: np.ndarray
    mover_k_radial: np.ndarray
    mover_k_axial: np.ndarray

    @classmethod
    def of(cls, geometries, cooling: Cooling | str | None = None) -> BatchGeometry:
        """The batch of a sequence of :class:`~suspension.machine.thermal.ThermalGeometry` with the default
        materials and common ``housing_thickness``, ``end_length`` and ``fill_factor`` (a water ``cooling``
        adds its jacket, as :func:`~suspension.machine.thermal.with_cooling`)."""
        gs = list(geometries)
        if not gs or not all(isinstance(g, ThermalGeometry) for g in gs):
            raise ValueError("geometries must be a non-empty sequence of ThermalGeometry")
        if cooling is not None:
            cool = COOLING_PRESETS[choice("cooling", cooling, COOLINGS)] if isinstance(cooling, str) else cooling
            gs = [with_cooling(g, cool) for g in gs]
        ref = ThermalGeometry(1.0, 1.0, 3.0, 4.0, 1.0, 1.0)
        for name in ("lamination", "housing", "cap", "resin", "liner_material"):
            if any(getattr(g, name) != getattr(ref, name) for g in gs):
                raise ValueError(f"geometries must use the default {name} material")
        for name in ("housing_thickness", "end_length", "fill_factor"):
            if len({getattr(g, name) for g in gs}) != 1:
                raise ValueError(f"geometries must share one {name}")
        col = lambda name: np.array([getattr(g, name) for g in gs], dtype=float)  # noqa: E731
        return cls(mover_radius=col("mover_radius"), winding_inner=col("winding_inner"),
                   winding_outer=col("winding_outer"), bore_radius=col("bore_radius"),
                   armature_radius=col("armature_radius"), housing_thickness=gs[0].housing_thickness,
                   active_length=col("active_length"), mover_length=col("mover_length"), end_length=gs[0].end_length,
                   fill_factor=gs[0].fill_factor, rod_radius=col("rod_radius"), mover_k_radial=col("mover_k_radial"),
                   mover_k_axial=col("mover_k_axial"))

    @property
    def outer_radius(self) -> np.ndarray:
        return self.armature_radius + self.housing_thickness

    @property
    def length(self) -> np.ndarray:
        return self.active_length + 2 * self.end_length


@dataclass(frozen=True)
class BatchState:
    """Steady states of ``N`` designs (°C, W; arrays of shape ``(N,)``).

    ``winding``, ``hot_spot``, ``magnet`` (the mover's mean), ``surface`` (outer side) and ``cap`` (end cap) are
    ``inf`` for a ``runaway``
    design, whose ``copper_loss`` is ``inf`` too. ``out_of_range`` marks designs one of whose iterates had no
    physical solution (the per-design path stops there); ``converged`` those whose fixed point met ``tol``
    within ``max_iter`` iterations; ``iterations`` counts them.
    """

    winding: np.ndarray
    hot_spot: np.ndarray
    magnet: np.ndarray
    surface: np.ndarray
    cap: np.ndarray
    copper_loss: np.ndarray
    runaway: np.ndarray
    out_of_range: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray


def shell_resistances(r_in, r_out, k, length):
    """Radial T-equivalent of cylindrical shells with uniform generation, K/W (Mellor et al. 1991).

    ``R_o = [1 - 2 r_i² ln(r_o/r_i)/(r_o² - r_i²)]/(4πkℓ)``, ``R_i = [2 r_o² ln(r_o/r_i)/(r_o² - r_i²) - 1]/(4πkℓ)``,
    ``R_m = -[r_o² + r_i² - 4 r_o² r_i² ln(r_o/r_i)/(r_o² - r_i²)]/(8πkℓ(r_o² - r_i²))``; a solid cylinder
    (``r_i = 0``) has ``R_o = 1/(4πkℓ)``, ``R_m = -R_o/2`` and no inner face. Arrays broadcast; m, W/(m K).
    Returns ``(R_o, R_i, R_m)`` (``R_i`` is ``None`` for a solid cylinder).
    """
    c = 1.0 / (4 * math.pi * k * length)
    if np.all(np.asarray(r_in) == 0):
        return c, None, -c / 2
    a2, b2 = r_in ** 2, r_out ** 2
    d = b2 - a2
    q = np.log(r_out / r_in) / d                         # ln(r_o/r_i)/(r_o² - r_i²)
    return c * (1 - 2 * a2 * q), c * (2 * b2 * q - 1), -0.5 * c * (b2 + a2 - 4 * b2 * a2 * q) / d


class _Net:
    """Nodes and conductances (``(N,)`` arrays) of the network, assembled into ``(N, n, n)``."""

    def __init__(self) -> None:
        self.n = 0
        self.edges: list = []

    def node(self) -> int:
        self.n += 1
        return self.n - 1

    def link(self, i: int, j: int, resistance) -> None:
        self.edges.append((i, j, 1.0 / resistance))

    def element(self, r_in, r_out, k_r, k_z, half, solid: bool) -> dict:
        """One cylindrical part of half length ``half``: mean, radial-junction, outer, [inner], axial, end nodes."""
        m, j = self.node(), self.node()
        ro, ri, r3 = shell_resistances(0.0 if solid else r_in, r_out, k_r, half)
        self.link(m, j, r3)
        outer = self.node()
        self.link(j, outer, ro)
        nodes = {"mean": m, "outer": outer}
        if not solid:
            nodes["inner"] = self.node()
            self.link(j, nodes["inner"], ri)
        area = math.pi * (r_out ** 2 - r_in ** 2)
        x = self.node()
        self.link(m, x, -half / (6 * k_z * area))
        nodes["end"] = self.node()
        self.link(x, nodes["end"], half / (2 * k_z * area))
        nodes["end_area"] = area
        return nodes

    def matrix(self, size: int, position: np.ndarray) -> np.ndarray:
        """``(size, n, n)`` conductance matrices, node ``k`` at row and column ``position[k]``."""
        G = np.zeros((size, self.n, self.n))
        for i, j, g in self.edges:
            i, j = position[i], position[j]
            G[:, i, i] += g
            G[:, j, j] += g
            G[:, i, j] -= g
            G[:, j, i] -= g
        return G


def _network(g: BatchGeometry, solid_mover: bool, contact_gap: float = 0.0):
    """The network without its two surface conductances, and the nodes of interest (``contact_gap``, m: the
    armature–housing contact as an equivalent still-air gap, 0 for a shrink fit)."""
    net = _Net()
    hl, hm = g.active_length / 2, g.mover_length / 2
    kw = mat.winding_conductivity(g.fill_factor, mat.COPPER.k, mat.RESIN.k)
    mover = net.element(g.rod_radius, g.mover_radius, g.mover_k_radial, g.mover_k_axial, hm, solid_mover)
    wind = net.element(g.winding_inner, g.winding_outer, kw, kw, hl, False)
    lam = mat.LAMINATION.k
    arm = net.element(g.bore_radius, g.armature_radius, lam, lam, hl, False)
    parts = [wind, arm]
    # clearance (still air over the mover's length) and liner: ln(r_o/r_i)/(2π k ℓ)
    net.link(mover["outer"], wind["inner"], np.log(g.winding_inner / g.mover_radius) / (2 * math.pi * _K_AIR * hm))
    net.link(wind["outer"], arm["inner"],
             np.log(g.bore_radius / g.winding_outer) / (2 * math.pi * mat.LINER.k * hl))
    outer = arm["outer"]
    if g.housing_thickness > 0:
        al = mat.ALUMINIUM.k
        hous = net.element(g.armature_radius, g.outer_radius, al, al, hl, False)
        # the armature-jacket contact: a still-air gap 2π r_3 ℓ k_air/δ, or (δ = 0) shrink-fitted, 1e6 W/K
        contact = 2 * math.pi * g.armature_radius * hl * _K_AIR / contact_gap if contact_gap > 0 else \
            np.full(hl.shape, 1e6)
        net.edges.append((arm["outer"], hous["inner"], contact))
        parts.append(hous)
        outer = hous["outer"]
    cap = net.node()
    for p in parts:
        net.link(p["end"], cap, g.end_length / (2 * mat.ALUMINIUM.k * p["end_area"]))
    net.link(mover["end"], cap, np.maximum(hl - hm, 1e-3) / (_K_AIR * mover["end_area"]))
    ro = g.outer_radius
    areas = (2 * math.pi * ro * hl, 2 * math.pi * ro * g.end_length + math.pi * ro ** 2)
    nodes = {"winding": wind["mean"], "winding inner": wind["inner"], "winding outer": wind["outer"],
             "winding end": wind["end"], "mover": mover["mean"], "armature": arm["mean"]}
    return net, nodes, (outer, cap), areas


def _air_table() -> tuple[np.ndarray, ...]:
    """Air at 1 atm sampled every 5 K over 250…700 K with :func:`~suspension.machine.thermal_materials.air`.

    The per-design correlations interpolate linearly in incropera2007 Table A.4 (nodes every 50 K); this grid
    holds those nodes, so interpolating in it gives the same piecewise-linear properties (K, W/(m K), m²/s, -).
    """
    tk = np.arange(250.0, 700.0 + 1e-9, 5.0)
    f = [mat.air(float(t) - 273.15) for t in tk]
    return tk, np.array([a.k for a in f]), np.array([a.nu for a in f]), np.array([a.pr for a in f])


_AIR = _air_table()


def _air(film):
    """Air properties ``(k, ν, Pr)`` at film temperatures (°C, clipped to the table)."""
    tk = np.minimum(film, _AIR_TOP) + 273.15
    return tuple(np.interp(tk, _AIR[0], col) for col in _AIR[1:])


def natural_convection(surface, ambient: float, diameter, length, orientation: str = "vertical",
                       correlation: str = "all-range"):
    """Churchill–Chu natural convection on the side, W/(m² K) (incropera2007 eqs. 9.26 vertical, 9.34 horizontal).

    ``Nu = {c + 0.387 Ra^(1/6)/[1 + (p/Pr)^(9/16)]^(8/27)}²`` with ``(c, p) = (0.825, 0.492)`` on the height
    ``length`` (vertical axis) or ``(0.60, 0.559)`` on ``diameter`` (horizontal); air at the film temperature,
    ``β = 1/T_film``, ``Ra = g β ΔT s³/(ν α)`` with ``α = ν/Pr`` and ``ΔT ≥ 1 mK``. Temperatures in °C, lengths m.
    ``correlation="laminar"``: below :data:`~suspension.machine.thermal_materials.LAMINAR_RAYLEIGH` the laminar
    forms ``Nu = c' + q Ra^(1/4)/[1 + (p/Pr)^(9/16)]^(4/9)``, ``(c', q) = (0.68, 0.670)`` vertical (eq. 9.27) or
    ``(0.36, 0.518)`` horizontal (as :func:`~suspension.machine.thermal_materials.natural_convection`).
    """
    film = 0.5 * (surface + ambient)
    k, nu, pr = _air(film)
    dT = np.maximum(np.abs(surface - ambient), 1e-3)
    scale = diameter if orientation == "horizontal" else length
    alpha = nu / pr
    ra = mat.G * dT * scale ** 3 / ((film + 273.15) * nu * alpha)
    c, p = (0.60, 0.559) if orientation == "horizontal" else (0.825, 0.492)
    nusselt = (c + 0.387 * ra ** (1 / 6) / (1 + (p / pr) ** (9 / 16)) ** (8 / 27)) ** 2
    if correlation == "laminar":
        c_l, q_l = (0.36, 0.518) if orientation == "horizontal" else (0.68, 0.670)
        laminar = c_l + q_l * ra ** 0.25 / (1 + (p / pr) ** (9 / 16)) ** (4 / 9)
        nusselt = np.where(ra <= mat.LAMINAR_RAYLEIGH, laminar, nusselt)
    return nusselt * k / scale


def cross_flow(speed: float, film, diameter):
    """Churchill–Bernstein cross flow, W/(m² K) (incropera2007 eq. 7.54).

    ``Nu = 0.3 + 0.62 Re^(1/2) Pr^(1/3)/[1 + (0.4/Pr)^(2/3)]^(1/4) · [1 + (Re/282000)^(5/8)]^(4/5)``,
    ``Re = V D/ν``; ``speed`` m/s, ``film`` °C, ``diameter`` m.
    """
    k, nu, pr = _air(film)
    re = speed * diameter / nu
    nusselt = 0.3 + 0.62 * re ** 0.5 * pr ** (1 / 3) / (1 + (0.4 / pr) ** (2 / 3)) ** 0.25 * (
        1 + (re / 282000.0) ** (5 / 8)) ** 0.8
    return nusselt * k / diameter


def radiation(surface, ambient: float, emissivity: float):
    """Linearised grey-body radiation ``ε σ (T_s² + T_a²)(T_s + T_a)`` (kelvin), W/(m² K) (incropera2007 eq. 1.9)."""
    ts, ta = surface + 273.15, ambient + 273.15
    return emissivity * mat.SIGMA * (ts ** 2 + ta ** 2) * (ts + ta)


def _surfaces(g: BatchGeometry) -> dict:
    """Outer diameter and length (m) and the half model's side and cap areas (m²) that the coefficients need."""
    ro = g.outer_radius
    return {"D": 2 * ro, "L": g.length, "side": 2 * math.pi * ro * (g.active_length / 2),
            "cap": 2 * math.pi * ro * g.end_length + math.pi * ro ** 2}


def surface_conductances(g: BatchGeometry, cooling: Cooling, surface, cap_surface, ambient: float):
    """Side and cap conductances (W/K) and the side's sink temperature (°C) at surface temperatures (°C).

    As :func:`~suspension.machine.thermal.surface_coefficients`: natural convection (or, with forced air,
    cross flow on side and caps) plus radiation on the air side; a water jacket's side sees the coolant
    (Gnielinski, times the channel coverage, no radiation) at ``T_a + COOLANT_RISE`` unless given.
    Returns ``((h_side + h_rad) A_side, (h_cap + h_cap,rad) A_cap, T_sink)`` for the half model.
    """
    return _conductances(_surfaces(g), cooling, np.asarray(surface, dtype=float),
                         np.asarray(cap_surface, dtype=float), ambient)


def _conductances(sf: dict, cooling: Cooling, surface, cap_surface, ambient: float):
    D, Lf = sf["D"], sf["L"]
    both = np.stack([surface, cap_surface])           # side and cap evaluated together
    h_rad = radiation(both, ambient, cooling.emissivity)
    side_rad, cap_rad = h_rad[0], h_rad[1]
    if cooling.kind == "forced-air":
        side = cap = cross_flow(cooling.air_speed, 0.5 * (surface + ambient), D)
    elif cooling.kind == "natural":
        side, cap = natural_convection(both, ambient, D, Lf, cooling.orientation, cooling.correlation)
    else:
        cap = natural_convection(cap_surface, ambient, D, Lf, cooling.orientation, cooling.correlation)
    sink = ambient
    if cooling.kind == "water":
        sink = ambient + COOLANT_RISE if cooling.coolant_temperature is None else cooling.coolant_temperature
        side = np.full(np.shape(surface), cooling.coverage * mat.gnielinski(cooling.channel_speed,
                                                                            cooling.hydraulic_diameter, sink))
        side_rad = 0.0
    return (side + side_rad) * sf["side"], (cap + cap_rad) * sf["cap"], sink


def _solve_interior(A: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Batched ``A⁻¹ rhs``; a singular matrix (never met in the bounds) gives NaN rows instead of failing the batch."""
    try:
        return np.linalg.solve(A, rhs)
    except np.linalg.LinAlgError:
        out = np.full(rhs.shape, np.nan)
        for k in range(A.shape[0]):
            try:
                out[k] = np.linalg.solve(A[k], rhs[k])
            except np.linalg.LinAlgError:
                pass
        return out


def steady_state_many(geometry: BatchGeometry, cooling: Cooling | str, copper_loss, ambient: float = 40.0,
                      loss_temperature: float = 20.0, iron_loss=0.0, tol: float = 1e-6, max_iter: int = 200,
                      limit: float = LIMIT) -> BatchState:
    """Steady temperatures of ``N`` actuators (the network of :func:`~suspension.machine.thermal.steady_state`).

    Parameters
    ----------
    geometry : BatchGeometry
        ``N`` designs (a water cooling's jacket must be in ``housing_thickness``).
    cooling : Cooling or str
        One of :data:`~suspension.machine.thermal.COOLINGS` or a :class:`~suspension.machine.thermal.Cooling`.
    copper_loss : array_like
        Copper loss of each whole winding at ``loss_temperature``, W; it follows ``ρ_Cu(T)``:
        ``P(T) = P_ref (1 + a (T - 20))/(1 + a (T_ref - 20))``, ``a`` = 3.93e-3 1/K.
    ambient : float
        Air temperature, °C (-40…80).
    loss_temperature : float
        Winding temperature at which ``copper_loss`` is given, °C.
    iron_loss : array_like
        Armature loss, W.
    tol : float
        Convergence of the surface temperatures, K.
    max_iter : int
        Iterations of the coefficient fixed point.
    limit : float
        Highest winding temperature of a steady state, °C.

    Returns
    -------
    BatchState
        See the module text for the fixed point and the runaway decision.
    """
    if not isinstance(geometry, BatchGeometry):
        raise ValueError("geometry must be a BatchGeometry")
    cooling = COOLING_PRESETS[choice("cooling", cooling, COOLINGS)] if isinstance(cooling, str) else cooling
    if not isinstance(cooling, Cooling):
        raise ValueError("cooling must be a Cooling or one of " + ", ".join(COOLINGS))
    Ta = finite("ambient", ambient)
    if not -40 <= Ta <= 80:
        raise ValueError(f"ambient must be within -40…80 °C, got {ambient!r}")
    n_designs = geometry.mover_radius.shape[0]
    P = np.broadcast_to(np.asarray(copper_loss, dtype=float), (n_designs,))
    Pfe = np.broadcast_to(np.asarray(iron_loss, dtype=float), (n_designs,))
    for name, v in (("copper_loss", P), ("iron_loss", Pfe)):
        if not np.all(np.isfinite(v)) or np.any(v < 0):
            raise ValueError(f"{name} must be finite and non-negative")
    Tref = finite("loss_temperature", loss_temperature)
    non_negative("tol", tol)
    if cooling.kind == "water" and geometry.housing_thickness < cooling.jacket_thickness:
        raise ValueError("geometry.housing_thickness must hold the water jacket (cooling.jacket_thickness)")

    water = cooling.kind == "water"
    net, nodes, ports, _ = _network(geometry, bool(np.all(geometry.rod_radius == 0)),
                                    cooling.contact_gap if water else 0.0)
    # a given coolant flow warms along the channel: the side sees inlet + Q/(2 ρ c_p V̇), Q the heat it carries
    flow_rate = cooling.coolant_flow if water else None
    flow = flow_rate is not None
    warming = 0.0 if flow_rate is None else 1.0 / (mat.WATER_DENSITY * mat.WATER_HEAT * flow_rate)
    # interior nodes first, the two ports (outer surface, cap) last
    order = np.concatenate([np.setdiff1d(np.arange(net.n), ports), ports])
    position = np.argsort(order)
    m = net.n - 2
    G = net.matrix(n_designs, position)
    b = np.zeros((n_designs, net.n))
    a = COPPER_TEMPERATURE_COEFFICIENT
    p_half = 0.5 * P / (1 + a * (Tref - 20))          # half model: P(T) = p (1 + a (T - 20))
    w = position[nodes["winding"]]
    G[:, w, w] -= p_half * a
    b[:, w] += p_half * (1 - 20 * a)
    b[:, position[nodes["armature"]]] += 0.5 * Pfe
    rhs = np.concatenate([b[:, :m, None], G[:, :m, m:]], axis=2)
    Xs = _solve_interior(G[:, :m, :m], rhs)           # G_II⁻¹ [a_I, G_IP]
    S = G[:, m:, m:] - np.einsum("nij,njk->nik", G[:, m:, :m], Xs[:, :, 1:])
    r = b[:, m:] - np.einsum("nij,nj->ni", G[:, m:, :m], Xs[:, :, 0])
    read = [position[nodes[k]] for k in ("winding", "winding inner", "winding outer", "winding end", "mover")]
    c0 = Xs[:, read, 0]                                # (N, 5)
    D = Xs[:, read, 1:]                                # (N, 5, 2)
    sf = _surfaces(geometry)
    ts, tc = np.full(n_designs, Ta + 20.0), np.full(n_designs, Ta + 10.0)
    gs, gc, sink = _conductances(sf, cooling, ts, tc, Ta)
    sink_n = np.broadcast_to(np.asarray(sink, dtype=float), (n_designs,)).copy()
    out_of_range = np.zeros(n_designs, bool)
    converged = np.zeros(n_designs, bool)
    iterations = np.zeros(n_designs, int)
    # the iteration runs on compacted copies of what it needs: the active designs only
    idx = np.arange(n_designs)
    loc = {"S00": S[:, 0, 0], "S01": S[:, 0, 1], "S10": S[:, 1, 0], "S11": S[:, 1, 1], "r0": r[:, 0],
           "r1": r[:, 1], "cw": c0[:, 0], "D0": D[:, 0, 0], "D1": D[:, 0, 1], "sink": sink_n, "ts": ts, "tc": tc,
           "gs": gs, "gc": gc, "was_ok": np.zeros(n_designs, bool), "crossings": np.zeros(n_designs, int),
           "inlet": sink_n.copy(), "heat": np.zeros(n_designs), **sf}
    loc = {k: np.ascontiguousarray(v) for k, v in loc.items()}
    for it in range(1, int(max_iter) + 1):
        if idx.size == 0:
            break
        cur = loc
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            m00, m11 = cur["S00"] + cur["gs"], cur["S11"] + cur["gc"]
            R0, R1 = cur["r0"] + cur["gs"] * cur["sink"], cur["r1"] + cur["gc"] * Ta
            det = m00 * m11 - cur["S01"] * cur["S10"]
            t0 = (R0 * m11 - cur["S01"] * R1) / det
            t1 = (m00 * R1 - cur["S10"] * R0) / det
            tw = cur["cw"] - cur["D0"] * t0 - cur["D1"] * t1
        ok = np.isfinite(t0) & np.isfinite(t1) & np.isfinite(tw) & (tw <= limit) & (tw >= Ta - 1e-6)
        out_of_range[idx[~ok]] = True
        cur["crossings"] += cur["was_ok"] & ~ok            # a valid iterate followed by one without a solution
        cur["was_ok"] = ok
        ts_new, tc_new = np.where(ok, t0, limit), np.where(ok, t1, limit)
        done = (np.abs(ts_new - cur["ts"]) < tol) & (np.abs(tc_new - cur["tc"]) < tol)
        cur["ts"] = 0.5 * (cur["ts"] + ts_new)
        cur["tc"] = 0.5 * (cur["tc"] + tc_new)
        if flow:
            # as the per-design path: the heat to the coolant, damped, converged to tol relative
            q = np.where(ok, 2 * cur["gs"] * (t0 - cur["sink"]), cur["heat"])
            done &= np.abs(q - cur["heat"]) < tol * np.maximum(np.abs(q), 1.0)
            cur["heat"] = 0.5 * (cur["heat"] + q)
        iterations[idx] = it
        converged[idx[done]] = True
        # a fixed point that keeps crossing into the region without a solution below the limit has none there
        stop = done | (cur["crossings"] >= 2)
        if stop.any():
            ts[idx[stop]], tc[idx[stop]] = cur["ts"][stop], cur["tc"][stop]
            sink_n[idx[stop]] = cur["sink"][stop]
            gs[idx[stop]], gc[idx[stop]] = cur["gs"][stop], cur["gc"][stop]
            go = ~stop
            idx = idx[go]
            loc = {k: x[go] for k, x in cur.items()}
        if idx.size:
            loc["gs"], loc["gc"], _ = _conductances(loc, cooling, loc["ts"], loc["tc"], Ta)
            if flow:
                loc["sink"] = loc["inlet"] + 0.5 * np.maximum(loc["heat"], 0.0) * warming
    if idx.size:                                       # max_iter reached: the last coefficients
        ts[idx], tc[idx], gs[idx], gc[idx] = loc["ts"], loc["tc"], loc["gs"], loc["gc"]
        sink_n[idx] = loc["sink"]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        m00, m11 = S[:, 0, 0] + gs, S[:, 1, 1] + gc
        R0, R1 = r[:, 0] + gs * sink_n, r[:, 1] + gc * Ta
        det = m00 * m11 - S[:, 0, 1] * S[:, 1, 0]
        t0 = (R0 * m11 - S[:, 0, 1] * R1) / det
        t1 = (m00 * R1 - S[:, 1, 0] * R0) / det
        t_read = c0 - D[:, :, 0] * t0[:, None] - D[:, :, 1] * t1[:, None]
    tw, tm = t_read[:, 0], t_read[:, 4]
    physical = np.isfinite(t0) & np.isfinite(t1) & np.all(np.isfinite(t_read), axis=1) & (tw <= limit) & \
        (tw >= Ta - 1e-6)
    runaway = ~physical | (out_of_range & ~converged)
    p_now = P * (1 + a * (tw - 20)) / (1 + a * (Tref - 20))
    hot = _hot_spot(geometry, t_read, p_now, sink_n)
    keep = lambda v: np.where(runaway, np.inf, v)  # noqa: E731
    return BatchState(winding=keep(tw), hot_spot=keep(hot), magnet=keep(tm), surface=keep(t0), cap=keep(t1),
                      copper_loss=keep(p_now), runaway=runaway, out_of_range=out_of_range, converged=converged,
                      iterations=iterations)


def _hot_spot(g: BatchGeometry, t_read: np.ndarray, loss: np.ndarray, sink: np.ndarray) -> np.ndarray:
    """Winding hot spot, °C: the hotter radial face plus the mid-plane excess of a fin with generation.

    ``T_hot = max(T_inner, T_outer, T_mean) + (T_mean - T_end)⁺ (φ - sech mℓ)/(1 - φ)``, ``φ = tanh(mℓ)/(mℓ)``,
    ``m = √(G'/(kA))`` with ``G' = q_rad/(ℓ (T_mean - T_sink))`` from the radial share ``q_rad = P/2 - q_ax`` of
    the half winding's loss, ``q_ax = 3 kA (T_mean - T_end)/ℓ``, ``ℓ`` the half length; ratio 0.5 for ``mℓ < 1e-3``
    (as :func:`~suspension.machine.thermal.steady_state`).
    """
    tm, te = t_read[:, 0], t_read[:, 3]
    radial = np.maximum(np.maximum(t_read[:, 1], t_read[:, 2]), tm)
    ell = g.active_length / 2
    area = math.pi * (g.winding_outer ** 2 - g.winding_inner ** 2)
    kA = mat.winding_conductivity(g.fill_factor, mat.COPPER.k, mat.RESIN.k) * area
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        q_ax = (tm - te) / (ell / (3 * kA))
        q_rad = np.maximum(0.5 * loss - q_ax, 1e-12)
        gp = q_rad / (ell * np.maximum(tm - sink, 1e-9))
        ml = ell * np.sqrt(gp / kA)
        big = np.maximum(ml, 1e-3)
        phi = np.tanh(big) / big
        ratio = np.where(ml < 1e-3, 0.5, (phi - 1 / np.cosh(big)) / (1 - phi))
    return radial + ratio * np.maximum(tm - te, 0.0)
