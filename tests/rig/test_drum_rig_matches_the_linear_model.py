"""Experiments: spectrum, generator damping, the rig against the linear model, CSV handling."""


import numpy as np
import pytest

from suspension import TABLE_I, frequency_response, state_space
from suspension.drive.converter import TwoPhaseActuator
from suspension.report.rig import workbench_rows
from suspension.rig.spectrum import amplitude_spectrum, spectral_peaks
from suspension.rig.workbench import (
    EXAMPLE_FILE,
    generator_damping,
    generator_impedance_damping,
    lab_winding_resistance,
    load_for_damping,
    nearest_preferred,
    read_measurement,
    simulate_rig,
    synthetic_measurement,
    write_measurement,
)
from suspension.vehicle.road import Sine, SumOfSines, drum_road

ACT = TwoPhaseActuator.from_design()


@pytest.mark.parametrize("lines", [[(1.0, 3.28)], [(0.008, 3.28), (0.0011, 6.93), (0.0004, 11.7)], [(2.5, 0.9), (1.0, 47.3)]])
def test_fft_recovers_amplitude_and_frequency(lines):
    rng = np.random.default_rng(3)
    t = np.arange(0, 5.0, 1e-3)
    x = sum(a * np.sin(2 * np.pi * f * t + rng.uniform(0, 6)) for a, f in lines) + 0.3
    peaks = spectral_peaks(t, x, count=len(lines))
    assert len(peaks) == len(lines)
    for (a, f), p in zip(sorted(lines, key=lambda l: l[1]), peaks):
        assert p.frequency == pytest.approx(f, rel=0.01)
        assert p.amplitude == pytest.approx(a, rel=0.01)


def test_on_bin_sine_has_exact_peak():
    t = np.arange(0, 2.0, 1e-3)
    f, a = amplitude_spectrum(t, 0.5 * np.sin(2 * np.pi * 5.0 * t))
    assert a[np.argmin(abs(f - 5.0))] == pytest.approx(0.5, rel=1e-3)


@pytest.mark.parametrize("t, x, msg", [(np.arange(5.0), np.ones(5), "at least 8"),
                                       (np.r_[0, 1, 1, 2, 3, 4, 5, 6, 7.0], np.ones(9), "increasing"),
                                       (np.r_[0, 1, 2, 3, 4, 5, 6, 7, 9.0], np.ones(9), "uniformly")])
def test_spectrum_rejects_bad_signals(t, x, msg):
    with pytest.raises(ValueError, match=msg):
        amplitude_spectrum(t, x)


def test_generator_damping_formula_and_load():
    c = generator_damping(ACT.force_constant, ACT.resistance, 0.39)
    assert c == pytest.approx(ACT.force_constant ** 2 / (ACT.resistance + 0.39))
    rl = load_for_damping(ACT.force_constant, ACT.resistance, 1350.0)
    assert generator_damping(ACT.force_constant, ACT.resistance, rl) == pytest.approx(1350.0)
    assert nearest_preferred(rl) == pytest.approx(0.39)
    with pytest.raises(ValueError, match="short-circuit"):
        load_for_damping(ACT.force_constant, ACT.resistance, 1e5)
    # with inductance the damping falls and an electrical spring appears; zero L gives the plain formula
    c0, k0 = generator_impedance_damping(ACT.force_constant, ACT.resistance + 0.39, 0.0, 3.28)
    assert c0 == pytest.approx(c) and k0 == 0.0
    c1, k1 = generator_impedance_damping(ACT.force_constant, ACT.resistance + 0.39, 5e-3, 30.0)
    assert c1 < c and k1 > 0


def test_generator_damping_is_position_independent_without_inductance():
    """With L = 0 the generator rig equals the linear passive damper exactly (θ drops out)."""
    road = drum_road(3.28, 0.03)  # large enough to sweep θ over a whole pole pitch
    c = generator_damping(ACT.force_constant, ACT.resistance, 0.39)
    g = simulate_rig("generator", road, 2.0, load_resistance=0.39, inductance=0.0)
    p = simulate_rig("passive", road, 2.0, damping=c)
    assert np.ptp(g.z_s - g.z_u) > ACT.pole_pitch / 2
    np.testing.assert_allclose(g.a_s, p.a_s, atol=1e-4 * np.abs(p.a_s).max())


