"""Tyre lift-off and the unilateral tyre, random-road peak statistics, sensed skyhook, mover mass:
each against an independent reference."""


import numpy as np
import pytest
from scipy.special import ndtr

from suspension import TABLE_I, frequency_response, from_rest, state_space
from suspension.vehicle.contact import lift_off, simulate_unilateral, static_load
from suspension.vehicle.quarter_car import with_moving_mass
from suspension.vehicle.ride import phasors, ride_metrics, synthesize
from suspension.vehicle.road import iso8608_road
from suspension.vehicle.road_statistics import coverage_speeds, peak_statistics
from suspension.vehicle.sensing import (
    IDEAL,
    SkyhookSensing,
    exact_frequency_response,
    sensed_ride_metrics,
    sensed_state_space,
)


def test_static_load():
    assert static_load(TABLE_I) == pytest.approx(349 * 9.81)


def test_lift_off_fraction_matches_gaussian_and_direct_count():
    road = iso8608_road("D", 25.0, count=2000)
    lo = lift_off(TABLE_I, "electromagnetic", road)
    Y = phasors(TABLE_I, "electromagnetic", road, ("tyre_load",))["tyre_load"]
    _, load = synthesize(road, Y)
    sigma = np.sqrt(np.mean(load ** 2))
    assert lo["ratio"] == pytest.approx(sigma / static_load(TABLE_I), rel=1e-9)   # Parseval vs samples
    assert lo["fraction"] == pytest.approx(np.mean(load < -static_load(TABLE_I)), abs=1e-12)
    assert lo["gaussian_fraction"] == pytest.approx(ndtr(-1 / lo["ratio"]), rel=1e-12)
    assert lo["fraction"] == pytest.approx(lo["gaussian_fraction"], rel=0.3)       # a Gaussian load
    assert lo["flagged"] == 1.0 and lo["ratio"] > 0.5
    good = lift_off(TABLE_I, "electromagnetic", iso8608_road("A", 25.0))
    assert good["fraction"] == 0.0 and good["flagged"] == 0.0


def test_unilateral_tyre_equals_linear_model_while_in_contact():
    road = iso8608_road("A", 20.0, count=200)
    run = simulate_unilateral(TABLE_I, "electromagnetic", road, 3.0, sample_rate=1000.0)
    assert run.airborne_fraction == 0.0
    ref = from_rest(state_space(), road.as_sines(), run.t)
    for name in ("z_s", "z_u", "a_s", "force", "tyre_load"):
        np.testing.assert_allclose(run.outputs[name], ref[name], atol=2e-5 * np.abs(ref[name]).max(), err_msg=name)


def test_unilateral_tyre_never_pulls_and_leaves_the_road_on_class_d():
    road = iso8608_road("D", 25.0)
    run = simulate_unilateral(TABLE_I, "electromagnetic", road, 6.0)
    lin = simulate_unilateral(TABLE_I, "electromagnetic", road, 6.0, unilateral=False)
    static = static_load(TABLE_I)
    assert np.all(run.outputs["tyre_load"] >= -static - 1e-9)
    assert np.any(lin.outputs["tyre_load"] < -static)
    assert 0.01 < run.airborne_fraction < 0.3
    airborne = run.outputs["contact"] == 0
    # airborne, the wheel is above the road: z_u - z_r > static deflection of the tyre
    assert np.all(run.outputs["z_u"][airborne] >= -1e-9 + (road.as_sines().displacement(run.t[airborne])
                                                              + static / TABLE_I.tyre_stiffness) - 1e-6)


def test_peak_statistics_scale_with_class_and_have_scatter():
    a = peak_statistics("B", 20.0, realisations=6, count=800)
    b = peak_statistics("C", 20.0, realisations=6, count=800)
    for q in ("force", "v_rel", "stroke"):
        assert b[q]["median"] == pytest.approx(2 * a[q]["median"], rel=1e-9)   # linear: PSD ×4 → ×2, same seeds
        assert a[q]["p5"] < a[q]["median"] < a[q]["p95"]
    assert a["distance"]["per_realisation"] == pytest.approx(800 / 2.83, rel=1e-9)
    # a Gaussian response: the 99.9th percentile of |y| is close to 3.29 σ
    m = ride_metrics(TABLE_I, "electromagnetic", iso8608_road("C", 20.0, count=800))
    assert b["force"]["median"] == pytest.approx(3.29 * m["rms_force"], rel=0.1)


