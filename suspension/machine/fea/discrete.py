"""Precomputed quadratic-triangle data on tensor-product meshes in (r, z) (SI units: m, Wb/m, T).

Two jobs, both for the axisymmetric magnetostatics of :mod:`suspension.machine.fea`:

* :class:`TensorP2` — a scikit-fem P2 basis on a tensor mesh with the element data that every Newton
  step needs computed once: the curl ``(-∂A/∂z, ∂A/∂r + A/r)`` of each local basis function at each
  quadrature point, the weights ``2πr dx``, and a fixed compressed-column (CSC) sparsity pattern of
  the condensed matrix with the position of every element entry in it. Assembly is then one
  ``numpy.bincount`` per step (no form evaluation), which is what makes the Newton loop cheap;
* exact point evaluation of ``A_φ`` and its gradient (the P2 shape functions at the point's
  barycentric coordinates, the element found from the tensor grid lines) instead of
  ``basis.probes``, which searches the mesh.

A degree-of-freedom limit (:data:`MAX_DOFS`) is checked from the grid-line counts *before* any mesh
is built, so a too-fine mesh is refused in microseconds rather than running out of memory.
"""

from __future__ import annotations

import math

import numpy as np
from skfem import Basis, ElementTriP2, MeshTri

MAX_DOFS = 250_000
"""Largest P2 problem accepted (about 0.5 GB for the sparse LU on these machines)."""


def p2_dofs(nr: int, nz: int) -> int:
    """Number of P2 degrees of freedom of a tensor triangle mesh with ``nr × nz`` grid lines."""
    vertices = nr * nz
    edges = (nr - 1) * nz + nr * (nz - 1) + (nr - 1) * (nz - 1)
    return vertices + edges


def check_dofs(nr: int, nz: int, what: str = "h") -> int:
    """Raise ``ValueError`` naming ``what`` when the mesh would exceed :data:`MAX_DOFS`."""
    n = p2_dofs(nr, nz)
    if n > MAX_DOFS:
        raise ValueError(f"{what} gives a mesh of {nr} x {nz} grid lines = {n} degrees of freedom, above the "
                         f"limit of {MAX_DOFS}; use a larger {what} (the DOFs scale as 1/{what}^2)")
    return n


