"""Full-car controllers and loops: the LQR against another solver, the quarter cars inside the full car, the
road-power invariant per corner, energy balance, braking without roll, levelling feedforward, and the time
integration against the exact phasors."""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

from suspension.system.full_car_control import (
    CONTROLLERS,
    CarLQRWeights,
    close_loop,
    frequency_response,
    full_car_controller,
    is_stable,
    lqr_cost,
    lqr_design,
    lqr_model,
)
from suspension.system.full_car_eval import default_drive, evaluate_manoeuvre, periodic_inputs, simulate
from suspension.vehicle.full_car import CORNERS, DEFAULT_CAR
from suspension.vehicle.quarter_car import state_space as quarter_state_space
from suspension.vehicle.response import frequency_response as quarter_response
from suspension.vehicle.road import ISO8608_CLASSES, ISO8608_N0
from suspension.vehicle.two_track import Manoeuvre, manoeuvre_inputs, two_track_road

DRIVE = default_drive()


def test_lqr_gain_matches_python_control():
    A, B, _, _, _ = lqr_model(DEFAULT_CAR)
    Q, R, N = lqr_cost(DEFAULT_CAR, CarLQRWeights())
    K_ct, _, _ = ct.lqr(A, B, Q, R, N)
    assert lqr_design(DEFAULT_CAR) == pytest.approx(np.asarray(K_ct), rel=1e-6, abs=1e-6)


@pytest.mark.parametrize("name", CONTROLLERS)
def test_every_loop_is_stable_with_the_actuator_lag(name):
    assert is_stable(close_loop(DEFAULT_CAR, full_car_controller(name), DRIVE.bandwidth))


@pytest.mark.parametrize("name,kind", [("passive", "passive"), ("skyhook", "electromagnetic")])
def test_front_corner_of_a_decoupled_car_is_the_quarter_car_under_its_law(name, kind):
    """No bars, dynamic index 1, equal tracks, ideal actuators, the same road under both front wheels: the
    front corner obeys the Table I quarter car with the same law (passive damper, or paper law (6))."""
    t = 1.57
    c = DEFAULT_CAR.with_(track_front=t, track_rear=t, bar_front=0.0, bar_rear=0.0)
    c = c.with_(pitch_inertia=c.sprung_mass * c.cg_to_front * c.cg_to_rear, roll_inertia=c.sprung_mass * t * t / 4)
    loop = close_loop(c, full_car_controller(name, c), None)
    f = np.array([0.7, 1.2, 4.0, 9.0, 15.0])
    H = frequency_response(loop, f, ("deflection_FL", "tyre_load_FL", "force_FL", "body_velocity_RL"))
    u = np.array([1.0, 1.0, 0, 0, 0, 0])
    qc = quarter_state_space(c.corner(0), kind)
    assert H[0] @ u == pytest.approx(quarter_response(qc, f, "deflection"), rel=1e-8)
    assert H[1] @ u == pytest.approx(quarter_response(qc, f, "tyre_load"), rel=1e-8)
    assert H[2] @ u == pytest.approx(quarter_response(qc, f, "force"), rel=1e-8)
    assert np.abs(H[3] @ u).max() < 1e-9


def _corner_powers(name, road):
    """Expected mean road power into each tyre, E[F_t,i ż_r,i] (W), and the actuators' absorbed power."""
    loop = close_loop(DEFAULT_CAR, full_car_controller(name), DRIVE.bandwidth)
    f = road.frequencies
    S = road.spectral_matrix(DEFAULT_CAR)                     # lines × 4 × 4, E[Z_i Z_j*]
    outs = tuple(f"tyre_load_{c}" for c in CORNERS) + tuple(f"force_{c}" for c in CORNERS) \
        + tuple(f"v_rel_{c}" for c in CORNERS)
    H = frequency_response(loop, f, outs)[:, :, :4]           # outputs × lines × 4 roads
    jw = 2j * math.pi * f
    road_power = [0.5 * np.sum(np.real(np.einsum("lj,lj->l", H[i], S[:, :, i]) * np.conj(jw))) for i in range(4)]
    absorbed = -sum(0.5 * np.sum(np.real(np.einsum("lj,ljk,lk->l", H[4 + i], S, np.conj(H[8 + i])))) for i in range(4))
    return np.array(road_power), absorbed


