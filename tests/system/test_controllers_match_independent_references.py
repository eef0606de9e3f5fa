"""Controllers, closed loops, LQR, H∞, the MathWorks benchmark and the drive's energy bill.

Model checks against independent references: the quarter-car force laws of ``quarter_car`` (a
separate code path), the invariant point of Hedrick & Butsuen, SciPy's Riccati and Lyapunov
solvers, python-control's interconnection and time simulation, dense frequency sweeps, the
closed-form road power of a white-velocity road, and the event-driven drive simulations of
``suspension.drive``.
"""

import json
import math

import numpy as np
import pytest
import scipy.linalg as sla

from suspension.__main__ import COMMANDS
from suspension.drive.budget import current_loop_bandwidth_rad_s
from suspension.report import control as R
from suspension.system import control as C
from suspension.system.control_energy import Drive, drive_power, hysteresis_frequency
from suspension.system.control_laws import (
    closed_loop,
    frequency_responses,
    groundhook,
    hybrid,
    is_stable,
    passive,
    skyhook,
    static_law,
)
from suspension.system.control_lqr import LQRWeights, cost_matrices, design_model, expected_cost, lqr, lqr_design
from suspension.vehicle.quarter_car import TABLE_I, QuarterCar, invariant_point, state_space
from suspension.vehicle.road import ISO8608_CLASSES, ISO8608_N0, iso8608_road

DRIVE = Drive.from_design()
ROAD_C72 = iso8608_road("C", 72 / 3.6)


# ------------------------------------------------------------------ closed loop


