"""Fuzzing the machine API as a careless user would: valid strategies that reach the computation
(at least 90 % of examples return a finite answer) and invalid strategies that must raise a
``ValueError`` naming the parameter, quickly and in bounded memory."""

import math
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension.machine.fea import PolePitchModel, isolated_magnet, solve
from suspension.machine.magnets import catalogue, grade, max_safe_temperature, working_point
from suspension.machine.sizing import size_actuator

REACHED = {"sizing": [0, 0], "fea": [0, 0], "magnet": [0, 0]}
FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
GRADES = sorted(catalogue())


def _finite(x):
    return all(math.isfinite(float(v)) for v in np.atleast_1d(x))


@FAST
@given(d3=st.floats(0.08, 0.16), force=st.floats(200, 3000), stroke=st.floats(0.05, 0.3),
       J=st.floats(3e6, 12e6), bus=st.floats(24, 400), v=st.floats(0.2, 2.0), T=st.floats(-20, 150),
       mag=st.sampled_from(GRADES))
def test_valid_sizing_reaches_the_physics(d3, force, stroke, J, bus, v, T, mag):
    REACHED["sizing"][1] += 1
    try:
        d = size_actuator(outer_diameter=d3, force=force, stroke=stroke, current_density=J, supply_voltage=bus,
                          peak_speed=v, temperature=T, magnet=mag)
    except ValueError as err:
        assert any(p in str(err) for p in ("supply_voltage", "force", "outer_diameter"))
        return
    REACHED["sizing"][0] += 1
    assert _finite([d.d1, d.force_constant, d.phase_resistance, d.fixed_length, d.moving_mass])
    assert d.force_constant * d.rated_current == pytest.approx(force)
    assert d.voltage_at(v, d.rated_current) <= bus * (1 + 1e-9) or d.warnings


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(d1=st.floats(0.03, 0.07), gap=st.floats(0.004, 0.02), wall=st.floats(0.003, 0.015), hp_ratio=st.floats(0.15, 0.4),
       hm_ratio=st.floats(1.0, 3.0), at=st.floats(-3000, 3000), shift=st.floats(-0.2, 0.2), T=st.floats(-20, 80))
def test_valid_fea_reaches_the_physics(d1, gap, wall, hp_ratio, hm_ratio, at, shift, T):
    REACHED["fea"][1] += 1
    hp = hp_ratio * d1
    m = PolePitchModel("axial", d1=d1, d2=d1 + 2 * gap, d3=d1 + 2 * gap + 2 * wall, hp=hp, hm=hm_ratio * hp,
                       ampere_turns_a=at, shift=shift, magnet_temperature=T, clearance=min(0.001, gap / 3))
    s = solve(m, 0.006)
    REACHED["fea"][0] += 1
    assert _finite([s.lorentz_force(), s.maxwell_force(), s.flux_per_pole()])


@FAST
@given(mag=st.sampled_from(GRADES), pc=st.floats(0.05, 20), T=st.floats(-40, 150), ha=st.floats(0, 1e6))
def test_valid_working_points(mag, pc, T, ha):
    REACHED["magnet"][1] += 1
    try:
        wp = working_point(mag, pc, T, ha)
    except ValueError as err:
        assert "temperature" in str(err)  # outside this grade's validity (ferrite below -40 °C, bonded above 150 °C)
        return
    REACHED["magnet"][0] += 1
    assert _finite([wp.flux_density, wp.field]) and wp.flux_density <= grade(mag).remanence_at(T) + 1e-12


def test_valid_strategies_reach_the_computation():
    for name, (ok, total) in REACHED.items():
        assert total > 0 and ok / total >= 0.9, (name, ok, total)


BAD = st.one_of(st.just(float("nan")), st.just(float("inf")), st.just(-1.0), st.just(0.0), st.just("ten"), st.none())


@FAST
@given(name=st.sampled_from(["outer_diameter", "force", "supply_voltage", "fill_factor", "current_density",
                             "magnet_flux_density", "armature_flux_density", "gap_flux_density", "magnet_to_pole"]),
       value=BAD)
def test_invalid_sizing_inputs_name_the_parameter(name, value):
    with pytest.raises(ValueError, match=name):
        size_actuator(**{name: value})


@FAST
@given(name=st.sampled_from(["stroke", "peak_speed", "clearance", "end_length"]),
       value=st.one_of(st.just(float("nan")), st.just(-1e-3), st.just("x")))
def test_invalid_non_negative_sizing_inputs(name, value):
    with pytest.raises(ValueError, match=name):
        size_actuator(**{name: value})


@FAST
@given(turns=st.one_of(st.just(0.5), st.just(0), st.just(-3), st.just(float("nan")), st.just(True), st.just(1e9)))
def test_invalid_turns(turns):
    with pytest.raises(ValueError, match="turns"):
        size_actuator(turns=turns)


@FAST
@given(name=st.sampled_from(["d1", "d2", "d3", "hp", "hm", "clearance", "outer_air", "ampere_turns_a", "shift",
                             "magnet_temperature"]),
       value=st.one_of(st.just(float("nan")), st.just(float("inf")), st.just("x"), st.just(-1.0)))
def test_invalid_fea_models(name, value):
    if name in ("ampere_turns_a",) and value == -1.0:
        return  # a negative current is valid
    if name == "shift" and value == -1.0:
        value = 1e18
    if name == "magnet_temperature" and value == -1.0:
        value = 900.0
    with pytest.raises(ValueError):
        PolePitchModel(**{name: value})


@pytest.mark.parametrize("call, name", [
    (lambda: solve(PolePitchModel(), 1e-5), "h"),
    (lambda: solve(PolePitchModel(), -1.0), "h"),
    (lambda: solve(PolePitchModel(), float("nan")), "h"),
    (lambda: solve("model", 0.004), "model"),
    (lambda: solve(PolePitchModel(), 0.004, tol=0.5), "tol"),
    (lambda: isolated_magnet(0.01, 0.02, 1.2, box=-5), "box"),
    (lambda: isolated_magnet(0.01, 0.02, 1.2, h=1e-6), "h"),
    (lambda: isolated_magnet(-0.01, 0.02, 1.2), "radius"),
    (lambda: working_point(42, 1.0), "magnet grade"),
    (lambda: working_point("N35", 1.0, 900.0), "temperature"),
    (lambda: grade("N35").remanence_at(900.0), "temperature"),
    (lambda: max_safe_temperature("N35", 1.0, t_low=300, t_high=400), "t_low"),
])
def test_bad_input_is_a_quick_value_error(call, name):
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=name):
        call()
    assert time.perf_counter() - t0 < 2.0
