"""The 7-DOF car and its road inputs against closed forms: decoupled modes, quarter cars, the wheelbase filter,
the isotropic coherence and the W_e weighting."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from suspension.vehicle import comfort
from suspension.vehicle.comfort_rotational import SEAT_FACTORS, seat_value, we_gain
from suspension.vehicle.full_car import (
    DEFAULT_CAR,
    PARAMETERS,
    FullCar,
    deflection_map,
    manoeuvre_loads,
    mass_matrix,
    natural_frequencies,
    state_space,
    stiffness_matrix,
)
from suspension.vehicle.quarter_car import state_space as quarter_state_space
from suspension.vehicle.response import frequency_response
from suspension.vehicle.two_track import SCENARIOS, isotropic_coherence, manoeuvre_inputs, two_track_road


def decoupled_car(**extra) -> FullCar:
    """Equal axles, equal tracks, no bars, dynamic index 1 and roll inertia m (t/2)²: every corner's mass
    matrix entry is a quarter of the body."""
    t = 1.57
    c = DEFAULT_CAR.with_(track_front=t, track_rear=t, bar_front=0.0, bar_rear=0.0)
    return c.with_(pitch_inertia=c.sprung_mass * c.cg_to_front * c.cg_to_rear,
                   roll_inertia=c.sprung_mass * (t / 2) ** 2, **extra)


def quarter_car_frequencies(ms: float, mu: float, ks: float, kt: float) -> np.ndarray:
    """Roots of m_s m_u λ² - (m_s(k_s + k_t) + m_u k_s) λ + k_s k_t = 0, as Hz."""
    b = ms * (ks + kt) + mu * ks
    disc = math.sqrt(b * b - 4 * ms * mu * ks * kt)
    lam = np.array([(b - disc), (b + disc)]) / (2 * ms * mu)
    return np.sqrt(lam) / (2 * math.pi)


def damped(car: FullCar, b: float) -> np.ndarray:
    """The plant's A with a damper b (N·s/m) in every corner."""
    p = state_space(car)
    P = deflection_map(car)
    A = p.A.copy()
    A[7:, 7:] -= np.diag(1 / np.diag(mass_matrix(car))) @ P.T @ (b * P)
    return A


def test_default_car_parameters_each_have_a_source_and_basis():
    for name, (value, unit, source, basis) in PARAMETERS.items():
        assert getattr(DEFAULT_CAR, name) == value and unit and source and basis in ("given", "design")
    assert DEFAULT_CAR.sprung_mass == 4 * 290.0


@pytest.mark.parametrize("name,value", [("sprung_mass", -1.0), ("anti_pitch", 1.5), ("cg_to_front", 3.0),
                                        ("roll_centre_front", 0.9), ("track_rear", float("nan"))])
def test_bad_parameters_raise_naming_them(name, value):
    with pytest.raises(ValueError, match=name):
        DEFAULT_CAR.with_(**{name: value})
    with pytest.raises(ValueError, match="unknown"):
        DEFAULT_CAR.with_(mass=1.0)


def test_decoupled_car_modes_are_the_quarter_cars_and_the_warp_hop():
    """Hand-derived: with a quarter of the body's mass matrix over each corner and no bars, heave, pitch and
    roll each behave as the Table I quarter car (its two frequencies, three times each), and the warp mode of
    the wheels (FL, RR against FR, RL) leaves the body still at √((k_s + k_t)/m_u)."""
    c = decoupled_car()
    q = quarter_car_frequencies(290.0, 59.0, 16_812.0, 190_000.0)
    hop = math.sqrt((16_812.0 + 190_000.0) / 59.0) / (2 * math.pi)
    expected = np.sort(np.r_[[q[0]] * 3, [q[1]] * 3, hop])
    assert natural_frequencies(c) == pytest.approx(expected, rel=1e-9)


