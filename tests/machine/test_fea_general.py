"""The general axisymmetric geometry (a list of rectangular regions, no forms written) against independent
solutions: magpylib's analytical fields with the iron removed, and a closed-form reluctance with iron."""

import math
from dataclasses import replace

import numpy as np
import pytest

from suspension.machine.fea import (
    ConvergenceError,
    Geometry,
    Linear,
    Magnet,
    Region,
    SteelCurve,
    solve,
    solve_geometry,
    table_v_model,
)
from suspension.machine.magnets import MU0, grade

magpy = pytest.importorskip("magpylib")

IDEAL_N35 = replace(grade("N35"), recoil_permeability=1.0)   # magpylib's magnets have μ_r = 1
RI, RO, L = 0.005, 0.015, 0.010                              # the ring magnet, m
RING = Region(RI, RO, -L / 2, L / 2, Magnet(IDEAL_N35, "axial", 1.0), name="ring")
MAGPY_RING = magpy.magnet.CylinderSegment(polarization=(0, 0, IDEAL_N35.remanence), dimension=(RI, RO, L, 0, 360))


def _errors(solution, z, ref_z, r, zr, ref_r):
    """Largest errors of ``B_z`` on the axis at ``z`` and of ``B_r`` at ``(r, zr)`` (m), as fractions of the peak
    reference ``|B_z|``."""
    bz = solution.flux_density_at(np.zeros_like(z), z)[1]
    br = solution.flux_density_at(r, zr)[0]
    peak = np.abs(ref_z).max()
    return np.abs(bz - ref_z).max() / peak, np.abs(br - ref_r).max() / peak


def test_axially_magnetised_ring_in_open_space_matches_magpylib():
    """B_z on the axis and B_r off it within 1.5 % of the peak field (P2 at 0.5 mm; the far boundary at 20 times
    the ring's size leaves a dipole error of order 1e-4)."""
    s = solve_geometry(Geometry([RING], boundary="open", far=20), h=0.0005)
    z = np.linspace(-0.02, 0.02, 9)
    ref_z = MAGPY_RING.getB(np.c_[np.zeros_like(z), np.zeros_like(z), z])[:, 2]
    r, zr = np.array([0.010, 0.018, 0.020, 0.025]), np.array([0.006, 0.004, 0.010, -0.008])
    ref_r = MAGPY_RING.getB(np.c_[r, np.zeros_like(r), zr])[:, 0]
    axis, off_axis = _errors(s, z, ref_z, r, zr, ref_r)
    assert axis < 0.015 and off_axis < 0.015
    assert s.flux_density_at(0.0, 0.0)[1][0] == pytest.approx(ref_z[4], rel=0.015)


def _thick_solenoid_axial_field(z, r1, r2, z0, z1, J):
    """Closed form on-axis ``B_z`` (T) of a coil ``r1 < r < r2``, ``z0 < z < z1`` (m) of current density ``J`` (A/m²):
    ``(μ0 J/2) [F(z1 - z) - F(z0 - z)]``, ``F(ζ) = ζ ln((r2 + √(r2² + ζ²))/(r1 + √(r1² + ζ²)))``."""
    def F(zeta):
        return zeta * np.log((r2 + np.hypot(r2, zeta)) / (r1 + np.hypot(r1, zeta)))
    return MU0 * J / 2 * (F(z1 - z) - F(z0 - z))


