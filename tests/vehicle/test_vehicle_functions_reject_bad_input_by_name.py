"""Fuzzing every public vehicle function: valid strategies reach the computation (counted:
at least 90 % of examples must return a result) and the result is finite; invalid strategies raise a
ValueError that names a parameter. Every call runs under a time cap; the known unbounded-work cases
are refused before the work starts."""

from __future__ import annotations

import dataclasses
import math
import signal
import tracemalloc
from contextlib import contextmanager

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension.vehicle import comfort, contact, ride, sensing
from suspension.vehicle import quarter_car as qc
from suspension.vehicle import requirements as rq
from suspension.vehicle import response as rs
from suspension.vehicle import road as rd
from suspension.vehicle import road_statistics as stats

TIME_CAP_S = 10


@contextmanager
def time_cap(seconds: int = TIME_CAP_S):
    def fail(*_):
        raise TimeoutError(f"call exceeded {seconds} s")
    old = signal.signal(signal.SIGALRM, fail)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def finite(x) -> bool:
    if isinstance(x, dict):
        return all(finite(v) for v in x.values())
    if isinstance(x, (tuple, list)):
        return all(finite(v) for v in x)
    if hasattr(x, "as_dict"):
        return finite(x.as_dict())
    if hasattr(x, "outputs"):
        return finite(x.outputs)
    if isinstance(x, str):
        return True
    if dataclasses.is_dataclass(x):
        return finite({f.name: getattr(x, f.name) for f in dataclasses.fields(x)})
    a = np.asarray(x)
    if a.dtype == object:
        return all(finite(v) for v in a.ravel())
    return bool(np.all(np.isfinite(a.astype(complex))))


class Counter:
    def __init__(self):
        self.ok = self.total = 0

    def __call__(self, fn, *args, **kw):
        self.total += 1
        with time_cap():
            try:
                out = fn(*args, **kw)
            except ValueError as err:
                assert str(err), "a ValueError must say what is wrong"
                return None
        assert finite(out), f"{fn.__name__} returned a non-finite result"
        self.ok += 1
        return out


# ---------------------------------------------------------------- valid strategies (physically plausible)

masses_s = st.floats(50, 2000)
masses_u = st.floats(10, 300)
stiff_s = st.floats(5e3, 2e5)
stiff_t = st.floats(5e4, 1e6)
gains = st.floats(0, 2e4)
damp = st.floats(50, 1e4)


@st.composite
def cars(draw):
    return qc.QuarterCar(draw(masses_s), draw(masses_u), draw(stiff_s), draw(stiff_t), draw(damp), draw(gains))


@st.composite
def sine_roads(draw, max_n=3):
    n = draw(st.integers(1, max_n))
    return rd.SumOfSines.of(*[(draw(st.floats(1e-4, 0.1)), draw(st.floats(0.1, 30.0)), draw(st.floats(-7, 7)))
                              for _ in range(n)])


kinds = st.sampled_from(["passive", "hydraulic", "electromagnetic"])
classes = st.sampled_from(list("ABCDE"))

VALID = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def reach(counter: Counter, threshold: float = 0.9):
    assert counter.total > 0
    assert counter.ok / counter.total >= threshold, f"only {counter.ok}/{counter.total} examples reached the computation"


@pytest.mark.slow  # Hypothesis: 40 random cars and roads, each through every response and requirement
def test_valid_quarter_car_and_responses_reach_the_physics():
    c = Counter()

    @VALID
    @given(cars(), kinds, sine_roads(), st.floats(0.2, 2.0))
    def run(p, kind, road, T):
        ss = c(qc.state_space, p, kind)
        c(qc.modes, p, kind)
        c(qc.invariant_point, p)
        c(qc.with_moving_mass, p, 9.0)
        if ss is None:
            return
        t = np.linspace(0, T, 400)
        c(rs.frequency_response, ss, [0.5, 1.2, 9.0], "a_s")
        c(rs.steady_state, ss, road, t)
        c(rs.from_rest, ss, road, t)
        c(rs.respond, p, kind, road, t)
        c(rq.requirements_for, road, "start-up", p, kind, T)
        c(rq.requirements_for, road, "steady-state", p, kind)
        c(rq.line_spectrum, road, p, kind, "force")

    run()
    reach(c)


