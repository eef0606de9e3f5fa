"""Actuator requirements: closed forms, and the paper's Tables II–III within tolerances set by each row's basis."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from suspension import paper
from suspension.vehicle.requirements import (
    START_UP_DURATION,
    actuator_requirements,
    common_period,
    design_envelope,
    paper_run,
    requirements_for,
    window_sweep,
)
from suspension.vehicle.response import Response
from suspension.vehicle.road import SumOfSines, table_ii_road, table_iii_road


def synthetic(t, deflection, v_rel, force):
    outs = {k: np.zeros_like(t) for k in ("z_s", "z_u", "v_s", "v_u", "a_s", "a_u", "tyre_load")}
    outs.update(deflection=deflection, v_rel=v_rel, force=force)
    return Response(t, np.zeros_like(t), outs, "test")


def test_requirements_of_known_sines():
    w = 2 * math.pi * 2.0
    t = np.linspace(0, 1.0, 100001)  # two whole periods
    r = synthetic(t, 0.03 * np.sin(w * t), 0.03 * w * np.cos(w * t), 500 * np.cos(w * t))
    req = actuator_requirements(r)
    assert req.max_stroke == pytest.approx(0.06, rel=1e-6)
    assert req.max_velocity == pytest.approx(0.03 * w, rel=1e-9)
    assert req.peak_force == pytest.approx(500, rel=1e-9)
    assert req.rms_force == pytest.approx(500 / math.sqrt(2), rel=1e-6)
    # P = 500·0.03w cos² : mean = P0/2, rms = P0·sqrt(3/8)
    p0 = 500 * 0.03 * w
    assert req.mean_power == pytest.approx(p0 / 2, rel=1e-6)
    assert req.rms_power == pytest.approx(p0 * math.sqrt(3 / 8), rel=1e-6)
    assert req.max_absorbed_power == 0.0 and req.max_delivered_power == pytest.approx(p0)


def test_common_period():
    assert common_period(table_iii_road(1)) == pytest.approx(5 / 3)
    assert common_period(table_ii_road()) == pytest.approx(1 / 1.2)
    assert common_period(SumOfSines.of((0.01, 1.0), (0.01, math.sqrt(2))), max_period=30) == pytest.approx(30, rel=0.05)


def test_steady_state_rms_is_period_independent():
    """The RMS over one common period equals the closed form sum of component RMS² (orthogonality)."""
    road = table_iii_road(2)
    run = paper_run(road, "steady-state")
    from suspension.vehicle.quarter_car import state_space
    from suspension.vehicle.response import frequency_response
    ss = state_space()
    amp = [c.amplitude * abs(frequency_response(ss, [c.frequency], "force")[0]) for c in road.components]
    assert actuator_requirements(run).rms_force == pytest.approx(math.sqrt(sum(a * a / 2 for a in amp)), rel=1e-6)


def test_window_sweep_matches_direct():
    d = np.array([1.0, 1.5])
    s = window_sweep(table_ii_road(), d)
    assert s["rms_force"][1] == pytest.approx(requirements_for(table_ii_road()).rms_force, rel=1e-3)
    with pytest.raises(ValueError, match="durations"):
        window_sweep(table_ii_road(), [0.0])


def test_start_up_duration_is_best_fit_of_table_iii():
    """The 1.5 s window is the least-squares fit of the six Table III RMS figures."""
    durations = np.arange(1.0, 3.0, 0.05)
    err = np.zeros_like(durations)
    for c in (1, 2, 3):
        s = window_sweep(table_iii_road(c), durations)
        for q in ("rms_force", "rms_power"):
            err += (s[q] / paper.TABLE_III[c][q] - 1) ** 2
    assert durations[np.argmin(err)] == pytest.approx(START_UP_DURATION, abs=0.051)


def dev(req, quantity, published):
    unit, scale = paper.UNITS[quantity]
    return abs(getattr(req, quantity) * scale / published[quantity] - 1)


def test_table_ii_reproduction():
    start = requirements_for(table_ii_road(), "start-up")
    steady = requirements_for(table_ii_road(), "steady-state")
    for q in ("max_stroke", "peak_force", "rms_force", "peak_power"):
        assert dev(start, q, paper.TABLE_II) < 0.03, q
    assert dev(start, "max_velocity", paper.TABLE_II) < 0.05
    assert dev(steady, "rms_power", paper.TABLE_II) < 0.03


@pytest.mark.parametrize("case", [1, 2, 3])
def test_table_iii_reproduction(case):
    req = requirements_for(table_iii_road(case), "start-up")
    pub = paper.TABLE_III[case]
    assert dev(req, "rms_force", pub) < 0.02
    assert dev(req, "rms_power", pub) < 0.02
    assert dev(req, "peak_force", pub) < 0.03
    if case < 3:
        assert dev(req, "max_stroke", pub) < 0.05
    else:  # does not reproduce: the book reports 180 mm against the printed 160 mm
        assert 1e3 * req.max_stroke == pytest.approx(180, rel=0.01)


def test_design_envelope_is_case_3():
    env = design_envelope()
    assert all(env[k] == 3 for k in env if k.endswith("_case"))
    assert env["rms_power"] == pytest.approx(paper.TABLE_IV["rms_power_W"], rel=0.02)
    assert env["max_velocity"] < paper.TABLE_IV["peak_velocity_m_s"]


@pytest.mark.slow  # the whole reproduction, in a fresh interpreter (python -m suspension reproduce --json)
def test_reproduce_cli_json():
    out = subprocess.run([sys.executable, "-m", "suspension", "reproduce", "--json"], capture_output=True,
                         text=True, check=True).stdout
    rows = json.loads(out)
    keys = {"table", "case", "quantity", "unit", "paper", "computed", "window"}
    assert all(keys <= set(r) for r in rows)
    tables = {(r["table"], r["case"], r["window"]) for r in rows}
    assert ("II", 1, "start-up") in tables and ("III", 3, "steady-state") in tables
    quantities = {r["quantity"] for r in rows if r["table"] in ("II", "III")}
    assert quantities == {"max_stroke", "max_velocity", "peak_force", "rms_force", "peak_power", "rms_power", "comfort_time"}
    comfort = [r for r in rows if r["quantity"] == "comfort_time"]
    assert [r["case"] for r in comfort] == [1, 2, 3] and [r["paper"] for r in comfort] == [4.0, 1.0, 0.01667]
    for r in rows:
        assert math.isfinite(r["computed"])
        if r["paper"] is not None:  # rows such as the chosen load resistance have no paper value
            assert r["paper"] > 0
            assert r["deviation"] == pytest.approx(r["computed"] / r["paper"] - 1, abs=1e-5)
    by_key = {(r["table"], r["case"], r["quantity"]): r for r in rows}
    assert ("V", 1, "force_per_pole") in by_key and ("V", 2, "one_pole_flux") in by_key
    assert by_key[("eq25", 1, "switching_frequency")]["computed"] == pytest.approx(5000, rel=0.05)
    assert by_key[("experiment", 1, "equivalent_damping")]["computed"] == pytest.approx(1350, rel=0.05)


@pytest.mark.slow  # the whole reproduction again, in a fresh interpreter, for the text table
def test_reproduce_cli_text():
    out = subprocess.run([sys.executable, "-m", "suspension", "reproduce"], capture_output=True, text=True, check=True).stdout
    assert "rms_force" in out and "start-up" in out and "steady-state" in out