def test_coil_of_current_density_matches_the_thick_solenoid_and_magpylib_loops():
    """B_z on the axis against the closed form, B_r off it against magpylib's loops (16×16 Gauss points over
    the cross-section), both within 1 % of the peak field."""
    r1, r2, z0, z1, J = 0.010, 0.020, -0.008, 0.008, 5e6
    s = solve_geometry(Geometry([Region(r1, r2, z0, z1, current_density=J, name="coil")], boundary="open", far=20),
                       h=0.0005)
    z = np.linspace(-0.03, 0.03, 13)
    ref_z = _thick_solenoid_axial_field(z, r1, r2, z0, z1, J)
    x, w = np.polynomial.legendre.leggauss(16)
    loops = magpy.Collection(*[magpy.current.Circle(current=J * wi * wj * (r2 - r1) * (z1 - z0) / 4,
                                                    diameter=2 * (0.5 * (r1 + r2) + 0.5 * (r2 - r1) * xi),
                                                    position=(0, 0, 0.5 * (z0 + z1) + 0.5 * (z1 - z0) * xj))
                               for xi, wi in zip(x, w) for xj, wj in zip(x, w)])
    r, zr = np.array([0.005, 0.015, 0.025, 0.030]), np.array([0.006, 0.012, 0.004, -0.010])
    ref_r = loops.getB(np.c_[r, np.zeros_like(r), zr])[:, 0]
    axis, off_axis = _errors(s, z, ref_z, r, zr, ref_r)
    assert axis < 0.01 and off_axis < 0.01
    assert np.abs(ref_r).max() > 0.2 * np.abs(ref_z).max()


@pytest.mark.parametrize("offset", [0.003, 0.006])
def test_moving_coil_force_matches_lorentz_force_in_the_magpylib_field(offset):
    """A coil of J = 4 A/mm² beside the ring, at an axial offset: the FEA force on it against
    -∫ J B_r dV with magpylib's field (16×16 Gauss points) within 1 % (mesh and far-boundary error)."""
    J = 4e6
    coil = Region(0.017, 0.022, offset - 0.004, offset + 0.004, current_density=J, name="coil")
    s = solve_geometry(Geometry([RING, coil], boundary="open", far=20), h=0.001)
    x, w = np.polynomial.legendre.leggauss(16)
    R, Z = np.meshgrid(0.0195 + 0.0025 * x, offset + 0.004 * x, indexing="ij")
    B = MAGPY_RING.getB(np.c_[R.ravel(), np.zeros(R.size), Z.ravel()])[:, 0].reshape(R.shape)
    f_ref = -J * np.sum(np.outer(w, w) * 0.0025 * 0.004 * B * 2 * np.pi * R)
    assert abs(f_ref) > 1.0
    assert s.coil_force("coil") == pytest.approx(f_ref, rel=0.01)
    assert s.coil_force() == pytest.approx(s.coil_force("coil"))   # the ring carries no current


POST, BORE = 0.010, 0.020
SHELL = math.hypot(POST, BORE)          # shell area = post area
NI = 500.0
IRON = Linear(1e5)


def _pot_core(gap: float, h: float = 0.001) -> Geometry:
    """A pot-core electromagnet (post, shell, back plate, linear iron μ_r = 1e5) under a plate ``gap`` away."""
    J = NI / ((BORE - POST - 0.001) * 0.013)
    return Geometry([Region(0, SHELL, -0.020, -0.015, IRON), Region(0, POST, -0.015, 0.0, IRON),
                     Region(BORE, SHELL, -0.015, 0.0, IRON),
                     Region(POST + 0.0005, BORE - 0.0005, -0.014, -0.001, current_density=J, name="coil"),
                     Region(0, SHELL, gap, gap + 0.005, IRON, name="plate")],
                    boundary="dirichlet", r_max=0.045, z_min=-0.045, z_max=0.045)


def _virtual_work_pull(gap: float) -> float:
    """Attraction on the plate (N), ``∂W'/∂g`` at constant current by a central difference of the energy."""
    d = 0.02 * gap
    w = [solve_geometry(_pot_core(gap + s), 0.001).energy() for s in (d, -d)]
    return -(w[0] - w[1]) / (2 * d)


def _reluctance_pull(gap: float) -> float:
    """Closed form: two gaps in series, ``F = Φ²(1/A_post + 1/A_shell)/(2μ0)`` with ``Φ = NI/ℛ`` (no fringing)."""
    a1, a2 = math.pi * POST ** 2, math.pi * (SHELL ** 2 - BORE ** 2)
    reluctance = gap / MU0 * (1 / a1 + 1 / a2)
    return 0.5 * (NI / reluctance) ** 2 * (1 / a1 + 1 / a2) / MU0


