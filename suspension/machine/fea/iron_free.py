"""Iron-free checks of the finite elements: a lone magnet cylinder beside its closed-form axial field (SI units)."""

from __future__ import annotations

import numpy as np

from ..._validate import finite, positive
from ..magnets import MU0
from .core import AxisymmetricField, FieldProblem, MagnetGroup, newton
from .discrete import TensorP2, check_dofs, graded_lines
from .materials import NU0


def isolated_magnet(radius: float, length: float, remanence: float, recoil_permeability: float = 1.0,
                    box: float = 10.0, h: float | None = None) -> AxisymmetricField:
    """An axially magnetized cylinder alone in air (iron-free check of units and r-weighting).

    The cylinder (radius, length in m; remanence in T) sits at the origin in a box reaching
    ``box`` times its larger dimension, with ``A = 0`` on the box; the grid is uniform (size ``h``,
    default ``radius/12``) up to three sizes out, then graded, and always has lines on the magnet's
    faces ``r = radius`` and ``z = ±length/2``. Linear, so one solve.
    """
    R, L = positive("radius", radius), positive("length", length)
    br = finite("remanence", remanence)
    mu = positive("recoil_permeability", recoil_permeability)
    box = finite("box", box)
    if box < 4:
        raise ValueError(f"box must be at least 4 (times the magnet size; 20–30 for a far field within 1 %), got {box!r}")
    size = box * max(R, L)
    h = R / 12 if h is None else positive("h", h)
    near = 3 * max(R, L)
    nr, nz = int(np.ceil(near / h)) + 31, int(np.ceil(2 * near / h)) + 61
    check_dofs(nr, nz, "h")
    r = np.unique(np.concatenate([graded_lines([0.0, R, near], h), near * np.geomspace(1, size / near, 30)]))
    zc = graded_lines([-near, -L / 2, L / 2, near], h)
    zo = near * np.geomspace(1, size / near, 30)
    z = np.unique(np.concatenate([-zo[::-1], zc, zo]))
    disc = TensorP2(r, z, dirichlet_r=(True, True), closure="dirichlet")
    c = disc.centroids
    inside = (c[0] < R) & (np.abs(c[1]) < L / 2)
    nu = np.where(inside, 1.0 / (MU0 * mu), NU0)
    group = MagnetGroup(np.flatnonzero(inside), np.zeros(int(inside.sum())), np.ones(int(inside.sum())), br, mu)
    result = newton(FieldProblem(disc, nu, np.zeros(nu.size), magnets=[group]))
    return AxisymmetricField(disc=disc, A=disc.expand(result.a))


def cylinder_axial_field(z: np.ndarray, radius: float, length: float, remanence: float) -> np.ndarray:
    """Closed form on-axis ``B_z`` (T) of a uniformly axially magnetized cylinder in air (lengths in m).

    ``B_z(z) = (B_r/2) [ (z + L/2)/√((z + L/2)² + R²) - (z - L/2)/√((z - L/2)² + R²) ]``.
    """
    z = np.asarray(z, dtype=float)
    R, L = radius, length
    a, b = z + L / 2, z - L / 2
    return remanence / 2 * (a / np.sqrt(a ** 2 + R ** 2) - b / np.sqrt(b ** 2 + R ** 2))