@pytest.mark.parametrize("name", ["passive", "skyhook", "modal", "lqr"])
@pytest.mark.parametrize("coherence", [0.0, 0.6, 1.0])
def test_front_tyres_take_the_white_velocity_road_power_pi2_kt_Gd_n0sq_V(name, coherence):
    """E[F_t ż_r] = k_t G_v/4 = π² k_t G_d(n0) n0² V at each front corner for every controller and any constant
    coherence (a tyre force responds to the other wheels' inputs only after them; the rear road is the
    front's past). Energy balance: the four actuators absorb all the road power."""
    V = 20.0
    road = two_track_road("C", V, coherence=coherence, count=800)
    expected = math.pi ** 2 * DEFAULT_CAR.tyre_stiffness * ISO8608_CLASSES["C"] * ISO8608_N0 ** 2 * V
    powers, absorbed = _corner_powers(name, road)
    assert powers[:2] == pytest.approx([expected] * 2, rel=0.01)
    assert absorbed == pytest.approx(powers.sum(), rel=1e-9)


def test_rear_tyres_take_the_invariant_power_without_the_delay_and_depart_from_it_with_it():
    """Without the delay the rear road is the front's present (no correlation with the tyre forces' past), so
    all four corners take π² k_t G_d n0² V; with it the rear road carries the front's past and the rear
    corners' power differs (the car's body carries the front input back to them)."""
    expected = math.pi ** 2 * DEFAULT_CAR.tyre_stiffness * ISO8608_CLASSES["C"] * ISO8608_N0 ** 2 * 20.0
    same, _ = _corner_powers("skyhook", two_track_road("C", 20.0, coherence=0.0, delay=False, count=800))
    assert same == pytest.approx([expected] * 4, rel=0.01)
    delayed, _ = _corner_powers("skyhook", two_track_road("C", 20.0, coherence=0.0, delay=True, count=800))
    assert abs(delayed[2] / expected - 1) > 0.02


@pytest.mark.parametrize("name", CONTROLLERS)
def test_symmetric_car_braking_does_not_roll(name):
    m = evaluate_manoeuvre(name, Manoeuvre("brake", 20.0, 0.8, duration=1.5))
    assert m["roll_peak"] < 1e-9 and m["pitch_peak"] > 0


@pytest.mark.parametrize("name", ["modal+ff", "lqr+ff"])
def test_feedforward_levels_the_body_in_a_steady_turn(name):
    """Without the drives' limits the compensated body settles level (the passive car rolls ~2°)."""
    loop = close_loop(DEFAULT_CAR, full_car_controller(name), DRIVE.bandwidth)
    t = np.arange(6000) / 1000
    w = manoeuvre_inputs(Manoeuvre("turn", 20.0, 0.3, duration=6.0), DEFAULT_CAR, t)
    out = simulate(loop, DRIVE, t, w, saturate=False)
    assert abs(math.degrees(out["roll"][-1])) < 1e-3 and abs(out["heave"][-1]) < 1e-6


def test_time_integration_reproduces_the_phasor_solution_on_a_random_road():
    """The ZOH discretisation from the exact periodic state, limits off, against the phasors (1 kHz-class
    sampling: agreement to 1 %)."""
    road = two_track_road("C", 20.0, count=150)
    loop = close_loop(DEFAULT_CAR, full_car_controller("skyhook"), DRIVE.bandwidth)
    from suspension.vehicle.ride import synthesize

    f = road.frequencies
    W = np.zeros((6, f.size), dtype=complex)
    W[:4] = road.corner_phasors(DEFAULT_CAR)
    H = frequency_response(loop, f, ("roll", "force_FL"))
    t, roll = synthesize(road.left, np.einsum("lj,jl->l", H[0], W))
    _, force = synthesize(road.left, np.einsum("lj,jl->l", H[1], W))
    t_sim, w, x0 = periodic_inputs(loop, road, W)
    assert t_sim == pytest.approx(t)
    out = simulate(loop, DRIVE, t, w, x0=x0, saturate=False)
    assert np.std(out["roll"]) == pytest.approx(np.std(roll), rel=0.01)
    assert np.std(out["force_FL"]) == pytest.approx(np.std(force), rel=0.01)