def test_skyhook_ideal_loop_is_the_electromagnetic_quarter_car():
    """Law (6) closed through an ideal actuator must equal quarter_car's own 'electromagnetic' model."""
    ss = closed_loop(TABLE_I, skyhook(), None)
    ref = state_space(TABLE_I, "electromagnetic")
    np.testing.assert_allclose(ss.A, ref.A, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(ss.B[:, 0], ref.B[:, 0], rtol=1e-12)
    f = np.array([0.5, 1.2, 9.0])
    for out in ("a_s", "deflection", "tyre_load", "force", "v_rel"):
        from suspension.vehicle.response import frequency_response

        np.testing.assert_allclose(frequency_responses(ss, f, (out,))[out], frequency_response(ref, f, out), rtol=1e-9)


def test_passive_law_with_physical_damper_plant_equals_passive_kind():
    ss = closed_loop(TABLE_I, static_law("none", {}), None, plant_kind="passive")
    np.testing.assert_allclose(ss.A, state_space(TABLE_I, "passive").A, rtol=1e-12)
    ss2 = closed_loop(TABLE_I, passive(), None)
    np.testing.assert_allclose(ss2.A, state_space(TABLE_I, "passive").A, rtol=1e-12)


def test_slow_current_loop_changes_the_response_and_fast_one_converges():
    f = np.array([1.2, 9.0])
    ideal = frequency_responses(closed_loop(TABLE_I, skyhook(), None), f, ("a_s",))["a_s"]
    fast = frequency_responses(closed_loop(TABLE_I, skyhook(), 1e6), f, ("a_s",))["a_s"]
    slow = frequency_responses(closed_loop(TABLE_I, skyhook(), 30.0), f, ("a_s",))["a_s"]
    np.testing.assert_allclose(fast, ideal, rtol=1e-4)
    assert abs(slow[0] - ideal[0]) > 0.05 * abs(ideal[0])  # a 30 rad/s loop is felt at the body resonance


def test_lag_is_first_order_from_reference_to_force():
    """|F/F*| = 1/|1 + jω/ω_a| and ∠ = -atan(ω/ω_a) whatever the law."""
    w = 200.0
    ss = closed_loop(TABLE_I, skyhook(), w)
    f = np.array([3.0, 20.0, 60.0])
    r = frequency_responses(ss, f, ("force", "force_reference"))
    np.testing.assert_allclose(r["force"] / r["force_reference"], 1 / (1 + 2j * np.pi * f / w), rtol=1e-9)


@pytest.mark.parametrize("name", C.CONTROLLERS)
def test_invariant_point_holds_for_every_controller(name):
    """At f_U0 = √(k_t/m_u)/2π the body acceleration per road metre is k_t/m_s for ANY force between
    the masses (Hedrick & Butsuen 1990): it fails if the force acts on one mass with the wrong sign."""
    f0, gain = invariant_point(TABLE_I)
    ctrl = C.controller(name)
    ss = closed_loop(TABLE_I, ctrl, DRIVE.bandwidth)
    assert is_stable(ss)
    H = frequency_responses(ss, np.array([f0, 0.7 * f0]), ("a_s",))["a_s"]
    assert abs(H[0]) == pytest.approx(gain, rel=1e-8)
    if name != "passive":  # elsewhere the controllers do change it
        Hp = frequency_responses(closed_loop(TABLE_I, passive(), DRIVE.bandwidth), np.array([0.7 * f0]), ("a_s",))["a_s"]
        assert abs(abs(H[1]) - abs(Hp[0])) > 1e-3 * abs(Hp[0])


def test_laws_reduce_to_each_other():
    assert np.allclose(hybrid(gain=2000, alpha=1.0).D, skyhook(gain=2000).D)
    assert np.allclose(hybrid(gain=2000, alpha=0.0).D, groundhook(gain=2000).D)
    assert np.allclose(skyhook(gain=0.0).D, passive().D)
    sk = skyhook()
    assert sk.gain("v_s") == -(TABLE_I.damping + TABLE_I.skyhook_gain)
    assert sk.gain("v_u") == TABLE_I.damping


def test_current_loop_bandwidth_from_the_drive():
    # U KΦ/(L F_r): 50 V × 31.57 N/A / (5 mH × 1000 N) ≈ 316 rad/s (≈ 50 Hz)
    assert DRIVE.bandwidth == pytest.approx(50.0 * DRIVE.force_constant / (5e-3 * 1000.0), rel=1e-12)
    assert 250 < DRIVE.bandwidth < 400
    assert current_loop_bandwidth_rad_s(5e-3, 100.0, 1000.0 / 31.57) == pytest.approx(
        2 * current_loop_bandwidth_rad_s(5e-3, 50.0, 1000.0 / 31.57))


# ------------------------------------------------------------------ LQR


def test_lqr_matches_scipy_riccati():
    w = LQRWeights()
    d = lqr_design(TABLE_I, w)
    A, B, _, _, _ = design_model(TABLE_I)
    Q, R, N = cost_matrices(TABLE_I, w)
    P = sla.solve_continuous_are(A, B, Q, R, s=N)
    K = np.linalg.solve(R, B.T @ P + N.T)
    np.testing.assert_allclose(d.P, P, rtol=1e-7)
    np.testing.assert_allclose(d.K, K, rtol=1e-7)
    assert np.all(np.linalg.eigvals(A - B @ K).real < 0)


def test_lqr_design_model_is_the_plant():
    """The design model in x' = [z_s-z_u, z_u-z_r, ż_s, ż_u] must have the plant's two invariant quantities:
    its force-to-acceleration gain 1/m_s and the tyre stiffness in the wheel row."""
    A, B, G, Cz, Dz = design_model(TABLE_I)
    assert B[2, 0] == pytest.approx(1 / TABLE_I.sprung_mass)
    assert B[3, 0] == pytest.approx(-1 / TABLE_I.unsprung_mass)
    assert A[3, 1] == pytest.approx(-TABLE_I.tyre_stiffness / TABLE_I.unsprung_mass)
    assert G[1, 0] == -1.0 and Cz[2, 1] == -TABLE_I.tyre_stiffness


def test_lqr_cost_equals_riccati_value_and_is_minimal():
    """E[J] from the closed-loop Lyapunov equation equals tr(GᵀPG) (the ARE's value) and grows for any
    perturbed gain: the LQR is optimal for a white road velocity."""
    w = LQRWeights()
    d = lqr_design(TABLE_I, w)
    J = expected_cost(TABLE_I, w, d.K)
    assert J == pytest.approx((d.G.T @ d.P @ d.G).item(), rel=1e-6)
    rng = np.random.default_rng(1)
    for _ in range(6):
        dK = d.K * (1 + 0.05 * rng.standard_normal(4))
        assert expected_cost(TABLE_I, w, dK) > J


def test_lqr_weights_trade_comfort_for_tyre_load():
    soft = C.evaluate(lqr(TABLE_I, LQRWeights(tyre=1 / 3000 ** 2)), ROAD_C72)
    firm = C.evaluate(lqr(TABLE_I, LQRWeights(tyre=1 / 500 ** 2)), ROAD_C72)
    assert soft["a_w"] < firm["a_w"] and soft["tyre_load_rms"] > firm["tyre_load_rms"]


@pytest.mark.parametrize("bandwidth", [None, 1e7])
def test_lqr_closed_loop_equals_design_model(bandwidth):
    """closed_loop() of the LQR (ideal, or through a very fast current loop) against the LQR's own design
    model A - BK driven by the road velocity: road → body acceleration and → tyre load."""
    d = lqr_design()
    A, B, G, Cz, Dz = design_model(TABLE_I)
    Ac, Ce = A - B @ d.K, Cz - Dz @ d.K
    f = np.array([0.3, 1.2, 4.0, 9.0, 20.0])
    ref = np.array([Ce @ np.linalg.solve(2j * np.pi * fi * np.eye(4) - Ac, G[:, 0]) * (2j * np.pi * fi) for fi in f])
    ss = closed_loop(TABLE_I, lqr(), bandwidth)
    r = frequency_responses(ss, f, ("a_s", "tyre_load", "force"))
    tol = 1e-8 if bandwidth is None else 1e-4
    np.testing.assert_allclose(r["a_s"], ref[:, 0], rtol=tol)
    np.testing.assert_allclose(r["tyre_load"], ref[:, 2], rtol=tol)
    np.testing.assert_allclose(r["force"], ref[:, 3], rtol=tol)


def test_lqr_controller_gains_are_minus_K_in_plant_coordinates():
    d = lqr_design()
    c = lqr()
    k = d.K[0]
    assert c.gain("z_s") == pytest.approx(-k[0])
    assert c.gain("z_u") == pytest.approx(k[0] - k[1])
    assert c.gain("z_r") == pytest.approx(k[1])
    assert c.gain("v_s") == pytest.approx(-k[2]) and c.gain("F") == 0.0


# ------------------------------------------------------------------ H∞ and the benchmark


def _sweep_norm(P, K, w):
    cl = P.lft(K)
    A, B, Cm, D = (np.asarray(x) for x in (cl.A, cl.B, cl.C, cl.D))
    n = A.shape[0]
    return max(np.linalg.svd(Cm @ np.linalg.solve(1j * wi * np.eye(n) - A, B) + D, compute_uv=False)[0] for wi in w)


def test_benchmark_gammas_checked_by_frequency_sweep_and_published():
    from suspension.system import control_benchmark as cb
    from suspension.system.control_hinf import generalized_plant

    w = np.logspace(-2, 4, 6000)
    for beta in cb.BETAS:
        d = cb.design(beta)
        res = d.controller.info["result"]
        sweep = _sweep_norm(res.P, res.K, w)
        assert d.gamma == pytest.approx(sweep, rel=2e-3)   # the verified γ is the loop's true peak gain
        # reproduction of the example's printed γ (two decimals, recalled): within 0.01
        assert d.gamma == pytest.approx(cb.PUBLISHED["gamma"][beta], abs=0.01)
    # the comfort design's controller must not do well on the handling problem and vice versa
    comfort, handling = cb.design(0.01).controller.info["result"], cb.design(0.99).controller.info["result"]
    P_h = generalized_plant(cb.BENCHMARK_CAR, "passive", cb.ACTUATOR_BANDWIDTH, 0.99)
    from suspension.system.control_hinf import closed_loop_norm

    assert closed_loop_norm(P_h, comfort.K) > 1.05 * handling.gamma


def test_benchmark_plant_is_the_mathworks_qcar():
    """Our benchmark car (quarter_car 'passive' + the 1/(s/60+1) actuator in kN) against the example's
    matrices typed from its text, through python-control."""
    import control as ct

    from suspension.system import control_benchmark as cb
    from suspension.system.control_hinf import inner_plant

    mb, mw, bs, ks, kt = 300.0, 60.0, 1000.0, 16000.0, 190000.0
    A = np.array([[0, 1, 0, 0], [-ks / mb, -bs / mb, ks / mb, bs / mb], [0, 0, 0, 1],
                  [ks / mw, bs / mw, -(ks + kt) / mw, -bs / mw]])
    B = np.array([[0, 0], [0, 1e3 / mb], [0, 0], [kt / mw, -1e3 / mw]])
    Cq = np.array([[1, 0, -1, 0], A[1]])
    Dq = np.array([[0, 0], B[1]])
    qcar = ct.ss(A, B, Cq, Dq, inputs=["r", "fs"], outputs=["sd", "ab"])
    act = ct.tf2ss(ct.tf(1, [1 / 60, 1]), inputs="u", outputs="fs")
    ref = ct.interconnect([qcar, act], inplist=["r", "u"], outlist=["sd", "ab"])
    ours = inner_plant(cb.BENCHMARK_CAR, "passive", cb.ACTUATOR_BANDWIDTH)
    for wi in (0.5, 5.0, 23.0, 56.0, 300.0):
        np.testing.assert_allclose(ours(1j * wi), ref(1j * wi), rtol=1e-9, atol=1e-12)
    # the example's two zeros of the force channels, rad/s
    z_ab = ct.zeros(ct.ss(A, B[:, 1:], Cq[1:], Dq[1:, 1:]))
    z_sd = ct.zeros(ct.ss(A, B[:, 1:], Cq[:1], Dq[:1, 1:]))
    assert np.min(np.abs(np.abs(z_ab) - cb.PUBLISHED["tyre_hop_zero_rad_s"])) < 0.01
    assert np.min(np.abs(np.abs(z_sd) - cb.PUBLISHED["rattlespace_zero_rad_s"])) < 0.01


def test_our_closed_loop_matches_python_control_feedback():
    """closed_loop() (our matrix assembly) against python-control's interconnection of the same car and K."""
    import control as ct

    from suspension.system import control_benchmark as cb
    from suspension.system.control_hinf import inner_plant

    d = cb.design(0.5)
    K = d.controller.info["result"].K
    car = inner_plant(cb.BENCHMARK_CAR, "passive", cb.ACTUATOR_BANDWIDTH)
    Kn = ct.ss(K.A, K.B, K.C, K.D, inputs=["sd", "ab"], outputs=["u"])
    ref = ct.interconnect([car, Kn], inplist=["r"], outlist=["sd", "ab"])
    ours = cb.closed(0.5)
    f = np.array([0.2, 1.0, 3.0, 9.0, 30.0])
    r = frequency_responses(ours, f, ("deflection", "a_s"))
    got = np.array([ref(2j * np.pi * fi)[:, 0] for fi in f])
    np.testing.assert_allclose(r["deflection"], got[:, 0], rtol=1e-8)
    np.testing.assert_allclose(r["a_s"], got[:, 1], rtol=1e-8)


def test_handling_design_cuts_deflection_and_comfort_design_cuts_body_acceleration():
    from suspension.system import control_benchmark as cb

    g = cb.gains(np.logspace(0, 2, 400))
    w = g["omega"]["rad/s"]
    body = (w > 3) & (w < 12)  # around the body resonance
    assert g["β = 0.01"]["ab"][body].max() < 0.8 * g["open loop"]["ab"][body].max()
    assert g["β = 0.99"]["sd"].max() < 0.9 * g["open loop"]["sd"].max()


def test_bump_response_is_exact_against_python_control_simulation():
    import control as ct

    from suspension.system import control_benchmark as cb

    ss = cb.closed(0.5)
    t = np.arange(0, 1.0 + 1e-12, 0.0025)
    ours = cb.bump_response(ss, t)
    tf = np.arange(0, 1.0 + 1e-12, 0.0025 / 8)
    sys = ct.ss(ss.A, ss.B, ss.C, ss.D)
    ref = ct.forced_response(sys, tf, cb.bump_road(tf)).outputs
    i = ss.outputs.index("z_s")
    np.testing.assert_allclose(ours["z_s"], ref[i, ::8], atol=2e-5 * np.abs(ref[i]).max() * 10)
    assert np.abs(ours["road"]).max() == pytest.approx(0.05)


def test_hinf_for_the_paper_car_is_verified_and_stable():
    c = C.controller("hinf")
    res = c.info["result"]
    w = np.logspace(-2, 4, 4000)
    assert c.info["gamma"] == pytest.approx(_sweep_norm(res.P, res.K, w), rel=2e-3)
    assert is_stable(closed_loop(TABLE_I, c, DRIVE.bandwidth))


# ------------------------------------------------------------------ energy


@pytest.mark.parametrize("v, F", [(0.3, 300.0), (1.0, 600.0)])
def test_hysteresis_frequency_matches_event_driven_drive(v, F):
    """Our local switching frequency (U² - u²)/(4ΔiLU), averaged over one electrical cycle, against the
    exact event-driven simulation of the two H-bridges at constant speed and force. At 1 m/s the
    inductive voltage ω_e L I of the commutated phases matters (3 % of the frequency)."""
    from suspension.drive.converter import HysteresisBridge, TwoPhaseActuator, simulate_drive

    act = TwoPhaseActuator.from_design()
    r = simulate_drive(act, HysteresisBridge(), force_reference=F, speed=v, duration=2 * act.pole_pitch / v)
    th = np.linspace(0, 2 * math.pi, 4000, endpoint=False)
    I, w = F / act.force_constant, math.pi * v / act.pole_pitch
    fs = []
    for tr, dtr in ((np.sin, np.cos), (np.cos, lambda x: -np.sin(x))):
        u = act.resistance * I * tr(th) + act.force_constant * v * tr(th) + act.inductance * I * w * dtr(th)
        fs.append(hysteresis_frequency(u, DRIVE).mean())
    assert np.mean(fs) == pytest.approx(r.mean_device_frequency, rel=0.005)
    # the same through drive_power: constant force and speed over one electrical period (θ from the deflection)
    T = 2 * act.pole_pitch / v
    t = np.arange(0, T, T / 4000)
    p = drive_power(DRIVE, t, np.full(t.size, F), np.full(t.size, v), v * t)
    assert p["mean_switching_frequency"] == pytest.approx(r.mean_device_frequency, rel=0.005)
    assert hysteresis_frequency(0.0, DRIVE) == pytest.approx(5000.0)  # paper eq. (25): 50 V, 0.5 A, 5 mH


@pytest.mark.parametrize("name", C.CONTROLLERS)
def test_mechanical_power_is_the_road_input_power(name):
    """On a white-velocity road (ISO 8608, w = 2) the mean power the suspension absorbs is
    k_t G_v / 4 with G_v = (2π n0)² G_d(n0) V, whatever the suspension (the tyre's impulse response
    starts at k_t): every controller must absorb the same mechanical power."""
    V = 72 / 3.6
    Gv = (2 * math.pi * ISO8608_N0) ** 2 * ISO8608_CLASSES["C"] * V
    expected = TABLE_I.tyre_stiffness * Gv / 4
    m = C.evaluate(C.controller(name), ROAD_C72)
    assert -m["power"]["mechanical"] == pytest.approx(expected, rel=0.01)


def test_drive_power_balance():
    """Σ u i = R I² + F v (inductor energy averages out over the period); battery = bridges + device losses."""
    m = C.evaluate(C.controller("skyhook"), ROAD_C72)
    p = m["power"]
    assert p["bridge_output"] == pytest.approx(p["mechanical"] + p["copper"], rel=2e-3, abs=0.05)
    assert p["battery"] == pytest.approx(p["bridge_output"] + p["conduction"] + p["switching"], rel=1e-9)
    assert p["drawn"] + p["returned"] == pytest.approx(p["battery"], rel=1e-9)
    assert p["copper"] == pytest.approx(DRIVE.resistance * (m["force_rms"] / DRIVE.force_constant) ** 2, rel=1e-3)
    burnt = C.evaluate(C.controller("skyhook"), ROAD_C72, regeneration=False)["power"]["battery"]
    assert burnt == pytest.approx(p["drawn"]) and burnt > p["battery"]


@pytest.mark.slow  # whole road periods of the event-driven closed loop
def test_drive_power_against_event_driven_closed_loop():
    """Mean bridge power of our phasor + drive model against the event-driven hysteresis loop of
    suspension.system.closed_loop (skyhook, lossless switches) over whole road periods in steady state."""
    from suspension.drive.converter import HysteresisBridge, TwoPhaseActuator
    from suspension.system.closed_loop import simulate_loop
    from suspension.vehicle.response import steady_state
    from suspension.vehicle.road import SumOfSines

    road = SumOfSines.of((0.01, 1.5), (0.001, 7.5))  # common period 2/3 s
    sim = simulate_loop(TABLE_I, TwoPhaseActuator.from_design(), HysteresisBridge(), road, duration=4.0)
    e = sim.window(2.0, 4.0).energy()
    t = np.arange(0, 2 / 3, 1e-4)
    r = steady_state(state_space(TABLE_I, "electromagnetic"), road, t)
    p = drive_power(DRIVE, t, r["force"], r["v_rel"], r["deflection"])
    assert p["bridge_output"] == pytest.approx(e["battery_net"] / 2.0, rel=0.03)
    assert p["copper"] == pytest.approx(e["copper_loss"] / 2.0, rel=0.03)
    # semiconductor losses over the same window (runs to 2 s and 4 s from rest are identical up to 2 s):
    # the event-driven loop integrates |i| and i² per transistor/diode interval and prices each switching event
    from suspension.drive.losses import DEVICES

    first = simulate_loop(TABLE_I, TwoPhaseActuator.from_design(), HysteresisBridge(), road, duration=2.0)
    l2, l4 = first.semiconductor_losses(DEVICES["igbt"]), sim.semiconductor_losses(DEVICES["igbt"])
    assert p["conduction"] == pytest.approx((l4["conduction"] - l2["conduction"]) / 2.0, rel=0.03)
    assert p["switching"] == pytest.approx((l4["switching"] - l2["switching"]) / 2.0, rel=0.04)


def test_mosfet_bridge_loses_less_than_igbt_at_50V():
    igbt = C.evaluate(C.controller("skyhook"), ROAD_C72, drive=DRIVE)["power"]
    mos = C.evaluate(C.controller("skyhook"), ROAD_C72, drive=DRIVE.with_device("mosfet"))["power"]
    assert mos["conduction"] + mos["switching"] < igbt["conduction"] + igbt["switching"]
    assert mos["mechanical"] == pytest.approx(igbt["mechanical"]) and mos["copper"] == pytest.approx(igbt["copper"])


# ------------------------------------------------------------------ rows, limits and the CLI


def test_rows_have_the_issue_fields_and_limits():
    rows = R.table_rows(classes=("C", "D"), speeds_kmh=(72, 130))
    assert len(rows) == 2 * 2 * len(C.CONTROLLERS)
    for r in rows:
        assert set(R.ROW_FIELDS) <= set(r)
        assert isinstance(r["within_limits"], bool)
        assert r["within_limits"] == (r["limits"] == "")
    d130 = [r for r in rows if r["road"] == "D" and r["speed_kmh"] == 130]
    assert not any(r["within_limits"] for r in d130)  # every law needs more than the 50 V bus there
    assert all(r["within_limits"] for r in rows if r["road"] == "C" and r["speed_kmh"] == 72)


def test_cli_json():
    out = json.loads(R.main(as_json=True))
    assert len(out) == len(C.CONTROLLERS) * len(R.CLASSES) * len(R.SPEEDS_KMH)
    assert all(tuple(r) == R.ROW_FIELDS for r in out)
    assert {r["controller"] for r in out} == set(C.CONTROLLERS)
    assert "a_w" in R.main()
    assert COMMANDS["control"][0] == "suspension.report.control"


# ------------------------------------------------------------------ bad input


@pytest.mark.parametrize("call, word", [
    (lambda: C.controller("pid"), "controller"),
    (lambda: C.controller("skyhook", alpha=0.3), "options"),
    (lambda: hybrid(alpha=1.5), "alpha"),
    (lambda: skyhook(gain=-1.0), "gain"),
    (lambda: LQRWeights(comfort=0, force=0), "comfort"),
    (lambda: LQRWeights(travel=float("nan")), "travel"),
    (lambda: R.row("skyhook", "Z", 72), "road_class"),
    (lambda: R.row("skyhook", "C", -5), "speed_kmh"),
    (lambda: R.row("skyhook", "C", 1e4), "speed_kmh"),
    (lambda: closed_loop(TABLE_I, skyhook(), -3.0), "bandwidth"),
    (lambda: closed_loop(TABLE_I, static_law("a", {"F": 1.0}), None), "ideal actuator"),
    (lambda: static_law("x", {"speed": 1.0}), "gains"),
    (lambda: Drive.from_design(device="thyristor"), "device"),
    (lambda: C.evaluate(skyhook(), "road"), "road"),
    (lambda: R.table_rows(classes=()), "rows"),
    (lambda: drive_power(DRIVE, np.arange(4), np.ones(4), np.ones(4), np.ones(4)), "arrays"),
    (lambda: hysteresis_frequency(np.nan, DRIVE), "voltage"),
    (lambda: __import__("suspension.system.control_hinf", fromlist=["hinf"]).hinf([1]), "params"),
    (lambda: __import__("suspension.system.control_benchmark", fromlist=["design"]).design(1.5), "beta"),
    (lambda: C.controller("hinf", beta=0.0), "beta"),
    (lambda: C.pareto("C", 72, skyhook_gains=range(300)), "200"),
])
def test_bad_input_raises_value_error_naming_it(call, word):
    with pytest.raises(ValueError, match=word):
        call()


def test_unstable_law_is_refused_not_evaluated():
    bad = static_law("push", {"v_s": +8000.0})  # negative skyhook: pumps energy into the body mode
    with pytest.raises(ValueError, match="unstable"):
        C.evaluate(bad, ROAD_C72)


def test_hinf_beta_out_of_range():
    from suspension.system.control_hinf import weights

    for b in (0.0, 1.0, -0.2, float("nan")):
        with pytest.raises(ValueError, match="beta"):
            weights(b)


# ------------------------------------------------------------------ saturated loop (time integration)


def test_unsaturated_integration_reproduces_the_exact_phasor_result():
    """solve_ivp on the closed-loop matrices from the exact periodic state against the frequency-domain
    metrics: a check of both (a wrong initial state or a wrong B shows as a transient)."""
    from suspension.system.control_saturation import simulate_saturated

    road = iso8608_road("C", 110 / 3.6, count=200)
    for name in ("skyhook", "lqr"):
        c = C.controller(name)
        lin = C.evaluate(c, road)
        sim = simulate_saturated(c, road, saturate=False, rate=1000.0)
        assert sim["a_w"] == pytest.approx(lin["a_w"], rel=2e-3)
        assert sim["force_rms"] == pytest.approx(lin["force_rms"], rel=2e-3)
        assert sim["stroke"] == pytest.approx(lin["stroke"], rel=5e-3)


def test_force_range_is_the_voltage_limit_of_the_commutated_phases():
    """At the bounds of force_range the phase voltage R i + e + L di/dt of the sin/cos commutated phases,
    evaluated numerically over an electrical cycle, reaches the usable bus exactly."""
    from suspension.drive.losses import DEVICES
    from suspension.system.control_saturation import force_range

    ub = DRIVE.bus_voltage - 2 * DEVICES["igbt"].v0
    for v in (0.0, 0.6, -1.1):
        lo, hi = force_range(v, DRIVE)
        w = math.pi * v / DRIVE.pole_pitch
        th = np.linspace(0, 2 * math.pi, 20000, endpoint=False)
        for F in (float(lo), float(hi)):
            I = F / DRIVE.force_constant
            i = I * np.sin(th)
            u = DRIVE.resistance * i + DRIVE.force_constant * v * np.sin(th) + DRIVE.inductance * I * w * np.cos(th)
            assert np.abs(u).max() == pytest.approx(ub, rel=1e-6)
    lo0, hi0 = force_range(0.0, DRIVE)
    assert float(hi0) == pytest.approx(-float(lo0)) == pytest.approx(DRIVE.force_constant * ub / DRIVE.resistance)
    lo_f, hi_f = force_range(3.0, DRIVE)  # back-EMF 95 V on a 50 V bus: only a braking force is possible
    assert float(hi_f) < 0 and float(lo_f) == pytest.approx(float(hi_f))


def test_saturation_clips_on_class_d_at_130():
    from suspension.system.control_saturation import simulate_saturated

    road = iso8608_road("D", 130 / 3.6, count=200)
    sim = simulate_saturated(C.controller("lqr"), road, rate=1000.0)
    assert 0.0 < sim["saturated_share"] < 1.0
    assert np.all(np.isfinite(sim["a_s"])) and sim["a_w"] > 0
    with pytest.raises(ValueError, match="rate"):
        simulate_saturated(C.controller("lqr"), road, rate=1e6)


def test_lqr_solves_the_riccati_equation_where_slycot_reports_poor_scaling():
    """A light wheel on a soft, lightly damped spring makes slycot's solver warn that its solution may be
    inaccurate; the gains then come from SciPy's Schur solver and must solve the Riccati equation of the cost."""
    car = QuarterCar(sprung_mass=218.0, unsprung_mass=25.0, spring_stiffness=1.2e4, tyre_stiffness=1.2e5, damping=500.0)
    d = lqr_design(car, LQRWeights())
    A, B, _, _, _ = design_model(car)
    Q, Rm, N = cost_matrices(car, LQRWeights())
    P = sla.solve_continuous_are(A, B, Q, Rm, s=N)
    assert d.K == pytest.approx(np.linalg.solve(Rm, B.T @ P + N.T), rel=1e-6)
    assert np.max(np.linalg.eigvals(A - B @ d.K).real) < 0