def test_valid_roads_comfort_ride_reach_the_physics():
    c = Counter()

    @settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(cars(), classes, st.floats(3, 40), st.integers(20, 400), st.integers(0, 2**31), st.floats(0.5, 80.0))
    def run(p, cls, speed, count, seed, f):
        road = c(rd.iso8608_road, cls, speed, count=count, seed=seed)
        c(rd.iso8608_psd, [0.05, 0.5], cls)
        c(rd.drum_road, 3.28, 0.008)
        c(comfort.weighting_gain, [f, 1e160], "Wk")
        c(comfort.boundary, min(max(f, 1.0), 80.0), 1.0)
        c(comfort.exposure_time, [(min(max(f, 1.0), 80.0), 0.5)])
        x = np.sin(2 * np.pi * f * np.arange(0, 2, 1e-3)) + 0.1
        for fn in (comfort.weighted_rms_spectral, comfort.mtvv, comfort.vdv):
            c(fn, x, 1000.0)
        c(comfort.crest_factor, x)
        c(comfort.comfort_reaction, abs(f) / 50)
        if road is None:
            return
        c(ride.ride_metrics, p, "electromagnetic", road)
        c(contact.lift_off, p, "electromagnetic", road)
        c(sensing.sensed_ride_metrics, p, sensing.SkyhookSensing(), road)
        c(rd.band_psd, road)

    run()
    reach(c)


def test_valid_statistics_and_contact_reach_the_physics():
    c = Counter()

    @settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(classes, st.floats(5, 35), st.integers(2, 4))
    def run(cls, speed, n):
        c(stats.peak_statistics, cls, speed, realisations=n, count=200)
        road = rd.iso8608_road(cls, speed, count=100)
        c(contact.simulate_unilateral, qc.TABLE_I, "electromagnetic", road, 0.5, sample_rate=1000.0)

    run()
    reach(c)


# ---------------------------------------------------------------- invalid strategies

bad_numbers = st.sampled_from([0.0, -1.0, -1e-300, 1e-320, float("nan"), float("inf"), -float("inf"), 1e300, "x", None])


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(list(qc.RANGES)), bad_numbers)
def test_invalid_quarter_car_parameters_are_named(name, value):
    if name in ("damping", "skyhook_gain", "friction_force") and value in (0.0, 1e-320):
        return  # zero (and a subnormal) gain is valid
    with pytest.raises(ValueError, match=name):
        qc.QuarterCar(**{name: value})


