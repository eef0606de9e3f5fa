"""Size and thermally check design vectors: sizing in the loop with the thermal network (SI units, °C).

A design is a vector (mover radius, winding build, pole pitch, number of poles, magnet proportions).
:func:`size_designs` is the one sizing, over arrays of ``N`` vectors: it sizes the armature wall from the pole
flux, counts the coils for the stroke, finds the ampere-turns for the force from the analytical field at the
hot-magnet remanence (closed form for the axial mover, the Bessel-harmonic solution of
:mod:`~suspension.machine.design_topology` for the rings), the copper and iron losses and, with the thermal network
(:mod:`suspension.machine.thermal`), the winding and magnet temperatures, then the constraints of
:data:`~.parameters.CONSTRAINT_NAMES`. :func:`evaluate` is its case ``N = 1`` (with the per-design steady state
:func:`~suspension.machine.thermal.steady_state`, whose continuation decides a runaway on the converged fixed point
and raises :class:`~suspension.machine.thermal.ThermalRunaway`); :func:`~.batch.evaluate_many` runs it over arrays
with :func:`~suspension.machine.thermal.steady_state_many`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.special import i0e, i1e, k0e, k1e

from ..._validate import choice, finite, non_negative, positive
from .. import thermal_materials as mat
from ..design_topology import (
    COIL_FACTOR,
    HARMONICS,
    TOPOLOGIES,
    Magnetics,
    axial_magnetics,
    magnetisation_harmonics,
    ring_magnetics,
)
from ..magnets import MU0, grade
from ..sizing import COPPER_DENSITY, COPPER_RESISTIVITY_20C, LAMINATION_DENSITY, STEEL_DENSITY, prototype
from ..thermal import COOLINGS, IRON_LOSS_REFERENCE, BatchState, Cooling, ThermalGeometry, ThermalRunaway, steady_state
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

AXIAL_RECOIL = 1.05
"""Recoil permeability of the axial mover's magnetic circuit (the default of
:func:`~suspension.machine.design_topology.axial_magnetics`, which the per-design path uses)."""
_RING_POINTS, _WINDING_POINTS = 24, 12
"""Gauss–Legendre points over the magnet ring and over the winding build (as :mod:`~suspension.machine.design_topology`)."""
_GAUSS_RING = np.polynomial.legendre.leggauss(_RING_POINTS)
_GAUSS_WINDING = np.polynomial.legendre.leggauss(_WINDING_POINTS)
_Z_POINTS = 121
_SIN = np.sin((2 * np.arange(HARMONICS)[:, None] + 1) * math.pi * np.linspace(0, 1, _Z_POINTS)[None, :])
"""``sin(k_n z)`` over one pitch, ``k_n z = (2n - 1) π z/τ`` on 121 points (independent of ``τ``)."""



def geometry_arrays(topology: str, X: np.ndarray) -> dict:
    """Radii, pitch and segment lengths of the design vectors (m), as the per-design sizing.

    ``r_wi = r_1 + clearance``, ``r_wo = r_wi + t_c``, ``r_2 = r_wo + liner``; axial: ``h_m = p_1 τ``,
    ``h_p = τ - h_m``; rings: rod ``r_i = r_1 (1 - p_1)``, radial segment ``α τ`` (``α = 1`` for the radial
    mover, ``p_2`` for the quasi-Halbach one).
    """
    r1, tc, tau, poles, p1, p2 = X.T
    poles = np.rint(poles).astype(int)
    rwi = r1 + CLEARANCE
    rwo = rwi + tc
    r2 = rwo + LINER
    if topology == "axial":
        hm = p1 * tau
        return dict(r1=r1, ri=np.zeros_like(r1), rwi=rwi, rwo=rwo, r2=r2, tau=tau, poles=poles, hm=hm, hp=tau - hm,
                    alpha=np.ones_like(r1))
    ri = r1 * (1 - p1)
    alpha = np.ones_like(r1) if topology == "radial" else p2
    return dict(r1=r1, ri=ri, rwi=rwi, rwo=rwo, r2=r2, tau=tau, poles=poles, hm=alpha * tau, hp=(1 - alpha) * tau,
                alpha=alpha)



def axial_field(geo: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Axial mover's magnetic circuit at unit remanence: force per ampere-turn (N/A), pole and rod flux (Wb).

    ``Φ_m = A_m/(1 + 4 μ_r μ0 R_g A_m/h_m)`` with ``A_m = π r_1²``, ``μ0 R_g = ln(r_2/r_1)/(2π ℓ_e)``,
    ``ℓ_e = min(h_p + g, τ)``; the pole flux ``2Φ_m`` crosses the gap as a square wave of width ``ℓ_e``, whose
    fundamental ``⟨r B̂_1⟩ = (4/π) sin(πα/2) 2Φ_m/(2π α τ)`` (``α = ℓ_e/τ``) gives
    ``F/(N I) = 2π ⟨r B̂_1⟩ · COIL_FACTOR`` (see :func:`~suspension.machine.design_topology.axial_magnetics`).
    """
    r1, r2, hm, hp = geo["r1"], geo["r2"], geo["hm"], geo["hp"]
    tau = hm + hp
    le = np.minimum(hp + (r2 - r1), tau)
    am = math.pi * r1 ** 2
    rg = np.log(r2 / r1) / (2 * math.pi * le)
    pole_flux = 2 * (am / (1 + 4 * AXIAL_RECOIL * rg * am / hm))
    alpha = le / tau
    mean_rb = (4 / math.pi) * np.sin(math.pi * alpha / 2) * pole_flux / (2 * math.pi * alpha * tau)
    return 2 * math.pi * mean_rb * COIL_FACTOR, pole_flux, np.zeros_like(r1)


