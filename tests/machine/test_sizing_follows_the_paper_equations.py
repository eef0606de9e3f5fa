"""Magnetic-circuit sizing, eqs (9)–(23), against hand-worked numbers and Table VI."""

import math

import pytest

from suspension import paper
from suspension.machine.sizing import (
    WINDING_FACTOR,
    armature_thickness,
    bore_diameter,
    copper_resistivity,
    force_constant,
    magnet_diameter,
    magnet_flux,
    pole_height,
    pole_wall_flux_density,
    poles_needed,
    prototype,
    size_actuator,
    table_v_design,
    winding_pair_force,
)


def test_hand_worked_100mm_design():
    # d1 = 100 / (sqrt2 (1 + 0.68/(4*1.36))) = 100 / (1.41421 * 1.125) = 62.854 mm
    d1 = magnet_diameter(0.100, 0.68, 1.36)
    assert d1 == pytest.approx(0.062854, abs=1e-6)
    hp = pole_height(d1)
    assert hp == pytest.approx(d1 / 4)
    d2 = bore_diameter(d1, 2 * hp, hp)
    assert d2 == pytest.approx(math.sqrt(2) * d1)
    la = armature_thickness(0.68, 1.36, d1, d2)
    assert d2 + 2 * la == pytest.approx(0.100, rel=1e-12)  # eq (18) closes system (19)
    assert (d2 - d1) / 2 == pytest.approx(0.013, abs=5e-5)  # Table V axial gap, 13 mm
    assert magnet_flux(0.68, d1) == pytest.approx(0.68 * math.pi * d1 ** 2 / 4)
    assert pole_wall_flux_density(0.68, d1, hp) == pytest.approx(0.68)  # eq (11)


def test_volume_rule_eq_13_reads_gap_volume():
    d1, hp, hm = 0.06, 0.015, 0.03
    d2 = bore_diameter(d1, hm, hp)
    v_gap = math.pi / 4 * (d2 ** 2 - d1 ** 2) * hp
    v_mag = math.pi / 4 * d1 ** 2 * hm
    assert 2 * v_gap == pytest.approx(v_mag)


def test_general_ratio_reduces_to_eq_20():
    for ratio in (0.5, 1.0, 2.0):
        d1 = magnet_diameter(0.1, 0.7, 1.4, ratio)
        hp = pole_height(d1)
        d2 = bore_diameter(d1, ratio * hp, hp)
        assert d2 + 2 * armature_thickness(0.7, 1.4, d1, d2) == pytest.approx(0.1)


def test_force_and_force_constant():
    f = winding_pair_force(1226, 0.0769, 0.5)
    assert f == pytest.approx(1226 * math.pi * 0.0769 * 0.5)
    assert poles_needed(1000, 148) == 7  # eq (22): 1000/148 = 6.76
    assert poles_needed(1000, 1000 / 7) == 7
    k = force_constant(34, 0.0845, 7, 0.5)
    assert k == pytest.approx(34 * math.pi * 0.0845 * 7 * 0.5)


def test_fitted_gap_flux_density_against_the_fea():
    """B_g = 0.50 T was fitted to Table V's 148 N; the FEA of the same design gives k_w B̂_1 independently."""
    from suspension.machine.fea import solve, table_v_model
    from suspension.machine.fea.studies import coil_averaged_field, harmonic_force

    s = solve(table_v_model("axial"), 0.003)
    assert WINDING_FACTOR == pytest.approx(2 * math.sqrt(2) / math.pi)
    assert coil_averaged_field(s) == pytest.approx(0.50, rel=0.02)
    # eq. (21) with the FEA's fundamental is the fundamental's share of the force; the harmonics add the rest:
    # the Fourier sum reproduces the FEA's Lorentz integral (an independent route through the same field)
    d = table_v_design()
    parts = harmonic_force(s)
    f21 = winding_pair_force(1226.0, d.mean_turn_diameter, coil_averaged_field(s))
    assert f21 == pytest.approx(parts[1], rel=1e-9)
    assert sum(parts.values()) == pytest.approx(s.lorentz_force(), rel=0.005)
    assert parts[3] / s.lorentz_force() == pytest.approx(0.033, abs=0.01)


