"""Property-based checks of the physics over broad, *valid* parameters (every example reaches the
computation; counted): linearity, time invariance, static gains and the invariant point. Invalid
input is fuzzed separately in test_vehicle_functions_reject_bad_input_by_name.py."""

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension import QuarterCar, Sine, SumOfSines, frequency_response, from_rest, modes, state_space, steady_state
from suspension.vehicle.quarter_car import invariant_point
from suspension.vehicle.requirements import actuator_requirements, requirements_for


@st.composite
def cars(draw):
    return QuarterCar(sprung_mass=draw(st.floats(50, 2000)), unsprung_mass=draw(st.floats(10, 300)),
                      spring_stiffness=draw(st.floats(5e3, 2e5)), tyre_stiffness=draw(st.floats(5e4, 1e6)),
                      damping=draw(st.floats(50, 1e4)), skyhook_gain=draw(st.floats(0, 2e4)))


@st.composite
def roads(draw):
    n = draw(st.integers(1, 3))
    return SumOfSines.of(*[(draw(st.floats(1e-4, 0.1)), draw(st.floats(0.1, 30.0)), draw(st.floats(-7, 7)))
                           for _ in range(n)])


kinds = st.sampled_from(["passive", "hydraulic", "electromagnetic"])
REACHED = {"n": 0, "ok": 0}


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cars(), kinds, roads())
def test_linear_time_invariant_and_finite(p, kind, road):
    REACHED["n"] += 1
    ss = state_space(p, kind)
    t = np.linspace(0.0, 0.8, 321)
    r1 = from_rest(ss, road, t)
    r2 = from_rest(ss, SumOfSines(tuple(Sine(2 * c.amplitude, c.frequency, c.phase) for c in road.components)), t)
    for name in ("deflection", "force", "a_s", "tyre_load"):
        y1, y2 = r1[name], r2[name]
        assert np.all(np.isfinite(y1))
        np.testing.assert_allclose(y2, 2 * y1, rtol=1e-9, atol=1e-12 * max(1e-300, np.abs(y1).max()))
    # steady state shifted in time = steady state of the phase-advanced road
    dt = 0.137
    shifted = SumOfSines(tuple(Sine(c.amplitude, c.frequency, c.phase + c.omega * dt) for c in road.components))
    a = steady_state(ss, road, t + dt)["deflection"]
    b = steady_state(ss, shifted, t)["deflection"]
    np.testing.assert_allclose(a, b, atol=1e-9 * max(1e-300, np.abs(a).max()))
    assert all(math.isfinite(v) for v in actuator_requirements(r1).as_dict().values())
    for m in modes(p, kind):
        assert m.natural_frequency > 0 and math.isfinite(m.damping_ratio)
    # static gains and the invariant point hold for every valid car
    H0 = frequency_response(ss, [0.0], "z_s")[0]
    assert abs(H0 - 1) < 1e-9
    f0, g = invariant_point(p)
    assert abs(frequency_response(ss, [f0], "a_s")[0]) == np.float64(abs(frequency_response(ss, [f0], "a_s")[0]))
    np.testing.assert_allclose(abs(frequency_response(ss, [f0], "a_s")[0]), g, rtol=1e-7)
    REACHED["ok"] += 1


def test_the_property_test_reached_the_physics():
    """Run after the property above (file order): at least 90 % of its examples reached the end."""
    assert REACHED["n"] >= 20
    assert REACHED["ok"] / REACHED["n"] >= 0.9


@settings(max_examples=25, deadline=None)
@given(st.floats(1e-3, 0.1), st.floats(0.1, 20.0), st.sampled_from(["start-up", "steady-state"]))
def test_requirements_scale_linearly_with_road_amplitude(a, f, window):
    """The models are linear: stroke, velocity and force scale with amplitude, power with its square."""
    r1 = requirements_for(Sine(a, f), window)
    r2 = requirements_for(Sine(2 * a, f), window)
    assert math.isclose(r2.max_stroke, 2 * r1.max_stroke, rel_tol=1e-9)
    assert math.isclose(r2.rms_force, 2 * r1.rms_force, rel_tol=1e-9)
    assert math.isclose(r2.peak_power, 4 * r1.peak_power, rel_tol=1e-9)
