"""Property tests of the control API (issues 11 and 12): valid settings (almost always) reach the computation and
give finite numbers; invalid ones raise a ValueError naming the parameter."""

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension.report import control as R
from suspension.system import control as C
from suspension.system.control_laws import closed_loop, hybrid, is_stable, skyhook
from suspension.system.control_lqr import LQRWeights, lqr
from suspension.vehicle.quarter_car import TABLE_I

REACHED = {"valid": 0, "computed": 0}
SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])

laws = st.one_of(
    st.builds(lambda g: ("skyhook", {"gain": g}), st.floats(0, 12000)),
    st.builds(lambda g: ("groundhook", {"gain": g}), st.floats(0, 6000)),
    st.builds(lambda g, a: ("hybrid", {"gain": g, "alpha": a}), st.floats(0, 8000), st.floats(0, 1)),
    st.builds(lambda t, f, tr: ("lqr", {"weights": LQRWeights(tyre=1 / t ** 2, force=1 / f ** 2, travel=1 / tr ** 2)}),
              st.floats(300, 10000), st.floats(200, 10000), st.floats(0.01, 0.5)),
)


@SETTINGS
@given(law=laws, cls=st.sampled_from("ABCD"), speed=st.floats(20, 140))
def test_valid_settings_give_finite_rows(law, cls, speed):
    name, options = law
    REACHED["valid"] += 1
    r = R.row(name, cls, speed, count=120, **options)
    REACHED["computed"] += 1
    for k in ("a_w", "travel_rms_mm", "tyre_load_rms_N", "force_rms_N", "force_peak_N", "electrical_power_W"):
        assert math.isfinite(r[k]), k
    assert r["a_w"] > 0 and r["force_rms_N"] >= 0 and isinstance(r["within_limits"], bool)


def test_valid_strategy_reaches_the_computation():
    assert REACHED["valid"] == 0 or REACHED["computed"] / REACHED["valid"] >= 0.9


@SETTINGS
@given(bad=st.one_of(st.just(float("nan")), st.just(float("inf")), st.floats(-1e6, -1e-3)))
def test_invalid_gains_and_speeds_raise_value_error(bad):
    for call, word in ((lambda: skyhook(gain=bad), "gain"), (lambda: hybrid(gain=bad), "gain"),
                       (lambda: R.row("skyhook", "C", bad), "speed_kmh"),
                       (lambda: LQRWeights(tyre=bad), "tyre")):
        with pytest.raises(ValueError, match=word):
            call()


@SETTINGS
@given(alpha=st.one_of(st.floats(1.0001, 1e6), st.floats(-1e6, -1e-4)))
def test_alpha_outside_unit_interval(alpha):
    with pytest.raises(ValueError, match="alpha"):
        hybrid(alpha=alpha)


@SETTINGS
@given(q=st.floats(1e-3, 1e3), r=st.floats(1e-12, 1e-4))
def test_every_lqr_design_is_stabilising_through_the_current_loop(q, r):
    """LQR is stabilising for the ideal actuator by construction; through the 316 rad/s current loop it stays so
    over these weights (a finite-bandwidth loop could in principle destabilise a high-gain design)."""
    c = lqr(TABLE_I, LQRWeights(comfort=q, force=r))
    assert is_stable(closed_loop(TABLE_I, c, C.default_drive().bandwidth))
