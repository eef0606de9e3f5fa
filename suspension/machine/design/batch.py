"""The analytic stage of the actuator design evaluation over arrays of designs (SI units, °C).

:func:`evaluate_many` computes for ``N`` design vectors at once what
:func:`suspension.machine.design.evaluate` computes for one: the geometry, the field of the topology
(closed form for the axial mover, the Bessel-harmonic solution of :mod:`~suspension.machine.design_topology` for the rings), the
armature wall, coil count, masses, ampere-turns, copper and iron losses, the thermal network's steady state
(:mod:`suspension.machine.thermal.batch`) at the magnet's remanence at its temperature (two passes, as the per-design path)
and the seven constraints of :data:`~suspension.machine.design.CONSTRAINT_NAMES`.

The batch path *finds*, the per-design path *reports*: :func:`to_design` re-evaluates one row with
:func:`~suspension.machine.design.evaluate`. Where the two differ it is in the runaway decision only: the
batch decides it on the converged fixed point (see :mod:`suspension.machine.thermal.batch`), and a runaway design carries
infinite temperatures and copper loss (its thermal constraints are violated), never a sentinel value.
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, fields
from typing import Any

import numpy as np
from scipy.special import i0e, i1e, k0e, k1e

from ..._validate import choice, finite, non_negative, positive
from .. import thermal_materials as mat
from ..design_topology import COIL_FACTOR, HARMONICS, TOPOLOGIES, magnetisation_harmonics
from ..magnets import MU0, grade
from ..sizing import COPPER_DENSITY, COPPER_RESISTIVITY_20C, LAMINATION_DENSITY, STEEL_DENSITY
from ..thermal import COOLINGS, IRON_LOSS_REFERENCE, Cooling
from ..thermal.batch import BatchGeometry, steady_state_many
from .evaluate import evaluate
from .parameters import (
    AMBIENT,
    ARMATURE_FLUX_DENSITY,
    BOUNDS,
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

CHUNK = 4096
"""Designs evaluated together (bounds the memory of the stacked conductance matrices)."""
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


@dataclass(frozen=True)
class DesignBatch:
    """``N`` evaluated designs: the fields of :class:`~suspension.machine.design.Design` as arrays of shape
    ``(N,)`` (``x`` ``(N, 6)``, ``constraints`` ``(N, 7)``), with the same names and units (m, kg, W, N, °C,
    A·turns), plus the inputs (``ambient`` °C, ``insulation``, ``speed`` m/s, the ``cooling_model``).

    ``runaway``: the converged fixed point of the thermal network has no steady state below 400 °C (the
    temperatures and the copper loss are then ``inf``); ``out_of_range``: an iterate of the fixed point had
    no physical solution (where the per-design path's first-iterate test stops); ``converged``: the fixed
    point met its tolerance.
    """

    topology: str
    cooling: str
    x: np.ndarray
    poles: np.ndarray
    coils: np.ndarray
    mover_radius: np.ndarray
    rod_radius: np.ndarray
    winding_inner: np.ndarray
    winding_outer: np.ndarray
    bore_radius: np.ndarray
    armature_radius: np.ndarray
    outer_diameter: np.ndarray
    length: np.ndarray
    pitch: np.ndarray
    magnet_length: np.ndarray
    pole_length: np.ndarray
    alpha: np.ndarray
    ampere_turns: np.ndarray
    current_density_rms: np.ndarray
    copper_loss: np.ndarray
    iron_loss: np.ndarray
    fixed_mass: np.ndarray
    moving_mass: np.ndarray
    total_mass: np.ndarray
    force: float
    winding_temperature: np.ndarray
    hot_spot: np.ndarray
    magnet_temperature: np.ndarray
    insulation_limit: float
    magnet_limit: float
    steel_flux_density: np.ndarray
    force_per_ampere_turn: np.ndarray
    constraints: np.ndarray
    feasible: np.ndarray
    magnet: str
    force_scale: float
    copper_loss_20: np.ndarray
    runaway: np.ndarray
    out_of_range: np.ndarray
    converged: np.ndarray
    ambient: float
    insulation: str
    speed: float
    cooling_model: Cooling

    def __len__(self) -> int:
        return int(self.x.shape[0])


_SCALARS = {"topology", "cooling", "force", "insulation_limit", "magnet_limit", "magnet", "force_scale", "ambient",
            "insulation", "speed", "cooling_model"}


def _concat(parts: list[DesignBatch]) -> DesignBatch:
    if len(parts) == 1:
        return parts[0]
    kw: dict[str, Any] = {f.name: (getattr(parts[0], f.name) if f.name in _SCALARS
                           else np.concatenate([getattr(p, f.name) for p in parts])) for f in fields(DesignBatch)}
    return DesignBatch(**kw)


def _geometry(topology: str, X: np.ndarray) -> dict:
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
    """Mover conductivities, W/(m K): axial discs in parallel radially ``f k_NdFeB + (1 - f) k_steel`` and in
    series axially ``1/(f/k_NdFeB + (1 - f)/k_steel)`` (``f = h_m/τ``); ring movers NdFeB."""
    if topology == "axial":
        fm = geo["hm"] / geo["tau"]
        return fm * mat.NDFEB.k + (1 - fm) * mat.STEEL.k, 1 / (fm / mat.NDFEB.k + (1 - fm) / mat.STEEL.k)
    full = np.full(geo["r1"].shape, mat.NDFEB.k)
    return full, full


def _cooling(cooling: str | Cooling) -> Cooling:
    if isinstance(cooling, Cooling):
        return cooling
    return Cooling(choice("cooling", cooling, COOLINGS))


def _design_vectors(topology: str, X) -> np.ndarray:
    """``X`` as an ``(N, 6)`` float array of finite vectors within :data:`~suspension.machine.design.BOUNDS`."""
    try:
        X = np.array(X, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("X must be an (N, 6) array of design vectors") from None
    if X.ndim == 1 and X.size == 6:
        X = X[None, :]
    if X.ndim != 2 or X.shape[1] != 6 or X.shape[0] == 0:
        raise ValueError(f"X must be an (N, 6) array of design vectors with N ≥ 1, got shape {X.shape}")
    if not np.all(np.isfinite(X)):
        raise ValueError("X must be finite")
    lo, hi = (np.array(b, dtype=float) for b in BOUNDS[topology])
    bad = np.flatnonzero(np.any((X < lo) | (X > hi), axis=1))
    if bad.size:
        raise ValueError(f"X must lie within BOUNDS[{topology!r}]; row {int(bad[0])} does not: {X[bad[0]].tolist()}")
    return X


def evaluate_many(topology: str, cooling: str | Cooling, X, force: float = FORCE, ambient: float = AMBIENT,
                  magnet: str = MAGNET, insulation: str = INSULATION, force_scale: float = 1.0,
                  speed: float = PEAK_SPEED, tol: float = 1e-6, max_iter: int = 200, workers: int = 1) -> DesignBatch:
    """Size and thermally check ``N`` design vectors at once (:func:`~suspension.machine.design.evaluate` over arrays).

    Parameters
    ----------
    topology : str
        One of :data:`~suspension.machine.design_topology.TOPOLOGIES`.
    cooling : str or Cooling
        One of :data:`~suspension.machine.thermal.COOLINGS` or a :class:`~suspension.machine.thermal.Cooling`.
    X : array_like
        N design vectors, shape (N, 6), ``[r_1 (m), t_c (m), τ (m), poles, p_1, p_2]`` within
        :data:`~suspension.machine.design.BOUNDS` (the pole count is rounded).
    force : float
        Continuous (RMS) force, N.
    ambient : float
        Air around the actuator, °C.
    magnet, insulation : str
        Magnet grade of the catalogue; insulation class (IEC 60085).
    force_scale : float
        Divides the analytical force per ampere-turn (the FEA correction).
    speed : float
        Bound of the mean speed for the iron loss, m/s.
    tol, max_iter
        The thermal fixed point's tolerance (K) and iteration limit (the per-design path's).
    workers : int
        Threads over chunks of designs (NumPy and SciPy's kernels release the GIL); results do not depend on it.

    Returns
    -------
    DesignBatch
        Per design: the armature ``r_3 = √(r_2² + Φ_pole/(2π B_a))`` (``B_a`` = 1.5 T), the coils
        ``⌈(n τ + stroke)/(τ/2)⌉`` rounded up to even, the ampere-turns ``N I = F/(n F'/(N I))``, the copper loss at
        20 °C ``P_20 = (coils/2) ρ_20 2π r_m (N I)²/(k_f A_slot)``, the iron-loss bound
        ``m_arm p_50 (v/(2τ)/50)``, the steady temperatures at the remanence ``B_r(T_magnet)`` (two passes from
        100 °C) and the constraints ``g ≤ 0``.
    """
    choice("topology", topology, TOPOLOGIES)
    cool = _cooling(cooling)
    force = positive("force", force)
    ambient = finite("ambient", ambient)
    if not -40 <= ambient <= 80:
        raise ValueError(f"ambient must be within -40…80 °C, got {ambient!r}")
    limit = mat.INSULATION_CLASSES[choice("insulation", insulation, tuple(mat.INSULATION_CLASSES))]
    m = grade(magnet)
    force_scale = positive("force_scale", force_scale)
    speed = non_negative("speed", speed)
    positive("tol", tol)
    max_iter = int(positive("max_iter", max_iter))
    workers = int(positive("workers", workers))
    X = _design_vectors(topology, X)
    size = min(CHUNK, -(-X.shape[0] // workers))
    chunks = [X[i:i + size] for i in range(0, X.shape[0], size)]

    def run(chunk):
        return _evaluate_chunk(topology, cool, chunk, force, ambient, m, insulation, limit, force_scale, speed, tol,
                               max_iter)

    if workers == 1 or len(chunks) == 1:
        return _concat([run(c) for c in chunks])
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return _concat(list(pool.map(run, chunks)))


def _evaluate_chunk(topology, cool, X, force, ambient, m, insulation, limit, force_scale, speed, tol, max_iter):
    n_designs = X.shape[0]
    geo = _geometry(topology, X)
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
    k_r, k_z = _mover_conduction(topology, geo)
    for _ in range(2):
        i = alive
        g = {k: (v[i] if isinstance(v, np.ndarray) else v) for k, v in geo.items()}
        br = m.remanence * (1.0 + m.alpha_br * (np.minimum(t_mag[i], m.valid_max) - 20.0))
        fpa = unit_fpa[i] * br / force_scale
        pole_flux = unit_pole[i] * br
        r3 = np.sqrt(g["r2"] ** 2 + pole_flux / (2 * math.pi * ARMATURE_FLUX_DENSITY))
        # solid steel is checked with the magnets at the ambient, their coldest and strongest state in the duty
        cold = m.remanence * (1.0 + m.alpha_br * (min(ambient, m.valid_max) - 20.0))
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
        tg = BatchGeometry(mover_radius=g["r1"], winding_inner=g["r1"] + CLEARANCE, winding_outer=g["r2"] - LINER,
                           bore_radius=g["r2"], armature_radius=r3, housing_thickness=housing, active_length=L,
                           mover_length=np.minimum(g["poles"] * g["tau"], L), end_length=END_LENGTH,
                           fill_factor=FILL_FACTOR, rod_radius=g["ri"] if topology != "axial" else np.zeros(i.size),
                           mover_k_radial=k_r[i], mover_k_axial=k_z[i])
        st = steady_state_many(tg, cool, p20, ambient, 20.0, pfe, tol=tol, max_iter=max_iter)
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
        alive = i[~st.runaway]               # a runaway design keeps this pass's sizing, as the per-design path
        if alive.size == 0:
            break
    if cool.kind == "water" and cool.cooler_mass_per_kw > 0:
        # the pump and radiator that reject the loss (a runaway design's loss is infinite: charged nothing, as the
        # per-design path, since its thermal constraints already reject it)
        rejected = np.where(flags["runaway"], 0.0, out["copper_loss"] + out["iron_loss"])
        out["fixed_mass"] = out["fixed_mass"] + cool.cooler_mass_per_kw * rejected / 1000
    r3 = out["armature_radius"]
    od = 2 * (r3 + housing)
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
    return DesignBatch(topology=topology, cooling=cool.kind, x=X, poles=geo["poles"], coils=coils,
                       mover_radius=geo["r1"], rod_radius=ri, winding_inner=geo["rwi"], winding_outer=geo["rwo"],
                       bore_radius=geo["r2"], outer_diameter=od, length=length, pitch=tau, magnet_length=geo["hm"],
                       pole_length=geo["hp"], alpha=geo["alpha"], total_mass=out["fixed_mass"] + out["moving_mass"],
                       force=force, insulation_limit=limit, magnet_limit=m.max_temperature, constraints=G,
                       feasible=np.max(G, axis=1) <= 0, magnet=m.name, force_scale=force_scale, ambient=ambient,
                       insulation=insulation, speed=speed, cooling_model=cool, **out, **flags)


def to_design(batch: DesignBatch, i: int) -> Design:
    """Row ``i`` of a batch as the per-design path reports it: :func:`~suspension.machine.design.evaluate` on its
    vector with the batch's inputs (the batch finds, the per-design path reports)."""
    n = len(batch)
    if not isinstance(i, (int, np.integer)) or not -n <= int(i) < n:
        raise ValueError(f"i must be an integer row index within the batch of {n}, got {i!r}")
    return evaluate(batch.topology, batch.cooling_model, batch.x[int(i)], force=batch.force, ambient=batch.ambient,
                    magnet=batch.magnet, insulation=batch.insulation, force_scale=batch.force_scale,
                    speed=batch.speed)
