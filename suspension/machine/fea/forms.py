"""The weak forms of axisymmetric magnetostatics written with scikit-fem's forms (SI units).

``A_φ`` (Wb/m) with ``B = curl A = (-∂A/∂z, ∂A/∂r + A/r)`` (T) and the volume element ``2πr dr dz``:

* :func:`tangent_form` — ``∫ [ν curl u·curl v + 2 (dν/d|B|²)(B·curl u)(B·curl v)] 2πr dr dz``, Newton's matrix at the
  previous iterate ``w.prev`` (the last term vanishes in linear materials);
* :func:`residual_form` — ``∫ [(ν B - ν_m B_r)·curl v - J_φ v] 2πr dr dz``.

The material values come in as fields at the quadrature points: ``nu``, ``dnu`` (:func:`reluctivity_fields`
evaluates them from the previous iterate), ``nu_m`` with the remanence ``brr``, ``brz`` (magnets), ``J``.
:class:`FormProblem` assembles them with ``skfem.asm`` and condenses with ``Tᵀ K T``, so that
:func:`.core.newton` can solve it: the reference against which the precomputed element data of
:class:`.core.FieldProblem` is checked and timed (``tests/``, ``bench/fem_bench.py``).
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from skfem import BilinearForm, ElementTriP0, LinearForm, asm

from .discrete import TensorP2
from .materials import SteelCurve


def curl(u, r):
    """``(B_r, B_z) = (-∂u/∂z, ∂u/∂r + u/r)`` of a scikit-fem field ``u`` at radii ``r`` (m)."""
    return -u.grad[1], u.grad[0] + u / r


@BilinearForm
def tangent_form(u, v, w):
    """Newton's tangent ``ν curl u·curl v + 2 dν (B·curl u)(B·curl v)``, weight ``2πr``."""
    r = w.x[0]
    br, bz = curl(w.prev, r)
    ur, uz = curl(u, r)
    vr, vz = curl(v, r)
    return (w.nu * (ur * vr + uz * vz) + 2 * w.dnu * (br * ur + bz * uz) * (br * vr + bz * vz)) * 2 * np.pi * r


@LinearForm
def residual_form(v, w):
    """The residual ``(ν B - ν_m B_r)·curl v - J v``, weight ``2πr``."""
    r = w.x[0]
    br, bz = curl(w.prev, r)
    vr, vz = curl(v, r)
    return ((w.nu * br - w.nu_m * w.brr) * vr + (w.nu * bz - w.nu_m * w.brz) * vz - w.J * v) * 2 * np.pi * r


def reluctivity_fields(basis, A: np.ndarray, nu_linear: np.ndarray, steel) -> tuple[np.ndarray, np.ndarray]:
    """``ν`` (m/H) and ``dν/d|B|²`` at the quadrature points (E×Q) for the potential ``A``: ``nu_linear`` per
    element, replaced in each ``(element mask, SteelCurve)`` of ``steel`` by the curve at the local ``|B|²``."""
    u = basis.interpolate(A)
    br, bz = curl(u, basis.global_coordinates()[0])
    b2 = np.asarray(br) ** 2 + np.asarray(bz) ** 2
    nu = np.repeat(np.asarray(nu_linear, float)[:, None], b2.shape[1], axis=1)
    dnu = np.zeros_like(nu)
    for mask, curve in steel:
        nu_s, dnu_s = curve.reluctivity_table()
        nu[mask] = nu_s(b2[mask])
        dnu[mask] = dnu_s(b2[mask])
    return nu, dnu


def condensation(disc: TensorP2):
    """The sparse map ``A = T a`` of a :class:`~.discrete.TensorP2`'s boundary conditions (N × n)."""
    keep = disc.col >= 0
    return coo_matrix((disc.sign[keep], (np.flatnonzero(keep), disc.col[keep])), shape=(disc.N, disc.n)).tocsr()


class FormProblem:
    """A magnetostatic problem assembled with :func:`tangent_form` and :func:`residual_form` (per-element coefficients).

    Parameters
    ----------
    basis : skfem.Basis
        P2 basis of the mesh.
    T : scipy.sparse.spmatrix
        Condensation ``A = T a`` (boundary conditions).
    nu_linear, J : ndarray
        Per element: reluctivity (m/H) where linear, current density (A/m²).
    steel : sequence of tuple of ndarray and SteelCurve
    nu_magnet, brr, brz : ndarray
        Per element: recoil reluctivity (m/H) and remanence components (T) of the linear magnets (0 elsewhere).
    """

    def __init__(self, basis, T, nu_linear: np.ndarray, J: np.ndarray, steel=(), nu_magnet=None, brr=None,
                 brz=None) -> None:
        self.basis, self.T = basis, T
        self.nu_linear = np.asarray(nu_linear, float)
        self.steel = [(np.asarray(mask, bool), curve) for mask, curve in steel if isinstance(curve, SteelCurve)]
        zero = np.zeros(self.nu_linear.size)
        b0 = basis.with_element(ElementTriP0())
        self.fields = {k: b0.interpolate(zero if v is None else np.asarray(v, float))
                       for k, v in dict(nu_m=nu_magnet, brr=brr, brz=brz, J=J).items()}
        self.size = T.shape[1]
        self.linear = not self.steel

    def residual(self, a: np.ndarray, tangent: bool):
        """Condensed residual and, if asked, the condensed tangent matrix (CSC)."""
        A = self.T @ a
        nu, dnu = reluctivity_fields(self.basis, A, self.nu_linear, self.steel)
        w = dict(self.fields, prev=self.basis.interpolate(A), nu=nu, dnu=dnu)
        res = self.T.T @ asm(residual_form, self.basis, **w)
        if not tangent:
            return res, None
        return res, (self.T.T @ asm(tangent_form, self.basis, **w) @ self.T).tocsc()