class TensorP2:
    """P2 basis and precomputed element data on the tensor mesh ``r_lines × z_lines`` (m).

    Parameters
    ----------
    r_lines, z_lines : ndarray
        Strictly increasing grid lines, m (``r_lines[0] >= 0``).
    dirichlet_r : tuple of bool
        Whether ``A = 0`` on the first and on the last r line.
    closure : str
        ``"antiperiodic"``: ``A(r, z_max) = -A(r, z_min)``; ``"periodic"``: ``A(r, z_max) = A(r, z_min)``;
        ``"dirichlet"``: ``A = 0`` on both z ends.
    """

    def __init__(self, r_lines: np.ndarray, z_lines: np.ndarray, dirichlet_r=(True, True),
                 closure: str = "antiperiodic") -> None:
        if closure not in ("antiperiodic", "periodic", "dirichlet"):
            raise ValueError(f"closure must be 'antiperiodic', 'periodic' or 'dirichlet', got {closure!r}")
        r_lines, z_lines = np.asarray(r_lines, float), np.asarray(z_lines, float)
        check_dofs(r_lines.size, z_lines.size)
        self.r_lines, self.z_lines = r_lines, z_lines
        self.mesh = MeshTri.init_tensor(r_lines, z_lines)
        self.basis = Basis(self.mesh, ElementTriP2())
        b = self.basis
        self.N = b.N
        self.dofs = np.asarray(b.element_dofs)                       # (6, E)
        x = np.asarray(b.global_coordinates())                      # (2, E, Q)
        self.r_q = x[0]
        r = np.maximum(self.r_q, 1e-300)
        phi = np.array([np.asarray(f[0]) for f in b.basis])   # (6, E, Q)
        grad = np.array([np.asarray(f[0].grad) for f in b.basis])   # (6, 2, E, Q)
        self.PHI = phi
        self.CR = -grad[:, 1]
        self.CZ = grad[:, 0] + phi / r
        self.W = 2 * np.pi * self.r_q * np.asarray(b.dx)            # (E, Q)
        self.centroids = self.mesh.p[:, self.mesh.t].mean(axis=1)    # (2, E)
        self._condense(dirichlet_r, closure)
        self._pattern()
        self._locator()
        self._unit = None

    # -- boundary conditions: A = T a, with each A_k = sign_k a_{col_k} or 0
    def _condense(self, dirichlet_r, closure) -> None:
        x = self.basis.doflocs
        r0, r1 = self.r_lines[0], self.r_lines[-1]
        z0, z1 = self.z_lines[0], self.z_lines[-1]
        tol = 1e-9 * max(r1 - r0, z1 - z0)
        fixed = np.zeros(self.N, bool)
        if dirichlet_r[0]:
            fixed |= np.abs(x[0] - r0) < tol
        if dirichlet_r[1]:
            fixed |= np.abs(x[0] - r1) < tol
        top = (np.abs(x[1] - z1) < tol) & ~fixed
        bot = (np.abs(x[1] - z0) < tol) & ~fixed
        if closure == "dirichlet":
            fixed |= top | bot
            top = np.zeros(self.N, bool)
        col = -np.ones(self.N, dtype=np.int64)
        sign = np.ones(self.N)
        free = np.flatnonzero(~fixed & ~top)
        col[free] = np.arange(free.size)
        if closure in ("antiperiodic", "periodic"):
            ti, bi = np.flatnonzero(top), np.flatnonzero(bot)
            ti, bi = ti[np.argsort(x[0, ti])], bi[np.argsort(x[0, bi])]
            if ti.size != bi.size or not np.allclose(x[0, ti], x[0, bi], atol=tol):
                raise RuntimeError("internal error: the periodic boundaries of the mesh do not match")
            col[ti] = col[bi]
            sign[ti] = -1.0 if closure == "antiperiodic" else 1.0
        sign[col < 0] = 0.0
        self.col, self.sign, self.n = col, sign, int(free.size)

    def _pattern(self) -> None:
        """CSC pattern of the condensed matrix and the slot of every local entry (dropped ones → ``nnz``)."""
        c = self.col[self.dofs]                                     # (6, E)
        s = self.sign[self.dofs]
        ci = np.broadcast_to(c[:, None, :], (6, 6, c.shape[1]))
        cj = np.broadcast_to(c[None, :, :], (6, 6, c.shape[1]))
        valid = (ci >= 0) & (cj >= 0)
        key = np.where(valid, cj.astype(np.int64) * self.n + ci, -1)
        uniq, inv = np.unique(key[valid], return_inverse=True)
        slot = np.full(key.shape, uniq.size, dtype=np.int64)
        slot[valid] = inv
        self.nnz = int(uniq.size)
        self.slot = slot.reshape(36, -1)
        self.local_sign = (s[:, None, :] * s[None, :, :]).reshape(36, -1)
        self.indices = (uniq % self.n).astype(np.int32)
        self.indptr = np.concatenate([[0], np.cumsum(np.bincount(uniq // self.n, minlength=self.n))]).astype(np.int32)
        self.vec_slot = np.where(c >= 0, c, self.n)                  # (6, E)
        self.vec_sign = s

    def matrix_data(self, local: np.ndarray, elements: np.ndarray | None = None) -> np.ndarray:
        """CSC data of the condensed matrix from local matrices ``local[i, j, e]`` (6×6×E; summed over the elements,
        optionally only over ``elements``): with ``indices`` and ``indptr`` it is the sparse matrix."""
        slot, sgn = (self.slot, self.local_sign) if elements is None else (self.slot[:, elements], self.local_sign[:, elements])
        return np.bincount(slot.ravel(), weights=(sgn * local.reshape(36, -1)).ravel(), minlength=self.nnz + 1)[:self.nnz]

    def vector(self, local: np.ndarray, elements: np.ndarray | None = None) -> np.ndarray:
        """Condensed vector from local vectors ``local[i, e]`` (6×E)."""
        slot, sgn = ((self.vec_slot, self.vec_sign) if elements is None
                     else (self.vec_slot[:, elements], self.vec_sign[:, elements]))
        return np.bincount(slot.ravel(), weights=(sgn * local).ravel(), minlength=self.n + 1)[:self.n]

    def expand(self, a: np.ndarray) -> np.ndarray:
        """Full nodal vector ``A = T a`` from the condensed unknowns."""
        return self.sign * np.append(a, 0.0)[np.where(self.col >= 0, self.col, self.n)]

    def unit_stiffness(self) -> np.ndarray:
        """Local ``∫ curl φ_i · curl φ_j 2πr dr dz`` (6×6×E), computed once."""
        if self._unit is None:
            self._unit = (np.einsum("ieq,jeq,eq->ije", self.CR, self.CR, self.W, optimize=True)
                          + np.einsum("ieq,jeq,eq->ije", self.CZ, self.CZ, self.W, optimize=True))
        return self._unit

    def curl(self, A: np.ndarray, elements: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(B_r, B_z)`` at the quadrature points (E×Q) of a full nodal vector ``A``, T."""
        if elements is None:
            loc = A[self.dofs]
            return np.einsum("ie,ieq->eq", loc, self.CR), np.einsum("ie,ieq->eq", loc, self.CZ)
        loc = A[self.dofs[:, elements]]
        return (np.einsum("ie,ieq->eq", loc, self.CR[:, elements]),
                np.einsum("ie,ieq->eq", loc, self.CZ[:, elements]))

    # -- point evaluation
    def _locator(self) -> None:
        m = self.mesh
        ir = np.clip(np.searchsorted(self.r_lines, self.centroids[0]) - 1, 0, self.r_lines.size - 2)
        iz = np.clip(np.searchsorted(self.z_lines, self.centroids[1]) - 1, 0, self.z_lines.size - 2)
        cell = ir * (self.z_lines.size - 1) + iz
        order = np.argsort(cell, kind="stable")
        counts = np.bincount(cell, minlength=(self.r_lines.size - 1) * (self.z_lines.size - 1))
        if not np.all(counts == 2):
            raise RuntimeError("internal error: expected two triangles per tensor cell")
        self._cell_tris = order.reshape(-1, 2)
        p = m.p[:, m.t]                                             # (2, 3, E)
        # barycentric map: λ1, λ2 = Minv (x - p0)
        d1, d2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
        det = d1[0] * d2[1] - d1[1] * d2[0]
        self._p0 = p[:, 0]
        self._minv = np.array([[d2[1], -d2[0]], [-d1[1], d1[0]]]) / det   # (2, 2, E)

    def evaluate(self, A: np.ndarray, r: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``A``, ``∂A/∂r`` and ``∂A/∂z`` of the P2 field with nodal vector ``A`` at points ``(r, z)`` (m).

        Points outside the mesh are moved onto its boundary.
        """
        r = np.clip(np.asarray(r, float).ravel(), self.r_lines[0], self.r_lines[-1])
        z = np.clip(np.asarray(z, float).ravel(), self.z_lines[0], self.z_lines[-1])
        ir = np.clip(np.searchsorted(self.r_lines, r, side="right") - 1, 0, self.r_lines.size - 2)
        iz = np.clip(np.searchsorted(self.z_lines, z, side="right") - 1, 0, self.z_lines.size - 2)
        cand = self._cell_tris[ir * (self.z_lines.size - 1) + iz]    # (n, 2)
        lam = []
        for k in range(2):
            e = cand[:, k]
            dx = np.vstack([r - self._p0[0, e], z - self._p0[1, e]])
            l1 = self._minv[0, 0, e] * dx[0] + self._minv[0, 1, e] * dx[1]
            l2 = self._minv[1, 0, e] * dx[0] + self._minv[1, 1, e] * dx[1]
            lam.append((l1, l2))
        inside0 = np.minimum(np.minimum(lam[0][0], lam[0][1]), 1 - lam[0][0] - lam[0][1])
        inside1 = np.minimum(np.minimum(lam[1][0], lam[1][1]), 1 - lam[1][0] - lam[1][1])
        use1 = inside1 > inside0
        e = np.where(use1, cand[:, 1], cand[:, 0])
        l1 = np.where(use1, lam[1][0], lam[0][0])
        l2 = np.where(use1, lam[1][1], lam[0][1])
        l0 = 1 - l1 - l2
        # gradients of the barycentric coordinates
        g1 = self._minv[0, :, e].T                                  # (2, n): ∇λ1
        g2 = self._minv[1, :, e].T
        g0 = -g1 - g2
        val = np.array([l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), 4 * l0 * l1, 4 * l1 * l2, 4 * l0 * l2])
        grd = np.array([(4 * l0 - 1) * g0, (4 * l1 - 1) * g1, (4 * l2 - 1) * g2, 4 * (l1 * g0 + l0 * g1),
                        4 * (l2 * g1 + l1 * g2), 4 * (l2 * g0 + l0 * g2)])  # (6, 2, n)
        loc = A[self.dofs[:, e]]                                   # (6, n)
        return (np.sum(loc * val, axis=0), np.sum(loc * grd[:, 0], axis=0), np.sum(loc * grd[:, 1], axis=0))


def graded_lines(edges: list[float], h: float, fine: set[int] = frozenset(), fine_factor: float = 1.0) -> np.ndarray:
    """Grid lines through every value of ``edges`` (m), at most ``h`` apart (``h/fine_factor`` in segments ``fine``).

    Every edge is a grid line, so element boundaries conform to every material interface.
    """
    pts = [edges[0]]
    for k in range(len(edges) - 1):
        length = edges[k + 1] - edges[k]
        hk = h / fine_factor if k in fine else h
        n = max(2, int(math.ceil(length / hk - 1e-9)))
        pts.extend(np.linspace(edges[k], edges[k + 1], n + 1)[1:])
    return np.array(pts)


def line_count(edges: list[float], h: float, fine: set[int] = frozenset(), fine_factor: float = 1.0) -> int:
    """Number of lines :func:`graded_lines` would make, without making them."""
    n = 1
    for k in range(len(edges) - 1):
        hk = h / fine_factor if k in fine else h
        n += max(2, int(math.ceil((edges[k + 1] - edges[k]) / hk - 1e-9)))
    return n