def test_rig_acceleration_matches_transfer_function():
    f = 3.28
    road = SumOfSines((Sine(0.008, f),))
    c = generator_damping(ACT.force_constant, ACT.resistance, 0.39)
    r = simulate_rig("generator", road, 8.0, load_resistance=0.39, inductance=1.6e-3, sample_rate=1000).steady(5.0)
    peak = [p for p in spectral_peaks(r.t, r.a_s, count=3) if abs(p.frequency - f) < 0.1][0]
    H = frequency_response(state_space(TABLE_I.with_(damping=c, skyhook_gain=0.0), "passive"), [f], "a_s")[0]
    # with inductance the generator is a damper c(ω) plus a spring k(ω) in parallel with k_s
    cw, kw = generator_impedance_damping(ACT.force_constant, ACT.resistance + 0.39, 1.6e-3, f)
    HL = frequency_response(state_space(TABLE_I.with_(damping=cw, skyhook_gain=0.0,
                                                      spring_stiffness=TABLE_I.spring_stiffness + kw), "passive"), [f], "a_s")[0]
    assert peak.amplitude == pytest.approx(0.008 * abs(HL), rel=0.01)
    r0 = simulate_rig("generator", road, 8.0, load_resistance=0.39, inductance=0.0, sample_rate=1000).steady(5.0)
    peak0 = [p for p in spectral_peaks(r0.t, r0.a_s, count=3) if abs(p.frequency - f) < 0.1][0]
    assert peak0.amplitude == pytest.approx(0.008 * abs(H), rel=0.005)


def test_example_file_is_what_the_package_generates(tmp_path):
    shipped = read_measurement(EXAMPLE_FILE)
    fresh = synthetic_measurement()
    for k in shipped:
        np.testing.assert_allclose(shipped[k], fresh[k], rtol=1e-5, atol=1e-9 * np.abs(fresh[k]).max() + 1e-12)


def test_csv_round_trip_loses_no_rows(tmp_path):
    data = synthetic_measurement(duration=1.0)
    path = tmp_path / "run.csv"
    write_measurement(path, data, comment="a test\nwith two comment lines")
    back = read_measurement(path)
    assert back["time"].size == data["time"].size
    np.testing.assert_allclose(back["force"], data["force"], rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("text, msg", [
    ("", "empty"),
    ("time,road,force\n0,0,0\n", "lacks column.*acceleration"),
    ("time,road,acceleration,force\n" + "".join(f"{k},0,0,0\n" for k in range(20)) + "20,0,zero,0\n", "line 22.*not a number"),
    ("time,road,acceleration,force\n" + "".join(f"{k},0,0,0\n" for k in range(20)) + "20,0,0\n", "line 22.*3 fields"),
    ("time,road,acceleration,force\n" + "".join(f"{k},0,0,0\n" for k in range(20)) + "20,nan,0,0\n", "not finite"),
    ("time,road,acceleration,force\n" + "".join(f"{k % 10},0,0,0\n" for k in range(20)), "time does not increase"),
    ("time,road,acceleration,force\n0,0,0,0\n", "at least"),
])
def test_csv_rejects_malformed_files(tmp_path, text, msg):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=msg):
        read_measurement(path)
    with pytest.raises(ValueError, match="no such file"):
        read_measurement(tmp_path / "missing.csv")


def test_drum_road_and_bad_modes():
    r = drum_road()
    assert r.components[0].frequency == 3.28 and r.components[0].amplitude == 0.008
    assert all(c.frequency == pytest.approx(3.28 * k) for c, k in zip(r.components[1:], (2, 3, 4, 5)))
    with pytest.raises(ValueError, match="mode"):
        simulate_rig("hydraulic")
    with pytest.raises(ValueError, match="frequency"):
        drum_road(frequency=0)


@pytest.mark.parametrize("inductance", [1.6e-3, 0.0])
def test_compiled_rig_agrees_with_lsoda_reference(inductance):
    """The compiled fixed-step RK4 against scipy's LSODA at rtol 1e-9 (independent integrator)."""
    a = simulate_rig("generator", duration=2.0, inductance=inductance)
    b = simulate_rig("generator", duration=2.0, inductance=inductance, method="lsoda")
    np.testing.assert_allclose(a.a_s, b.a_s, atol=1e-6 * np.abs(b.a_s).max())
    np.testing.assert_allclose(a.force, b.force, atol=1e-6 * np.abs(b.force).max())
    np.testing.assert_allclose(a.load_power, b.load_power, atol=1e-6 * b.load_power.max())


def test_rig_limits():
    with pytest.raises(ValueError, match="sample_rate"):
        simulate_rig("generator", duration=1e4, sample_rate=1e3)
    with pytest.raises(ValueError, match="method"):
        simulate_rig("generator", method="euler")


def test_lab_winding_damping_is_predicted_from_copper_resistivity():
    """Winding at 20 °C instead of 75 °C: R scales with ρ_Cu(T) = ρ20(1 + α(T − 20)), α = 3.93e-3 /K."""
    r20 = lab_winding_resistance(ACT.resistance, 20.0)
    assert r20 == pytest.approx(ACT.resistance / (1 + 3.93e-3 * 55), rel=2e-3)
    c20 = generator_damping(ACT.force_constant, r20, 0.39)
    assert 1450 < c20 < 1530  # ≈ 1490 N·s/m: 10 % above the paper's 1350 with a cold winding
    rows = {r["quantity"]: r for r in workbench_rows()}
    assert rows["equivalent_damping_20C"]["basis"] == "predicted"
    assert rows["equivalent_damping_20C"]["computed"] == pytest.approx(c20, rel=1e-6)
    assert rows["load_resistance"]["basis"] == "given" and rows["equivalent_damping"]["basis"] == "design"