def test_body_modes_on_rigid_tyres_match_the_two_by_two_closed_forms():
    """With nearly rigid tyres, heave–pitch is the 2×2 problem of the springs about the CG and roll is
    √(K_φ/I_x), K_φ = k_f t_f²/2 + k_r t_r²/2 + the bars (default car, bars included, CG moved forward)."""
    c = DEFAULT_CAR.with_(tyre_stiffness=1e9, cg_to_front=1.2, spring_rear=20_000.0)
    kf, kr, a, b = c.spring_front, c.spring_rear, c.cg_to_front, c.cg_to_rear
    K = np.array([[2 * kf + 2 * kr, -2 * kf * a + 2 * kr * b], [-2 * kf * a + 2 * kr * b, 2 * kf * a * a + 2 * kr * b * b]])
    m, I = c.sprung_mass, c.pitch_inertia
    tr, det = K[0, 0] / m + K[1, 1] / I, (K[0, 0] * K[1, 1] - K[0, 1] ** 2) / (m * I)
    lam = np.array([tr / 2 - math.sqrt(tr * tr / 4 - det), tr / 2 + math.sqrt(tr * tr / 4 - det)])
    kphi = kf * c.track_front ** 2 / 2 + kr * c.track_rear ** 2 / 2 + c.bar_front + c.bar_rear
    expected = np.sort(np.r_[np.sqrt(lam), math.sqrt(kphi / c.roll_inertia)]) / (2 * math.pi)
    assert natural_frequencies(c)[:3] == pytest.approx(expected, rel=2e-4)


def test_front_axle_of_a_decoupled_car_responds_as_the_quarter_car():
    """Same road under both front wheels only, a damper b_s per corner: the front corner's body and wheel
    follow the Table I passive quarter car exactly, and the rear body corners stay still."""
    c = decoupled_car()
    A = damped(c, c.damping)
    p = state_space(c)
    f = np.array([0.5, 1.2, 3.0, 9.0, 20.0])
    s = 2j * math.pi * f
    u = np.array([1.0, 1.0, 0.0, 0.0, 0.0, 0.0])
    X = np.linalg.solve(s[:, None, None] * np.eye(14)[None] - A[None],
                        np.broadcast_to(p.B_w @ u, (f.size, 14))[..., None])[..., 0]
    zs_front = X[:, 0] - c.corner_x[0] * X[:, 1]
    zs_rear = X[:, 0] - c.corner_x[2] * X[:, 1]
    qc = quarter_state_space(c.corner(0), "passive")
    assert zs_front == pytest.approx(frequency_response(qc, f, "z_s"), rel=1e-9, abs=1e-12)
    assert X[:, 3] == pytest.approx(frequency_response(qc, f, "z_u"), rel=1e-9, abs=1e-12)
    assert np.abs(zs_rear).max() < 1e-10


def test_symmetric_car_braking_loads_no_roll():
    """A left–right symmetric car: the braking load has no roll moment and the static solution has no roll."""
    E = manoeuvre_loads(DEFAULT_CAR)
    assert E[2, 1] == 0.0
    q = np.linalg.solve(stiffness_matrix(DEFAULT_CAR), E[:, 1] * (-0.8 * 9.81))
    assert abs(q[2]) < 1e-15 and q[1] > 0  # nose down


