"""ISO 2631 boundaries and weightings, evaluation quantities, ISO 8608 roads, random-road requirements."""

import math

import numpy as np
import pytest
from scipy import signal

from suspension.report.vehicle import coverage_frame
from suspension.vehicle.comfort import (
    ISO2631_1_TABLE,
    boundary,
    comfort_reaction,
    crest_factor,
    exposure_time,
    fit_boundary_level,
    frequency_allowance,
    mtvv,
    rms,
    running_rms,
    vdv,
    weight,
    weighted_rms_spectral,
    weighting_gain,
    weighting_sos,
)
from suspension.vehicle.ride import carpet, requirement_sweep, ride_metrics, synthesize, table_iii_exposures
from suspension.vehicle.road import ISO8608_CLASSES, band_psd, iso8608_psd, iso8608_road

FC = np.array(sorted(ISO2631_1_TABLE))


@pytest.mark.parametrize("name, col", [("Wk", 0), ("Wd", 1)])
def test_weighting_matches_iso_table(name, col):
    table = np.array([ISO2631_1_TABLE[f][col] for f in FC]) / 1000
    np.testing.assert_allclose(weighting_gain(FC, name), table, rtol=0.01)


@pytest.mark.parametrize("fs, tol", [(1000.0, 0.04), (2000.0, 0.01)])
def test_digital_weighting_close_to_analog(fs, tol):
    f = FC[FC <= 100]
    for name in ("Wk", "Wd"):
        _, h = signal.sosfreqz(weighting_sos(name, fs), worN=f, fs=fs)
        np.testing.assert_allclose(np.abs(h), weighting_gain(f, name), rtol=tol)


def test_aw_of_pure_sine_is_weight_times_rms():
    fs = 1000.0
    t = np.arange(0, 40, 1 / fs)
    for f in (1.0, 5.0, 16.0):
        x = 0.8 * np.sin(2 * np.pi * f * t)
        expected = weighting_gain(f, "Wk") * 0.8 / math.sqrt(2)
        assert weighted_rms_spectral(x, fs) == pytest.approx(expected, rel=1e-3)
        assert rms(weight(x, fs)[int(20 * fs):]) == pytest.approx(expected, rel=0.01)


def test_vdv_running_rms_and_crest_factor_of_known_signals():
    fs = 1000.0
    T = 40.0
    t = np.arange(0, T, 1 / fs)
    x = 1.5 * np.sin(2 * np.pi * 4 * t)
    # ∫ (A sin)^4 dt = 3 A^4 T / 8
    assert vdv(x, fs) == pytest.approx(1.5 * (3 * T / 8) ** 0.25, rel=1e-3)
    assert crest_factor(x) == pytest.approx(math.sqrt(2), rel=1e-4)
    assert running_rms(x, fs)[-1] == pytest.approx(1.5 / math.sqrt(2), rel=0.02)
    step = np.r_[np.zeros(5000), np.ones(20000)]
    assert mtvv(step, fs) == pytest.approx(1.0, rel=1e-3)  # settles to the step's RMS


def test_iso2631_boundaries():
    assert boundary(5.0, 8.0, "fatigue") == pytest.approx(0.315)
    assert boundary(5.0, 8.0, "exposure") == pytest.approx(0.63)
    assert boundary(5.0, 8.0, "reduced-comfort") == pytest.approx(0.1)
    assert boundary(1.0, 8.0, "fatigue") == pytest.approx(0.63)  # (4/1)^0.5 = 2
    assert boundary(16.0, 1.0, "fatigue") == pytest.approx(2.36)  # 16/8 = 2
    e = exposure_time([(5.0, 0.1)])
    assert e.hours == pytest.approx(8.0) and not e.extrapolated
    assert exposure_time([(5.0, 0.1), (2.0, 0.3)]).governing_frequency == 2.0


def test_table_iii_literal_and_fitted_readings():
    ex = table_iii_exposures()
    hours = [ex[c][1].hours for c in (1, 2, 3)]
    assert hours[0] > hours[1] > hours[2]
    assert 2.0 < hours[0] < 4.0  # the literal reading does not give the paper's 4 h
    low = table_iii_exposures(frequencies=(1.2,))
    level = fit_boundary_level([low[c][0] for c in (1, 2, 3)], [4.0, 1.0, 1 / 60])
    fitted = table_iii_exposures(level=level, frequencies=(1.2,))
    for c, h in zip((1, 2, 3), (4.0, 1.0, 1 / 60)):
        assert fitted[c][1].hours == pytest.approx(h, rel=0.15)


