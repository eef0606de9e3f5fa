"""A general axisymmetric magnetostatic geometry: rectangles of material in (r, z), solved with no forms written.

A :class:`Geometry` is a list of :class:`Region` rectangles ``r0 < r < r1``, ``z0 < z < z1`` (m), each of a
material — :class:`~.materials.Linear` (``μ_r``), a non-linear :class:`~.materials.SteelCurve`, or a
:class:`~.materials.Magnet` (grade, axial or radial magnetisation of either sign, temperature) — and an
azimuthal current density ``J_φ`` (A/m²); later regions paint over earlier ones, and the rest is air. The
boundary conditions (``A = 0`` on the axis always):

* ``"dirichlet"`` — ``A = 0`` on the outer radius and on both ends of ``z_min … z_max``;
* ``"periodic"`` / ``"antiperiodic"`` — ``A(r, z_max) = ±A(r, z_min)``, ``A = 0`` on the outer radius;
* ``"open"`` — the regions in free space: the grid is extended geometrically to ``far`` times the regions'
  extent, where ``A = 0`` (the truncation error falls as the cube of ``1/far`` for a dipole field).

:func:`solve_geometry` meshes it (P2 triangles on a tensor grid with a line on every region edge) and solves
it with :func:`.core.newton`; :class:`GeometrySolution` gives ``B`` anywhere, the Lorentz force on the
current-carrying regions, the Maxwell-stress force on whatever a surface in air encloses, flux linkages and
the stored energy. A moving-coil or moving-iron tubular actuator is a list of regions and a loop over positions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..._validate import choice, finite, positive
from .core import AxisymmetricField, FieldProblem, MagnetGroup, magnet_group, newton
from .discrete import TensorP2, check_dofs
from .materials import AIR_MATERIAL, NU0, Linear, Magnet, SteelCurve

BOUNDARIES = ("dirichlet", "periodic", "antiperiodic", "open")


@dataclass(frozen=True)
class Region:
    """A rectangle ``r0 < r < r1``, ``z0 < z < z1`` (m) of ``material`` carrying ``current_density`` (A/m², along
    ``e_φ``); ``mesh_size`` (m) caps the element size across it (default: the solve's ``h``)."""

    r0: float
    r1: float
    z0: float
    z1: float
    material: Linear | SteelCurve | Magnet = AIR_MATERIAL
    current_density: float = 0.0
    name: str = ""
    mesh_size: float | None = None

    def __post_init__(self) -> None:
        for n in ("r0", "r1", "z0", "z1", "current_density"):
            finite(n, getattr(self, n))
        if not 0 <= self.r0 < self.r1:
            raise ValueError(f"r0 and r1 must satisfy 0 <= r0 < r1, got r0={self.r0}, r1={self.r1}")
        if not self.z0 < self.z1:
            raise ValueError(f"z0 must be below z1, got z0={self.z0}, z1={self.z1}")
        if not isinstance(self.material, (Linear, SteelCurve, Magnet)):
            raise ValueError(f"material must be a Linear, SteelCurve or Magnet, got {type(self.material).__name__}")
        if self.mesh_size is not None:
            positive("mesh_size", self.mesh_size)


@dataclass(frozen=True)
class Geometry:
    """Regions, boundary condition and domain (m): ``r_max`` outer radius, ``z_min … z_max`` axial extent
    (defaults: the regions' extent; with ``"open"`` the domain reaches ``far`` times it)."""

    regions: tuple[Region, ...]
    boundary: str = "dirichlet"
    r_max: float | None = None
    z_min: float | None = None
    z_max: float | None = None
    far: float = 10.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "regions", tuple(self.regions))
        if not self.regions or not all(isinstance(r, Region) for r in self.regions):
            raise ValueError("regions must be a non-empty sequence of Region")
        choice("boundary", self.boundary, BOUNDARIES)
        if finite("far", self.far) < 2:
            raise ValueError(f"far must be at least 2 (times the regions' extent), got {self.far!r}")
        _, hi_r, lo_z, hi_z = self.extent
        if self.r_max is not None and positive("r_max", self.r_max) < hi_r:
            raise ValueError(f"r_max must reach the outermost region ({hi_r} m), got {self.r_max}")
        if self.z_min is not None and finite("z_min", self.z_min) > lo_z:
            raise ValueError(f"z_min must be at or below the lowest region ({lo_z} m), got {self.z_min}")
        if self.z_max is not None and finite("z_max", self.z_max) < hi_z:
            raise ValueError(f"z_max must be at or above the highest region ({hi_z} m), got {self.z_max}")

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """``(0, r_max, z_min, z_max)`` of the regions, m."""
        return (0.0, max(r.r1 for r in self.regions), min(r.z0 for r in self.regions),
                max(r.z1 for r in self.regions))

    def domain(self) -> tuple[float, float, float]:
        """``(r_max, z_min, z_max)`` of the meshed domain before any open-boundary extension, m."""
        _, r1, z0, z1 = self.extent
        return (r1 if self.r_max is None else self.r_max, z0 if self.z_min is None else self.z_min,
                z1 if self.z_max is None else self.z_max)


def _divide(edges: list[float], sizes: list[float]) -> list[float]:
    pts = [edges[0]]
    for a, b, hk in zip(edges[:-1], edges[1:], sizes):
        n = max(2, int(math.ceil((b - a) / hk - 1e-9)))
        pts.extend(np.linspace(a, b, n + 1)[1:].tolist())
    return pts