CASES = [
    (lambda: rd.iso8608_road(count=0.5), "count"),
    (lambda: rd.iso8608_road(count=1), "count"),
    (lambda: rd.iso8608_road(n_min=2.8, n_max=2.83, count=10), "band"),
    (lambda: rd.iso8608_road(seed=1.5), "seed"),
    (lambda: rd.iso8608_road(seed=-1), "seed"),
    (lambda: rd.iso8608_road("Z"), "road_class"),
    (lambda: rd.iso8608_road(speed=float("nan")), "speed"),
    (lambda: rd.SumOfSines.of((0.01, 1.0, 0.0, 5.0)), "pairs"),
    (lambda: rd.SumOfSines.of(3.0), "pairs"),
    (lambda: rd.table_iii_road([1]), "case"),
    (lambda: rd.table_iii_road(True), "case"),
    (lambda: rd.Sine(0.01, 1e9), "frequency"),
    (lambda: rd.drum_road(harmonics=((1.5, 0.1),)), "harmonic"),
    (lambda: rd.iso8608_psd([0.1], "C", waviness=50), "waviness"),
    (lambda: rq.requirements_for(rd.Sine(0.01, 1e5)), "samples"),
    (lambda: rq.requirements_for(rd.table_ii_road(), duration=1e4), "duration"),
    (lambda: rq.requirements_for(rd.table_ii_road(), window="forever"), "window"),
    (lambda: rq.time_grid(rd.table_ii_road(), 1.0, samples_per_period=2.5), "samples_per_period"),
    (lambda: rs.from_rest(qc.state_space(), rd.table_ii_road(), np.linspace(0, 1, 3_000_000)), "samples"),
    (lambda: rs.frequency_response(qc.state_space(qc.TABLE_I.with_(damping=0, skyhook_gain=0), "passive"),
                                   [qc.modes(qc.TABLE_I.with_(damping=0, skyhook_gain=0), "passive")[0].natural_frequency]),
     "pole"),
    (lambda: rs.from_rest("ss", rd.table_ii_road(), [0, 1]), "ss"),
    (lambda: rs.steady_state(qc.state_space(), "road", [0, 1]), "road"),
    (lambda: rs.respond(qc.TABLE_I, "pneumatic", rd.table_ii_road(), [0, 1]), "kind"),
    (lambda: comfort.weighting_gain(["a"]), "frequency"),
    (lambda: comfort.exposure_time([(5.0, 0.1, 3.0)]), "components"),
    (lambda: comfort.exposure_time([(5.0, 1e-300)]), "rms acceleration"),
    (lambda: comfort.crest_factor(np.zeros(10)), "zero"),
    (lambda: comfort.fit_boundary_level([[(5.0, 0.1)]], [1.0, 2.0]), "hours"),
    (lambda: comfort.weighting_sos("Wk", 1e300), "fs"),
    (lambda: comfort.running_rms([1.0, 2.0], 100.0, tau=-1), "tau"),
    (lambda: ride.ride_metrics(road=rd.table_ii_road()), "road"),
    (lambda: ride.synthesize(rd.iso8608_road(), np.ones(3)), "Y"),
    (lambda: ride.carpet(np.zeros(200), np.zeros(200)), "grid"),
    (lambda: ride.requirement_sweep(kinds=("pneumatic",)), "kinds"),
    (lambda: contact.simulate_unilateral(qc.TABLE_I, "electromagnetic", rd.iso8608_road(), 1e4), "samples"),
    (lambda: stats.peak_statistics(realisations=1), "realisations"),
    (lambda: stats.peak_statistics(percentile=30), "percentile"),
    (lambda: stats.coverage_speeds({"jerk": 1.0}), "limits"),
    (lambda: sensing.SkyhookSensing(sample_rate=0.0), "sample_rate"),
    (lambda: sensing.SkyhookSensing(pade_order=0), "pade_order"),
    (lambda: rq.window_identifiability(step=-1), "step"),
    (lambda: rq.printing_noise([]), "values"),
]


@pytest.mark.parametrize("call, name", CASES, ids=[c[1] + str(i) for i, c in enumerate(CASES)])
def test_invalid_input_raises_value_error_naming_it(call, name):
    tracemalloc.start()
    try:
        with time_cap(5):
            with pytest.raises(ValueError, match=name):
                call()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 400e6, f"refusal used {peak / 1e6:.0f} MB"


@settings(max_examples=60, deadline=None)
@given(st.one_of(st.integers(-5, 10), st.floats(allow_nan=True), st.text(max_size=3), st.none(),
                 st.lists(st.integers(), max_size=2)))
def test_table_iii_case_is_1_2_or_3(case):
    """A case is the integer 1, 2 or 3; a float such as 1.0 or a bool is refused, as every count in the package."""
    if isinstance(case, int) and not isinstance(case, bool) and case in (1, 2, 3):
        assert rd.table_iii_road(case).components
    else:
        with pytest.raises(ValueError, match="case"):
            rd.table_iii_road(case)


@settings(max_examples=60, deadline=None)
@given(st.floats(0, 1e300))
def test_weighting_gain_is_finite_at_every_frequency(f):
    g = comfort.weighting_gain([f], "Wk")
    assert np.all(np.isfinite(g)) and np.all(g >= 0) and np.all(g < 1.2)


@settings(max_examples=30, deadline=None)
@given(st.floats(1e-6, 1e-2), st.floats(0.2, 5.0))
def test_steady_state_of_very_low_or_close_frequencies(f_low, f):
    """Very slow sines (down to 1 µHz) and close pairs: a finite answer, the exact RMS."""
    road = rd.SumOfSines.of((0.01, f_low), (0.01, f), (0.005, f * 1.0005))
    with time_cap():
        req = rq.requirements_for(road, "steady-state")
    ss = qc.state_space()
    amps = [c.amplitude * abs(rs.frequency_response(ss, [c.frequency], "force")[0]) for c in road.components]
    assert req.rms_force == pytest.approx(math.sqrt(sum(a * a / 2 for a in amps)), rel=1e-9)
