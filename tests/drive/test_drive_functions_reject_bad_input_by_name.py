"""Hypothesis over the public drive functions: valid strategies that reach the computation (and must
give finite results), invalid ones (a ValueError naming the parameter), all under a time cap."""

import math
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension import table_iii_road
from suspension.drive.converter import (
    HysteresisBridge,
    TwoPhaseActuator,
    electrical_angle,
    max_switching_frequency,
    phase_references,
    simulate_drive,
    simulate_fixed_step,
    switching_frequency,
)
from suspension.drive.losses import DEVICES, bridge_loss
from suspension.system.closed_loop import simulate_loop

CAP_S = 10.0
"""CPU seconds one call may take (process time: robust to other load on a shared machine)."""
REACHED = {"drive": [0, 0], "loop": [0, 0], "fixed": [0, 0]}
SETTINGS = dict(deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])

actuators = st.builds(TwoPhaseActuator, force_constant=st.floats(5.0, 60.0), resistance=st.floats(0.05, 2.0),
                      inductance=st.floats(1e-3, 20e-3), pole_pitch=st.floats(0.02, 0.1))
bridges = st.builds(HysteresisBridge, supply_voltage=st.floats(10.0, 200.0), band=st.floats(0.1, 2.0))
bad_values = st.sampled_from([0.0, -1.0, float("nan"), float("inf"), "x", None])


def _timed(fn):
    t0 = time.process_time()
    out = fn()
    assert time.process_time() - t0 < CAP_S
    return out


@settings(max_examples=40, **SETTINGS)
@given(actuators, bridges, st.floats(-2000.0, 2000.0), st.floats(-1.5, 1.5), st.floats(1e-3, 4e-3))
def test_simulate_drive_valid(act, br, force, speed, duration):
    REACHED["drive"][1] += 1
    try:
        r = _timed(lambda: simulate_drive(act, br, force_reference=force, speed=speed, duration=duration))
    except ValueError as err:  # a stated work limit: must say which knobs to turn
        assert "band" in str(err) and "duration" in str(err)
        return
    REACHED["drive"][0] += 1
    for x in (r.i_a, r.i_b, r.force, r.u_a):
        assert np.all(np.isfinite(x))
    assert math.isfinite(r.max_device_frequency)
    # eq. (25) bounds every device (slowly varying reference at constant speed), 2 % for the θ drift
    assert r.max_device_frequency <= 1.02 * max_switching_frequency(br.supply_voltage, br.band, act.inductance)


@settings(max_examples=30, **SETTINGS)
@given(actuators, bridges, st.floats(0.005, 0.05), st.sampled_from([1, 2, 3]))
def test_simulate_loop_valid(act, br, duration, case):
    REACHED["loop"][1] += 1
    try:
        r = _timed(lambda: simulate_loop(actuator=act, bridge=br, road=table_iii_road(case), duration=duration))
    except ValueError as err:
        assert "duration" in str(err)
        return
    REACHED["loop"][0] += 1
    assert all(np.all(np.isfinite(x)) for x in (r.z_s, r.i_a, r.force, r.i_bat))
    assert all(math.isfinite(v) for v in r.energy().values())


@settings(max_examples=15, **SETTINGS)
@given(actuators, bridges, st.floats(-1000.0, 1000.0), st.floats(-1.0, 1.0), st.floats(1e-7, 1e-5))
def test_simulate_fixed_step_valid(act, br, force, speed, dt):
    REACHED["fixed"][1] += 1
    r = _timed(lambda: simulate_fixed_step(act, br, force_reference=force, speed=speed, duration=2e-3, dt=dt))
    REACHED["fixed"][0] += 1
    assert np.all(np.isfinite(r.i_a)) and np.all(np.isfinite(r.force))


@settings(max_examples=60, **SETTINGS)
@given(st.floats(-100.0, 100.0), st.floats(0.0, 1e6), st.floats(1.0, 100.0), st.sampled_from(["igbt", "mosfet"]))
def test_bridge_loss_valid(i, f, U, dev):
    p = bridge_loss(i, f, U, DEVICES[dev])
    assert np.isfinite(p) and p >= 0


@settings(max_examples=60, **SETTINGS)
@given(st.floats(1.0, 500.0), st.floats(0.01, 5.0), st.floats(1e-4, 0.1), st.floats(-600.0, 600.0))
def test_switching_frequency_never_exceeds_eq_25(U, di, L, e):
    f = switching_frequency(U, di, L, e)
    assert 0.0 <= f <= max_switching_frequency(U, di, L) * (1 + 1e-12)


@settings(max_examples=40, **SETTINGS)
@given(st.floats(-1e4, 1e4), st.floats(-0.2, 0.2), st.floats(1.0, 100.0))
def test_commutation_valid(force, x, k):
    th = electrical_angle(x, 0.05)
    ia, ib = phase_references(force, th, k)
    assert math.isclose(k * (ia * math.sin(th) + ib * math.cos(th)), force, rel_tol=1e-9, abs_tol=1e-9)


PARAMS = {
    "force_constant": lambda v: TwoPhaseActuator(force_constant=v),
    "resistance": lambda v: TwoPhaseActuator(resistance=v),
    "inductance": lambda v: TwoPhaseActuator(inductance=v),
    "pole_pitch": lambda v: TwoPhaseActuator(pole_pitch=v),
    "supply_voltage": lambda v: HysteresisBridge(supply_voltage=v),
    "band": lambda v: HysteresisBridge(band=v),
    "duration": lambda v: simulate_drive(duration=v),
    "dt": lambda v: simulate_fixed_step(dt=v, duration=1e-3),
    "bus_voltage": lambda v: bridge_loss(1.0, 5e3, v, DEVICES["igbt"]),
    "sample_time": lambda v: simulate_loop(sample_time=v, duration=0.01),
    "max_step": lambda v: simulate_loop(max_step=v, duration=0.01),
}
FINITE_ONLY = {  # where any finite value is allowed: only NaN, inf and non-numbers are invalid
    "force_reference": lambda v: simulate_drive(force_reference=v, duration=1e-3),
    "speed": lambda v: simulate_drive(speed=v, duration=1e-3),
    "theta0": lambda v: simulate_drive(theta0=v, duration=1e-3),
}


@settings(max_examples=120, **SETTINGS)
@given(st.sampled_from(sorted(PARAMS)), bad_values)
def test_invalid_positive_parameters_name_themselves(name, value):
    with pytest.raises(ValueError, match=name):
        _timed(lambda: PARAMS[name](value))


@settings(max_examples=40, **SETTINGS)
@given(st.sampled_from(sorted(FINITE_ONLY)), st.sampled_from([float("nan"), float("inf"), -float("inf"), "x", None]))
def test_invalid_finite_parameters_name_themselves(name, value):
    with pytest.raises(ValueError, match=name):
        _timed(lambda: FINITE_ONLY[name](value))


def test_valid_strategies_reach_the_computation():
    """Runs last in this module: ≥ 90 % of the valid examples must have reached the simulation."""
    for name, (reached, total) in REACHED.items():
        assert total > 0 and reached / total >= 0.9, (name, reached, total)