def _lines(geometry: Geometry, h: float, axis: int) -> np.ndarray:
    """Grid lines along r (``axis`` 0) or z (1): every region edge, at most ``h`` (or a region's ``mesh_size``) apart."""
    r_max, z_min, z_max = geometry.domain()
    lo, hi = (0.0, r_max) if axis == 0 else (z_min, z_max)
    spans = [((g.r0, g.r1) if axis == 0 else (g.z0, g.z1), g) for g in geometry.regions]
    edges = sorted({lo, hi} | {v for (a, b), _ in spans for v in (a, b)})
    edges = [v for k, v in enumerate(edges) if k == 0 or v - edges[k - 1] > 1e-12 * (hi - lo)]
    sizes = []
    for a, b in zip(edges[:-1], edges[1:]):
        caps = [g.mesh_size for (s0, s1), g in spans if g.mesh_size is not None and s0 <= a and b <= s1]
        sizes.append(min([h] + caps))
    lines = _divide(edges, sizes)
    if geometry.boundary == "open":
        span = max(hi - lo, 1e-12)
        far = geometry.far * span
        out = np.geomspace(h, far, 24)
        lines = ([] if axis == 0 else (lo - out[::-1]).tolist()) + lines + (hi + out).tolist()
    return np.array(lines)


@dataclass
class GeometrySolution(AxisymmetricField):
    """A solved :class:`Geometry`: the field, the region index of every element (-1: background air) and
    ``J_φ`` per element (A/m²)."""

    geometry: Geometry = None
    region_of: np.ndarray = None
    current_density: np.ndarray = None
    newton_iterations: int = 0
    _magnets: list = field(default_factory=list, repr=False)

    def _mask(self, names) -> np.ndarray:
        regions = self.geometry.regions
        if not names:
            return np.ones(self.region_of.size, bool)
        idx = []
        for n in names:
            found = [k for k, g in enumerate(regions) if g.name == n] if isinstance(n, str) else [int(n)]
            if not found or not all(0 <= k < len(regions) for k in found):
                raise ValueError(f"region {n!r} is not in the geometry (names: {[g.name for g in regions]})")
            idx += found
        return np.isin(self.region_of, idx)

    def coil_force(self, *regions) -> float:
        """Axial Lorentz force ``F_z = -∫ J_φ B_r dV`` (N) on the named (or indexed) regions, default all."""
        J = np.where(self._mask(regions), self.current_density, 0.0)
        return -self.lorentz_force(J)

    def force_inside(self, radius: float, z0: float, z1: float) -> float:
        """Axial force (N) on everything inside ``r < radius``, ``z0 < z < z1`` (m) by the Maxwell stress on
        that surface, which must lie in air (:meth:`~.core.AxisymmetricField.maxwell_force_on_box`)."""
        return self.maxwell_force_on_box(positive("radius", radius), finite("z0", z0), finite("z1", z1))

    def flux_linkage_per_turn(self, region) -> float:
        """Mean of ``2π r A_φ`` over a region, Wb: the flux linked by one turn of a coil filling it."""
        d = self.disc
        mask = self._mask((region,)).astype(float)[:, None]
        a = np.einsum("ie,ieq->eq", self.A[d.dofs], d.PHI)
        dx = d.W / (2 * np.pi * np.maximum(d.r_q, 1e-300))
        return float(np.sum(mask * 2 * np.pi * d.r_q * a * dx) / np.sum(mask * dx))

    def energy(self) -> float:
        """``½ ∫ J_φ A_φ dV`` (J): the stored energy, equal to the coenergy, of a linear magnet-free geometry."""
        if self._magnets or any(isinstance(g.material, SteelCurve) for g in self.geometry.regions):
            raise ValueError("energy() needs linear materials and no magnets (½∫J·A is then the coenergy)")
        return self.linear_energy(self.current_density)


def solve_geometry(geometry: Geometry, h: float, tol: float = 1e-8, max_iter: int = 40) -> GeometrySolution:
    """Mesh (element size ``h`` m, finer where a region asks) and solve a :class:`Geometry`.

    Raises ``ValueError`` for a mesh above :data:`~.discrete.MAX_DOFS` (before meshing) and
    :class:`~.core.ConvergenceError` when Newton does not converge.
    """
    if not isinstance(geometry, Geometry):
        raise ValueError(f"geometry must be a Geometry, got {type(geometry).__name__}")
    h = positive("h", h)
    r, z = _lines(geometry, h, 0), _lines(geometry, h, 1)
    check_dofs(r.size, z.size, "h")
    closure = geometry.boundary if geometry.boundary in ("periodic", "antiperiodic") else "dirichlet"
    disc = TensorP2(r, z, dirichlet_r=(True, True), closure=closure)
    cr, cz = disc.centroids
    region_of = np.full(cr.size, -1)
    for k, g in enumerate(geometry.regions):
        region_of[(cr > g.r0) & (cr < g.r1) & (cz > g.z0) & (cz < g.z1)] = k
    nu = np.full(cr.size, NU0)
    J = np.zeros(cr.size)
    steel: dict[SteelCurve, list[np.ndarray]] = {}
    magnets: list[MagnetGroup] = []
    for k, g in enumerate(geometry.regions):
        el = np.flatnonzero(region_of == k)
        J[el] = g.current_density
        m = g.material
        if isinstance(m, Linear):
            nu[el] = m.reluctivity
        elif isinstance(m, SteelCurve):
            steel.setdefault(m, []).append(el)
        else:
            er, ez = m.easy_axis
            group = magnet_group(el, er, ez, m.grade, m.temperature, m.model == "nonlinear")
            nu[el] = group.recoil_reluctivity
            magnets.append(group)
    problem = FieldProblem(disc, nu, J, [(np.concatenate(v), c) for c, v in steel.items()], magnets)
    result = newton(problem, tol, max_iter)
    return GeometrySolution(disc=disc, A=disc.expand(result.a), geometry=geometry, region_of=region_of,
                            current_density=J, newton_iterations=result.iterations,
                            _magnets=[g for g in magnets if g.elements.size])