@pytest.mark.parametrize("call, msg", [
    (lambda: frequency_allowance(0.5), "1–80 Hz"), (lambda: boundary(5, 48.0), "duration_h"),
    (lambda: boundary(5, 1.0, "comfortable"), "kind"), (lambda: exposure_time([]), "components"),
    (lambda: exposure_time([(5.0, -1.0)]), "rms acceleration"), (lambda: weighting_gain([1.0], "Wz"), "weighting"),
    (lambda: weighting_sos("Wk", 150.0), "fs"), (lambda: comfort_reaction(float("nan")), "aw"),
    (lambda: vdv([1.0, float("nan")], 100.0), "finite"), (lambda: iso8608_road("Z"), "road_class"),
    (lambda: iso8608_road("C", -3.0), "speed"),
])
def test_comfort_rejects_bad_input(call, msg):
    with pytest.raises(ValueError, match=msg):
        call()


def test_comfort_scale():
    assert comfort_reaction(0.2) == "not uncomfortable"
    assert comfort_reaction(0.7) == "fairly uncomfortable"
    assert comfort_reaction(3.0) == "extremely uncomfortable"


@pytest.mark.parametrize("cls", ["A", "C", "E"])
def test_iso8608_profile_psd_matches_class(cls):
    road = iso8608_road(cls, 20.0)
    c, gen, ref = band_psd(road)
    np.testing.assert_allclose(gen, ref, rtol=1e-9)           # the lines carry exactly the class PSD
    np.testing.assert_allclose(gen, iso8608_psd(c, cls), rtol=0.10)  # and the band averages follow the class line
    # total variance against the closed form ∫ G0 (n/n0)^-2 dn over the cells of the lines (midpoint rule)
    g0 = ISO8608_CLASSES[cls]
    dn = road.n[1] - road.n[0]
    var = g0 * 0.1 ** 2 * (1 / (road.n[0] - dn / 2) - 1 / (road.n[-1] + dn / 2))
    # (5 %: the lowest cells are coarse, Δn/n = 0.5, where the midpoint rule is least accurate for n^-2)
    assert np.sum(road.amplitude ** 2 / 2) == pytest.approx(var, rel=0.05)


def test_random_road_synthesis_is_exact_and_periodic():
    road = iso8608_road("B", 15.0, count=60)
    t, y = synthesize(road, road.amplitude * np.exp(1j * road.phase))
    direct = road.as_sines().displacement(t)
    np.testing.assert_allclose(y, direct, atol=1e-12)
    np.testing.assert_allclose(road.profile(road.speed * t[:50]), direct[:50], atol=1e-12)


def test_ride_metrics_scale_with_road_class_and_phasor_rms():
    a = ride_metrics(road=iso8608_road("A", 20.0))
    b = ride_metrics(road=iso8608_road("B", 20.0))
    assert b["a_w"] == pytest.approx(2 * a["a_w"], rel=1e-9)   # PSD ×4 → amplitude ×2
    assert b["rms_power"] == pytest.approx(4 * a["rms_power"], rel=1e-9)
    road = iso8608_road("C", 20.0)
    m = ride_metrics(road=road)
    from suspension import TABLE_I
    from suspension.vehicle.ride import phasors
    t, f = synthesize(road, phasors(TABLE_I, "electromagnetic", road, ("force",))["force"])
    assert m["rms_force"] == pytest.approx(rms(f), rel=1e-9)   # Parseval


def test_requirement_sweep_and_coverage():
    df = requirement_sweep(classes=("A", "D"), speeds_kmh=(30, 130), progress=False)
    assert len(df) == 2 * 2 * 3 and np.all(np.isfinite(df.select_dtypes("number").to_numpy()))
    cov = coverage_frame(df)
    assert cov.loc["A", "within Table IV at every speed"] == "yes"
    assert cov.loc["D", "within Table IV at every speed"] == "no"


def test_carpet_skyhook_improves_comfort():
    c = carpet(np.array([0.0, 3000.0]), np.array([1000.0]), iso8608_road("C", 60 / 3.6))
    assert c["a_w"][1, 0] < c["a_w"][0, 0]
