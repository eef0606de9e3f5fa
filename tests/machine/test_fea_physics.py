"""Reviewer's points on the magnetic design, pinned against independent references: the demagnetized
volume fraction (magpylib), the force ripple's period, the temperature drop of K_Φ (remanence),
radial against axial per magnet volume, the non-linear magnet model, the inductance with magnets."""

from dataclasses import replace

import numpy as np
import pytest

from suspension.machine.fea import COARSE_H, PolePitchModel, demagnetization, solve, table_v_model
from suspension.machine.fea.studies import (
    demagnetization_sweep,
    force_constant_ratio,
    force_ripple,
    magnet_volume_comparison,
    phase_inductance,
    radial_sensitivity,
)
from suspension.machine.magnets import grade

magpy = pytest.importorskip("magpylib")


def test_demagnetized_fraction_matches_magpylib():
    """Iron-free stack, μ_r = 1, a low-coercivity variant so that a large part lies beyond the knee: the FEA's
    volume fractions against magpylib's H on a 150 × 150 midpoint grid over the magnet (weight r)."""
    g = replace(grade("N35"), recoil_permeability=1.0, coercivity_j=560e3)
    m = PolePitchModel("axial", d1=0.060, d2=0.086, d3=0.098, hp=0.0137, hm=0.0311, clearance=0.0013, magnet=g,
                       iron=False, outer_air=0.25)
    dm = demagnetization(solve(m, 0.003))
    stack = magpy.Collection(*[magpy.magnet.Cylinder(polarization=(0, 0, -(-1) ** k * g.remanence),
                                                     dimension=(m.d1, m.hm), position=(0, 0, (k + 0.5) * m.tau))
                               for k in range(-40, 40)])
    n = 150
    r = (np.arange(n) + 0.5) / n * m.d1 / 2
    z = m.hp / 2 + (np.arange(n) + 0.5) / n * m.hm / 2
    R, Z = np.meshgrid(r, z, indexing="ij")
    h_par = -stack.getH(np.c_[R.ravel(), np.zeros(R.size), Z.ravel()])[:, 2].reshape(R.shape)  # easy axis −z here
    knee = np.sum(R * (h_par < dm.knee_field)) / R.sum()
    onset = np.sum(R * (h_par < dm.onset_field)) / R.sum()
    assert 0.2 < knee < 0.9
    assert dm.fraction_beyond_knee == pytest.approx(knee, abs=0.01)
    assert dm.fraction_beyond_onset == pytest.approx(onset, abs=0.01)
    assert dm.min_field == pytest.approx(h_par.min(), rel=0.01)


def test_demagnetization_grows_with_temperature_and_current():
    rows = demagnetization_sweep(temperatures=(20.0, 80.0), ampere_turns=(0.0, 2452.0))
    by = {(r["temperature_C"], r["ampere_turns"]): r for r in rows}
    assert by[(20.0, 0.0)]["beyond_knee_pct"] < 1.0
    assert by[(80.0, 0.0)]["beyond_knee_pct"] > by[(20.0, 0.0)]["beyond_knee_pct"]
    assert by[(80.0, 2452.0)]["beyond_onset_pct"] >= by[(80.0, 0.0)]["beyond_onset_pct"]


def test_nonlinear_magnet_agrees_where_linear_holds_and_loses_force_when_hot():
    lin20, non20 = (solve(replace(table_v_model("axial"), magnet_model=k), COARSE_H).lorentz_force()
                    for k in ("linear", "nonlinear"))
    assert non20 == pytest.approx(lin20, rel=0.005)
    lin100, non100 = (solve(replace(table_v_model("axial", temperature=100.0), magnet_model=k), COARSE_H).lorentz_force()
                      for k in ("linear", "nonlinear"))
    assert non100 < 0.97 * lin100


def test_force_ripple_repeats_every_half_pitch():
    """Four times the electrical frequency: the electrical period is 2τ, the ripple's τ/2."""
    m = table_v_model("axial")
    r = force_ripple(m, 1226.0, points=16)
    assert r["period"] == pytest.approx(m.tau / 2)
    assert 0.04 < r["relative"] < 0.12
    zero = force_ripple(m, 0.0, points=8)
    assert zero["relative"] is None and zero["peak_to_peak"] < 1.0


def test_force_constant_follows_remanence():
    g = grade("N35")
    assert force_constant_ratio(80.0) == pytest.approx(g.remanence_at(80.0) / g.remanence_at(20.0), rel=0.01)


def test_radial_advantage_is_a_magnet_volume_effect():
    ax, rad = magnet_volume_comparison(h=COARSE_H)
    assert ax["force_N"] / rad["force_N"] == pytest.approx(1.74, abs=0.1)      # per pole
    assert ax["N_per_cm3"] == pytest.approx(rad["N_per_cm3"], rel=0.1)        # per magnet volume
    assert ax["N_per_kg"] == pytest.approx(rad["N_per_kg"], rel=0.1)


def test_radial_force_is_steep_in_the_ring_thickness():
    rows = radial_sensitivity((0.004, 0.006, 0.008))
    f = [r["force_N"] for r in rows]
    assert f[0] < f[1] < f[2] and f[2] / f[0] > 1.3


def test_inductance_with_magnets():
    with_m, without = phase_inductance(), phase_inductance(magnets=False)
    assert 1e-3 < with_m < 3e-3
    assert with_m == pytest.approx(without, rel=0.05)


def test_finite_mover_force_matches_the_periodic_model_with_ends():
    """The whole 7-pole mover, commutated at the rated current: within 10 % of 7 × the periodic pitch force
    (the ends differ; a wrong commutation convention would give about zero or the opposite sign)."""
    from suspension.machine.fea import MoverModel, mover_force
    from suspension.machine.sizing import prototype

    d = prototype()
    at = d.turns * d.rated_current
    whole = mover_force(replace(MoverModel.from_design(d), ampere_turns=at), h=0.006)["force_N"]
    pitch = solve(table_v_model("axial", design=d, ampere_turns=at), COARSE_H).lorentz_force()
    assert whole == pytest.approx(d.poles * pitch, rel=0.10)


def test_radial_pull_stiffness_closed_form():
    from suspension.machine.fea.studies import radial_pull_stiffness

    k = radial_pull_stiffness()
    assert 2e5 < k < 5e6   # of the order of 1 N/µm for a 110 mm, 7-pole tube