def test_coverage_speed_of_class_c_velocity():
    c = coverage_speeds({"v_rel": 1.2}, "C", speeds_kmh=(70, 90, 110, 130), realisations=8, count=1000)
    row = c["v_rel"]
    assert row["p95"] <= row["median"] <= row["p5"]
    assert 85 < row["median"] < 125


def test_sensed_skyhook_pade_state_space_matches_exact_delay():
    f = np.array([0.3, 1.2, 5.0, 9.0, 20.0])
    for sen in (SkyhookSensing(), SkyhookSensing(high_pass=1.0, delay=0.01, sample_rate=200.0, force_bandwidth=20.0)):
        ss = sensed_state_space(TABLE_I, sen)
        for out in ("a_s", "tyre_load", "force", "deflection"):
            H = exact_frequency_response(TABLE_I, sen, f, out)
            np.testing.assert_allclose(frequency_response(ss, f, out), H, rtol=1e-5, atol=1e-6 * np.abs(H).max())


def test_ideal_sensing_is_the_papers_law():
    f = np.array([0.5, 1.2, 9.0, 25.0])
    ss = sensed_state_space(TABLE_I, IDEAL)
    for out in ("a_s", "tyre_load", "force", "deflection"):
        np.testing.assert_allclose(frequency_response(ss, f, out),
                                   frequency_response(state_space(TABLE_I, "electromagnetic"), f, out), rtol=1e-10)
    road = iso8608_road("C", 20.0)
    ideal, real = sensed_ride_metrics(TABLE_I, IDEAL, road), sensed_ride_metrics(TABLE_I, SkyhookSensing(), road)
    assert ideal["a_w"] == pytest.approx(ride_metrics(TABLE_I, "electromagnetic", road)["a_w"], rel=1e-10)
    assert real["a_w"] > ideal["a_w"]


def test_unstable_sensing_is_refused():
    with pytest.raises(ValueError, match="unstable"):
        sensed_state_space(TABLE_I.with_(skyhook_gain=60000.0), SkyhookSensing(delay=0.05, force_bandwidth=5.0))
    with pytest.raises(ValueError, match="delay"):
        SkyhookSensing(delay=-1.0)


def test_mover_on_the_wheel_raises_tyre_load():
    road = iso8608_road("C", 20.0)
    base = ride_metrics(TABLE_I, "electromagnetic", road)["tyre_load_rms"]
    heavy = ride_metrics(with_moving_mass(TABLE_I, 10.38), "electromagnetic", road)["tyre_load_rms"]
    assert 1.04 < heavy / base < 1.12


def test_unilateral_run_obeys_newton_on_the_wheel():
    """m_u dv_u/dt = k_s (z_s - z_u) - F_A + F_tyre with the reported (clipped) tyre load, airborne or not."""
    road = iso8608_road("D", 25.0)
    run = simulate_unilateral(TABLE_I, "electromagnetic", road, 4.0, sample_rate=4000.0, rtol=1e-9)
    o, t = run.outputs, run.t
    acc = np.gradient(o["v_u"], t)
    rhs = (TABLE_I.spring_stiffness * o["deflection"] - o["force"] + o["tyre_load"]) / TABLE_I.unsprung_mass
    inner = slice(5, -5)
    err = np.sqrt(np.mean((acc - rhs)[inner] ** 2)) / np.sqrt(np.mean(rhs[inner] ** 2))
    assert err < 0.01
    assert run.airborne_fraction > 0.01


def test_ride_tyre_load_ratio_is_over_the_whole_static_load():
    road = iso8608_road("C", 20.0)
    m = ride_metrics(TABLE_I, "electromagnetic", road)
    assert m["tyre_load_ratio"] == pytest.approx(m["tyre_load_rms"] / ((290 + 59) * 9.81), rel=1e-12)


def test_percentile_stroke_is_the_range_between_percentiles():
    """Recomputed independently from the same seeds: stroke = P_p(d) - P_(100-p)(d), not 2 P_p(|d|)."""
    s = peak_statistics("C", 20.0, realisations=3, count=300, percentile=99.0, seed=11)
    draws = []
    for k in range(3):
        road = iso8608_road("C", 20.0, count=300, seed=11 + k)
        _, d = synthesize(road, phasors(TABLE_I, "electromagnetic", road, ("deflection",))["deflection"])
        draws.append(np.percentile(d, 99.0) - np.percentile(d, 1.0))
    assert s["stroke"]["median"] == pytest.approx(np.median(draws), rel=1e-12)
    assert s["stroke"]["min"] == pytest.approx(min(draws), rel=1e-12)
