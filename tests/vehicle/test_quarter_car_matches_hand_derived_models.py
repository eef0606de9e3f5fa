"""Model checks of the quarter car against references written independently of ``state_space``:
hand-derived 2-DOF transfer functions, the invariant point, energy balances and the stroke
definition on asymmetric multi-sine roads, and the exact propagation against ``expm``/``solve_ivp``.
These fail for a flipped sign, swapped masses or a changed definition (see the mutation notes)."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from suspension import TABLE_I, SumOfSines, frequency_response, from_rest, state_space, steady_state
from suspension.vehicle.quarter_car import invariant_point, with_moving_mass
from suspension.vehicle.requirements import (
    actuator_requirements,
    common_period,
    requirements_for,
    steady_state_requirements,
)

F = np.array([0.3, 1.0, 1.2, 2.5, 5.0, 9.0, 9.0317, 15.0, 30.0])
# an asymmetric road: a second harmonic in quadrature makes every response's crest differ from its trough
ASYM = SumOfSines.of((0.03, 1.2, 0.0), (0.012, 2.4, math.pi / 2), (0.002, 9.0, 0.7))


def hand_tf(p, kind, f):
    """Zs/Zr, Zu/Zr and the element force per unit road, from the two equations of motion solved by Cramer.

    m_s s² Z_s = -(k_s + b s)(Z_s - Z_u) - c s Z_s
    m_u s² Z_u =  (k_s + b s)(Z_s - Z_u) + c s Z_s - k_t (Z_u - Z_r)
    with b = b_s (every kind keeps the damper or the equivalent term of law (6)) and c = C for the
    active kinds, 0 for the passive one.
    """
    s = 2j * np.pi * np.asarray(f, float)
    ms, mu, ks, kt = p.sprung_mass, p.unsprung_mass, p.spring_stiffness, p.tyre_stiffness
    b = p.damping
    c = 0.0 if kind == "passive" else p.skyhook_gain
    a11 = ms * s**2 + ks + b * s + c * s
    a12 = -(ks + b * s)
    a21 = -(ks + b * s + c * s)
    a22 = mu * s**2 + ks + b * s + kt
    det = a11 * a22 - a12 * a21
    zs = -a12 * kt / det
    zu = a11 * kt / det
    force = {"passive": -b * s * (zs - zu), "hydraulic": -c * s * zs,
             "electromagnetic": -b * s * (zs - zu) - c * s * zs}[kind]
    return {"z_s": zs, "z_u": zu, "a_s": s**2 * zs, "a_u": s**2 * zu, "deflection": zs - zu,
            "v_rel": s * (zs - zu), "tyre_load": kt * (1 - zu), "force": force}


PARAMS = [TABLE_I, TABLE_I.with_(sprung_mass=400.0, unsprung_mass=35.0, damping=1500.0, skyhook_gain=800.0)]


@pytest.mark.parametrize("p", PARAMS)
@pytest.mark.parametrize("kind", ["passive", "hydraulic", "electromagnetic"])
def test_transmissibilities_match_hand_derived_transfer_functions(p, kind):
    ss = state_space(p, kind)
    ref = hand_tf(p, kind, F)
    for out, H in ref.items():
        np.testing.assert_allclose(frequency_response(ss, F, out), H, rtol=1e-10, atol=1e-12 * np.abs(H).max(),
                                   err_msg=f"{kind} {out}")


def test_force_input_matches_hand_derived():
    """Plant driven by the actuator force alone: m_s s² Zs = -k_s(Zs-Zu) + F, m_u s² Zu = k_s(Zs-Zu) - k_t Zu - F."""
    p = TABLE_I
    s = 2j * np.pi * F
    ms, mu, ks, kt = p.sprung_mass, p.unsprung_mass, p.spring_stiffness, p.tyre_stiffness
    a11, a12, a21, a22 = ms * s**2 + ks, -ks, -ks, mu * s**2 + ks + kt
    det = a11 * a22 - a12 * a21
    zs = (1.0 * a22 - a12 * (-1.0)) / det   # right-hand side [1, -1] (per newton)
    zu = (a11 * (-1.0) - a21 * 1.0) / det
    ss = state_space(p, "plant")
    np.testing.assert_allclose(frequency_response(ss, F, "z_s", "F"), zs, rtol=1e-10, atol=1e-12 * np.abs(zs).max())
    np.testing.assert_allclose(frequency_response(ss, F, "z_u", "F"), zu, rtol=1e-10, atol=1e-12 * np.abs(zu).max())
    np.testing.assert_allclose(frequency_response(ss, F, "a_s", "F"), s**2 * zs, rtol=1e-10, atol=1e-12 * np.abs(s**2 * zs).max())


@pytest.mark.parametrize("b, c", [(0.0, 0.0), (300.0, 0.0), (1000.0, 3000.0), (4000.0, 8000.0), (50.0, 20000.0)])
@pytest.mark.parametrize("kind", ["passive", "hydraulic", "electromagnetic"])
def test_invariant_point_for_every_force_between_the_masses(b, c, kind):
    """|a_s/z_r| = k_t/m_s at f = √(k_t/m_u)/2π whatever the damper and the skyhook gain (Hedrick & Butsuen)."""
    p = TABLE_I.with_(damping=b, skyhook_gain=c)
    f0, gain = invariant_point(p)
    assert f0 == pytest.approx(math.sqrt(190000 / 59) / (2 * math.pi), rel=1e-12)
    assert gain == pytest.approx(190000 / 290, rel=1e-12)
    if b == 0 and (c == 0 or kind == "passive"):
        return  # undamped: the invariant point is a zero of det only through cancellation; skip the pole case
    H = frequency_response(state_space(p, kind), [f0], "a_s")[0]
    assert abs(H) == pytest.approx(gain, rel=1e-9)
    assert abs(hand_tf(p, kind, [f0])["a_s"][0]) == pytest.approx(gain, rel=1e-9)
    # and not at a neighbouring frequency: the gains of different suspensions differ there
    other = TABLE_I.with_(damping=b + 2000.0, skyhook_gain=c)
    away = f0 * np.array([0.1, 0.3, 0.6, 1.5, 2.5])
    g1 = np.abs(frequency_response(state_space(p, kind), away, "a_s"))
    g2 = np.abs(frequency_response(state_space(other, kind), away, "a_s"))
    assert np.max(np.abs(g1 / g2 - 1)) > 0.01


def test_moving_mass_lowers_wheel_hop():
    from suspension.vehicle.quarter_car import modes

    heavy = with_moving_mass(TABLE_I, 10.38)
    assert heavy.unsprung_mass == pytest.approx(69.38)
    wheel = lambda p: min(modes(p), key=lambda m: m.sprung_share).natural_frequency  # noqa: E731
    assert wheel(TABLE_I) == pytest.approx(9.107, abs=0.005)
    assert wheel(heavy) == pytest.approx(8.397, abs=0.005)
    with pytest.raises(ValueError, match="moving_mass"):
        with_moving_mass(TABLE_I, -1.0)


def phasor_series(p, kind, road, t, out):
    y = np.zeros_like(t)
    for c in road.components:
        H = hand_tf(p, kind, [c.frequency])[out][0]
        y += np.imag(c.amplitude * np.exp(1j * c.phase) * H * np.exp(1j * 2 * np.pi * c.frequency * t))
    return y


def test_stroke_is_peak_to_peak_on_an_asymmetric_response():
    T = common_period(ASYM)
    assert T == pytest.approx(5 / 3)
    t = np.linspace(0, T, 200001)
    d = phasor_series(TABLE_I, "electromagnetic", ASYM, t, "deflection")
    assert abs(np.ptp(d) - 2 * np.abs(d).max()) > 0.05 * np.ptp(d)   # the road does discriminate
    req = requirements_for(ASYM, "steady-state")
    assert req.max_stroke == pytest.approx(np.ptp(d), rel=1e-6)
    assert req.max_velocity == pytest.approx(np.abs(phasor_series(TABLE_I, "electromagnetic", ASYM, t, "v_rel")).max(), rel=1e-6)


@pytest.mark.parametrize("kind", ["passive", "hydraulic", "electromagnetic"])
def test_energy_balance_of_the_steady_state_on_an_asymmetric_road(kind):
    """Over a period the road's work through the tyre is dissipated: for the EM car by its actuator
    alone (mean F_A v_rel = -mean F_t ż_r), for the others by damper + actuator."""
    p = TABLE_I
    mean_road = 0.0   # mean F_t ż_r from hand phasors: ½ Re(T conj(V)) per line
    mean_vrel2 = mean_vs_vrel = 0.0
    for c in ASYM.components:
        h = hand_tf(p, kind, [c.frequency])
        a = c.amplitude * np.exp(1j * c.phase)
        w = 2j * np.pi * c.frequency
        Ft, Vr, Vs = a * h["tyre_load"][0], a * h["v_rel"][0], a * w * h["z_s"][0]
        mean_road += 0.5 * np.real(Ft * np.conj(a * w))
        mean_vrel2 += 0.5 * abs(Vr) ** 2
        mean_vs_vrel += 0.5 * np.real(Vs * np.conj(Vr))
    b, C = p.damping, p.skyhook_gain
    actuator = {"passive": -b * mean_vrel2, "hydraulic": -C * mean_vs_vrel,
                "electromagnetic": -b * mean_vrel2 - C * mean_vs_vrel}[kind]
    damper = -b * mean_vrel2 if kind == "hydraulic" else 0.0
    assert mean_road > 0
    assert actuator + damper == pytest.approx(-mean_road, rel=1e-9)
    got = steady_state_requirements(ASYM, p, kind)
    assert got.mean_power == pytest.approx(actuator, rel=1e-9)
    # and the sampled steady state over one exact period agrees (trapezoid on 200k samples)
    t = np.linspace(0, 5 / 3, 200001)
    r = steady_state(state_space(p, kind), ASYM, t)
    assert np.trapezoid(r.power, t) / t[-1] == pytest.approx(actuator, rel=1e-6)


def test_closed_form_rms_of_power_and_force_against_a_sampled_period():
    t = np.linspace(0, 5 / 3, 400001)
    r = steady_state(state_space(), ASYM, t)
    sampled = actuator_requirements(r)
    exact = steady_state_requirements(ASYM)
    assert exact.rms_force == pytest.approx(sampled.rms_force, rel=1e-7)
    assert exact.rms_power == pytest.approx(sampled.rms_power, rel=1e-7)


def test_rms_of_close_frequencies_is_the_exact_long_run_value():
    """1 Hz + 1.0005 Hz: the long-run RMS is √(Σ|F_k|²/2); a 1 s window is far off (beat)."""
    road = SumOfSines.of((0.0254, 1.0), (0.0254, 1.0005))
    amps = [0.0254 * abs(hand_tf(TABLE_I, "electromagnetic", [f])["force"][0]) for f in (1.0, 1.0005)]
    exact = math.sqrt(sum(a * a / 2 for a in amps))
    assert requirements_for(road, "steady-state").rms_force == pytest.approx(exact, rel=1e-9)
    assert common_period(road, max_period=None) == pytest.approx(2000.0)
    t = np.linspace(0, 1.0, 10001)
    one_second = actuator_requirements(steady_state(state_space(), road, t)).rms_force
    assert abs(one_second / exact - 1) > 0.2


def test_same_frequency_components_are_merged_before_the_rms():
    road = SumOfSines.of((0.01, 1.2, 0.0), (0.01, 1.2, math.pi))   # cancel exactly
    assert requirements_for(road, "steady-state").rms_force == pytest.approx(0.0, abs=1e-9)


def test_from_rest_against_expm_on_a_non_uniform_grid():
    ss = state_space()
    t = np.r_[0.0, np.sort(np.random.default_rng(7).uniform(0, 1.5, 300))]
    r = from_rest(ss, ASYM, t)
    xss = np.column_stack([phasor_series(TABLE_I, "electromagnetic", ASYM, t, o) for o in ("z_s", "z_u")])
    vss = np.column_stack([np.gradient(xss[:, 0], t), np.gradient(xss[:, 1], t)])  # only for x_ss(0) below
    # exact x_ss(0) from phasors, velocities included
    x0 = np.zeros(4)
    for c in ASYM.components:
        h = hand_tf(TABLE_I, "electromagnetic", [c.frequency])
        a = c.amplitude * np.exp(1j * c.phase)
        w = 2j * np.pi * c.frequency
        x0 += np.imag(a * np.array([h["z_s"][0], h["z_u"][0], w * h["z_s"][0], w * h["z_u"][0]]))
    free = np.array([expm(ss.A * tk) @ (-x0) for tk in t])
    ref_zs = xss[:, 0] + free[:, 0]
    ref_zu = xss[:, 1] + free[:, 1]
    assert vss.shape == xss.shape
    np.testing.assert_allclose(r["z_s"], ref_zs, atol=1e-12 * np.abs(ref_zs).max())
    np.testing.assert_allclose(r["z_u"], ref_zu, atol=1e-12 * np.abs(ref_zu).max())


def test_from_rest_against_tight_rk45_on_table_ii_road():
    from suspension import table_ii_road

    ss, road = state_space(), table_ii_road()
    t = np.linspace(0, 1.5, 1801)
    sol = solve_ivp(lambda tt, x: ss.A @ x + ss.B[:, 0] * road.displacement(tt), (0, 1.5), np.zeros(4),
                    method="DOP853", t_eval=t, rtol=1e-13, atol=1e-16)
    r = from_rest(ss, road, t)
    for k, name in enumerate(("z_s", "z_u", "v_s", "v_u")):
        np.testing.assert_allclose(r[name], sol.y[k], atol=2e-11 * np.abs(sol.y[k]).max())


def test_defective_matrix_falls_back_to_expm():
    """A critically damped single mode makes A defective; the fallback must still be exact."""
    from suspension.vehicle.response import free_response

    A = np.array([[0.0, 1.0], [-4.0, -4.0]])   # double eigenvalue -2
    t = np.linspace(0, 3, 50)
    d = np.array([1.0, 0.0])
    ref = np.column_stack([(1 + 2 * t) * np.exp(-2 * t), -4 * t * np.exp(-2 * t)])
    np.testing.assert_allclose(free_response(A, t, d), ref, atol=1e-12)


def test_power_rms_when_sum_and_difference_lines_coincide():
    """Lines at 1.2, 2.4 and 3.6 Hz: the power's sum line 1.2 + 1.2 and difference line 3.6 - 1.2 fall on
    2.4 Hz and must be added with their signs (Im a · Im b = ½Re(a b̄) - ½Re(a b))."""
    road = SumOfSines.of((0.03, 1.2, 0.0), (0.01, 2.4, 0.4), (0.004, 3.6, 1.1))
    t = np.linspace(0, 5 / 6, 200001)
    sampled = actuator_requirements(steady_state(state_space(), road, t))
    exact = steady_state_requirements(road)
    assert exact.rms_power == pytest.approx(sampled.rms_power, rel=1e-7)
    assert exact.mean_power == pytest.approx(sampled.mean_power, rel=1e-7)
