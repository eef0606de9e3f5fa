"""Drive: hysteresis control, eq. (25), event-driven exactness, commutation, closed loop."""

import math

import numpy as np
import pytest

from suspension import paper_run, table_ii_road, table_iii_road
from suspension.drive.converter import (
    HysteresisBridge,
    TwoPhaseActuator,
    electrical_angle,
    lvdt_deflection,
    max_switching_frequency,
    phase_references,
    simulate_drive,
    simulate_fixed_step,
    switching_frequency,
)
from suspension.system.closed_loop import compare_with_ideal, simulate_loop, simulate_loop_fixed_step

ACT = TwoPhaseActuator.from_design()


@pytest.mark.parametrize("U, di, L", [(50, 0.5, 5e-3), (100, 0.5, 5e-3), (50, 0.25, 2e-3), (24, 1.0, 10e-3)])
def test_max_switching_frequency_matches_eq_25_at_zero_emf(U, di, L):
    act = TwoPhaseActuator(ACT.force_constant, ACT.resistance, L, ACT.pole_pitch)
    r = simulate_drive(act, HysteresisBridge(U, di), force_reference=0.0, speed=0.0, duration=0.01)
    assert r.max_device_frequency == pytest.approx(max_switching_frequency(U, di, L), rel=0.05)


def test_eq_25_is_the_maximum():
    f0 = max_switching_frequency(50, 0.5, 5e-3)
    assert f0 == pytest.approx(5000.0)
    for e in (5.0, 20.0, 40.0):
        assert switching_frequency(50, 0.5, 5e-3, e) < f0
    sims = [simulate_drive(ACT, HysteresisBridge(), force_reference=300.0, speed=v, duration=0.004).mean_device_frequency
            for v in (0.0, 0.5, 1.0)]
    assert sims[0] > sims[1] > sims[2]


def test_switching_frequency_of_a_waveform_is_the_scalar_law_sample_by_sample():
    e = np.array([[-60.0, -50.0, -20.0], [0.0, 35.0, 50.0]])
    f = switching_frequency(50, 0.5, 5e-3, e)
    assert f.shape == e.shape
    assert f.tolist() == [[switching_frequency(50, 0.5, 5e-3, float(x)) for x in row] for row in e]
    assert f[1, 0] == 5000.0 and f[0, 0] == f[0, 1] == f[1, 2] == 0.0
    with pytest.raises(ValueError, match="opposing_voltage"):
        switching_frequency(50, 0.5, 5e-3, np.array([0.0, np.nan]))


def test_event_driven_is_exact_against_fine_fixed_step():
    """Fixed-step switching instants converge to the event-driven ones at first order in dt."""
    kw = dict(force_reference=400.0, speed=0.4, duration=0.003)
    exact = simulate_drive(ACT, HysteresisBridge(), **kw)
    n = 12
    errors = {}
    for dt in (4e-8, 1e-8):
        ref = simulate_fixed_step(ACT, HysteresisBridge(), dt=dt, **kw)
        for ph in (0, 1):
            te, tf = exact.switch_times[ph][:n], ref.switch_times[ph][:n]
            assert te.size == tf.size == n
            # each switch is late by at most dt, and its overshoot delays the next ramp by about as much:
            # the k-th instant lags by at most 2 (k + 1) dt, and never leads
            assert np.all(tf - te >= -1e-12) and np.all(tf - te <= 2 * (np.arange(n) + 1) * dt)
        errors[dt] = np.abs(tf - te).max()
        np.testing.assert_allclose(np.interp(ref.t[::200], exact.t, exact.i_a), ref.i_a[::200], atol=0.02)
    assert errors[1e-8] < errors[4e-8] / 2  # converges to the event-driven instants as dt -> 0


def test_current_stays_inside_band():
    br = HysteresisBridge(50.0, 0.5)
    r = simulate_drive(ACT, br, force_reference=800.0, speed=0.6, duration=0.02)
    assert r.tracking_error <= br.band * (1 + 1e-6)


def test_force_proportional_to_reference_within_ripple():
    br = HysteresisBridge(50.0, 0.5)
    for F in (200.0, 600.0, 1000.0):
        r = simulate_drive(ACT, br, force_reference=F, speed=0.3, duration=0.02)
        ripple = ACT.force_constant * br.band * math.sqrt(2)
        assert np.all(np.abs(r.force - F) <= ripple * (1 + 1e-6))
        assert np.mean(r.force) == pytest.approx(F, abs=0.1 * ripple)


