"""Quarter-car models: parameters, state-space form, resonances (paper eqs (1)–(8))."""

import math

import numpy as np
import pytest

from suspension import TABLE_I, QuarterCar, frequency_response, modes, state_space, uncoupled_frequencies
from suspension.vehicle.quarter_car import KINDS


@pytest.mark.parametrize("name", ["sprung_mass", "unsprung_mass", "spring_stiffness", "tyre_stiffness"])
@pytest.mark.parametrize("bad", [-1.0, 0.0, float("nan"), float("inf"), "heavy"])
def test_bad_mass_or_stiffness_is_rejected_by_name(name, bad):
    with pytest.raises(ValueError, match=name):
        QuarterCar(**{name: bad})


@pytest.mark.parametrize("name", ["damping", "skyhook_gain", "friction_force"])
def test_negative_gains_rejected_zero_allowed(name):
    with pytest.raises(ValueError, match=name):
        QuarterCar(**{name: -1.0})
    assert getattr(QuarterCar(**{name: 0.0}), name) == 0.0


def test_unknown_parameter_and_kind():
    with pytest.raises(ValueError, match="unknown quarter-car parameter"):
        TABLE_I.with_(mass=3)
    with pytest.raises(ValueError, match="kind"):
        state_space(TABLE_I, "pneumatic")


def test_table_i_defaults():
    p = TABLE_I
    assert (p.sprung_mass, p.unsprung_mass, p.spring_stiffness, p.tyre_stiffness, p.damping, p.skyhook_gain) == (
        290.0, 59.0, 16812.0, 190000.0, 1000.0, 3000.0)


def test_uncoupled_frequencies_eqs_7_8():
    fs, fu = uncoupled_frequencies(TABLE_I)
    assert fs == pytest.approx(math.sqrt(16812 / 290) / (2 * math.pi), rel=1e-12)
    assert fu == pytest.approx(math.sqrt(190000 / 59) / (2 * math.pi), rel=1e-12)
    assert fs == pytest.approx(1.2118, abs=1e-4) and fu == pytest.approx(9.0317, abs=1e-4)


def test_undamped_modes_match_two_dof_closed_form():
    p = TABLE_I.with_(damping=0.0, skyhook_gain=0.0)
    ms, mu, ks, kt = p.sprung_mass, p.unsprung_mass, p.spring_stiffness, p.tyre_stiffness
    # det(K - w^2 M) = 0: ms mu w^4 - (ks (ms + mu) + kt ms) w^2 + ks kt = 0
    roots = np.sort(np.roots([ms * mu, -(ks * (ms + mu) + kt * ms), ks * kt]).real)
    expected = np.sqrt(roots) / (2 * math.pi)
    got = [m.natural_frequency for m in modes(p, "passive")]
    np.testing.assert_allclose(got, expected, rtol=1e-10)
    assert all(abs(m.damping_ratio) < 1e-9 for m in modes(p, "passive"))


def test_skyhook_damping_ratio_of_body_mode():
    """Body mode of the active car is close to a single-DOF body with damping b_s + C."""
    body = max(modes(TABLE_I, "electromagnetic"), key=lambda m: m.sprung_share)
    zeta_1dof = (TABLE_I.damping + TABLE_I.skyhook_gain) / (2 * math.sqrt(TABLE_I.spring_stiffness * TABLE_I.sprung_mass))
    assert body.damping_ratio == pytest.approx(zeta_1dof, rel=0.05)


def test_hydraulic_without_friction_equals_electromagnetic():
    a = state_space(TABLE_I, "hydraulic")
    b = state_space(TABLE_I, "electromagnetic")
    np.testing.assert_array_equal(a.A, b.A)
    np.testing.assert_array_equal(a.B, b.B)
    # the EM actuator force is the hydraulic actuator force plus the damper force
    k = a.output_index("force")
    np.testing.assert_allclose(b.C[k] - a.C[k], [0, 0, -TABLE_I.damping, TABLE_I.damping])


@pytest.mark.parametrize("kind", ["passive", "hydraulic", "electromagnetic"])
def test_static_gains(kind):
    ss = state_space(TABLE_I, kind)
    # a constant road lift moves both masses by the same amount, no deflection, no force
    assert frequency_response(ss, [0.0], "z_s")[0] == pytest.approx(1.0)
    assert frequency_response(ss, [0.0], "z_u")[0] == pytest.approx(1.0)
    assert abs(frequency_response(ss, [0.0], "deflection")[0]) < 1e-12
    assert abs(frequency_response(ss, [0.0], "tyre_load")[0]) < 1e-9


@pytest.mark.parametrize("kind", KINDS)
def test_acceleration_is_velocity_derivative(kind):
    ss = state_space(TABLE_I, kind)
    f = np.array([0.5, 1.2, 9.0, 20.0])
    s = 2j * np.pi * f
    for inp in ss.inputs:
        np.testing.assert_allclose(frequency_response(ss, f, "a_s", inp), s * frequency_response(ss, f, "v_s", inp), rtol=1e-10)
        np.testing.assert_allclose(frequency_response(ss, f, "v_u", inp), s * frequency_response(ss, f, "z_u", inp), rtol=1e-10)


def test_plant_force_input_passes_to_force_output():
    ss = state_space(TABLE_I, "plant")
    assert frequency_response(ss, [3.0], "force", "F")[0] == pytest.approx(1.0)
    # a static force F compresses the spring by -F/ks in series with the tyre ... deflection = F/ks
    assert frequency_response(ss, [0.0], "deflection", "F")[0].real == pytest.approx(1 / TABLE_I.spring_stiffness)


def test_frequency_response_rejects_bad_input():
    ss = state_space()
    with pytest.raises(ValueError, match="frequencies"):
        frequency_response(ss, [-1.0])
    with pytest.raises(ValueError, match="output"):
        frequency_response(ss, [1.0], "speed")
    with pytest.raises(ValueError, match="input"):
        frequency_response(ss, [1.0], "a_s", "voltage")
