"""Voltage budget, current-loop bandwidth (checked by the exact drive simulation), ripple on the body."""

import math

import pytest
from scipy.optimize import brentq

from suspension import TABLE_I
from suspension.drive.budget import (
    current_bandwidth_hz,
    current_loop_bandwidth_rad_s,
    ripple_body_acceleration,
    ripple_force_amplitude,
    voltage_budget,
)
from suspension.drive.converter import HysteresisBridge, TwoPhaseActuator, simulate_drive
from suspension.drive.losses import DEVICES

ACT = TwoPhaseActuator.from_design()
BR = HysteresisBridge()


def test_budget_at_rated_force_and_peak_speed():
    I = 1000.0 / ACT.force_constant
    b = voltage_budget(ACT, I, 1.2)
    assert b["needed"] == pytest.approx(ACT.force_constant * 1.2 + ACT.resistance * I)
    assert 48.0 < b["needed"] < 50.0  # fits the 50 V bus with lossless switches ...
    bi = voltage_budget(ACT, I, 1.2, device=DEVICES["igbt"])
    assert bi["semiconductors"] == pytest.approx(2 * (0.9 + 0.020 * I))
    assert bi["margin"] < 0  # ... but not with two IGBT drops
    assert voltage_budget(ACT, I, 1.2, device=DEVICES["mosfet"])["margin"] > 0


def test_bandwidth_hand_value_at_standstill():
    I = 31.67
    w = math.sqrt(50 ** 2 - (ACT.resistance * I) ** 2) / (ACT.inductance * I)
    assert current_bandwidth_hz(ACT, BR, I) == pytest.approx(w / (2 * math.pi))
    assert 45 < current_bandwidth_hz(ACT, BR, I) < 52
    assert current_bandwidth_hz(ACT, BR, I, 0.6) < current_bandwidth_hz(ACT, BR, I, 0.3) < current_bandwidth_hz(ACT, BR, I)
    assert current_bandwidth_hz(ACT, BR, I, 2.0) == 0.0


@pytest.mark.parametrize("e", [0.0, 12.0, 30.0, 49.9])
def test_bandwidth_puts_the_phase_voltage_phasor_on_the_supply(e):
    """At the returned ω the peak of u = jωL I + e' is exactly U: the bridge has no voltage left."""
    L, U, I = 5e-3, 50.0, 20.0
    w = current_loop_bandwidth_rad_s(L, U, I, e)
    assert abs(1j * w * L * I + e) == pytest.approx(U, rel=1e-12)
    assert current_loop_bandwidth_rad_s(L, U, I, 50.0) == 0.0


def test_bandwidth_at_rated_current_is_the_slew_rate_lag_of_the_control_laws():
    """At e' = 0 and I_r = F_r/KΦ: ω_a = U KΦ/(L F_r) (a first-order lag's initial slope at the bus ramp U/L)."""
    kphi, L, U, Fr = 31.57, 5e-3, 50.0, 1000.0
    assert current_loop_bandwidth_rad_s(L, U, Fr / kphi) == pytest.approx(U * kphi / (L * Fr), rel=1e-12)
    assert current_loop_bandwidth_rad_s(L, 2 * U, Fr / kphi) == pytest.approx(2 * current_loop_bandwidth_rad_s(L, U, Fr / kphi))


@pytest.mark.parametrize("L", [5e-3, 15e-3])
def test_bandwidth_predicts_loss_of_tracking_in_the_exact_simulation(L):
    """At constant speed the commutated reference is a sinusoid of v/(2τ) Hz with the back-EMF in
    phase: the bridge tracks while current_bandwidth_hz(v) > v/(2τ), and loses the band just above."""
    act = TwoPhaseActuator(ACT.force_constant, ACT.resistance, L, ACT.pole_pitch)
    I = 25.0
    v_star = brentq(lambda v: current_bandwidth_hz(act, BR, I, v) - v / (2 * act.pole_pitch), 0.01, 1.6)
    T = 2 * act.pole_pitch / v_star  # one electrical period
    ok = simulate_drive(act, BR, force_reference=I * act.force_constant, speed=0.95 * v_star, duration=T)
    bad = simulate_drive(act, BR, force_reference=I * act.force_constant, speed=1.05 * v_star, duration=T)
    assert ok.tracking_error <= BR.band * 1.02
    assert bad.tracking_error > BR.band * 1.5


def test_ripple_on_the_body():
    assert ripple_force_amplitude(ACT, BR) == pytest.approx(ACT.force_constant * 0.5 * math.sqrt(2))
    r = ripple_body_acceleration(ACT, BR)
    assert r["frequency"] == pytest.approx(5000.0, rel=0.01)
    # far above the wheel hop the body responds as a free mass
    assert r["acceleration"] == pytest.approx(r["force"] / TABLE_I.sprung_mass, rel=1e-4)


@pytest.mark.parametrize("call, name", [
    (lambda: voltage_budget(ACT, float("nan"), 0.0), "current"),
    (lambda: voltage_budget(ACT, 1.0, 0.0, supply_voltage=0), "supply_voltage"),
    (lambda: voltage_budget("act", 1.0, 0.0), "actuator"),
    (lambda: current_bandwidth_hz(ACT, BR, 0.0), "current"),
    (lambda: current_bandwidth_hz(ACT, "br", 1.0), "bridge"),
    (lambda: current_loop_bandwidth_rad_s(0.0, 50.0, 1.0), "inductance"),
    (lambda: current_loop_bandwidth_rad_s(5e-3, 50.0, 1.0, float("inf")), "opposing_voltage"),
    (lambda: ripple_body_acceleration(ACT, BR, frequency=-1.0), "frequency"),
])
def test_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()
