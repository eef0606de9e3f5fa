"""The compiled closed loop: agreement with the held-θ loop and the fixed-step reference, the eq. (25)
bound with θ continuous, energy balances with device losses and the DC link, work limits."""

import math

import numpy as np
import pytest

from suspension import table_ii_road, table_iii_road
from suspension.drive.converter import HysteresisBridge, TwoPhaseActuator, max_switching_frequency
from suspension.drive.losses import DEVICES
from suspension.system.closed_loop import DCLink, simulate_loop, simulate_loop_fixed_step

ACT = TwoPhaseActuator.from_design()
F25 = max_switching_frequency(50.0, 0.5, ACT.inductance)


@pytest.fixture(scope="module")
def case3():
    return simulate_loop(road=table_iii_road(3), duration=1.0, sample_time=5e-6)


@pytest.mark.slow  # 20 ms of the held-θ loop refreshed every 2 µs, stepped in numpy
def test_switching_instants_and_energy_agree_with_the_held_theta_loop_at_short_hold():
    """The pure-numpy closed form with θ refreshed every 2 µs converges to the continuous-θ loop.

    Each event of one has a partner in the other within 0.5 µs, except the odd one the held-θ
    loop loses: a band left right at a θ refresh was switched without being recorded (the
    fixed-step reference has those events too)."""
    a = simulate_loop(road=table_iii_road(3), duration=0.02)
    b = simulate_loop(road=table_iii_road(3), duration=0.02, method="held-theta", max_interval=2e-6)
    for ph in (0, 1):
        ta, tb = a.switch_times[ph], b.switch_times[ph]
        assert abs(ta.size - tb.size) <= 2 and tb.size > 150
        j = np.clip(np.searchsorted(tb, ta), 1, tb.size - 1)
        gap = np.minimum(np.abs(ta - tb[j - 1]), np.abs(ta - tb[j]))
        assert np.mean(gap < 5e-7) >= 0.98
    assert a.energy()["battery_net"] == pytest.approx(b.energy()["battery_net"], rel=2e-3)
    assert a.energy()["copper_loss"] == pytest.approx(b.energy()["copper_loss"], rel=2e-3)
    np.testing.assert_allclose(a.z_s, b.z_s, atol=1e-8)


def test_step_convergence_of_the_switching_instants():
    a = simulate_loop(road=table_ii_road(), duration=0.03)
    b = simulate_loop(road=table_ii_road(), duration=0.03, max_step=1.25e-6)
    for ph in (0, 1):
        assert a.switch_times[ph].size == b.switch_times[ph].size
        np.testing.assert_allclose(a.switch_times[ph], b.switch_times[ph], atol=5e-8)


@pytest.mark.slow  # the fixed-step reference: 50 000 RK4 steps of 0.2 µs
def test_compiled_loop_against_fixed_step_reference():
    """RK4 at 0.2 µs with the bands checked after each step: each instant lags by about one step per event."""
    a = simulate_loop(road=table_ii_road(), duration=0.01)
    b = simulate_loop_fixed_step(road=table_ii_road(), duration=0.01, dt=2e-7)
    for ph in (0, 1):
        ta, tb = a.switch_times[ph], b.switch_times[ph]
        n = min(ta.size, tb.size)
        assert abs(ta.size - tb.size) <= 1 and n > 80
        lag = tb[:n] - ta[:n]
        assert np.all(lag >= -1e-9) and np.all(lag <= 2 * (np.arange(n) + 1) * 2e-7)
    n = min(a.t.size, b.t.size)
    np.testing.assert_allclose(a.z_s[:n], b.z_s[:n], atol=1e-8)


def test_eq_25_bound_holds_in_the_closed_loop(case3):
    """Table III case 3 (the fast 9 Hz reference): no device exceeds U/(4ΔiL) beyond the second-order
    term of x changing within one period (≈ 0.2 %); holding θ for 0.2 ms overshot it by 16 %."""
    assert case3.max_device_frequency <= F25 * 1.005
    assert case3.max_device_frequency >= F25 * 0.99


def test_local_frequency_follows_the_closed_form(case3):
    """f = (U² − x²)/(4ΔiLU) with x = e + R i* + L di*/dt at each period's middle."""
    r, L = case3, ACT.inductance
    for ph, trig in ((0, np.sin), (1, np.cos)):
        s = r.switch_times[ph]
        f = 1.0 / (s[2:] - s[:-2])
        tm = 0.5 * (s[2:] + s[:-2])
        iref = r.force_reference / ACT.force_constant * trig(r.theta)
        x = ACT.force_constant * r.v_rel * trig(r.theta) + ACT.resistance * iref + L * np.gradient(iref, r.t)
        fp = (50.0 ** 2 - np.interp(tm, r.t, x) ** 2) / (4 * 0.5 * L * 50.0)
        ok = fp > 0.2 * F25
        rel = np.abs(f[ok] / fp[ok] - 1)
        assert ok.sum() > 5000
        assert np.percentile(rel, 99) < 0.01 and np.median(rel) < 1e-3


