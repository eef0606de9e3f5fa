"""Analytical magnetic models of three tubular moving-magnet topologies, for sizing in an optimisation loop (SI).

* ``"axial"`` — the paper's Fig. 8(b)/9: axially magnetised NdFeB discs of length ``h_m`` with opposing
  polarity between steel poles of length ``h_p`` (pitch ``τ = h_m + h_p``). Magnetic circuit: each magnet
  drives its flux through the pole walls, twice across the magnetic gap ``g = r_2 - r_1`` and back,
  ``Φ_m = B_r A_m / (1 + 4 μ_r μ0 R_g A_m / h_m)`` with the cylindrical gap reluctance
  ``R_g = ln(r_2/r_1) / (2π μ0 ℓ_e)`` over the pole footprint ``ℓ_e = h_p + g``; the pole's flux ``2Φ_m``
  crosses the gap as a square wave of width ``ℓ_e`` whose fundamental drives the force. Leakage between
  the magnet faces is neglected (the FEA verification corrects the design).
* ``"radial"`` — Fig. 8(a): radially magnetised rings (thickness ``t_m``, a fraction ``α`` of the pitch,
  the rest non-magnetic spacer) on a steel rod that returns the flux;
* ``"halbach"`` — quasi-Halbach (Wang, Jewell and Howe 1999; Gysen et al. 2010): radial rings of a fraction
  ``α`` of the pitch alternating with axially magnetised rings, on a non-magnetic (aluminium) tube: the
  array is self-shielding and needs no back iron.

For the two ring topologies the field is the exact solution of the slotless tubular machine with
infinitely permeable armature (and rod): the magnetisation is expanded in the odd harmonics
``k_n = (2n - 1) π/τ`` of the anti-periodic pitch, its equivalent currents are ``J_φ = ∂M_r/∂z`` in the ring
and ``±M_z`` on its faces, and each harmonic of ``A_φ`` solves the modified Bessel equation of order one
with the Green's function built from ``I_1``/``K_1`` that meets ``∂(rA)/∂r = 0`` on the iron (magnets at
``μ_r = 1``). With the two-phase winding of two coils per pitch commutated in quadrature (coil span
``τ/2``), the force per pitch is ``F = N I · 2π ⟨r B̂_1⟩ · (4/π) sin(π/4)`` with ``⟨r B̂_1⟩`` the mean over the
winding's radial build of ``r`` times the fundamental's peak radial field.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import ive, kve

from .._validate import choice, positive
from .magnets import MU0

TOPOLOGIES = ("axial", "radial", "halbach")
_GAUSS_RING = np.polynomial.legendre.leggauss(24)
_GAUSS_WINDING = np.polynomial.legendre.leggauss(12)
HARMONICS = 11
"""Odd harmonics kept in the ring-topology field (the force uses the first; fluxes use all)."""
COIL_FACTOR = (4 / math.pi) * math.sin(math.pi / 4)
"""Mean of ``cos(πz/τ)`` over a coil of span ``τ/2`` centred on a pole, times ``2`` — ``0.9003 × 2/2``."""


@dataclass(frozen=True)
class Magnetics:
    """What the sizing needs from a topology's field model (SI units).

    ``force_per_ampere_turn``: force of one pitch per ampere-turn of coil amplitude, N/A;
    ``pole_flux``: flux per pole into the armature, Wb; ``rod_flux``: largest axial flux in the rod (0 without
    one), Wb; ``gap_field``: peak of the fundamental radial field at the mean winding radius, T.
    """

    force_per_ampere_turn: float
    pole_flux: float
    rod_flux: float
    gap_field: float


def _green(k: float, r_inner: float, r_s: float):
    """Green's function ``G(r, s)`` of ``(r u')' - (1/r + k² r) u = f`` on ``[r_inner, r_s]`` with iron on both sides.

    ``∂(r u)/∂r = 0`` on iron (no tangential ``H``); ``r_inner = 0`` is the axis (``u`` finite). Homogeneous solutions
    ``u_in = K0(k r_i) I1(k r) + I0(k r_i) K1(k r)`` (or ``I1(k r)``) and ``u_out = K0(k r_s) I1(k r) + I0(k r_s) K1(k r)``,
    ``G = u_in(r<) u_out(r>) / (p W)`` with ``p W = -(α_in β_out - β_in α_out)`` from ``W[I1, K1] = -1/x``. Every
    Bessel function is evaluated exponentially scaled (``ive``, ``kve``) so that large ``k r`` cannot overflow.
    """
    k = np.asarray(k, dtype=float)
    xs = k * r_s

    def u_in(r):
        x = k * r
        if r_inner <= 0:
            return ive(1, x), x
        xi = k * r_inner
        return kve(0, xi) * ive(1, x) + ive(0, xi) * kve(1, x) * np.exp(2 * (xi - x)), x - xi

    def u_out(r):
        x = k * r
        return kve(0, xs) * ive(1, x) * np.exp(2 * (x - xs)) + ive(0, xs) * kve(1, x), xs - x

    if r_inner <= 0:
        pw, pw_e = -ive(0, xs), xs
    else:
        xi = k * r_inner
        pw, pw_e = -(kve(0, xi) * ive(0, xs) - ive(0, xi) * kve(0, xs) * np.exp(2 * (xi - xs))), xs - xi

    def green(r, s):
        lo, hi = np.minimum(r, s), np.maximum(r, s)
        a, ea = u_in(lo)
        b, eb = u_out(hi)
        return a * b / pw * np.exp(ea + eb - pw_e)
    return green


def _harmonic_potential(k: float, r: np.ndarray, r_inner: float, r_s: float, ring: tuple[float, float],
                        volume: float, surface: float) -> np.ndarray:
    """Amplitude ``A_n(r)`` (of ``sin k z``) for a volume current ``volume`` in the ring and surface currents
    ``+surface`` at its outer and ``-surface`` at its inner radius (A/m², A/m): ``A = ∫ G(r, s) (-μ0 s j(s)) ds``
    (24-point Gauss–Legendre over the ring).
    """
    k = np.atleast_1d(np.asarray(k, dtype=float))[:, None, None]
    volume = np.atleast_1d(np.asarray(volume, dtype=float))[:, None]
    surface = np.atleast_1d(np.asarray(surface, dtype=float))[:, None]
    green = _green(k, r_inner, r_s)
    ra, rb = ring
    xg, wg = _GAUSS_RING
    s = 0.5 * (rb - ra) * xg + 0.5 * (rb + ra)
    ws = 0.5 * (rb - ra) * wg
    r = np.atleast_1d(np.asarray(r, dtype=float))
    A = -MU0 * volume * (green(r[None, :, None], s[None, None, :]) * (s * ws)[None, None, :]).sum(axis=2)
    gb = green(r[None, :, None], np.full((1, 1, 1), rb))[..., 0]
    ga = green(r[None, :, None], np.full((1, 1, 1), ra))[..., 0]
    A = A - MU0 * surface * (gb * rb - ga * ra)
    return A   # shape (harmonics, radii)


def magnetisation_harmonics(topology: str, alpha: float, remanence: float, n: int = HARMONICS):
    """Fourier coefficients of ``M_r = Σ a_n cos(k_n z)`` and ``M_z = Σ b_n sin(k_n z)`` (A/m), ``k_n = (2n-1)π/τ``.

    Radial segments of width ``α τ`` centred on ``z = 0`` (outward) and ``z = τ`` (inward); for the quasi-Halbach
    array axial segments fill the rest, pointing towards the outward pole so that the field adds outside.
    """
    m0 = remanence / MU0
    j = np.arange(1, n + 1)
    odd = 2 * j - 1
    a = (4 / math.pi) * m0 / odd * np.sin(odd * math.pi * alpha / 2)
    if topology != "halbach":
        return a, np.zeros(n)
    # axial segment on (ατ/2, τ - ατ/2) with M_z = -M0 (pointing to the pole at z = 0), anti-periodic
    # b_n = (2/τ)∫_0^τ M_z sin(k z) dz = -(2 M0/(odd π)) [cos(odd π α/2) - cos(odd π (1 - α/2))]
    b = -(2 * m0 / (odd * math.pi)) * (np.cos(odd * math.pi * alpha / 2) - np.cos(odd * math.pi * (1 - alpha / 2)))
    return a, b


def ring_magnetics(topology: str, rod_radius: float, mover_radius: float, winding_inner: float,
                   winding_outer: float, bore_radius: float, pitch: float, alpha: float, remanence: float) -> Magnetics:
    """Field of a radial or quasi-Halbach ring mover (see the module text). Radii and pitch in m, remanence in T."""
    choice("topology", topology, ("radial", "halbach"))
    ri, r1, rs, tau = rod_radius, mover_radius, bore_radius, positive("pitch", pitch)
    if not 0 <= ri < r1 < winding_inner < winding_outer <= rs:
        raise ValueError("radii must satisfy 0 <= rod_radius < mover_radius < winding_inner < winding_outer <= bore_radius")
    if not 0 < alpha <= 1:
        raise ValueError(f"alpha must be within (0, 1], got {alpha!r}")
    a, b = magnetisation_harmonics(topology, alpha, remanence)
    r_inner = ri if topology == "radial" else 0.0
    xg, wg = _GAUSS_WINDING
    rw = 0.5 * (winding_outer - winding_inner) * xg + 0.5 * (winding_outer + winding_inner)
    ww = 0.5 * wg
    z = np.linspace(0, tau, 121)
    k = (2 * np.arange(a.size) + 1) * math.pi / tau
    radii = np.concatenate([rw, [rs * (1 - 1e-9)], [max(ri, 1e-9 * r1) * (1 + 1e-9)]])
    An = _harmonic_potential(k, radii, r_inner, rs, (ri, r1), volume=-a * k, surface=b)
    mean_rb = abs(float(np.sum(ww * rw * k[0] * An[0, :rw.size])))   # ⟨r B̂_r1⟩ over the winding, T·m
    sin = np.sin(k[:, None] * z[None, :])
    A_bore = An[:, rw.size] @ sin
    A_rod = An[:, rw.size + 1] @ sin
    pole_flux = float(4 * math.pi * rs * np.max(np.abs(A_bore)))   # 2πr (max A - min A)
    rod_flux = float(2 * math.pi * ri * np.max(np.abs(A_rod))) if (topology == "radial" and ri > 0) else 0.0
    rm = 0.5 * (winding_inner + winding_outer)
    return Magnetics(force_per_ampere_turn=2 * math.pi * mean_rb * COIL_FACTOR, pole_flux=pole_flux,
                     rod_flux=rod_flux, gap_field=mean_rb / rm)


def axial_magnetics(mover_radius: float, bore_radius: float, winding_inner: float, winding_outer: float,
                    magnet_length: float, pole_length: float, remanence: float,
                    recoil_permeability: float = 1.05) -> Magnetics:
    """Magnetic circuit of the axial-magnet mover (see the module text). Lengths in m, remanence in T."""
    r1, r2 = positive("mover_radius", mover_radius), positive("bore_radius", bore_radius)
    hm, hp = positive("magnet_length", magnet_length), positive("pole_length", pole_length)
    if not r1 < winding_inner < winding_outer <= r2:
        raise ValueError("radii must satisfy mover_radius < winding_inner < winding_outer <= bore_radius")
    tau = hm + hp
    g = r2 - r1
    le = min(hp + g, tau)
    am = math.pi * r1 ** 2
    rg = math.log(r2 / r1) / (2 * math.pi * le)          # μ0 R_g
    phi_m = remanence * am / (1 + 4 * recoil_permeability * rg * am / hm)
    pole_flux = 2 * phi_m
    alpha = le / tau
    mean_rb = (4 / math.pi) * math.sin(math.pi * alpha / 2) * pole_flux / (2 * math.pi * alpha * tau)
    rm = 0.5 * (winding_inner + winding_outer)
    return Magnetics(force_per_ampere_turn=2 * math.pi * mean_rb * COIL_FACTOR, pole_flux=pole_flux, rod_flux=0.0,
                     gap_field=mean_rb / rm)
