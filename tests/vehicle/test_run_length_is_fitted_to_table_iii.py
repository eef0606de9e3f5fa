"""How well paper Table III identifies the start-up window : the sweep, its minima, the
consistent range, and the alternative readings. Reproduction checks, tolerances set by the basis
(the window is *fitted*: these tests check the fit's landscape, never the fitted value against itself)."""

import math

import numpy as np
import pytest

from suspension import paper
from suspension.report.vehicle import requirements_rows
from suspension.vehicle.requirements import (
    START_UP_DURATION,
    alternative_readings,
    printing_noise,
    table_iii_rms_deviation,
    window_identifiability,
    window_sweep,
)
from suspension.vehicle.road import table_iii_road


def test_printing_noise_closed_form():
    # one value 100 printed to units: uniform ±0.5 → σ = 0.5/√3 → 0.2887 %
    assert printing_noise([100.0]) == pytest.approx(0.005 / math.sqrt(3), rel=1e-12)
    values = [paper.TABLE_III[c][q] for c in (1, 2, 3) for q in ("rms_force", "rms_power")]
    assert printing_noise(values) == pytest.approx(0.00572, abs=5e-5)
    with pytest.raises(ValueError, match="values"):
        printing_noise([0.0])


def test_cumulative_deviation_agrees_with_direct_requirements():
    """The fast cumulative sweep equals actuator_requirements cut at each length (independent path)."""
    T = np.array([1.2, 1.5, 2.25])
    e = table_iii_rms_deviation(T)
    direct = np.zeros(T.size)
    for c in (1, 2, 3):
        s = window_sweep(table_iii_road(c), T)
        for q in ("rms_force", "rms_power"):
            direct += (s[q] / paper.TABLE_III[c][q] - 1) ** 2
    np.testing.assert_allclose(e, np.sqrt(direct / 6), atol=2e-4)


def test_several_run_lengths_fit_the_tables():
    wf = window_identifiability()
    assert wf.best == pytest.approx(START_UP_DURATION, abs=0.006)
    minima = [m[0] for m in wf.minima]
    for expected in (1.5, 1.87, 2.245):
        assert any(abs(m - expected) < 0.011 for m in minima), (expected, minima)
    assert len(wf.minima) >= 3
    best, second = wf.minima[0][1], wf.minima[1][1]
    assert second < 1.2 * best             # the second minimum fits nearly as well: not identified
    lo, hi = wf.consistent_range
    assert lo < 1.5 < 1.87 < 2.24 <= hi
    assert 1.45 < lo < 1.5 and 2.24 <= hi < 2.3
    # between the consistent intervals there are lengths that do not fit
    assert len(wf.consistent) >= 3
    assert np.max(wf.deviation) > 10 * wf.threshold


def test_alternative_readings():
    rows = alternative_readings()
    book = rows[0]
    assert book["best_T_s"] == pytest.approx(1.5, abs=0.006)
    nine = [r for r in rows if r["hypothesis"].startswith("from rest, 9 Hz")]
    # any phase of the 9 Hz sine fits within the printing noise at some length: the phase is not identified
    assert all(r["deviation"] < printing_noise([186, 451, 1041, 21, 139, 615]) for r in nine)
    both = [r for r in rows if r["hypothesis"].startswith("from rest, both") and abs(r["phase_rad"] - math.pi) > 0.1]
    # shifting the 1.2 Hz sine (a height step at t = 0) spoils the fit: the start at a zero crossing is identified
    assert min(r["deviation"] for r in both) > 0.1
    steady = rows[-1]
    assert steady["hypothesis"].startswith("window of the periodic steady state") and steady["deviation"] > 0.02


def test_fitted_rows_carry_the_consistent_range():
    rows = [r for r in requirements_rows() if r["basis"] == "fitted"]
    assert rows
    fit = rows[0]["fitted"]
    assert fit["parameter"] == "START_UP_DURATION" and fit["value"] == START_UP_DURATION
    lo, hi = fit["consistent_range"]
    assert lo < START_UP_DURATION < hi
    assert all(r["fitted"] == fit for r in rows)
    assert {r["basis"] for r in requirements_rows() if r["window"] == "steady-state"} == {"predicted"}


@pytest.mark.parametrize("kw", [dict(lo=2.0, hi=1.0), dict(step=0.0), dict(hi=100.0), dict(threshold=-1.0)])
def test_identifiability_rejects_bad_input(kw):
    with pytest.raises(ValueError):
        window_identifiability(**kw)