def test_moving_iron_pull_matches_the_reluctance_model_as_the_gap_closes():
    """Fringing adds permeance in proportion to the gap (about 25 % per mm here), so the FEA pull exceeds the
    fringe-free closed form by a few per cent at 0.2 mm and by twice that at 0.4 mm; extrapolated linearly to
    a closed gap the two agree within 2 %. The Maxwell stress on a surface around the plate agrees with the
    virtual work within 1 %."""
    ratio = {g: _virtual_work_pull(g) / _reluctance_pull(g) for g in (0.0002, 0.0004)}
    assert 1.0 < ratio[0.0002] < 1.08
    assert ratio[0.0004] > ratio[0.0002]
    at_contact = 2 * ratio[0.0002] - ratio[0.0004]
    assert at_contact == pytest.approx(1.0, abs=0.02)
    s = solve_geometry(_pot_core(0.0002), 0.001)
    maxwell = -s.force_inside(0.030, 0.0001, 0.0002 + 0.010)
    assert maxwell == pytest.approx(_virtual_work_pull(0.0002), rel=0.01)


def test_general_geometry_reproduces_the_table_v_pitch():
    """The axial Table V pitch written as regions with the anti-periodic condition gives the force of the
    pitch builder within 1 % (different meshes: the builder grades the gap)."""
    m = table_v_model("axial")
    r1, rc, r2, r3 = m.d1 / 2, m.d1 / 2 + m.clearance, m.d2 / 2, m.d3 / 2
    tau, at = m.tau, m.ampere_turns_a
    J = at / m.coil_area
    lam, solid = m.armature_steel, m.pole_steel
    regions = [Region(0, r1, -tau / 2, -m.hp / 2, Magnet("N35", "axial", 1.0)),
               Region(0, r1, m.hp / 2, tau / 2, Magnet("N35", "axial", -1.0)),
               Region(0, r1, -m.hp / 2, m.hp / 2, solid),
               Region(rc, r2, -tau / 4, tau / 4, current_density=J, name="coil A"),
               Region(r2, r3, -tau / 2, tau / 2, lam)]
    s = solve_geometry(Geometry(regions, boundary="antiperiodic", r_max=r3 + m.outer_air,
                                z_min=-tau / 2, z_max=tau / 2), h=0.002)
    assert -s.coil_force("coil A") == pytest.approx(solve(m, 0.002).lorentz_force(), rel=0.01)


def test_periodic_and_antiperiodic_closures_differ_as_the_physics_says():
    """A single coil in a periodic strip: the periodic field repeats, the anti-periodic one reverses."""
    coil = Region(0.01, 0.02, -0.005, 0.005, current_density=1e6, name="coil")
    for boundary, sign in (("periodic", 1.0), ("antiperiodic", -1.0)):
        s = solve_geometry(Geometry([coil], boundary=boundary, r_max=0.05, z_min=-0.02, z_max=0.02), 0.002)
        a_lo, a_hi = s.potential_at(np.array([0.015, 0.015]), np.array([-0.02, 0.02]))
        assert a_hi == pytest.approx(sign * a_lo, rel=1e-9)
        assert abs(a_lo) > 0


def test_bad_geometries_are_refused_naming_the_parameter():
    with pytest.raises(ValueError, match="r0 and r1"):
        Region(0.02, 0.01, 0, 1)
    with pytest.raises(ValueError, match="material"):
        Region(0, 1, 0, 1, material="iron")
    with pytest.raises(ValueError, match="boundary"):
        Geometry([RING], boundary="neumann")
    with pytest.raises(ValueError, match="r_max"):
        Geometry([RING], r_max=0.001)
    with pytest.raises(ValueError, match="direction"):
        Magnet("N35", "tangential")
    with pytest.raises(ValueError, match="energy"):
        solve_geometry(Geometry([RING], boundary="open"), 0.002).energy()


def test_saturating_steel_raises_convergence_error_when_newton_is_cut_short():
    steel = Region(0, 0.01, -0.01, 0.01, SteelCurve(), name="core")
    coil = Region(0.012, 0.02, -0.01, 0.01, current_density=5e7, name="coil")
    with pytest.raises(ConvergenceError, match="max_iter=1"):
        solve_geometry(Geometry([steel, coil], r_max=0.05, z_min=-0.05, z_max=0.05), 0.004, max_iter=1)