def ring_field(topology: str, geo: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ring movers' field at unit remanence: force per ampere-turn (N/A), pole flux and rod flux (Wb).

    Each odd harmonic ``k_n = (2n - 1)π/τ`` of ``A_φ`` is ``A_n(r) = ∫ G_n(r, s)(-μ0 s j_n(s)) ds`` over the ring
    ``r_i < s < r_1`` (volume current ``-a_n k_n``, surface currents ``±b_n`` on its faces, 24-point Gauss–Legendre)
    with the Green's function ``G_n(r, s) = u_in(r_<) u_out(r_>)/(p W)`` of
    :func:`~suspension.machine.design_topology.ring_magnetics`: ``u_in = K_0(k r_i) I_1(k r) + I_0(k r_i) K_1(k r)``
    (``I_1(k r)`` on the axis), ``u_out = K_0(k r_s) I_1(k r) + I_0(k r_s) K_1(k r)``. All observation radii
    (winding, bore) lie outside the ring and the rod radius inside it, so ``G`` separates into a product and
    ``A_n`` costs one Bessel pair per point. ``F/(N I) = 2π ⟨r B̂_1⟩ · COIL_FACTOR`` with
    ``⟨r B̂_1⟩ = |Σ w r k_1 A_1(r)|`` over the winding (12 points); ``Φ_pole = 4π r_s max_z |A(r_s, z)|``,
    ``Φ_rod = 2π r_i max_z |A(r_i, z)|`` (radial mover). Bessel functions exponentially scaled (``i1e``…).
    """
    ri, r1, rwi, rwo, rs, tau = geo["ri"], geo["r1"], geo["rwi"], geo["rwo"], geo["r2"], geo["tau"]
    radial = topology == "radial"
    av, bv = magnetisation_harmonics(topology, geo["alpha"][:, None], 1.0)
    av = np.broadcast_to(av, (r1.size, HARMONICS))
    k = (2 * np.arange(HARMONICS) + 1) * math.pi / tau[:, None]             # (N, H)
    volume, surface = -av * k, np.broadcast_to(bv, av.shape)
    xs = k * rs[:, None]
    if radial:
        xi = k * ri[:, None]
        k0i, i0i = k0e(xi), i0e(xi)
        pw, pw_e = -(k0i * i0e(xs) - i0i * k0e(xs) * np.exp(2 * (xi - xs))), xs - xi
    else:
        xi = np.zeros_like(k)
        pw, pw_e = -i0e(xs), xs
    k0s, i0s = k0e(xs), i0e(xs)

    def bessel(r, h=slice(None)):
        x = k[:, h, None] * r[:, None, :]
        return x, i1e(x), k1e(x)

    def u_in(x, i1, k1):
        """``u_in`` scaled: value and exponent (``x - x_i``)."""
        if not radial:
            return i1, x
        xi3 = xi[:, :, None]
        return k0i[:, :, None] * i1 + i0i[:, :, None] * k1 * np.exp(2 * (xi3 - x)), x - xi3

    def u_out(x, i1, k1, h=slice(None)):
        """``u_out`` scaled: value and exponent (``x_s - x``), harmonics ``h``."""
        xs3 = xs[:, h, None]
        return k0s[:, h, None] * i1 * np.exp(2 * (x - xs3)) + i0s[:, h, None] * k1, xs3 - x

    xg, wg = _GAUSS_RING
    half = 0.5 * (r1 - ri)
    s = half[:, None] * xg + (0.5 * (r1 + ri))[:, None]                     # (N, 24)
    ws = half[:, None] * wg
    ring = np.concatenate([s, r1[:, None], ri[:, None]], axis=1)            # Gauss points, outer and inner face
    xr = k[:, :, None] * ring[:, None, :]
    i1r = i1e(xr)
    k1r = k1e(xr) if radial else None
    ui, ei = u_in(xr, i1r, k1r)
    g_in = ui * np.exp(ei - pw_e[:, :, None]) / pw[:, :, None]              # u_in(s) e^(e_in - e_pW)/(pW)
    weight = np.concatenate([(s * ws)[:, None, :] * volume[:, :, None], (surface * r1[:, None])[:, :, None],
                             (-surface * ri[:, None])[:, :, None]], axis=2)
    source = -MU0 * np.sum(g_in * weight, axis=2)                           # (N, H): A_n(r) = u_out(r) e^(e_out) · source

    def outside(r, h=slice(None)):
        x, i1, k1 = bessel(r, h)
        uo, eo = u_out(x, i1, k1, h)
        return uo * np.exp(eo) * source[:, h, None]

    xw, wwg = _GAUSS_WINDING
    rw = (0.5 * (rwo - rwi))[:, None] * xw + (0.5 * (rwo + rwi))[:, None]  # (N, 12)
    A1 = outside(rw, slice(0, 1))[:, 0, :]                                  # fundamental over the winding
    mean_rb = np.abs(np.sum(0.5 * wwg * rw * k[:, :1] * A1, axis=1))
    A_bore = outside((rs * (1 - 1e-9))[:, None])[:, :, 0]
    pole_flux = 4 * math.pi * rs * np.max(np.abs(A_bore @ _SIN), axis=1)
    rod_flux = np.zeros_like(r1)
    if radial:
        rr = (np.maximum(ri, 1e-9 * r1) * (1 + 1e-9))[:, None]
        x, i1, k1 = bessel(rr)
        ui_r, ei_r = u_in(x, i1, k1)                                       # the rod point is inside the ring
        uo_s, eo_s = u_out(xr, i1r, k1r)
        g_out = uo_s * np.exp(eo_s + ei_r - pw_e[:, :, None]) * ui_r / pw[:, :, None]
        A_rod = -MU0 * np.sum(g_out[:, :, :-1] * weight[:, :, :-1], axis=2)
        # inner face (s = r_i < r_rod): G = u_in(r_i) u_out(r_rod)
        uo_r, eo_r = u_out(x, i1, k1)
        g_face = ui[:, :, -1:] * uo_r * np.exp(ei[:, :, -1:] + eo_r - pw_e[:, :, None]) / pw[:, :, None]
        A_rod = A_rod - MU0 * (g_face[:, :, 0] * weight[:, :, -1])
        rod_flux = 2 * math.pi * ri * np.max(np.abs(A_rod @ _SIN), axis=1)
    return 2 * math.pi * mean_rb * COIL_FACTOR, pole_flux, rod_flux


def _masses(topology: str, geo: dict, r3, housing: float, coils, rho_m: float):
    """Fixed and moving mass (kg) and active length (m).

    Fixed: winding ``π(r_wo² - r_wi²) L (k_f ρ_Cu + (1 - k_f) ρ_resin)``, liner, laminated armature
    ``π(r_3² - r_2²) L ρ_lam``, aluminium jacket and two aluminium end caps ``2π r_o² ℓ_cap ρ_Al`` with
    ``L = coils τ/2``. Moving: per pole, magnet and steel discs (axial), magnet ring and spacer on a steel rod
    (radial) or magnet rings on an aluminium tube (quasi-Halbach).
    """
    tau, r1, ri, r2 = geo["tau"], geo["r1"], geo["ri"], geo["r2"]
    L = coils * tau / 2
    ro = r3 + housing

    def shell(outer, inner):
        """Volume of a tube over the active length, m³."""
        return math.pi * (outer ** 2 - inner ** 2) * L

    fixed = (shell(geo["rwo"], geo["rwi"]) * (FILL_FACTOR * COPPER_DENSITY + (1 - FILL_FACTOR) * mat.RESIN.rho)
             + shell(r2, geo["rwo"]) * mat.LINER.rho + shell(r3, r2) * LAMINATION_DENSITY
             + shell(ro, r3) * mat.ALUMINIUM.rho + 2 * math.pi * ro ** 2 * END_LENGTH * mat.ALUMINIUM.rho)
    rod, ring = math.pi * ri ** 2, math.pi * (r1 ** 2 - ri ** 2)       # cross-sections, m²
    if topology == "axial":
        moving = geo["poles"] * math.pi * r1 ** 2 * (geo["hm"] * rho_m + geo["hp"] * STEEL_DENSITY)
    elif topology == "radial":
        alpha = geo["alpha"]
        moving = geo["poles"] * tau * (ring * (alpha * rho_m + (1 - alpha) * mat.ALUMINIUM.rho) + rod * STEEL_DENSITY)
    else:
        moving = geo["poles"] * tau * (ring * rho_m + rod * mat.ALUMINIUM.rho)
    return fixed, moving, L


def _mover_conduction(topology: str, geo: dict):
    """Mover conductivities (W/(m K)) and heat capacity (J/(m³ K)): axial discs in parallel radially
    ``f k_NdFeB + (1 - f) k_steel`` and in series axially ``1/(f/k_NdFeB + (1 - f)/k_steel)`` (``f = h_m/τ``),
    ``f (ρc)_NdFeB + (1 - f)(ρc)_steel``; ring movers NdFeB."""
    if topology == "axial":
        fm = geo["hm"] / geo["tau"]
        return (fm * mat.NDFEB.k + (1 - fm) * mat.STEEL.k, 1 / (fm / mat.NDFEB.k + (1 - fm) / mat.STEEL.k),
                fm * mat.NDFEB.volumetric_heat + (1 - fm) * mat.STEEL.volumetric_heat)
    shape = geo["r1"].shape
    return np.full(shape, mat.NDFEB.k), np.full(shape, mat.NDFEB.k), np.full(shape, mat.NDFEB.volumetric_heat)


Thermal = Callable[[dict, np.ndarray, np.ndarray], BatchState]
"""A steady-state solver for :func:`size_designs`: from the thermal inputs of the designs (arrays, m, W/(m K),
J/(m³ K)), their copper loss at 20 °C and iron loss (W), the :class:`~suspension.machine.thermal.BatchState`."""


def size_designs(topology: str, cool: Cooling, X: np.ndarray, force: float, ambient: float, magnet: Any,
                 insulation: str, force_scale: float, speed: float, armature_radius: float | None,
                 thermal: Thermal) -> dict:
    """The sizing of ``N`` checked design vectors ``X`` (``(N, 6)``), the one model behind :func:`evaluate` and
    :func:`~.batch.evaluate_many`.

    Per design: the armature ``r_3 = √(r_2² + Φ_pole/(2π B_a))`` (``B_a`` = 1.5 T) unless ``armature_radius``
    (m) is given, the coils ``⌈(n τ + stroke)/(τ/2)⌉`` rounded up to even, the ampere-turns
    ``N I = F/(n F'/(N I))`` with the analytical ``F'/(N I)`` divided by ``force_scale``, the copper loss at 20 °C
    ``P_20 = (coils/2) ρ_20 2π r_m (N I)²/(k_f A_slot)``, the iron-loss bound ``m_arm p_50 (v/(2τ)/50)(B_a/1.5)²``
    (``speed`` m/s), the steady temperatures by ``thermal`` at the remanence ``B_r(T_magnet)`` (two passes from
    100 °C; a runaway design keeps its pass's sizing and infinite temperatures), a water cooling's
    ``cooler_mass_per_kw`` (kg/kW) charged to the fixed mass, and the constraints ``g ≤ 0``. ``force`` in N,
    ``ambient`` in °C, ``magnet`` a catalogue grade. Returns the arrays of the fields of
    :class:`~.parameters.Design` (``constraints`` ``(N, 7)``) and the flags of the thermal state.
    """
    m = magnet
    limit = mat.INSULATION_CLASSES[insulation]
    n_designs = X.shape[0]
    geo = geometry_arrays(topology, X)
    housing = cool.jacket_thickness if cool.kind == "water" else 0.0
    if topology == "axial":
        unit_fpa, unit_pole, unit_rod = axial_field(geo)    # linear in the remanence: computed at 1 T
    else:
        unit_fpa, unit_pole, unit_rod = ring_field(topology, geo)
    tau, poles = geo["tau"], geo["poles"]
    coils = np.ceil((poles * tau + STROKE) / (tau / 2) - 1e-9).astype(int)
    coils += coils % 2
    out = {k: np.zeros(n_designs) for k in ("armature_radius", "fixed_mass", "moving_mass", "ampere_turns",
                                            "current_density_rms", "copper_loss", "iron_loss", "steel_flux_density",
                                            "force_per_ampere_turn", "copper_loss_20", "winding_temperature",
                                            "hot_spot", "magnet_temperature", "active_length")}
    flags = {k: np.zeros(n_designs, bool) for k in ("runaway", "out_of_range", "converged")}
    t_mag = np.full(n_designs, 100.0)
    alive = np.arange(n_designs)
    k_r, k_z, heat = _mover_conduction(topology, geo)
    # solid steel is checked with the magnets at the ambient, their coldest and strongest state in the duty
    cold = m.remanence * (1.0 + m.alpha_br * (min(ambient, m.valid_max) - 20.0))
    for _ in range(2):
        i = alive
        g = {k: (v[i] if isinstance(v, np.ndarray) else v) for k, v in geo.items()}
        br = m.remanence * (1.0 + m.alpha_br * (np.minimum(t_mag[i], m.valid_max) - 20.0))
        fpa = unit_fpa[i] * br / force_scale
        pole_flux = unit_pole[i] * br
        r3 = np.sqrt(g["r2"] ** 2 + pole_flux / (2 * math.pi * ARMATURE_FLUX_DENSITY)) if armature_radius is None \
            else np.full(i.size, float(armature_radius))
        if topology == "axial":
            steel = unit_pole[i] * cold / (2 * math.pi * g["r1"] * g["hp"])
        elif topology == "radial":
            steel = unit_rod[i] * cold / (math.pi * g["ri"] ** 2)
        else:
            steel = np.zeros(i.size)
        fixed, moving, L = _masses(topology, g, r3, housing, coils[i], m.density)
        ni = force / (g["poles"] * fpa)
        area = (g["rwo"] - g["rwi"]) * g["tau"] / 2
        rm = 0.5 * (g["rwi"] + g["rwo"])
        p20 = coils[i] / 2 * COPPER_RESISTIVITY_20C * 2 * math.pi * rm * ni ** 2 / (FILL_FACTOR * area)
        arm_mass = math.pi * (r3 ** 2 - g["r2"] ** 2) * L * LAMINATION_DENSITY
        # iron-loss bound p_50 (f/50)(B/1.5)² per kg at f = v/(2τ) (thermal.iron_loss_bound)
        pfe = arm_mass * IRON_LOSS_REFERENCE * (speed / (2 * g["tau"]) / 50.0) * (ARMATURE_FLUX_DENSITY / 1.5) ** 2
        st = thermal(dict(mover_radius=g["r1"], bore_radius=g["r2"], armature_radius=r3, active_length=L,
                          mover_length=np.minimum(g["poles"] * g["tau"], L),
                          rod_radius=g["ri"] if topology != "axial" else np.zeros(i.size), mover_k_radial=k_r[i],
                          mover_k_axial=k_z[i], mover_heat=heat[i]), p20, pfe)
        for k, v in (("armature_radius", r3), ("fixed_mass", fixed), ("moving_mass", moving), ("ampere_turns", ni),
                     ("current_density_rms", ni / (FILL_FACTOR * area) / math.sqrt(2)), ("iron_loss", pfe),
                     ("steel_flux_density", steel), ("force_per_ampere_turn", fpa), ("copper_loss_20", p20),
                     ("copper_loss", st.copper_loss), ("winding_temperature", st.winding), ("hot_spot", st.hot_spot),
                     ("magnet_temperature", st.magnet), ("active_length", L)):
            out[k][i] = v
        flags["runaway"][i] = st.runaway
        flags["out_of_range"][i] |= st.out_of_range
        flags["converged"][i] = st.converged
        t_mag[i] = st.magnet
        alive = i[~st.runaway]               # a runaway design keeps this pass's sizing
        if alive.size == 0:
            break
    if cool.kind == "water" and cool.cooler_mass_per_kw > 0:
        # the pump and radiator that reject the loss (a runaway design's loss is infinite: charged nothing, since
        # its thermal constraints already reject it)
        rejected = np.where(flags["runaway"], 0.0, out["copper_loss"] + out["iron_loss"])
        out["fixed_mass"] = out["fixed_mass"] + cool.cooler_mass_per_kw * rejected / 1000
    od = 2 * (out["armature_radius"] + housing)
    length = out.pop("active_length") + 2 * END_LENGTH
    tw, ths, tm = out["winding_temperature"], out["hot_spot"], out["magnet_temperature"]
    ri = geo["ri"]
    if topology == "radial":
        g_geo = (0.003 - ri) / 0.003
    elif topology == "halbach":
        g_geo = (0.002 - ri) / 0.002
    else:
        g_geo = np.full(n_designs, -1.0)
    G = np.stack([od / MAX_DIAMETER - 1, length / MAX_LENGTH - 1, (tw - mat.winding_limit(insulation)) / 100,
                  (ths - limit) / 100, (tm - m.max_temperature) / 100, out["steel_flux_density"] / STEEL_LIMIT - 1,
                  g_geo], axis=1)
    return dict(poles=geo["poles"], coils=coils, mover_radius=geo["r1"], rod_radius=ri, winding_inner=geo["rwi"],
                winding_outer=geo["rwo"], bore_radius=geo["r2"], outer_diameter=od, length=length, pitch=tau,
                magnet_length=geo["hm"], pole_length=geo["hp"], alpha=geo["alpha"],
                total_mass=out["fixed_mass"] + out["moving_mass"], insulation_limit=limit,
                magnet_limit=m.max_temperature, constraints=G, feasible=np.max(G, axis=1) <= 0, **out, **flags)


def _cooling(c: str | Cooling) -> Cooling:
    if isinstance(c, Cooling):
        return c
    return Cooling(choice("cooling", c, COOLINGS))


def _vector(topology: str, x) -> np.ndarray:
    """One design vector ``x`` as a ``(1, 6)`` array, checked to describe a geometry (not to lie within the
    search's bounds: the prototype and FEA-corrected designs may lie outside them)."""
    try:
        v = np.array(x, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ValueError("x must be a design vector of 6 numbers") from None
    if v.size != 6 or not np.all(np.isfinite(v)):
        raise ValueError(f"x must be a design vector of 6 finite numbers, got {x!r}")
    r1, tc, tau, poles, p1, p2 = v
    if not (r1 > 0 and tc > 0 and tau > 0 and round(poles) >= 1 and 0 < p1 < (1 if topology == "axial" else 1 + 1e-12)
            and (topology != "halbach" or 0 < p2 <= 1)):
        raise ValueError(f"x must give positive radii, build and pitch, at least one pole and proportions within "
                         f"(0, 1), got {v.tolist()}")
    return v[None, :]


def _steady_one(cool: Cooling, ambient: float) -> Thermal:
    """The per-design thermal step: :func:`~suspension.machine.thermal.steady_state` of the one design, a
    :class:`~suspension.machine.thermal.ThermalRunaway` reported as a runaway state (infinite temperatures)."""
    def solve(tg: dict, p20: np.ndarray, pfe: np.ndarray) -> BatchState:
        one = {k: float(v[0]) for k, v in tg.items()}
        try:
            st = steady_state(_thermal_geometry(one), cool, float(p20[0]), ambient, 20.0, float(pfe[0]))
            values, runaway = (st.winding, st.temperatures["hot spot"], st.magnet, st.temperatures["surface"],
                               st.temperatures.get("end cap", math.inf), st.copper_loss), False
        except ThermalRunaway:
            values, runaway = (math.inf,) * 6, True
        w, hot, mag, surface, cap, loss = (np.array([v]) for v in values)
        return BatchState(winding=w, hot_spot=hot, magnet=mag, surface=surface, cap=cap, copper_loss=loss,
                          runaway=np.array([runaway]), out_of_range=np.array([False]),
                          converged=np.array([not runaway]), iterations=np.array([0]))
    return solve


def _thermal_geometry(tg: dict) -> ThermalGeometry:
    """The :class:`~suspension.machine.thermal.ThermalGeometry` of one design from its thermal inputs (without a
    water jacket, which the steady state adds)."""
    return ThermalGeometry(clearance=CLEARANCE, end_length=END_LENGTH, fill_factor=FILL_FACTOR, liner=LINER,
                           housing_thickness=0.0, **tg)


def evaluate(topology: str, cooling: str | Cooling, x, force: float = FORCE, ambient: float = AMBIENT,
             magnet: str = MAGNET, insulation: str = INSULATION, force_scale: float = 1.0,
             speed: float = PEAK_SPEED, armature_radius: float | None = None) -> Design:
    """Size and thermally check one design vector ``x`` (see :data:`BOUNDS`) for ``force`` (N) at ``ambient`` (°C).

    :func:`size_designs` with ``N = 1``. ``force_scale`` divides the analytical force per ampere-turn (the FEA
    correction of :func:`~suspension.machine.design.verify.verify` and
    :func:`~suspension.machine.design.refine.refine_cooling`); ``speed`` (m/s) bounds the armature's iron loss
    (:func:`~suspension.machine.thermal.iron_loss_bound`); ``armature_radius`` (m) replaces the wall sized for
    :data:`ARMATURE_FLUX_DENSITY` (the prototype's is given). The magnet remanence is taken at the magnet's computed
    temperature (two fixed-point passes). A water cooling's ``cooler_mass_per_kw`` (kg/kW) charges the fixed mass
    with the pump and radiator for the loss. Every input is checked (a ``ValueError`` naming it) before any work.
    """
    choice("topology", topology, TOPOLOGIES)
    cool = _cooling(cooling)
    force = positive("force", force)
    ambient = finite("ambient", ambient)
    if not -40 <= ambient <= 80:
        raise ValueError(f"ambient must be within -40…80 °C, got {ambient!r}")
    choice("insulation", insulation, tuple(mat.INSULATION_CLASSES))
    m = grade(magnet)
    m.check_temperature(min(ambient, m.valid_max))
    force_scale = positive("force_scale", force_scale)
    speed = non_negative("speed", speed)
    if armature_radius is not None:
        positive("armature_radius", armature_radius)
    X = _vector(topology, x)
    r = size_designs(topology, cool, X, force, ambient, m, insulation, force_scale, speed, armature_radius,
                     _steady_one(cool, ambient))
    row = {k: (v if k in ("insulation_limit", "magnet_limit") else v[0]) for k, v in r.items()
           if k not in ("out_of_range", "converged")}
    args: dict[str, Any] = {k: (int(v) if k in ("poles", "coils") else bool(v) if k in ("feasible", "runaway")
                                else float(v)) for k, v in row.items() if k != "constraints"}
    return Design(topology=topology, cooling=cool.kind, x=tuple(float(v) for v in x), force=force,
                  constraints=tuple(float(v) for v in row["constraints"]), magnet=magnet, force_scale=force_scale,
                  armature_given=armature_radius, insulation=insulation, **args)


def magnetics(topology: str, geo: dict, remanence: float) -> Magnetics:
    """The analytical field of the topology (:mod:`~suspension.machine.design_topology`'s per-geometry models) for
    one design's geometry (:func:`geometry` of its vector), at ``remanence`` (T)."""
    if topology == "axial":
        return axial_magnetics(geo["r1"], geo["r2"], geo["rwi"], geo["rwo"], geo["hm"], geo["hp"], remanence)
    return ring_magnetics(topology, geo["ri"], geo["r1"], geo["rwi"], geo["rwo"], geo["r2"], geo["tau"], geo["alpha"],
                          remanence)


def geometry(topology: str, x) -> dict:
    """Radii, pitch and segment lengths (m) of one design vector (:func:`geometry_arrays` of it, as numbers)."""
    geo = geometry_arrays(topology, _vector(topology, x))
    return {k: (int(v[0]) if k == "poles" else float(v[0])) for k, v in geo.items()}


def thermal_geometry(d: Design) -> ThermalGeometry:
    """The :class:`~suspension.machine.thermal.ThermalGeometry` of an evaluated design (without its water jacket,
    which :func:`~suspension.machine.thermal.with_cooling` adds)."""
    geo = geometry_arrays(d.topology, _vector(d.topology, d.x))
    k_r, k_z, heat = _mover_conduction(d.topology, geo)
    L = d.coils * d.pitch / 2
    return _thermal_geometry(dict(mover_radius=float(geo["r1"][0]), bore_radius=float(geo["r2"][0]),
                                  armature_radius=d.armature_radius, active_length=L,
                                  mover_length=min(int(geo["poles"][0]) * float(geo["tau"][0]), L),
                                  rod_radius=float(geo["ri"][0]) if d.topology != "axial" else 0.0,
                                  mover_k_radial=float(k_r[0]), mover_k_axial=float(k_z[0]), mover_heat=float(heat[0])))


def reevaluate(d: Design, **changes) -> Design:
    """:func:`evaluate` again with a design's own topology, cooling, vector, magnet, correction and armature,
    changing only ``changes`` (e.g. ``force``, ``ambient``, ``cooling``)."""
    args: dict[str, Any] = dict(topology=d.topology, cooling=d.cooling, x=d.x, force=d.force, magnet=d.magnet,
                                force_scale=d.force_scale, armature_radius=d.armature_given, insulation=d.insulation)
    args.update(changes)
    return evaluate(**args)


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
