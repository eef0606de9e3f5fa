"""Finite-length axisymmetric model of the whole mover in its armature: end and detent forces (SI units).

The pole-pitch model of :mod:`.pitch` is infinitely periodic, so it has no ends. Here
the whole stack — ``poles`` steel poles between ``poles + 1`` axially magnetized magnets of alternating
polarity — sits at an axial ``offset`` inside an armature tube of ``coils`` half-pitch coils with its
two ends, in air, with ``A = 0`` on the axis, on a far radius and on two far planes. The same
materials and the same non-linear solver (:func:`.core.newton`) are used.

The axial force on the mover is the Maxwell stress over a closed surface around it: the cylinder in
the middle of the clearance (averaged over three radii of the layer) and two discs in the air beyond
the mover's ends. With no current it is the *detent* force that the ends of the magnet stack and of
the armature produce together; with the coils commutated it gives the whole actuator's force, ends
included. Commutation: the coil at ``z_k`` carries ``N I cos(π (z_k - z_p)/τ)`` with ``z_p`` the centre of
the first pole (the pitch model's convention).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from ..._validate import finite, positive
from ..magnets import MU0, grade
from ..sizing import ActuatorDesign
from .core import FieldProblem, magnet_group, newton
from .discrete import TensorP2, check_dofs, graded_lines, line_count
from .materials import LAMINATION, NU0, SOLID_STEEL, SteelCurve
from .pitch import AIR, ARMATURE, COIL_A, COIL_B, GAP_LAYER, MAGNET, POLE


@dataclass(frozen=True)
class MoverModel:
    """The whole actuator in (r, z) (m, A·turns, °C): mover of ``poles`` poles at ``offset`` in ``coils`` coils."""

    d1: float
    d2: float
    d3: float
    hp: float
    hm: float
    clearance: float
    poles: int
    coils: int
    offset: float = 0.0
    ampere_turns: float = 0.0
    magnet: str = "N35"
    magnet_temperature: float = 20.0
    end_air: float = 0.06
    outer_air: float = 0.015
    armature_steel: SteelCurve = LAMINATION
    pole_steel: SteelCurve = SOLID_STEEL

    def __post_init__(self) -> None:
        for name in ("d1", "d2", "d3", "hp", "hm", "clearance", "end_air", "outer_air"):
            positive(name, getattr(self, name))
        if not self.d1 < self.d2 < self.d3 or self.d1 / 2 + self.clearance >= self.d2 / 2:
            raise ValueError("diameters must satisfy d1 < d2 < d3 with room for the clearance and coils")
        for name, lo in (("poles", 1), ("coils", 2)):
            v = getattr(self, name)
            if isinstance(v, bool) or float(v) != int(v) or not lo <= v <= 200:
                raise ValueError(f"{name} must be a whole number from {lo} to 200, got {v!r}")
        finite("ampere_turns", self.ampere_turns)
        if abs(finite("offset", self.offset)) > self.coils * self.tau:
            raise ValueError(f"offset must be within ±{self.coils * self.tau:.3g} m (the armature's length)")

    @property
    def tau(self) -> float:
        """Pole pitch, m."""
        return self.hm + self.hp

    @property
    def mover_length(self) -> float:
        """``(poles + 1) h_m + poles h_p``, m."""
        return (self.poles + 1) * self.hm + self.poles * self.hp

    @property
    def armature_length(self) -> float:
        """``coils τ/2``, m."""
        return self.coils * self.tau / 2

    @classmethod
    def from_design(cls, design: ActuatorDesign, **kw) -> MoverModel:
        """The whole sized actuator (default clearance from the design)."""
        return cls(d1=design.d1, d2=design.d2, d3=design.d3, hp=design.hp, hm=design.hm,
                   clearance=design.air_gap - design.coil_radial, poles=design.poles, coils=design.coils, **kw)


def _layout(m: MoverModel):
    z0 = m.offset - m.mover_length / 2
    magnets = [(z0 + i * m.tau, z0 + i * m.tau + m.hm, 1.0 if i % 2 == 0 else -1.0) for i in range(m.poles + 1)]
    poles = [(z0 + i * m.tau + m.hm, z0 + (i + 1) * m.tau) for i in range(m.poles)]
    la = m.armature_length
    coils = [(-la / 2 + k * m.tau / 2, -la / 2 + (k + 1) * m.tau / 2) for k in range(m.coils)]
    return magnets, poles, coils


@lru_cache(maxsize=8)
def _mesh(geom: MoverModel, h: float) -> tuple[TensorP2, np.ndarray, np.ndarray]:
    """Discretisation, region code and axial easy-axis sign (0 outside the magnets) per element."""
    m = geom
    magnets, poles, coils = _layout(m)
    r1, rc, r2, r3 = m.d1 / 2, m.d1 / 2 + m.clearance, m.d2 / 2, m.d3 / 2
    r_edges = [0.0, r1, rc, r2, r3, r3 + m.outer_air]
    fine_r = {0, 1, 2, 3}
    lo = min(magnets[0][0], coils[0][0]) - m.end_air
    hi = max(magnets[-1][1], coils[-1][1]) + m.end_air
    zs = {lo, hi}
    for a, b, _ in magnets:
        zs |= {a, b}
    for a, b in coils:
        zs |= {a, b}
    z = sorted(zs)
    z = [v for k, v in enumerate(z) if k == 0 or v - z[k - 1] > 1e-6 * m.tau]
    inner = set(range(1, len(z) - 2))
    nr, nz = line_count(r_edges, h, fine_r, 3.0), line_count(z, h, inner, 2.0)
    check_dofs(nr, nz, "h")
    disc = TensorP2(graded_lines(r_edges, h, fine_r, 3.0), graded_lines(z, h, inner, 2.0), dirichlet_r=(True, True),
                    closure="dirichlet")
    r, zc = disc.centroids
    reg = np.full(r.shape, AIR)
    easy = np.zeros(r.size)
    inside = r < r1
    for a, b, sgn in magnets:
        sel = inside & (zc > a) & (zc < b)
        reg[sel] = MAGNET
        easy[sel] = sgn
    for a, b in poles:
        reg[inside & (zc > a) & (zc < b)] = POLE
    la = m.armature_length
    within = np.abs(zc) < la / 2
    reg[(r > r1) & (r < rc)] = GAP_LAYER
    coil_index = np.floor((zc + la / 2) / (m.tau / 2)).astype(np.int64)
    in_coil = (r > rc) & (r < r2) & within
    reg[in_coil & (coil_index % 2 == 0)] = COIL_A
    reg[in_coil & (coil_index % 2 == 1)] = COIL_B
    reg[(r > r2) & (r < r3) & within] = ARMATURE
    return disc, reg, easy


def mover_force(model: MoverModel, h: float = 0.004, tol: float = 1e-7, max_iter: int = 40) -> dict[str, float]:
    """Axial force on the whole mover (N) by Maxwell stress, and the number of DOFs.

    ``h`` is the element size away from the gap (m); the coils are commutated for ``ampere_turns`` (A·turns
    amplitude per coil) relative to the mover's position.
    """
    h = positive("h", h)
    d, regions, easy = _mesh(replace(model, ampere_turns=0.0), h)
    magnets, poles, coils = _layout(model)
    zp = 0.5 * (poles[0][0] + poles[0][1])
    r, zc = d.centroids
    la = model.armature_length
    coil_area = (model.d2 / 2 - model.d1 / 2 - model.clearance) * model.tau / 2
    k = np.floor((zc + la / 2) / (model.tau / 2)).astype(np.int64)
    centre = -la / 2 + (k + 0.5) * model.tau / 2
    J = np.where(np.isin(regions, (COIL_A, COIL_B)),
                 model.ampere_turns * np.cos(np.pi * (centre - zp) / model.tau) / coil_area, 0.0)
    mag = np.flatnonzero(regions == MAGNET)
    nu = np.full(regions.shape, NU0)
    nu[mag] = 1.0 / (MU0 * grade(model.magnet).recoil_permeability)
    steel = [(np.flatnonzero(regions == ARMATURE), model.armature_steel),
             (np.flatnonzero(regions == POLE), model.pole_steel)]
    group = magnet_group(mag, 0.0, easy[mag], model.magnet, model.magnet_temperature)
    result = newton(FieldProblem(d, nu, J, steel, [group]), tol, max_iter)
    A = d.expand(result.a)
    # Maxwell stress over closed surfaces around the mover: the cylinder term averaged over the clearance
    # layer's volume (quadrature points, as in the pitch model), the two discs in the air beyond the ends
    r1 = model.d1 / 2
    za, zb = magnets[0][0] - 0.4 * model.end_air, magnets[-1][1] + 0.4 * model.end_air
    el = np.flatnonzero((regions == GAP_LAYER) & (zc > za) & (zc < zb))
    br, bz = d.curl(A, el)
    cyl = float(np.sum(br * bz / MU0 * d.W[el]) / model.clearance)
    ends = 0.0
    nr = 400
    for rs in (r1 + 0.25 * model.clearance, r1 + 0.5 * model.clearance, r1 + 0.75 * model.clearance):
        rq = (np.arange(nr) + 0.5) / nr * rs
        for zd, sgn in ((zb, 1.0), (za, -1.0)):
            a_, ar, az = d.evaluate(A, rq, np.full(nr, zd))
            brd, bzd = -az, ar + a_ / rq
            ends += sgn * np.sum((bzd ** 2 - brd ** 2) / (2 * MU0) * 2 * np.pi * rq) * rs / nr / 3
    cyl += ends
    return {"force_N": float(cyl), "dofs": int(d.n), "newton_iterations": int(result.iterations)}


def detent_curve(model: MoverModel, positions, h: float = 0.004) -> np.ndarray:
    """Detent force (N, no current) of the whole mover at axial ``positions`` (m) of its centre.

    The stack and the armature are mirror-symmetric, so the exact detent force is odd in the offset,
    ``F(-x) = -F(x)``. The triangle mesh is not mirror-symmetric, and the Maxwell stress in the thin
    clearance near the magnet corners carries a bias of the same sign at ``x`` and ``-x`` (about 35–45 N
    at 4–6 mm meshes for the prototype, 3–4 % of the rated force). ``(F(x) - F(-x))/2`` cancels it.
    """
    out = []
    for x in np.atleast_1d(np.asarray(positions, dtype=float)):
        f = [mover_force(replace(model, offset=s * float(x), ampere_turns=0.0), h)["force_N"] for s in (1.0, -1.0)]
        out.append(0.5 * (f[0] - f[1]))
    return np.array(out)