@pytest.mark.parametrize("speed", [10.0, 25.0])
def test_wheelbase_filter_zeros_pitch_at_k_V_over_L_and_heave_at_odd_half_multiples(speed):
    """Identical tracks and a car with a = b and equal axles: front and rear inputs Z and Z e^{-jωL/V}. The
    pitch input ∝ 1 - e^{-jωL/V} vanishes at f = kV/L; the heave input ∝ 1 + e^{-jωL/V} at f = (k + ½)V/L."""
    c = DEFAULT_CAR.with_(track_rear=DEFAULT_CAR.track_front)
    A = damped(c, c.damping)
    p = state_space(c)
    L = c.wheelbase
    road = two_track_road("C", speed, c, coherence=1.0)

    def response(f):
        f = np.atleast_1d(f)
        lag = np.exp(-2j * math.pi * f * L / speed)
        u = np.zeros((f.size, 6), dtype=complex)
        u[:, :2], u[:, 2:4] = 1.0, lag[:, None]
        s = 2j * math.pi * f
        X = np.linalg.solve(s[:, None, None] * np.eye(14)[None] - A[None], (p.B_w @ u.T).T[..., None])[..., 0]
        return np.abs(X[:, 0]), np.abs(X[:, 1])

    k = np.arange(1, 4)
    heave_ref, pitch_ref = response(0.25 * speed / L)
    _, pitch = response(k * speed / L)
    heave, _ = response((k + 0.5) * speed / L)
    assert np.all(pitch < 1e-9 * pitch_ref) and np.all(heave < 1e-9 * heave_ref)
    Z = road.corner_phasors(c)
    assert Z[2] == pytest.approx(Z[0] * np.exp(-2j * math.pi * road.frequencies * L / speed))
    assert Z[1] == pytest.approx(Z[0])


def test_isotropic_coherence_matches_the_integral_of_the_two_dimensional_spectrum():
    """ρ(n) = ∫ (n² + m²)^{-3/2} cos(2π m B) dm / ∫ (n² + m²)^{-3/2} dm for waviness 2, integrated numerically."""
    B = 1.57
    for n in (0.02, 0.1, 0.3, 1.0):
        num = quad(lambda m, n=n: (n * n + m * m) ** -1.5, 0, np.inf, weight="cos", wvar=2 * math.pi * B)[0]
        den = quad(lambda m, n=n: (n * n + m * m) ** -1.5, 0, np.inf)[0]
        assert isotropic_coherence(np.array([n]), B)[0] == pytest.approx(num / den, rel=1e-6)
    assert isotropic_coherence(np.array([0.0]), B)[0] == 1.0


def test_right_track_keeps_the_class_psd_and_the_stated_coherence():
    road = two_track_road("C", 20.0, coherence=0.4, count=200)
    S = road.spectral_matrix(DEFAULT_CAR)
    a2 = road.left.amplitude ** 2
    assert S[:, 1, 1].real == pytest.approx(a2) and S[:, 0, 1].real == pytest.approx(0.4 * a2)
    with pytest.raises(ValueError, match="coherence"):
        two_track_road(coherence=1.5)


def test_we_weights_angular_velocity_above_one_hertz_half_as_much_as_wd():
    """W_e and W_d share the band limits; their a–v transitions at 1 and 2 Hz make W_e/W_d → 1/2 above
    a few hertz (both ∝ 1/f there), and both → 1 between the band limit and the transition."""
    f = np.array([8.0, 12.0, 20.0])
    assert we_gain(f) / comfort.weighting_gain(f, "Wd") == pytest.approx(0.5, rel=0.02)
    assert we_gain(np.array([12.0])) * 12.0 == pytest.approx(we_gain(np.array([24.0])) * 24.0, rel=0.03)


def test_seat_value_combines_axes_with_the_iso_factors():
    assert seat_value(0.3, 0.4, 0.5) == pytest.approx(math.sqrt(0.09 + (0.63 * 0.4) ** 2 + (0.4 * 0.5) ** 2))
    assert SEAT_FACTORS["roll"] == 0.63 and SEAT_FACTORS["pitch"] == 0.40


def test_bump_reaches_the_rear_left_wheel_a_wheelbase_later():
    m = SCENARIOS["bump"]
    t = np.arange(3000) / 1000
    w = manoeuvre_inputs(m, DEFAULT_CAR, t)
    lag = DEFAULT_CAR.wheelbase / m.speed
    assert t[np.argmax(w[:, 2])] - t[np.argmax(w[:, 0])] == pytest.approx(lag, abs=2e-3)
    assert np.all(w[:, [1, 3]] == 0) and w[:, 0].max() == pytest.approx(0.03, rel=1e-3)
