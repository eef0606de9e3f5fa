"""Exact responses (phasors, matrix exponential) against independent references."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from suspension import TABLE_I, Sine, SumOfSines, from_rest, respond, simulate, state_space, steady_state
from suspension.vehicle.road import table_ii_road, table_iii_road

ROAD = SumOfSines.of((0.035, 1.2), (0.0015, 9.0, 0.3))


@pytest.mark.parametrize("kind", ["passive", "hydraulic", "electromagnetic"])
def test_phasor_steady_state_is_long_time_limit_of_exact_response(kind):
    ss = state_space(TABLE_I, kind)
    t = np.linspace(0, 40, 40001)
    full = from_rest(ss, ROAD, t)
    late = t >= 38
    ref = steady_state(ss, ROAD, t[late])
    for name in ("deflection", "force", "a_s", "tyre_load"):
        scale = np.abs(ref[name]).max()
        np.testing.assert_allclose(full[name][late], ref[name], atol=1e-9 * scale)


def test_exact_response_matches_tight_ode_solve():
    ss = state_space(TABLE_I, "electromagnetic")
    road = table_iii_road(3)
    t = np.linspace(0, 2.0, 2001)

    def rhs(tt, x):
        return ss.A @ x + ss.B[:, 0] * road.displacement(tt)

    sol = solve_ivp(rhs, (0, 2.0), np.zeros(4), t_eval=t, method="DOP853", rtol=1e-12, atol=1e-14)
    exact = from_rest(ss, road, t)
    np.testing.assert_allclose(exact["z_s"], sol.y[0], atol=1e-10)
    np.testing.assert_allclose(exact["v_u"], sol.y[3], atol=1e-9)


def test_uniform_and_non_uniform_grids_agree():
    ss = state_space()
    t_uniform = np.linspace(0, 1.5, 301)
    t_random = np.sort(np.random.default_rng(1).uniform(0, 1.5, 50))
    t_random[0] = 0.0
    a = from_rest(ss, ROAD, t_uniform)
    b = from_rest(ss, ROAD, t_random)
    np.testing.assert_allclose(np.interp(t_random, t_uniform, a["z_s"]), b["z_s"], atol=2e-5)  # linear interpolation error only
    c = from_rest(ss, ROAD, t_random[[0, 20, 49]])
    np.testing.assert_allclose(c["z_s"], b["z_s"][[0, 20, 49]], atol=1e-12)


def test_energy_balance():
    """E(T) - E(0) = work of the road through the tyre + work of the actuator."""
    p = TABLE_I
    ss = state_space(p, "electromagnetic")
    road = table_ii_road()
    t = np.linspace(0, 3.0, 300001)
    r = from_rest(ss, road, t)
    zs, zu, vs, vu = r["z_s"], r["z_u"], r["v_s"], r["v_u"]
    E = 0.5 * (p.sprung_mass * vs**2 + p.unsprung_mass * vu**2 + p.spring_stiffness * (zs - zu) ** 2
               + p.tyre_stiffness * (zu - r.road) ** 2)
    work = np.trapezoid(r.power + r["tyre_load"] * road.velocity(t), t)
    assert E[-1] - E[0] == pytest.approx(work, rel=1e-6, abs=1e-6)


def test_zero_road_zero_response():
    r = from_rest(state_space(), Sine(0.0, 1.2), np.linspace(0, 2, 101))
    for name in r.outputs:
        assert np.all(r[name] == 0.0)
    r = simulate(TABLE_I.with_(friction_force=50.0), "hydraulic", Sine(0.0, 1.2), np.linspace(0, 1, 11))
    assert np.all(r["z_s"] == 0.0)


def test_simulate_without_friction_equals_exact():
    t = np.linspace(0, 1.5, 1501)
    a = simulate(TABLE_I, "hydraulic", ROAD, t)
    b = from_rest(state_space(TABLE_I, "hydraulic"), ROAD, t)
    np.testing.assert_allclose(a["deflection"], b["deflection"], atol=1e-8)


def test_friction_dissipates_and_opposes_motion():
    t = np.linspace(0, 1.5, 3001)
    p = TABLE_I.with_(friction_force=100.0)
    r = respond(p, "hydraulic", table_ii_road(), t)
    # friction is the extra force input: it must always oppose the relative velocity
    a_extra = r["a_s"] - (state_space(p, "hydraulic").C[6] @ np.vstack([r["z_s"], r["z_u"], r["v_s"], r["v_u"]]))
    friction = a_extra * p.sprung_mass
    assert np.all(friction * r["v_rel"] <= 1e-9)
    assert np.abs(friction).max() == pytest.approx(100.0, rel=0.01)


def test_response_window_and_bad_names():
    r = from_rest(state_space(), ROAD, np.linspace(0, 2, 201))
    w = r.window(0.5, 1.0)
    assert w.t[0] == pytest.approx(0.5) and w.t[-1] == pytest.approx(1.0)
    with pytest.raises(ValueError, match="window"):
        r.window(5, 6)
    with pytest.raises(ValueError, match="unknown output"):
        r["jerk"]


@pytest.mark.parametrize("bad", [[np.nan, 1.0], [1.0, 0.5], [[0, 1], [2, 3]], []])
def test_bad_time_arrays(bad):
    with pytest.raises(ValueError, match="t"):
        from_rest(state_space(), ROAD, bad)


@pytest.mark.parametrize("kw, name", [(dict(amplitude=-1, frequency=1), "amplitude"),
                                      (dict(amplitude=0.01, frequency=-1), "frequency"),
                                      (dict(amplitude=np.nan, frequency=1), "amplitude"),
                                      (dict(amplitude=0.01, frequency=1, phase=np.inf), "phase")])
def test_bad_roads(kw, name):
    with pytest.raises(ValueError, match=name):
        Sine(**kw)


def test_road_velocity_is_derivative():
    t = np.linspace(0, 2, 20001)
    num = np.gradient(ROAD.displacement(t), t)
    np.testing.assert_allclose(num[1:-1], ROAD.velocity(t)[1:-1], atol=1e-5)