@pytest.mark.slow  # 0.3 s of the held-θ loop, stepped in numpy
def test_held_theta_overshoots_eq_25():
    """The artefact the compiled loop removes: each θ refresh makes the reference jump by I·Δθ."""
    r = simulate_loop(road=table_iii_road(3), duration=0.3, method="held-theta")
    assert r.max_device_frequency > 1.1 * F25


@pytest.mark.parametrize("device", [None, DEVICES["igbt"], DEVICES["mosfet"]])
def test_energy_balance_with_device_drops(device):
    """DC side = copper + mechanical + magnetic + conduction (exact integrals), asymmetric two-sine road."""
    r = simulate_loop(road=table_iii_road(2), duration=0.4, device=device)
    e, Q = r.energy(), r.quadratures
    magnetic = 0.5 * ACT.inductance * (r.i_a[-1] ** 2 + r.i_b[-1] ** 2)
    rhs = e["copper_loss"] + e["mechanical"] + magnetic + Q["conduction"]
    assert e["battery_net"] == pytest.approx(rhs, abs=1e-6 * e["battery_drawn"])
    if device is None:
        assert Q["conduction"] == 0.0
    else:
        # the integral of the run equals the post-hoc formula from the path quadratures within the knee rounding
        post = r.semiconductor_losses(device)["conduction"]
        assert post == pytest.approx(Q["conduction"], rel=0.01)


def test_igbt_conduction_by_hand_on_a_constant_current():
    """Post-hoc conduction energy: 2(v0∫|i| + r∫i²) over the transistor path; reverse current via diodes."""
    r = simulate_loop(road=table_ii_road(), duration=0.2)
    Q = r.quadratures
    d = DEVICES["igbt"]
    hand = 2 * (d.v0 * Q["transistor_abs"] + d.r_on * Q["transistor_i2"] + d.vf0 * Q["diode_abs"] + d.rf * Q["diode_i2"])
    assert r.semiconductor_losses(d)["conduction"] == pytest.approx(hand, rel=1e-12)
    # both paths carry current; ∫|i| over both equals the trapezoid of the samples
    total = np.trapezoid(np.abs(r.i_a) + np.abs(r.i_b), r.t)
    assert Q["transistor_abs"] + Q["diode_abs"] == pytest.approx(total, rel=2e-3)
    assert Q["transistor_abs"] > 0 and Q["diode_abs"] > 0
    # switching energy: one e_sw(U/v_ref)(|i|/i_ref) per event
    i_sw = np.concatenate(r.switch_currents)
    assert r.semiconductor_losses(d)["switching"] == pytest.approx(d.e_sw * 50 / d.v_ref * np.abs(i_sw).sum() / d.i_ref)


def test_dc_link_capacitor_takes_the_bipolar_exchange():
    r = simulate_loop(road=table_ii_road(), duration=0.6)
    e = r.energy()
    rms = r.dc_link_rms()
    # the battery only exchanges a small part of what the bridges swap with the bus every period
    assert e["battery_cell_drawn"] < 0.2 * e["battery_drawn"]
    assert rms["capacitor"] > 5 * rms["battery"]
    # net energy agrees (the capacitor and L_b store little; the bridges see the ideal bus U)
    assert e["battery_cell_net"] == pytest.approx(e["battery_net"], abs=0.01 * e["battery_drawn"])
    assert np.ptp(r.v_c) < 2.0
    # a ten times smaller capacitor lets more ripple through to the battery
    s = simulate_loop(road=table_ii_road(), duration=0.6, dc_link=DCLink(capacitance=0.47e-3))
    assert s.dc_link_rms()["battery"] > 2 * rms["battery"]
    assert DCLink().corner_frequency == pytest.approx(1 / (2 * math.pi * math.sqrt(5e-6 * 4.7e-3)))


@pytest.mark.parametrize("kw, name", [
    (dict(duration=100.0, sample_time=1e-6), "sample_time"),
    (dict(bridge=HysteresisBridge(50.0, 1e-6)), "band"),
    (dict(actuator=TwoPhaseActuator(31.57, 0.341, 1e-9, 0.05185)), "inductance"),
    (dict(method="euler"), "method"),
    (dict(max_step=0.0), "max_step"),
    (dict(device="igbt"), "device"),
    (dict(dc_link=None), "dc_link"),
])
def test_limits_and_bad_input_are_refused_before_the_work(kw, name):
    with pytest.raises(ValueError, match=name):
        simulate_loop(**kw)
