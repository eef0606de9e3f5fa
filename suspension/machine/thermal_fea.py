"""Axisymmetric steady heat conduction in the actuator by finite elements (scikit-fem), the check of the network.

Half the actuator, ``(r, z) ∈ [0, r_o] × [0, L/2 + e]``, with the regions of
:class:`~suspension.machine.thermal.ThermalGeometry`: mover (anisotropic ``k_r``, ``k_z``), still air in the
clearance and in the bore beyond the mover, winding (transverse conductivity from the fill factor and
resin, copper loss ``q(T) = q_ref ρ_Cu(T)/ρ_Cu(T_ref)``), liner, armature (with its iron loss), housing and
a full aluminium end-cap disc. Weak form, with the ``2πr`` of the volume element kept::

    ∫ (k_r ∂_r T ∂_r v + k_z ∂_z T ∂_z v) 2πr dA + ∮_Robin h T v 2πr ds - ∫ q'(T) T v 2πr dA
        = ∫ q_0 v 2πr dA + ∮_Robin h T_sink v 2πr ds .

The mid-plane ``z = 0`` and the axis are adiabatic (natural condition); the outer side of the active part
exchanges with the side sink, the caps' cylinder and end face with ambient, with the coefficients of a
network solution (so the comparison isolates conduction). P2 triangles on a tensor mesh whose lines
follow every material boundary.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse.linalg import spsolve
from skfem import Basis, BilinearForm, ElementTriP0, ElementTriP2, FacetBasis, Functional, LinearForm, MeshTri, asm

from .._validate import positive
from . import thermal_materials as mat
from .sizing import COPPER_TEMPERATURE_COEFFICIENT
from .thermal import COOLING_PRESETS, ThermalGeometry, ThermalState, with_cooling

MAX_DOFS = 400_000
"""Largest system the FEA accepts (memory and time stay within a few seconds); coarsen ``h`` to get under it."""

AIR_K = mat.air(40.0).k


@dataclass
class ThermalField:
    """A solved temperature field (°C) with its mesh, basis and per-region mean temperatures."""

    mesh: MeshTri
    basis: Basis
    T: np.ndarray
    regions: np.ndarray
    names: tuple
    means: dict
    maxima: dict
    dofs: int

    @property
    def winding(self) -> float:
        return self.means["winding"]

    @property
    def hot_spot(self) -> float:
        return self.maxima["winding"]


def _divide(edges, h, min_div=2):
    pts = [edges[0]]
    for a, b in zip(edges[:-1], edges[1:]):
        n = max(min_div, int(math.ceil((b - a) / h)))
        pts.extend(np.linspace(a, b, n + 1)[1:])
    return np.array(pts)


def solve_conduction(geometry: ThermalGeometry, state: ThermalState, cooling="natural", loss_temperature: float = 20.0,
                     copper_loss: float | None = None, h: float = 0.004) -> ThermalField:
    """Steady temperature field of ``geometry`` with the losses and surface coefficients of a network ``state``.

    ``copper_loss`` (W at ``loss_temperature``) defaults to the state's loss referred back to that
    temperature; ``h`` is the element size away from thin layers, m.
    """
    if not isinstance(geometry, ThermalGeometry):
        raise ValueError("geometry must be a ThermalGeometry")
    if not isinstance(state, ThermalState):
        raise ValueError("state must be a ThermalState (from thermal.steady_state)")
    cooling = COOLING_PRESETS[cooling] if isinstance(cooling, str) else cooling
    g = with_cooling(geometry, cooling)
    h = positive("h", h)
    a = COPPER_TEMPERATURE_COEFFICIENT
    if copper_loss is None:
        copper_loss = state.copper_loss * (1 + a * (loss_temperature - 20)) / (1 + a * (state.winding - 20))
    radii = [0.0] + ([g.rod_radius] if g.rod_radius > 0 else []) + [g.mover_radius, g.winding_inner, g.winding_outer,
                                                                    g.bore_radius, g.armature_radius]
    if g.housing_thickness > 0:
        radii.append(g.outer_radius)
    hl, hm, e = g.active_length / 2, g.mover_length / 2, g.end_length
    zs = sorted({0.0, hm, hl, hl + e}) if e > 0 else sorted({0.0, hm, hl})
    r = _divide(radii, h)
    z = _divide(zs, h)
    if r.size * z.size * 4 > MAX_DOFS:
        raise ValueError(f"h = {h} m gives about {r.size * z.size * 4} unknowns; the limit is {MAX_DOFS}: use a larger h")
    mesh = MeshTri.init_tensor(r, z)
    c = mesh.p[:, mesh.t].mean(axis=1)
    rc, zc = c
    names = ("air", "mover", "winding", "liner", "armature", "housing", "end cap")
    reg = np.zeros(rc.size, dtype=int)
    active = zc < hl
    reg[active & (rc > g.rod_radius) & (rc < g.mover_radius) & (zc < hm)] = 1
    reg[active & (rc > g.winding_inner) & (rc < g.winding_outer)] = 2
    reg[active & (rc > g.winding_outer) & (rc < g.bore_radius)] = 3
    reg[active & (rc > g.bore_radius) & (rc < g.armature_radius)] = 4
    reg[active & (rc > g.armature_radius)] = 5
    reg[~active] = 6
    kw = g.winding_conductivity
    kr_tab = np.array([AIR_K, g.mover_k_radial, kw, g.liner_material.k, g.lamination.k, g.housing.k, g.cap.k])
    kz_tab = np.array([AIR_K, g.mover_k_axial, kw, g.liner_material.k, g.lamination.k, g.housing.k, g.cap.k])
    v_w = math.pi * (g.winding_outer ** 2 - g.winding_inner ** 2) * g.active_length
    v_a = math.pi * (g.armature_radius ** 2 - g.bore_radius ** 2) * g.active_length
    q_ref = copper_loss / v_w / (1 + a * (loss_temperature - 20))   # q = q_ref (1 + a (T - 20))
    q0 = np.where(reg == 2, q_ref * (1 - 20 * a), 0.0) + np.where(reg == 4, state.iron_loss / v_a, 0.0)
    q1 = np.where(reg == 2, q_ref * a, 0.0)

    basis = Basis(mesh, ElementTriP2())
    b0 = basis.with_element(ElementTriP0())
    fields = {"kr": b0.interpolate(kr_tab[reg]), "kz": b0.interpolate(kz_tab[reg]),
              "q0": b0.interpolate(q0), "q1": b0.interpolate(q1)}

    @BilinearForm
    def stiffness(u, v, w):
        rr = w.x[0]
        return (w.kr * u.grad[0] * v.grad[0] + w.kz * u.grad[1] * v.grad[1] - w.q1 * u * v) * 2 * np.pi * rr

    @LinearForm
    def source(v, w):
        return w.q0 * v * 2 * np.pi * w.x[0]

    K = asm(stiffness, basis, **fields)
    F = asm(source, basis, **fields)
    co = state.coefficients
    ro, tol = g.outer_radius, 1e-9 * g.outer_radius
    h_side = co["side"] + co["side_radiation"]
    h_cap = co["cap"] + co["cap_radiation"]
    side = mesh.facets_satisfying(lambda x: (np.abs(x[0] - ro) < tol) & (x[1] < hl + tol))
    sides = [(side, h_side, co["sink"])]
    if e > 0:
        cap_side = mesh.facets_satisfying(lambda x: (np.abs(x[0] - ro) < tol) & (x[1] > hl - tol))
        cap_end = mesh.facets_satisfying(lambda x: np.abs(x[1] - (hl + e)) < tol)
        sides += [(cap_side, h_cap, state.ambient), (cap_end, h_cap, state.ambient)]
    else:
        end = mesh.facets_satisfying(lambda x: np.abs(x[1] - hl) < tol)
        sides += [(end, h_cap, state.ambient)]

    @BilinearForm
    def robin(u, v, w):
        return w.hh * u * v * 2 * np.pi * w.x[0]

    @LinearForm
    def robin_rhs(v, w):
        return w.hh * w.ts * v * 2 * np.pi * w.x[0]

    for facets, hh, ts in sides:
        fb = FacetBasis(mesh, ElementTriP2(), facets=facets)
        K = K + asm(robin, fb, hh=hh)
        F = F + asm(robin_rhs, fb, hh=hh, ts=ts)
    T = spsolve(K.tocsc(), F)

    @Functional
    def weighted(w):
        return w.mask * w.u * 2 * np.pi * w.x[0]

    @Functional
    def volume(w):
        return w.mask * 2 * np.pi * w.x[0]

    u = basis.interpolate(T)
    means, maxima = {}, {}
    for k, name in enumerate(names):
        mask = b0.interpolate((reg == k).astype(float))
        vol = volume.assemble(basis, mask=mask)
        if vol > 0:
            means[name] = float(weighted.assemble(basis, mask=mask, u=u) / vol)
            nodes = np.unique(basis.element_dofs[:, reg == k])
            maxima[name] = float(T[nodes].max())
    return ThermalField(mesh=mesh, basis=basis, T=T, regions=reg, names=names, means=means, maxima=maxima,
                        dofs=int(basis.N))


def compare(geometry: ThermalGeometry, state: ThermalState, cooling="natural", loss_temperature: float = 20.0,
            h: float = 0.004) -> dict[str, float]:
    """Network against FEA: mean temperatures of each part (°C) and the relative error of each rise over ambient."""
    fea = solve_conduction(geometry, state, cooling, loss_temperature, h=h)
    out = {"fea_dofs": fea.dofs, "fea_hot_spot": fea.hot_spot}
    for part in ("mover", "winding", "armature", "housing", "end cap"):
        if part in fea.means and part in state.temperatures:
            net, ref = state.temperatures[part], fea.means[part]
            out[f"{part}_network"] = net
            out[f"{part}_fea"] = ref
            sink = state.coefficients["sink"]
            out[f"{part}_rise_error"] = (net - sink) / (ref - sink) - 1
    return out