def test_commutation_gives_position_independent_force():
    x = np.linspace(-0.1, 0.1, 101)
    th = electrical_angle(x, ACT.pole_pitch)
    ia, ib = phase_references(750.0, th, ACT.force_constant)
    np.testing.assert_allclose(ACT.force(ia, ib, th), 750.0)
    assert electrical_angle(0.0, 0.05) == pytest.approx(math.pi / 2)
    assert electrical_angle(0.05, 0.05) == pytest.approx(1.5 * math.pi)  # one pole pitch = π
    assert lvdt_deflection(2.0, 0.01) == pytest.approx(0.02)
    # power balance e·i = F·v
    ea, eb = ACT.back_emf(0.7, th)
    np.testing.assert_allclose(ea * ia + eb * ib, ACT.force(ia, ib, th) * 0.7)


def test_hysteresis_law_with_band():
    br = HysteresisBridge(50.0, 0.5)
    assert br.voltage(0.6, -50.0) == 50.0
    assert br.voltage(-0.6, 50.0) == -50.0
    assert br.voltage(0.3, -50.0) == -50.0 and br.voltage(-0.3, 50.0) == 50.0  # inside the band: unchanged


@pytest.mark.slow  # the fixed-step reference: 50 000 steps of 1 µs
def test_closed_loop_matches_fixed_step_reference():
    a = simulate_loop(road=table_ii_road(), duration=0.05)
    b = simulate_loop_fixed_step(road=table_ii_road(), duration=0.05, dt=1e-6)
    n = min(a.t.size, b.t.size)
    np.testing.assert_allclose(a.z_s[:n], b.z_s[:n], atol=1e-6)
    np.testing.assert_allclose(a.z_u[:n], b.z_u[:n], atol=1e-6)
    assert abs(len(a.switch_times[0]) - len(b.switch_times[0])) <= 0.02 * len(a.switch_times[0]) + 2


@pytest.mark.parametrize("road", [table_ii_road(), table_iii_road(2)])
def test_closed_loop_close_to_ideal_force(road):
    loop = simulate_loop(road=road, duration=0.6)
    ideal = paper_run(road, "start-up", duration=0.6)
    c = compare_with_ideal(loop, ideal)
    assert c["rms_force_drive_N"] == pytest.approx(c["rms_force_ideal_N"], rel=0.01)
    assert c["rms_body_acc_drive"] == pytest.approx(c["rms_body_acc_ideal"], rel=0.01)
    assert c["stroke_drive_mm"] == pytest.approx(c["stroke_ideal_mm"], rel=0.005)
    assert c["force_tracking_max_N"] <= ACT.force_constant * 0.5 * math.sqrt(2) * 1.05


def test_energy_balance_of_the_drive():
    loop = simulate_loop(road=table_ii_road(), duration=0.4, sample_time=2e-6)
    e = loop.energy()
    np.testing.assert_allclose(loop.supply_current(50.0) * 50.0, loop.supply_power)
    magnetic = 0.5 * ACT.inductance * (loop.i_a[-1] ** 2 + loop.i_b[-1] ** 2)
    # battery (exact, per interval) = copper + mechanical (sampled) + stored magnetic energy
    assert e["battery_net"] == pytest.approx(e["copper_loss"] + e["mechanical"] + magnetic, abs=0.005 * e["battery_drawn"])


@pytest.mark.parametrize("call, name", [
    (lambda: TwoPhaseActuator(force_constant=0), "force_constant"),
    (lambda: TwoPhaseActuator(inductance=-1e-3), "inductance"),
    (lambda: HysteresisBridge(band=0), "band"),
    (lambda: HysteresisBridge(supply_voltage=float("nan")), "supply_voltage"),
    (lambda: simulate_drive(duration=0), "duration"),
    (lambda: max_switching_frequency(50, 0.5, 0), "inductance"),
    (lambda: electrical_angle(0.0, 0.0), "pole_pitch"),
    (lambda: simulate_loop(duration=-1), "duration"),
])
def test_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()
