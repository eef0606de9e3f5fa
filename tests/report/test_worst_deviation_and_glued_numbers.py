"""Small helpers the chapters' prose uses: the worst deviation of report rows and numbers glued as plain floats."""

import numpy as np
import pytest

from suspension.report.vehicle import requirements_rows, worst_deviation
from suspension.views import prose

ROWS = [
    {"table": "III", "case": 1, "quantity": "rms_force", "window": "start-up", "deviation": 0.001},
    {"table": "III", "case": 2, "quantity": "rms_force", "window": "start-up", "deviation": -0.004},
    {"table": "III", "case": 3, "quantity": "rms_force", "window": "start-up", "deviation": 0.002},
    {"table": "III", "case": 3, "quantity": "rms_force", "window": "steady-state", "deviation": 0.09},
    {"table": "II", "case": 1, "quantity": "rms_force", "window": "start-up", "deviation": -0.5},
]


def test_worst_deviation_is_the_largest_magnitude_in_percent():
    assert worst_deviation(ROWS, "III", "rms_force") == pytest.approx(0.4)  # |−0.4 %|, not the signed max
    assert worst_deviation(ROWS, "III", "rms_force", cases=(1, 3)) == pytest.approx(0.2)
    assert worst_deviation(ROWS, "III", "rms_force", window="steady-state") == pytest.approx(9.0)
    with pytest.raises(ValueError, match="quantity"):
        worst_deviation(ROWS, "III", "peak_power")


def test_worst_deviation_on_the_report_matches_the_rows():
    rows = requirements_rows()
    sel = [abs(r["deviation"]) for r in rows if r["table"] == "III" and r["quantity"] == "rms_force"
           and r["window"] == "start-up"]
    assert worst_deviation(rows, "III", "rms_force") == pytest.approx(100 * max(sel))


def test_glue_number_glues_a_plain_float(monkeypatch):
    seen = []
    monkeypatch.setattr(prose, "glue", lambda key, value, display: seen.append((key, value, display)))
    prose.glue_number("k", np.float64(5.1248555963))
    key, value, display = seen[0]
    assert key == "k" and type(value) is float and value == 5.12486 and display is False
    with pytest.raises((TypeError, ValueError)):
        prose.glue_number("k", "not a number")