def test_current_density_is_an_amplitude():
    d = prototype()
    window = d.coil_radial * d.coil_axial
    # the force constant times the amplitude gives the force: the density of that amplitude is the peak one
    assert d.current_density == pytest.approx(d.turns * d.rated_current / (0.6 * window))
    assert d.current_density_rms == pytest.approx(d.current_density / math.sqrt(2))


def test_prototype_against_table_vi():
    d = prototype()
    t6 = paper.TABLE_VI
    assert d.poles == t6["poles"]
    assert d.phases == t6["phases"]
    assert abs(d.coils - t6["coils"]) <= 2
    assert d.fixed_mass == pytest.approx(t6["fixed_part_mass_kg"], rel=0.05)
    assert d.moving_mass == pytest.approx(t6["moving_part_mass_kg"], rel=0.2)
    assert d.fixed_length == pytest.approx(t6["length_mm"] / 1e3, rel=0.06)
    # the voltage condition that fixed the turns holds at rated force and peak speed
    assert d.voltage_at(d.peak_speed, d.rated_current) <= d.supply_voltage
    assert d.force_constant * d.rated_current == pytest.approx(1000)
    # resistance closed form: rho L / A with L = coils/2 * N * pi d_m, A = kf * window / N
    window = d.coil_radial * d.coil_axial
    R = copper_resistivity(75) * (d.coils // 2) * d.turns * math.pi * d.mean_turn_diameter / (0.6 * window / d.turns)
    assert d.phase_resistance == pytest.approx(R)


def test_copper_resistivity():
    assert copper_resistivity(20) == pytest.approx(1.724e-8)
    assert copper_resistivity(120) == pytest.approx(1.724e-8 * 1.393)


@pytest.mark.parametrize("call, name", [
    (lambda: armature_thickness(0.68, 1.36, 0.09, 0.06), "d1 must be smaller than d2"),
    (lambda: magnet_diameter(-0.1, 0.68, 1.36), "d3"),
    (lambda: magnet_diameter(0.1, 0.0, 1.36), "magnet_flux_density"),
    (lambda: size_actuator(outer_diameter=0.0), "outer_diameter"),
    (lambda: size_actuator(fill_factor=1.5), "fill_factor"),
    (lambda: size_actuator(magnet="N99"), "unknown magnet grade"),
    (lambda: size_actuator(clearance=0.05), "clearance"),
    (lambda: size_actuator(force=float("nan")), "force"),
    (lambda: size_actuator(turns=0.5), "turns"),
    (lambda: size_actuator(turns=0), "turns"),
    (lambda: size_actuator(end_length=-0.01), "end_length"),
    (lambda: size_actuator(force=4800, supply_voltage=1.0), "supply_voltage"),
    (lambda: size_actuator(outer_diameter=0.02, force=5000), "poles"),
    (lambda: size_actuator(gap_flux_density=0), "gap_flux_density"),
    (lambda: size_actuator(magnet=42), "unknown magnet grade"),
])
def test_bad_geometry(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_infeasible_designs_are_flagged():
    ours = prototype()   # 22 coils keep every pole under copper over 180 mm, and break Table IV's 600 mm
    assert ours.coils == 22 and ours.warnings == ("fixed length 626 mm exceeds Table IV's 600 mm",)
    assert ours.active_stroke - ours.coil_axial >= 0.180 > ours.active_stroke - 2 * ours.coil_axial  # 21 coils, made even
    built = size_actuator(coils=20)   # as built (Table VI): shorter active stroke, inside 600 mm
    assert built.feasible and built.fixed_length == pytest.approx(0.574, abs=0.001)
    assert built.active_stroke == pytest.approx(0.156, abs=0.001)
    with pytest.raises(ValueError, match="coils"):
        size_actuator(coils=13)
    low_bus = size_actuator(supply_voltage=18.0, turns=34)   # the 50 V turns on an 18 V bus
    assert not low_bus.feasible and any("V bus" in w for w in low_bus.warnings)
    assert low_bus.voltage_at(low_bus.peak_speed, low_bus.rated_current) > 18.0
    long = size_actuator(outer_diameter=0.070)
    assert any("600 mm" in w for w in long.warnings) and long.fixed_length > 0.6
